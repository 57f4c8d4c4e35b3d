/**
 * Test-only XTC writer: the xdr3dfcoord compression (encoding side), written from the published
 * description of the format so that the reader can be checked by round trips and by re-encoding a
 * GROMACS-written frame bit for bit.
 */
import { FIRST_IDX, LAST_IDX, MAGIC_INTS, sizeOfInt, sizeOfInts } from '../../src/trajectory/index.ts';

/** The table plus one guard entry: the encoder may look one past the last radix. */
const RADIX = [...MAGIC_INTS, MAGIC_INTS[MAGIC_INTS.length - 1]!];

export class BitWriter {
  bytes: number[] = [];
  private cur = 0;
  private curBits = 0;

  /** Appends the low `n` bits of `v` (n ≤ 32), most significant first. */
  bits(n: number, v: number): void {
    for (let b = n - 1; b >= 0; b--) {
      const bit = Math.floor(v / 2 ** b) % 2;
      this.cur = (this.cur << 1) | bit;
      if (++this.curBits === 8) {
        this.bytes.push(this.cur);
        this.cur = 0;
        this.curBits = 0;
      }
    }
  }

  /** A mixed-radix triple ((x · s1) + y) · s2 + z in `n` bits, least significant byte first. */
  ints3(n: number, sizes: readonly number[], nums: readonly number[]): void {
    for (let k = 0; k < 3; k++) if (nums[k]! < 0 || nums[k]! >= sizes[k]!) throw new Error(`value ${nums[k]} outside [0, ${sizes[k]})`);
    let v = (BigInt(nums[0]!) * BigInt(sizes[1]!) + BigInt(nums[1]!)) * BigInt(sizes[2]!) + BigInt(nums[2]!);
    let left = n;
    while (left > 0) {
      const w = Math.min(8, left);
      this.bits(w, Number(v & 0xffn));
      v >>= 8n;
      left -= w;
    }
    if (v !== 0n) throw new Error('number does not fit its bit count');
  }

  /** The bytes written, the last partial byte left-aligned. */
  finish(): Uint8Array {
    const out = [...this.bytes];
    if (this.curBits) out.push((this.cur << (8 - this.curBits)) & 0xff);
    return new Uint8Array(out);
  }
}

/** Quantizes like the C writer: float product, ±0.5 in double, stored to float, truncated. */
export function quantize(x: number, precision: number): number {
  const p = Math.fround(Math.fround(x) * Math.fround(precision));
  const lf = Math.fround(p >= 0 ? p + 0.5 : p - 0.5);
  return Math.trunc(lf) + 0; // +0: no negative zero, as for a C int
}

export interface CompressedCoords {
  minint: [number, number, number];
  maxint: [number, number, number];
  smallidx: number;
  data: Uint8Array;
}

