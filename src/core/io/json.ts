/**
 * The strict JSON reader of scene files and page links: RFC 8259 JSON, as JSON.parse reads it, plus what JSON.parse
 * cannot see — a key given twice in one object is refused (naming the key and where), nesting is bounded
 * (MAX_JSON_DEPTH, so no input can exhaust the stack), and a UTF-8 byte order mark before the text is skipped.
 * Objects are plain objects; a "__proto__" key becomes an own property, as with JSON.parse.
 */
import { FfdError } from '../errors';
import { MAX_JSON_DEPTH } from '../limits';
import { stripBom } from './text-input';

const QUOTE = 0x22, BACKSLASH = 0x5c, MINUS = 0x2d, PLUS = 0x2b, DOT = 0x2e, ZERO = 0x30, NINE = 0x39;
const ESCAPES: Record<string, string> = { '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t' };

class Reader {
  pos = 0;
  /** The keys and indices from the root to the value being read (for messages only). */
  readonly path: (string | number)[] = [];
  constructor(
    readonly text: string,
    readonly field: string,
  ) {}

  fail(rule: string, at = this.pos): never {
    const near = this.text.slice(at, at + 20);
    const { line, column } = this.position(at);
    throw new FfdError(this.field, near === '' ? 'the end of the text' : near, `must be valid JSON (${rule} at line ${line}, column ${column})`);
  }

  space(): void {
    const t = this.text;
    for (;;) {
      const c = t.charCodeAt(this.pos);
      if (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) this.pos++;
      else return;
    }
  }

  value(depth: number): unknown {
    this.space();
    const t = this.text;
    const c = t.charCodeAt(this.pos);
    if (c === 0x7b) return this.object(depth + 1);
    if (c === 0x5b) return this.array(depth + 1);
    if (c === QUOTE) return this.string();
    if (c === MINUS || (c >= ZERO && c <= NINE)) return this.number();
    if (t.startsWith('true', this.pos)) return (this.pos += 4), true;
    if (t.startsWith('false', this.pos)) return (this.pos += 5), false;
    if (t.startsWith('null', this.pos)) return (this.pos += 4), null;
    return this.fail(this.pos >= t.length ? 'unexpected end, a value expected' : 'a value expected');
  }

  object(depth: number): Record<string, unknown> {
    if (depth > MAX_JSON_DEPTH) this.fail(`nested deeper than ${MAX_JSON_DEPTH} levels`);
    this.pos++;
    const out: Record<string, unknown> = {};
    this.space();
    if (this.text.charCodeAt(this.pos) === 0x7d) return this.pos++, out;
    for (;;) {
      this.space();
      const keyAt = this.pos;
      if (this.text.charCodeAt(this.pos) !== QUOTE) this.fail('a key in double quotes expected');
      const key = this.string();
      if (Object.prototype.hasOwnProperty.call(out, key)) {
        const { line, column } = this.position(keyAt);
        throw new FfdError(this.pathField(key), key, `is given twice (a JSON object names each key once; line ${line}, column ${column})`);
      }
      this.space();
      if (this.text.charCodeAt(this.pos) !== 0x3a) this.fail('":" expected after the key');
      this.pos++;
      this.path.push(key);
      const v = this.value(depth);
      this.path.pop();
      if (key === '__proto__') Object.defineProperty(out, key, { value: v, writable: true, enumerable: true, configurable: true });
      else out[key] = v;
      this.space();
      const c = this.text.charCodeAt(this.pos);
      this.pos++;
      if (c === 0x7d) return out;
      if (c !== 0x2c) this.fail('"," or "}" expected', this.pos - 1);
    }
  }

  array(depth: number): unknown[] {
    if (depth > MAX_JSON_DEPTH) this.fail(`nested deeper than ${MAX_JSON_DEPTH} levels`);
    this.pos++;
    const out: unknown[] = [];
    this.space();
    if (this.text.charCodeAt(this.pos) === 0x5d) return this.pos++, out;
    for (;;) {
      this.path.push(out.length);
      out.push(this.value(depth));
      this.path.pop();
      this.space();
      const c = this.text.charCodeAt(this.pos);
      this.pos++;
      if (c === 0x5d) return out;
      if (c !== 0x2c) this.fail('"," or "]" expected', this.pos - 1);
    }
  }

  /** `field.a.b[2].key`: where the value being read sits. */
  pathField(key: string): string {
    let f = this.field;
    for (const p of this.path) f += typeof p === 'number' ? `[${p}]` : `.${p}`;
    return `${f}.${key}`;
  }

  /** The line and column (from 1) of the character at `at`; the messages spell them out where they are made. */
  position(at: number): { line: number; column: number } {
    let line = 1, column = 1;
    for (let i = 0; i < at; i++) {
      if (this.text.charCodeAt(i) === 0x0a) {
        line++;
        column = 1;
      } else column++;
    }
    return { line, column };
  }

  string(): string {
    const t = this.text;
    const start = ++this.pos;
    let i = start;
    for (;;) {
      const c = t.charCodeAt(i);
      if (c === QUOTE) {
        this.pos = i + 1;
        return t.slice(start, i);
      }
      if (c === BACKSLASH) break;
      if (c < 0x20 || i >= t.length) this.fail(i >= t.length ? 'unterminated string' : 'a control character in a string', i);
      i++;
    }
    let s = t.slice(start, i);
    for (;;) {
      const c = t.charCodeAt(i);
      if (i >= t.length) this.fail('unterminated string', i);
      if (c === QUOTE) {
        this.pos = i + 1;
        return s;
      }
      if (c < 0x20) this.fail('a control character in a string', i);
      if (c !== BACKSLASH) {
        s += t[i++];
        continue;
      }
      const e = t[i + 1];
      if (e === 'u') {
        const hex = t.slice(i + 2, i + 6);
        if (!/^[0-9a-fA-F]{4}$/.test(hex)) this.fail('a \\u escape needs 4 hex digits', i);
        s += String.fromCharCode(parseInt(hex, 16));
        i += 6;
      } else if (e !== undefined && e in ESCAPES) {
        s += ESCAPES[e];
        i += 2;
      } else this.fail('an unknown escape in a string', i);
    }
  }

  number(): number {
    const t = this.text;
    const start = this.pos;
    let i = start;
    if (t.charCodeAt(i) === MINUS) i++;
    const digits = (): number => {
      const from = i;
      while (t.charCodeAt(i) >= ZERO && t.charCodeAt(i) <= NINE) i++;
      return i - from;
    };
    if (t.charCodeAt(i) === ZERO) i++;
    else if (digits() === 0) this.fail('a digit expected', i);
    if (t.charCodeAt(i) === DOT) {
      i++;
      if (digits() === 0) this.fail('a digit expected after "."', i);
    }
    const e = t.charCodeAt(i);
    if (e === 0x65 || e === 0x45) {
      i++;
      const s = t.charCodeAt(i);
      if (s === PLUS || s === MINUS) i++;
      if (digits() === 0) this.fail('a digit expected in the exponent', i);
    }
    this.pos = i;
    return Number(t.slice(start, i));
  }
}

/**
 * Reads JSON text strictly (see the module doc). Throws FfdError naming `field` (or `field.key.path` for a repeated
 * key) with the line and column. Allocates the values.
 */
export function parseJson(text: string, field = 'json'): unknown {
  const r = new Reader(stripBom(text), field);
  const v = r.value(0);
  r.space();
  if (r.pos < r.text.length) r.fail('unexpected text after the JSON value');
  return v;
}
