/**
 * The XTC coordinate compression (xdr3dfcoord) — decoding side, bit for bit.
 *
 * Coordinates are quantized to integers (x · precision, rounded). The first atom of a group is sent
 * "large": its offset from the frame minimum, the three components packed into one mixed-radix
 * number of `sizeofints(range)` bits (or three fixed bit fields when a range exceeds 2^24). A
 * 1-bit flag follows; when set, 5 bits give `run + is_smaller + 1` (run = 3 × the number of
 * following "small" atoms, is_smaller ∈ {-1, 0, 1} adapts the small-integer size); when clear the
 * previous run length holds. Each small atom is a mixed-radix triple of deltas to the previous atom
 * (offset by smallnum), `smallidx` bits with radix magicints[smallidx]. The encoder swaps the
 * first two atoms of a run (water: H before O), so the decoder emits the first small atom before
 * the large one. Mixed-radix numbers are laid out least significant byte first, each byte (the
 * last one partial) written most significant bit first.
 */

/** Radices of the small-integer code: roughly 2^(i/3), chosen so that magicints[i]^3 < 2^i. */
export const MAGIC_INTS: readonly number[] = [
  0, 0, 0, 0, 0, 0, 0, 0, 0, 8, 10, 12, 16, 20, 25, 32, 40, 50, 64, 80, 101, 128, 161, 203, 256, 322, 406,
  512, 645, 812, 1024, 1290, 1625, 2048, 2580, 3250, 4096, 5060, 6501, 8192, 10321, 13003, 16384, 20642,
  26007, 32768, 41285, 52015, 65536, 82570, 104031, 131072, 165140, 208063, 262144, 330280, 416127, 524287,
  660561, 832255, 1048576, 1321122, 1664510, 2097152, 2642245, 3329021, 4194304, 5284491, 6658042, 8388607,
  10568983, 13316085, 16777216,
];
export const FIRST_IDX = 9;
export const LAST_IDX = MAGIC_INTS.length;

/** Raised when the compressed bytes are inconsistent; `bitOffset` counts from the start of the data. */
export class XtcBitsError extends Error {
  readonly bitOffset: number;
  constructor(bitOffset: number, what: string) {
    super(what);
    this.name = 'XtcBitsError';
    this.bitOffset = bitOffset;
  }
}

/** Number of bits of `size` (the bit field width of a component in [0, size)), at most 32. */
export function sizeOfInt(size: number): number {
  let bits = 0;
  let num = 1;
  while (size >= num && bits < 32) {
    bits++;
    num *= 2;
  }
  return bits;
}

/** Bit length of the product of `sizes` (the width of their mixed-radix number, as the format defines it). */
export function sizeOfInts(sizes: ArrayLike<number>): number {
  let p = 1n;
  for (let i = 0; i < sizes.length; i++) p *= BigInt(sizes[i]!);
  let bits = 0;
  while (p > 0n) {
    bits++;
    p >>= 1n;
  }
  return bits;
}

/** MSB-first bit reader over `buf[0, limitBytes)`. */
export class BitReader {
  buf: Uint8Array;
  pos = 0;
  limit: number;
  private readonly bytes = new Float64Array(40);

  constructor(buf: Uint8Array, limitBytes = buf.byteLength) {
    this.buf = buf;
    this.limit = limitBytes * 8;
  }

  reset(buf: Uint8Array, limitBytes: number): void {
    this.buf = buf;
    this.pos = 0;
    this.limit = limitBytes * 8;
  }

  /** The next `n` bits (0 ≤ n ≤ 32) as an unsigned number. */
  bits(n: number): number {
    let pos = this.pos;
    const end = pos + n;
    if (end > this.limit) throw new XtcBitsError(pos, `compressed data ends early (bit ${pos} + ${n} > ${this.limit})`);
    const buf = this.buf;
    let v = 0;
    while (pos < end) {
      const off = pos & 7;
      const avail = 8 - off;
      const left = end - pos;
      const take = avail < left ? avail : left;
      v = v * (1 << take) + ((buf[pos >>> 3]! >>> (avail - take)) & ((1 << take) - 1));
      pos += take;
    }
    this.pos = pos;
    return v;
  }

  /**
   * A mixed-radix triple of `nbits` bits with radices s0, s1, s2 into out[at..at+2]: the number is
   * ((x · s1) + y) · s2 + z, least significant byte first.
   */
  ints3(nbits: number, s0: number, s1: number, s2: number, out: Int32Array, at: number): void {
    const start = this.pos;
    if (nbits <= 52) {
      let n = 0;
      let scale = 1;
      let left = nbits;
      while (left > 8) {
        n += this.bits(8) * scale;
        scale *= 256;
        left -= 8;
      }
      if (left > 0) n += this.bits(left) * scale;
      const z = n % s2;
      n = (n - z) / s2;
      const y = n % s1;
      const x = (n - y) / s1;
      if (x >= s0) throw new XtcBitsError(start, `packed coordinate out of range (${x} ≥ ${s0})`);
      out[at] = x;
      out[at + 1] = y;
      out[at + 2] = z;
      return;
    }
    // Wide numbers: long division on bytes, most significant first.
    const bytes = this.bytes;
    let nb = 0;
    let left = nbits;
    while (left > 8) {
      bytes[nb++] = this.bits(8);
      left -= 8;
    }
    if (left > 0) bytes[nb++] = this.bits(left);
    const radix = [s0, s1, s2];
    for (let i = 2; i > 0; i--) {
      const s = radix[i]!;
      let rem = 0;
      for (let j = nb - 1; j >= 0; j--) {
        const cur = rem * 256 + bytes[j]!;
        const q = Math.floor(cur / s);
        bytes[j] = q;
        rem = cur - q * s;
      }
      out[at + i] = rem;
    }
    let x = 0;
    for (let j = nb - 1; j >= 0; j--) {
      x = x * 256 + bytes[j]!;
      if (x >= s0) throw new XtcBitsError(start, 'packed coordinate out of range');
    }
    out[at] = x;
  }
}

