/**
 * Line scanning over a ByteSource in fixed-size chunks (for the one pass that indexes the frames of
 * text trajectories), and number parsing straight from bytes.
 */
import type { ByteSource } from './byte-source.ts';

export const TEXT_CHUNK = 1 << 20;

/**
 * Calls `onLine(buf, start, end, fileOffset)` for every line (without its "\n" or "\r\n"; the last
 * line may lack a newline), where `fileOffset` is the file offset of buf[start]. Return false from
 * `onLine` to stop. Resolves to the number of bytes consumed.
 */
export async function scanLines(
  source: ByteSource,
  onLine: (buf: Uint8Array, start: number, end: number, fileOffset: number) => boolean | void,
  chunkSize: number = TEXT_CHUNK,
): Promise<number> {
  let carry: Uint8Array = new Uint8Array(0);
  let carryOffset = 0;
  let pos = 0;
  while (pos < source.size) {
    const got = await source.read(pos, Math.min(chunkSize, source.size - pos));
    if (got.byteLength === 0) break;
    let buf: Uint8Array;
    let bufOffset: number;
    if (carry.byteLength) {
      buf = new Uint8Array(carry.byteLength + got.byteLength);
      buf.set(carry);
      buf.set(got, carry.byteLength);
      bufOffset = carryOffset;
    } else {
      buf = got;
      bufOffset = pos;
    }
    pos += got.byteLength;
    let s = 0;
    for (;;) {
      const nl = buf.indexOf(10, s);
      if (nl < 0) break;
      const e = nl > s && buf[nl - 1] === 13 ? nl - 1 : nl;
      if (onLine(buf, s, e, bufOffset + s) === false) return bufOffset + nl + 1;
      s = nl + 1;
    }
    // Copy the partial line: `got` may be a view the next read overwrites.
    carry = buf.slice(s);
    carryOffset = bufOffset + s;
  }
  if (carry.byteLength) {
    const e = carry[carry.byteLength - 1] === 13 ? carry.byteLength - 1 : carry.byteLength;
    onLine(carry, 0, e, carryOffset);
  }
  return pos;
}

/** Iterates the lines of `buf[0, end)`: onLine(start, end) with "\r" stripped. */
export function forEachLine(buf: Uint8Array, onLine: (start: number, end: number) => boolean | void): void {
  let s = 0;
  const n = buf.byteLength;
  while (s < n) {
    let nl = buf.indexOf(10, s);
    if (nl < 0) nl = n;
    const e = nl > s && buf[nl - 1] === 13 ? nl - 1 : nl;
    if (onLine(s, e) === false) return;
    s = nl + 1;
  }
}

const POW10 = [1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];

/**
 * The decimal number in buf[start, end), surrounding blanks allowed; NaN when the field is not a
 * number. Plain decimals are parsed without creating strings (exact as Number() up to 15 digits).
 */
export function parseFloatBytes(buf: Uint8Array, start: number, end: number): number {
  while (start < end && (buf[start] === 32 || buf[start] === 9)) start++;
  while (end > start && (buf[end - 1] === 32 || buf[end - 1] === 9)) end--;
  if (start >= end) return NaN;
  let i = start;
  let neg = false;
  if (buf[i] === 45 || buf[i] === 43) {
    neg = buf[i] === 45;
    i++;
  }
  let mant = 0;
  let digits = 0;
  let frac = 0;
  let seenDot = false;
  for (; i < end; i++) {
    const c = buf[i]!;
    if (c >= 48 && c <= 57) {
      mant = mant * 10 + (c - 48);
      digits++;
      if (seenDot) frac++;
    } else if (c === 46 && !seenDot) {
      seenDot = true;
    } else {
      break;
    }
  }
  if (i < end || digits > 15 || digits === 0 || frac >= POW10.length) {
    // Exponents, long mantissas and anything unusual: the slow, exact path.
    const v = Number(asciiString(buf, start, end));
    return Number.isFinite(v) ? v : NaN;
  }
  const v = frac ? mant / POW10[frac]! : mant;
  return neg ? -v : v;
}

/** Integer in buf[start, end) (blanks allowed), NaN when not an integer. */
export function parseIntBytes(buf: Uint8Array, start: number, end: number): number {
  while (start < end && buf[start] === 32) start++;
  while (end > start && buf[end - 1] === 32) end--;
  if (start >= end) return NaN;
  let i = start;
  let neg = false;
  if (buf[i] === 45 || buf[i] === 43) {
    neg = buf[i] === 45;
    i++;
  }
  if (i >= end) return NaN;
  let v = 0;
  for (; i < end; i++) {
    const c = buf[i]!;
    if (c < 48 || c > 57) return NaN;
    v = v * 10 + (c - 48);
  }
  return neg ? -v : v;
}

export function asciiString(buf: Uint8Array, start: number, end: number): string {
  let s = '';
  for (let i = start; i < end; i++) s += String.fromCharCode(buf[i]!);
  return s;
}

/** True when buf[start, ...) begins with `prefix` (ASCII). */
export function startsWith(buf: Uint8Array, start: number, end: number, prefix: string): boolean {
  if (end - start < prefix.length) return false;
  for (let k = 0; k < prefix.length; k++) if (buf[start + k] !== prefix.charCodeAt(k)) return false;
  return true;
}

/** A growable Float64Array of offsets, never beyond `max` entries. */
export class OffsetList {
  data: Float64Array;
  length = 0;
  private readonly max: number;
  constructor(max: number) {
    this.max = Math.max(1, max);
    this.data = new Float64Array(Math.min(1024, this.max));
  }
  push(v: number): void {
    if (this.length >= this.data.length) {
      if (this.data.length >= this.max) throw new RangeError('offset list exceeds its bound');
      const grown = new Float64Array(Math.min(this.data.length * 2, this.max));
      grown.set(this.data);
      this.data = grown;
    }
    this.data[this.length++] = v;
  }
}
