/**
 * The output arrays of the main thread's dense grids, reused from frame to frame. A fresh Float64Array per grid
 * and frame is what a drag cost on the CPU path: in Chromium a new 16 MB array (a 1024² grid's x, y) took 45.7 ms
 * against 2.6 ms for evaluating the grid into an array it had already (fast evaluator, 4×4 cubic lattice, medians
 * of 15), and a frame made two (the surface and its displacements).
 *
 * Each role (a side's surface, its displacements) has two arrays, handed out in turn: the frame model being
 * replaced keeps its numbers while the next one is computed into the other array. A model is therefore valid until
 * the second model after it is computed; the page only reads its newest model (the frame loop, the panels, picking,
 * the exports and the automation hooks all read GridSource.model when they run). Small grids are not worth it and
 * are allocated as before.
 */

/** Grids with more numbers than this (a 129² grid's x, y) get reused arrays. */
export const REUSE_MIN_NUMBERS = 2 * 129 * 129;

export class FrameBuffers {
  private readonly rings = new Map<string, { length: number; arrays: (Float64Array | null)[]; next: number }>();

  /**
   * An array of exactly `length` numbers for `role`, the other one of its two than last time (contents: stale).
   * Each array is allocated when first handed out, so a grid shown once costs one.
   */
  take(role: string, length: number): Float64Array {
    let ring = this.rings.get(role);
    if (!ring || ring.length !== length) {
      ring = { length, arrays: [null, null], next: 0 };
      this.rings.set(role, ring);
    }
    const a = (ring.arrays[ring.next] ??= new Float64Array(length));
    ring.next = 1 - ring.next;
    return a;
  }

  /** Lets the arrays go (a mode or structure without dense main-thread grids). */
  clear(): void {
    this.rings.clear();
  }
}
