/**
 * Byte-level scanning of ASCII text (headers and number lists) without decoding the whole file
 * into a string: a cursor over the bytes, lines, and a float parser.
 */

export class TextCursor {
  pos = 0;
  constructor(readonly bytes: Uint8Array, start = 0) {
    this.pos = start;
  }

  get done(): boolean {
    return this.pos >= this.bytes.length;
  }

  /** The next line (without \r\n), or null at the end. ASCII/Latin-1 only. */
  line(maxLength = 1 << 16): string | null {
    const b = this.bytes;
    if (this.pos >= b.length) return null;
    let end = this.pos;
    while (end < b.length && b[end] !== 0x0a && end - this.pos < maxLength) end++;
    let stop = end;
    if (stop > this.pos && b[stop - 1] === 0x0d) stop--;
    const s = latin1(b, this.pos, stop);
    this.pos = end < b.length && b[end] === 0x0a ? end + 1 : end;
    return s;
  }

  skipSpace(): void {
    const b = this.bytes;
    while (this.pos < b.length) {
      const c = b[this.pos]!;
      if (c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d || c === 0x2c) this.pos++;
      else break;
    }
  }

  /**
   * Parses the next number (decimal, optional sign, fraction, exponent; also nan/inf), or returns
   * undefined (cursor unchanged) when the next token is not a number.
   */
  number(): number | undefined {
    this.skipSpace();
    const b = this.bytes;
    const n = b.length;
    let i = this.pos;
    if (i >= n) return undefined;
    let neg = false;
    if (b[i] === 0x2d || b[i] === 0x2b) {
      neg = b[i] === 0x2d;
      i++;
    }
    let mant = 0;
    let digits = 0;
    let exp10 = 0;
    let any = false;
    while (i < n && b[i]! >= 0x30 && b[i]! <= 0x39) {
      if (digits < 17) {
        mant = mant * 10 + (b[i]! - 0x30);
        if (mant !== 0) digits++;
      } else exp10++;
      any = true;
      i++;
    }
    if (i < n && b[i] === 0x2e) {
      i++;
      while (i < n && b[i]! >= 0x30 && b[i]! <= 0x39) {
        if (digits < 17) {
          mant = mant * 10 + (b[i]! - 0x30);
          if (mant !== 0) digits++;
          exp10--;
        }
        any = true;
        i++;
      }
    }
    if (!any) {
      const word = latin1(b, i, Math.min(n, i + 3)).toLowerCase();
      if (word === 'nan' || word === 'inf') {
        this.pos = i + 3;
        if (word === 'inf' && latin1(b, this.pos, Math.min(n, this.pos + 5)).toLowerCase() === 'inity') this.pos += 5;
        return word === 'nan' ? NaN : neg ? -Infinity : Infinity;
      }
      return undefined;
    }
    if (i < n && (b[i] === 0x65 || b[i] === 0x45)) {
      let j = i + 1;
      let eneg = false;
      if (j < n && (b[j] === 0x2d || b[j] === 0x2b)) {
        eneg = b[j] === 0x2d;
        j++;
      }
      let e = 0;
      let eany = false;
      while (j < n && b[j]! >= 0x30 && b[j]! <= 0x39) {
        e = Math.min(e * 10 + (b[j]! - 0x30), 100000);
        eany = true;
        j++;
      }
      if (eany) {
        exp10 += eneg ? -e : e;
        i = j;
      }
    }
    // A token must end at a separator, or it is not a number (e.g. "1abc").
    if (i < n) {
      const c = b[i]!;
      if (!(c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d || c === 0x2c)) return undefined;
    }
    this.pos = i;
    let v: number;
    if (exp10 === 0) v = mant;
    else if (exp10 > 0) v = exp10 > 308 ? (mant === 0 ? 0 : Infinity) : mant * 10 ** exp10;
    else v = exp10 < -300 ? mant / 10 ** 300 / 10 ** (-exp10 - 300) : mant / 10 ** -exp10;
    return neg ? -v : v;
  }
}

export function latin1(b: Uint8Array, start: number, end: number): string {
  let s = '';
  for (let i = start; i < end; i += 4096) s += String.fromCharCode(...b.subarray(i, Math.min(end, i + 4096)));
  return s;
}