export interface XtcCompressedHeader {
  minint: ArrayLike<number>;
  maxint: ArrayLike<number>;
  smallidx: number;
}

/**
 * Decodes `natoms` quantized coordinates (integers, 3 per atom) from the compressed bytes
 * `data[0, byteCount)` into `ints`. Throws XtcBitsError on inconsistent data.
 */
export function decodeXtcInts(
  data: Uint8Array,
  byteCount: number,
  natoms: number,
  h: XtcCompressedHeader,
  ints: Int32Array,
  reader: BitReader = new BitReader(data, byteCount),
): void {
  reader.reset(data, byteCount);
  const min0 = h.minint[0]!, min1 = h.minint[1]!, min2 = h.minint[2]!;
  const size0 = h.maxint[0]! - min0 + 1;
  const size1 = h.maxint[1]! - min1 + 1;
  const size2 = h.maxint[2]! - min2 + 1;
  if (!(size0 > 0 && size1 > 0 && size2 > 0) || size0 > 2 ** 32 || size1 > 2 ** 32 || size2 > 2 ** 32) {
    throw new XtcBitsError(0, `invalid coordinate range (minint ${min0},${min1},${min2}, maxint ${h.maxint[0]},${h.maxint[1]},${h.maxint[2]})`);
  }
  let bitsize = 0;
  let bits0 = 0, bits1 = 0, bits2 = 0;
  if (size0 > 0xffffff || size1 > 0xffffff || size2 > 0xffffff) {
    bits0 = sizeOfInt(size0);
    bits1 = sizeOfInt(size1);
    bits2 = sizeOfInt(size2);
  } else {
    bitsize = sizeOfInts([size0, size1, size2]);
  }
  let smallidx = h.smallidx;
  if (!(smallidx >= FIRST_IDX && smallidx < LAST_IDX)) throw new XtcBitsError(0, `invalid small-integer index ${smallidx}`);
  let smaller = MAGIC_INTS[Math.max(FIRST_IDX, smallidx - 1)]! >> 1;
  let smallnum = MAGIC_INTS[smallidx]! >> 1;
  let sizesmall = MAGIC_INTS[smallidx]!;
  let run = 0;
  let i = 0;
  let w = 0; // write index into ints (3 per atom)
  const end = 3 * natoms;
  while (i < natoms) {
    // The large atom, decoded into the slot it takes unless a run swaps it one slot later.
    if (bitsize === 0) {
      ints[w] = reader.bits(bits0);
      ints[w + 1] = reader.bits(bits1);
      ints[w + 2] = reader.bits(bits2);
    } else {
      reader.ints3(bitsize, size0, size1, size2, ints, w);
    }
    i++;
    let px = ints[w]! + min0;
    let py = ints[w + 1]! + min1;
    let pz = ints[w + 2]! + min2;
    let isSmaller = 0;
    if (reader.bits(1) === 1) {
      run = reader.bits(5);
      isSmaller = (run % 3) - 1;
      run -= isSmaller + 1;
    }
    if (run > 0) {
      if (i + run / 3 > natoms) throw new XtcBitsError(reader.pos, `run of ${run / 3} small atoms overruns the ${natoms} atoms`);
      for (let k = 0; k < run; k += 3) {
        // Small atom: delta to the previous one, written after the slot in hand.
        reader.ints3(smallidx, sizesmall, sizesmall, sizesmall, ints, w + 3);
        i++;
        const sx = ints[w + 3]! + px - smallnum;
        const sy = ints[w + 4]! + py - smallnum;
        const sz = ints[w + 5]! + pz - smallnum;
        if (k === 0) {
          // First of the run: it was swapped with the large atom, so it comes first.
          ints[w] = sx;
          ints[w + 1] = sy;
          ints[w + 2] = sz;
          ints[w + 3] = px;
          ints[w + 4] = py;
          ints[w + 5] = pz;
        } else {
          ints[w + 3] = sx;
          ints[w + 4] = sy;
          ints[w + 5] = sz;
        }
        // The next delta is relative to the atom decoded just now (in stream order).
        px = sx;
        py = sy;
        pz = sz;
        w += 3;
      }
      w += 3;
    } else {
      ints[w] = px;
      ints[w + 1] = py;
      ints[w + 2] = pz;
      w += 3;
    }
    smallidx += isSmaller;
    if (isSmaller < 0) {
      smallnum = smaller;
      smaller = smallidx > FIRST_IDX ? MAGIC_INTS[smallidx - 1]! >> 1 : 0;
    } else if (isSmaller > 0) {
      smaller = smallnum;
      smallnum = MAGIC_INTS[smallidx]! >> 1;
    }
    if (smallidx < FIRST_IDX || smallidx >= LAST_IDX) throw new XtcBitsError(reader.pos, `small-integer index ${smallidx} out of range`);
    sizesmall = MAGIC_INTS[smallidx]!;
  }
  if (w !== end) throw new XtcBitsError(reader.pos, `decoded ${w / 3} atoms, expected ${natoms}`);
}
