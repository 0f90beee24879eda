/**
 * The built-in picture of the deformable-picture layer, drawn procedurally (no file to load): a checkerboard
 * with a stylised face on it — straight lines and circles show every bend of the warp.
 */

export const SAMPLE_SIZE = 512;

/** Draws the sample picture on a new canvas of SAMPLE_SIZE². */
export function drawSampleImage(): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = SAMPLE_SIZE;
  c.height = SAMPLE_SIZE;
  const g = c.getContext('2d');
  if (!g) return c;
  const n = 8;
  const s = SAMPLE_SIZE / n;
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      g.fillStyle = (i + j) % 2 === 0 ? '#f4e6c8' : '#d7e7f2';
      g.fillRect(i * s, j * s, s, s);
    }
  g.strokeStyle = 'rgba(40, 50, 70, 0.35)';
  g.lineWidth = 2;
  for (let k = 0; k <= n; k++) {
    g.beginPath();
    g.moveTo(k * s, 0);
    g.lineTo(k * s, SAMPLE_SIZE);
    g.moveTo(0, k * s);
    g.lineTo(SAMPLE_SIZE, k * s);
    g.stroke();
  }
  const cx = SAMPLE_SIZE / 2;
  const cy = SAMPLE_SIZE * 0.52;
  // Hair, face, ears.
  g.fillStyle = '#5b3a29';
  g.beginPath();
  g.ellipse(cx, cy - 40, 150, 150, 0, Math.PI, 2 * Math.PI);
  g.fill();
  g.fillStyle = '#f2c29b';
  g.strokeStyle = '#6b4a36';
  g.lineWidth = 6;
  for (const ex of [-148, 148]) {
    g.beginPath();
    g.ellipse(cx + ex, cy + 10, 22, 36, 0, 0, 2 * Math.PI);
    g.fill();
    g.stroke();
  }
  g.beginPath();
  g.ellipse(cx, cy + 10, 140, 165, 0, 0, 2 * Math.PI);
  g.fill();
  g.stroke();
  // Eyes, brows.
  for (const ex of [-55, 55]) {
    g.fillStyle = '#ffffff';
    g.beginPath();
    g.ellipse(cx + ex, cy - 20, 28, 18, 0, 0, 2 * Math.PI);
    g.fill();
    g.stroke();
    g.fillStyle = '#2b5f8a';
    g.beginPath();
    g.arc(cx + ex, cy - 20, 11, 0, 2 * Math.PI);
    g.fill();
    g.beginPath();
    g.moveTo(cx + ex - 32, cy - 58);
    g.lineTo(cx + ex + 32, cy - 62);
    g.stroke();
  }
  // Nose and mouth.
  g.beginPath();
  g.moveTo(cx, cy - 5);
  g.lineTo(cx - 16, cy + 45);
  g.lineTo(cx + 8, cy + 50);
  g.stroke();
  g.strokeStyle = '#a3343a';
  g.lineWidth = 8;
  g.beginPath();
  g.arc(cx, cy + 60, 60, 0.15 * Math.PI, 0.85 * Math.PI);
  g.stroke();
  // A straight bar and the title: straight lines show bending best.
  g.fillStyle = '#1f6fb2';
  g.fillRect(0, SAMPLE_SIZE - 56, SAMPLE_SIZE, 56);
  g.fillStyle = '#ffffff';
  g.font = 'bold 40px "Atkinson Hyperlegible Next Variable", "DejaVu Sans", sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText('FFD Lab', cx, SAMPLE_SIZE - 28);
  return c;
}
