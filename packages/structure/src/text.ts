/**
 * Allocation-free scanning helpers: numbers parsed straight from a range of a string (no
 * substring), blank tests, trimmed ranges.
 */

const POW10 = [1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 13;
}

/**
 * Decimal number in `s[start, end)`, surrounding blanks allowed: optional sign, digits, optional
 * fraction, optional exponent. NaN when the range is blank or holds anything else.
 */
export function parseNumber(s: string, start: number, end: number): number {
  while (start < end && isSpace(s.charCodeAt(start))) start++;
  while (end > start && isSpace(s.charCodeAt(end - 1))) end--;
  if (start >= end) return NaN;
  let i = start;
  let c = s.charCodeAt(i);
  let neg = false;
  if (c === 45 || c === 43) {
    neg = c === 45;
    i++;
  }
  let mant = 0;
  let digits = 0;
  let exp = 0;
  while (i < end) {
    c = s.charCodeAt(i);
    if (c < 48 || c > 57) break;
    mant = mant * 10 + (c - 48);
    digits++;
    i++;
  }
  if (i < end && c === 46) {
    i++;
    while (i < end) {
      c = s.charCodeAt(i);
      if (c < 48 || c > 57) break;
      mant = mant * 10 + (c - 48);
      digits++;
      exp--;
      i++;
    }
  }
  if (digits === 0) return NaN;
  if (i < end && (c === 101 || c === 69)) {
    i++;
    let eneg = false;
    c = s.charCodeAt(i);
    if (i < end && (c === 45 || c === 43)) {
      eneg = c === 45;
      i++;
    }
    let e = 0;
    let ed = 0;
    while (i < end) {
      c = s.charCodeAt(i);
      if (c < 48 || c > 57) break;
      e = e * 10 + (c - 48);
      ed++;
      i++;
    }
    if (ed === 0) return NaN;
    exp += eneg ? -e : e;
  }
  if (i !== end) return NaN;
  if (digits > 15 || exp < -22 || exp > 22) return Number(s.slice(start, end)); // validated above
  const v = exp < 0 ? mant / POW10[-exp]! : mant * POW10[exp]!;
  return neg ? -v : v;
}

/** Integer in `s[start, end)` (blanks allowed around it); NaN when blank or not an integer. */
export function parseInteger(s: string, start: number, end: number): number {
  while (start < end && isSpace(s.charCodeAt(start))) start++;
  while (end > start && isSpace(s.charCodeAt(end - 1))) end--;
  if (start >= end) return NaN;
  let i = start;
  let neg = false;
  const c0 = s.charCodeAt(i);
  if (c0 === 45 || c0 === 43) {
    neg = c0 === 45;
    i++;
  }
  if (i >= end || end - i > 15) return NaN;
  let v = 0;
  for (; i < end; i++) {
    const c = s.charCodeAt(i);
    if (c < 48 || c > 57) return NaN;
    v = v * 10 + (c - 48);
  }
  return neg ? -v : v;
}

/** True when `s[start, end)` holds only blanks (or is empty / past the end of the line). */
export function isBlank(s: string, start: number, end: number): boolean {
  for (let i = start; i < end; i++) if (!isSpace(s.charCodeAt(i))) return false;
  return true;
}

/** Trimmed substring of `s[start, min(end, lineEnd))`; "" when past the end. */
export function field(s: string, start: number, end: number, lineEnd: number): string {
  if (end > lineEnd) end = lineEnd;
  while (start < end && isSpace(s.charCodeAt(start))) start++;
  while (end > start && isSpace(s.charCodeAt(end - 1))) end--;
  return start < end ? s.slice(start, end) : '';
}

/** A short, printable excerpt of a value for error messages. */
export function excerpt(s: string, max = 40): string {
  const t = s.length > max ? `${s.slice(0, max)}...` : s;
  return JSON.stringify(t);
}

/** A cursor over the lines of a text (LF or CRLF, a leading BOM skipped), 1-based line numbers for error messages. */
export class Lines {
  pos = 0;
  lineNo = 0;
  start = 0;
  end = 0;
  constructor(readonly text: string) {
    if (text.charCodeAt(0) === 0xfeff) this.pos = 1;
  }
  /** Advance to the next line; false at the end of the text. */
  next(): boolean {
    const t = this.text;
    if (this.pos >= t.length) return false;
    let nl = t.indexOf('\n', this.pos);
    if (nl < 0) nl = t.length;
    let e = nl;
    if (e > this.pos && t.charCodeAt(e - 1) === 13) e--;
    this.start = this.pos;
    this.end = e;
    this.pos = nl + 1;
    this.lineNo++;
    return true;
  }
  /** The current line, without its line ending. */
  line(): string {
    return this.text.slice(this.start, this.end);
  }
  /** True when only blank lines remain. */
  atEnd(): boolean {
    const t = this.text;
    for (let i = this.pos; i < t.length; i++) {
      const c = t.charCodeAt(i);
      if (c !== 32 && c !== 10 && c !== 13 && c !== 9) return false;
    }
    return true;
  }
}