/** Compresses quantized coordinates (3 per atom, more than 9 atoms). */
export function compressInts(input: Int32Array): CompressedCoords {
  const natoms = input.length / 3;
  const ints = Int32Array.from(input);
  const minint: [number, number, number] = [Infinity, Infinity, Infinity];
  const maxint: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  let mindiff = 2 ** 31 - 1;
  for (let i = 0; i < natoms; i++) {
    for (let k = 0; k < 3; k++) {
      minint[k] = Math.min(minint[k], ints[3 * i + k]!);
      maxint[k] = Math.max(maxint[k], ints[3 * i + k]!);
    }
    if (i > 0) {
      const diff = Math.abs(ints[3 * i]! - ints[3 * i - 3]!) + Math.abs(ints[3 * i + 1]! - ints[3 * i - 2]!) + Math.abs(ints[3 * i + 2]! - ints[3 * i - 1]!);
      if (diff < mindiff) mindiff = diff;
    }
  }
  const sizeint = [0, 1, 2].map((k) => maxint[k]! - minint[k]! + 1);
  const large = sizeint.some((s) => s > 0xffffff);
  const bitsizeint = sizeint.map(sizeOfInt);
  const bitsize = large ? 0 : sizeOfInts(sizeint);
  let smallidx = FIRST_IDX;
  while (smallidx < LAST_IDX && RADIX[smallidx]! < mindiff) smallidx++;
  const firstSmallidx = smallidx;
  const maxidx = Math.min(LAST_IDX, smallidx + 8);
  const minidx = maxidx - 8;
  let smaller = RADIX[Math.max(FIRST_IDX, smallidx - 1)]! >> 1;
  let smallnum = RADIX[smallidx]! >> 1;
  let sizesmall = RADIX[smallidx]!;
  const larger = RADIX[maxidx]! >> 1;
  const w = new BitWriter();
  const prev = [0, 0, 0];
  let prevrun = -1;
  let i = 0;
  const at = (j: number, k: number): number => ints[3 * j + k]!;
  while (i < natoms) {
    let isSmall = false;
    let isSmaller: number;
    if (smallidx < maxidx && i >= 1 && [0, 1, 2].every((k) => Math.abs(at(i, k) - prev[k]!) < larger)) isSmaller = 1;
    else if (smallidx > minidx) isSmaller = -1;
    else isSmaller = 0;
    if (i + 1 < natoms && [0, 1, 2].every((k) => Math.abs(at(i, k) - at(i + 1, k)) < smallnum)) {
      // Swap the first two atoms of a run (water: the hydrogen goes first as the large atom).
      for (let k = 0; k < 3; k++) {
        const t = at(i, k);
        ints[3 * i + k] = at(i + 1, k);
        ints[3 * i + 3 + k] = t;
      }
      isSmall = true;
    }
    const big = [0, 1, 2].map((k) => at(i, k) - minint[k]!);
    if (large) for (let k = 0; k < 3; k++) w.bits(bitsizeint[k]!, big[k]!);
    else w.ints3(bitsize, sizeint, big);
    for (let k = 0; k < 3; k++) prev[k] = at(i, k);
    i++;
    const deltas: number[][] = [];
    if (!isSmall && isSmaller === -1) isSmaller = 0;
    while (isSmall && deltas.length < 8) {
      if (isSmaller === -1) {
        const d2 = [0, 1, 2].reduce((s, k) => s + (at(i, k) - prev[k]!) ** 2, 0);
        if (d2 >= smaller * smaller) isSmaller = 0;
      }
      deltas.push([0, 1, 2].map((k) => at(i, k) - prev[k]! + smallnum));
      for (let k = 0; k < 3; k++) prev[k] = at(i, k);
      i++;
      isSmall = i < natoms && [0, 1, 2].every((k) => Math.abs(at(i, k) - prev[k]!) < smallnum);
    }
    const run = 3 * deltas.length;
    if (run !== prevrun || isSmaller !== 0) {
      prevrun = run;
      w.bits(1, 1);
      w.bits(5, run + isSmaller + 1);
    } else {
      w.bits(1, 0);
    }
    for (const d of deltas) w.ints3(smallidx, [sizesmall, sizesmall, sizesmall], d);
    if (isSmaller !== 0) {
      smallidx += isSmaller;
      if (isSmaller < 0) {
        smallnum = smaller;
        smaller = smallidx > FIRST_IDX ? RADIX[smallidx - 1]! >> 1 : 0;
      } else {
        smaller = smallnum;
        smallnum = RADIX[smallidx]! >> 1;
      }
      sizesmall = RADIX[smallidx]!;
    }
  }
  return { minint, maxint, smallidx: firstSmallidx, data: w.finish() };
}

export interface XtcFrameIn {
  step: number;
  time: number;
  /** 9 floats, nm */
  box: ArrayLike<number>;
  /** nm, xyz interleaved */
  x: ArrayLike<number>;
  precision?: number;
}

/** One XTC frame as bytes (uncompressed for ≤ 9 atoms, like the C writer). */
export function encodeXtcFrame(f: XtcFrameIn): Uint8Array {
  const natoms = f.x.length / 3;
  const parts: number[] = [];
  const dv = new DataView(new ArrayBuffer(4));
  const int = (v: number): void => {
    dv.setInt32(0, v, false);
    parts.push(dv.getUint8(0), dv.getUint8(1), dv.getUint8(2), dv.getUint8(3));
  };
  const float = (v: number): void => {
    dv.setFloat32(0, v, false);
    parts.push(dv.getUint8(0), dv.getUint8(1), dv.getUint8(2), dv.getUint8(3));
  };
  int(1995);
  int(natoms);
  int(f.step);
  float(f.time);
  for (let k = 0; k < 9; k++) float(f.box[k]!);
  int(natoms);
  if (natoms <= 9) {
    for (let j = 0; j < 3 * natoms; j++) float(f.x[j]!);
    return new Uint8Array(parts);
  }
  const precision = f.precision ?? 1000;
  const ints = new Int32Array(3 * natoms);
  for (let j = 0; j < 3 * natoms; j++) ints[j] = quantize(f.x[j]!, precision);
  const c = compressInts(ints);
  float(precision);
  for (const v of c.minint) int(v);
  for (const v of c.maxint) int(v);
  int(c.smallidx);
  int(c.data.byteLength);
  for (const b of c.data) parts.push(b);
  while (parts.length % 4) parts.push(0);
  return new Uint8Array(parts);
}
