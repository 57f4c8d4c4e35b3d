/**
 * CIF 1.1 / STAR tokenizer over a whole text. No substring is made unless asked for: a token is a
 * range `[start, end)` of the text plus its kind and its 1-based line.
 *
 * - whitespace separates tokens; `#` outside a value starts a comment to the end of the line;
 * - `'...'` and `"..."`: a quote closes the value only when followed by whitespace or the end
 *   (so `'O5''` style primes and `"C1"'` work), and a quoted value cannot span lines;
 * - `;` at the start of a line opens a text field that ends at the next line starting with `;`;
 * - `loop_`, `data_NAME`, `save_`, `global_`, `stop_` are reserved words (case-insensitive);
 * - `_name` is a tag; unquoted `?` and `.` are the unknown / inapplicable values.
 */
import { StructureParseError } from './model.ts';

export const TOKEN_EOF = 0;
export const TOKEN_TAG = 1;
export const TOKEN_VALUE = 2;
export const TOKEN_LOOP = 3;
export const TOKEN_DATA = 4;
export const TOKEN_SAVE = 5;
export const TOKEN_GLOBAL = 6;
export const TOKEN_STOP = 7;

export const VALUE_BARE = 0;
export const VALUE_QUOTED = 1;
export const VALUE_TEXT = 2;
/** Unquoted `?`. */
export const VALUE_UNKNOWN = 3;
/** Unquoted `.`. */
export const VALUE_INAPPLICABLE = 4;

/** A value as a range of the source text. */
export interface CifValueRef {
  start: number;
  end: number;
  kind: number;
  line: number;
}

export class CifTokenizer implements CifValueRef {
  /** Token type of the last `next()`. */
  type = TOKEN_EOF;
  start = 0;
  end = 0;
  /** Value kind (VALUE_*) when `type` is TOKEN_VALUE. */
  kind = VALUE_BARE;
  /** 1-based line the token starts on. */
  line = 1;

  private pos = 0;
  private curLine = 1;
  private lineStart = 0;
  private pushedBack = false;

  constructor(
    readonly text: string,
    readonly file: string,
  ) {
    if (text.charCodeAt(0) === 0xfeff) this.pos = this.lineStart = 1;
  }

  /** Make the next `next()` return the current token again. */
  unread(): void {
    this.pushedBack = true;
  }

  /** The current token's text (quotes and text-field markers removed). */
  value(): string {
    return this.text.slice(this.start, this.end);
  }

  /** A parse error at the current token's line (or `line`). */
  error(what: string, line = this.line): StructureParseError {
    return new StructureParseError(this.file, line, what);
  }

  next(): number {
    if (this.pushedBack) {
      this.pushedBack = false;
      return this.type;
    }
    const s = this.text;
    const n = s.length;
    let i = this.pos;
    let c = 0;
    for (;;) {
      if (i >= n) {
        this.pos = i;
        this.line = this.curLine;
        this.start = this.end = n;
        return (this.type = TOKEN_EOF);
      }
      c = s.charCodeAt(i);
      if (c === 10) {
        i++;
        this.curLine++;
        this.lineStart = i;
      } else if (c === 32 || c === 9 || c === 13) {
        i++;
      } else if (c === 35) {
        const nl = s.indexOf('\n', i);
        i = nl < 0 ? n : nl;
      } else break;
    }
    this.line = this.curLine;

    if (c === 59 && i === this.lineStart) return this.textField(i);
    if (c === 39 || c === 34) return this.quoted(i, c);

    const start = i;
    while (i < n) {
      c = s.charCodeAt(i);
      if (c === 32 || c === 10 || c === 9 || c === 13) break;
      i++;
    }
    this.pos = i;
    this.start = start;
    this.end = i;
    const len = i - start;
    const c0 = s.charCodeAt(start);
    if (c0 === 95) return (this.type = TOKEN_TAG);
    this.type = TOKEN_VALUE;
    this.kind = VALUE_BARE;
    if (len === 1) {
      if (c0 === 63) this.kind = VALUE_UNKNOWN;
      else if (c0 === 46) this.kind = VALUE_INAPPLICABLE;
      return TOKEN_VALUE;
    }
    if (len >= 5) {
      const l0 = c0 | 0x20;
      if (s.charCodeAt(start + 4) === 95 /* _ */ && (l0 === 108 || l0 === 100 || l0 === 115)) {
        const word = s.slice(start, start + 5).toLowerCase();
        if (word === 'loop_' && len === 5) return (this.type = TOKEN_LOOP);
        if (word === 'data_') {
          this.start = start + 5;
          return (this.type = TOKEN_DATA);
        }
        if (word === 'save_') {
          this.start = start + 5;
          return (this.type = TOKEN_SAVE);
        }
      }
      if (len === 5 && s.slice(start, i).toLowerCase() === 'stop_') return (this.type = TOKEN_STOP);
      if (len === 7 && s.slice(start, i).toLowerCase() === 'global_') return (this.type = TOKEN_GLOBAL);
    }
    return TOKEN_VALUE;
  }

  private quoted(i: number, q: number): number {
    const s = this.text;
    const n = s.length;
    let nl = s.indexOf('\n', i);
    if (nl < 0) nl = n;
    let j = i + 1;
    for (;;) {
      const k = s.indexOf(q === 39 ? "'" : '"', j);
      if (k < 0 || k >= nl)
        throw this.error(`unterminated ${q === 39 ? 'single' : 'double'}-quoted value (expected a closing quote before the end of the line)`);
      const after = k + 1 < n ? s.charCodeAt(k + 1) : 32;
      if (after === 32 || after === 10 || after === 9 || after === 13) {
        this.start = i + 1;
        this.end = k;
        this.pos = k + 1;
        this.kind = VALUE_QUOTED;
        return (this.type = TOKEN_VALUE);
      }
      j = k + 1;
    }
  }

  private textField(i: number): number {
    const s = this.text;
    const close = s.indexOf('\n;', i);
    if (close < 0) throw this.error('unterminated text field (expected a line starting with ";")');
    let lines = 0;
    for (let k = s.indexOf('\n', i); k >= 0 && k <= close; k = s.indexOf('\n', k + 1)) lines++;
    this.curLine += lines;
    this.lineStart = close + 1;
    this.start = i + 1;
    let end = close;
    if (end > this.start && s.charCodeAt(end - 1) === 13) end--;
    this.end = end;
    this.pos = close + 2;
    this.kind = VALUE_TEXT;
    return (this.type = TOKEN_VALUE);
  }
}

/** Text of a value reference ("" for `?` and `.`). */
export function refText(text: string, v: CifValueRef): string {
  return v.kind === VALUE_UNKNOWN || v.kind === VALUE_INAPPLICABLE ? '' : text.slice(v.start, v.end);
}

/** True when the value is `?` or `.` (unquoted). */
export function isNull(v: CifValueRef): boolean {
  return v.kind === VALUE_UNKNOWN || v.kind === VALUE_INAPPLICABLE;
}
