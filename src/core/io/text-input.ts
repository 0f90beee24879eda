/** Text a user hands in: a UTF-8 byte order mark (U+FEFF) before a scene, CSV or OBJ is not part of the text. */
export function stripBom(text: string): string {
  return text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
}
