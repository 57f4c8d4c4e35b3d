/**
 * Fast decoding of the bitpack stage (codec id 6) for frame chain [1,5,6]: the same bytes as
 * bitpack.ts (layout there and in docs/wire-format.md), decoded block by block into a small
 * buffer that stays in the L1 cache, so the predictor can reconstruct straight from it (one pass
 * over the frame instead of unpack-everything-then-reconstruct through frame-sized scratch).
 *
 *   bitpackCheck(words, count, L, base)   every structural check of bitpackDecode (block sizes
 *                                         against the stream, widths, exception counts and
 *                                         indices, trailing words), same errors, no values
 *   BitStream.reset(words, count, L)      then refill(need): unpacks blocks until `need` values
 *                                         are buffered (zigzag residuals, exceptions
 *                                         patched) in buf[pos..len); next(): one block at 0
 *
 * Values are cut out 32 at a time by the unrolled unpacker of the block's width
 * (bitpack-unpack.ts, generated); a short last block goes value by value. Bits o..o+31 of the
 * 64-bit window (w, w+1) are `(words[w] >>> o) | ((words[w+1] << 1) << (31 - o))` (the double
 * shift makes o = 0 give 0 instead of JavaScript's shift-by-32 = shift-by-0), branch-free. The
 * stream is copied once into a buffer padded with two zero words so that no read leaves the
 * array. It relies on bitpackCheck having run: it checks nothing itself.
 */
import { BITPACK_MAX_BITS, BITPACK_MAX_LOG2_BLOCK, BITPACK_MIN_LOG2_BLOCK } from './bitpack.ts';
import { TEMPORAL, UNPACK } from './bitpack-unpack.ts';
import { CodecError } from './errors.ts';

/** n (<= 25) bits at bit position p; the caller has checked that they lie inside `words`. */
function read(words: Uint32Array, p: number, n: number): number {
  if (n === 0) return 0;
  const w = p >>> 5;
  const o = p & 31;
  let v = words[w]! >>> o;
  if (o + n > 32) v |= words[w + 1]! << (32 - o);
  return v & ((1 << n) - 1);
}

/**
 * The checks of bitpackDecode, in its order and with its errors, without decoding the values
 * (headers and exceptions only: a few bits per block).
 */
export function bitpackCheck(words: Uint32Array, count: number, L: number, base: number): void {
  if (!(L >= BITPACK_MIN_LOG2_BLOCK && L <= BITPACK_MAX_LOG2_BLOCK)) throw new CodecError('invalid', base, `bitpack: block size 2^${L} is outside 2^5..2^8`);
  const B = 1 << L;
  const nw = words.length;
  const limit = nw * 32;
  let p = 0;
  for (let s = 0; s < count; s += B) {
    const len = Math.min(B, count - s);
    const at = base + 4 * (p >>> 5);
    if (p + 11 + L > limit) throw new CodecError('truncated', at, `bitpack: stream ends in the header of block ${s >>> L} (${count} values)`);
    const b = read(words, p, 5);
    const x = read(words, p + 5, 5);
    const e = read(words, p + 10, L + 1);
    p += 11 + L;
    if (b + x > BITPACK_MAX_BITS) throw new CodecError('invalid', at, `bitpack: block ${s >>> L} width ${b} + ${x} exceeds ${BITPACK_MAX_BITS} bits`);
    if (e > len) throw new CodecError('invalid', at, `bitpack: block ${s >>> L} has ${e} exceptions for ${len} values`);
    if (e === 0 && x !== 0) throw new CodecError('invalid', at, `bitpack: block ${s >>> L} has an exception width ${x} but no exceptions`);
    if (p + len * b + e * (L + x) > limit) throw new CodecError('truncated', at, `bitpack: block ${s >>> L} needs ${len * b + e * (L + x)} bits, the stream has ${limit - p} left`);
    p += len * b;
    // an index has L bits: only the short last block can hold one that is out of range
    if (len < B) {
      for (let k = 0; k < e; k++) {
        const j = read(words, p, L);
        if (j >= len) throw new CodecError('invalid', base + 4 * (p >>> 5), `bitpack: exception index ${j} outside block ${s >>> L} (${len} values)`);
        p += L + x;
      }
    } else {
      p += e * (L + x);
    }
  }
  if (Math.ceil(p / 32) !== nw) throw new CodecError('invalid', base + 4 * Math.ceil(p / 32), `bitpack: ${nw - Math.ceil(p / 32)} trailing words after ${count} values`);
}

/** Block-by-block reader of one checked bit stream (see the top of the file). */
export class BitStream {
  /** the stream, padded with two zero words */
  private words = new Uint32Array(2);
  private p = 0;
  private L = BITPACK_MIN_LOG2_BLOCK;
  /** words in the stream (not the padding), values in all, message offset of word 0 (errors) */
  private nw = 0;
  private count = 0;
  private base = 0;
  /** values not unpacked yet */
  left = 0;
  /** zigzag residuals buf[pos..len); room for a carried remainder plus the largest block */
  readonly buf = new Int32Array(8 + (1 << BITPACK_MAX_LOG2_BLOCK));
  len = 0;
  pos = 0;

  /**
   * `words` must have passed bitpackCheck(words, count, L), except for `temporal()`, which makes
   * the same checks itself as it goes (`base`: message offset of words[0], for its errors).
   */
  reset(words: Uint32Array, count: number, L: number, base = 0): void {
    const nw = words.length;
    this.nw = nw;
    this.count = count;
    this.base = base;
    if (this.words.length < nw + 2) this.words = new Uint32Array(nw + 2 + (nw >>> 3));
    this.words.set(words);
    this.words[nw] = 0;
    this.words[nw + 1] = 0;
    this.p = 0;
    this.L = L;
    this.left = count;
    this.len = 0;
    this.pos = 0;
  }

  /** The next block at buf[0..len) (nothing carried); returns len, 0 at the end of the stream. */
  next(): number {
    this.pos = 0;
    this.len = 0;
    if (this.left > 0) this.unpack();
    return this.len;
  }

  /**
   * Moves the unread values buf[pos..len) to the front and unpacks blocks after them until at
   * least `need` (<= 8) values are buffered or the stream is exhausted; returns the values buffered.
   */
  refill(need: number): number {
    const buf = this.buf;
    let n = 0;
    for (let i = this.pos; i < this.len; i++) buf[n++] = buf[i]!;
    this.pos = 0;
    this.len = n;
    while (this.len < need && this.left > 0) this.unpack();
    return this.len;
  }

  /**
   * The whole stream as temporal residuals: out[k] = ref[k] + unzigzag(value k) for its `left`
   * values (k from 0). Each block goes through the fused unpacker of its width (TEMPORAL) with
   * the low parts only, then its exceptions overwrite their values (the low part re-read from
   * the stream). A low part has the sign bit of its zigzag value and at most its magnitude, so
   * for a valid frame ref + low part lies between ref and the true coordinate, inside 0..65535;
   * a block whose fused pass still leaves the range (a corrupt stream) is decoded again exactly
   * through buf before the range error is reported.
   * Returns the OR of every result (the caller checks the u16 range).
   */
  temporal(ref: Uint16Array, out: Uint16Array): number {
    const words = this.words;
    const L = this.L;
    if (!(L >= BITPACK_MIN_LOG2_BLOCK && L <= BITPACK_MAX_LOG2_BLOCK)) throw new CodecError('invalid', this.base, `bitpack: block size 2^${L} is outside 2^5..2^8`);
    const B = 1 << L;
    const limit = this.nw * 32;
    let p = this.p;
    let k = 0;
    let bad = 0;
    while (this.left > 0) {
      const len = Math.min(B, this.left);
      let w = p >>> 5;
      let o = p & 31;
      // the checks of bitpackCheck, block by block, before the block is read
      const blk = (this.count - this.left) >>> L;
      const at = this.base + 4 * w;
      if (p + 11 + L > limit) throw new CodecError('truncated', at, `bitpack: stream ends in the header of block ${blk} (${this.count} values)`);
      const h = (words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o));
      const b = h & 31;
      const x = (h >>> 5) & 31;
      const e = (h >>> 10) & ((2 << L) - 1);
      if (b + x > BITPACK_MAX_BITS) throw new CodecError('invalid', at, `bitpack: block ${blk} width ${b} + ${x} exceeds ${BITPACK_MAX_BITS} bits`);
      if (e > len) throw new CodecError('invalid', at, `bitpack: block ${blk} has ${e} exceptions for ${len} values`);
      if (e === 0 && x !== 0) throw new CodecError('invalid', at, `bitpack: block ${blk} has an exception width ${x} but no exceptions`);
      if (p + 11 + L + len * b + e * (L + x) > limit) throw new CodecError('truncated', at, `bitpack: block ${blk} needs ${len * b + e * (L + x)} bits, the stream has ${limit - p - 11 - L} left`);
      if (len < B) {
        const mj = (1 << L) - 1;
        for (let i = 0, q = p + 11 + L + len * b; i < e; i++, q += L + x) {
          const j = ((words[q >>> 5]! >>> (q & 31)) | ((words[(q >>> 5) + 1]! << 1) << (31 - (q & 31)))) & mj;
          if (j >= len) throw new CodecError('invalid', this.base + 4 * (q >>> 5), `bitpack: exception index ${j} outside block ${blk} (${len} values)`);
        }
      }
      const p0 = p + 11 + L;
      const groups = len >>> 5;
      let bb = groups > 0 ? TEMPORAL[b]!(words, p0, ref, out, k, groups) : 0;
      const mask = (1 << b) - 1;
      let q = p0 + 32 * groups * b;
      for (let j = k + 32 * groups, end = k + len; j < end; j++, q += b) {
        w = q >>> 5;
        o = q & 31;
        const z = ((words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o))) & mask;
        const v = ref[j]! + ((z >>> 1) ^ -(z & 1));
        bb |= v;
        out[j] = v;
      }
      const pEnd = q + e * (L + x);
      if (bb & ~0xffff && e > 0) {
        // maybe only a low part out of range: decode this block exactly
        this.p = p;
        this.len = 0;
        this.unpack();
        const buf = this.buf;
        bb = 0;
        for (let j = 0; j < len; j++) {
          const z = buf[j]!;
          const v = ref[k + j]! + ((z >>> 1) ^ -(z & 1));
          bb |= v;
          out[k + j] = v;
        }
      } else {
        const mj = (1 << L) - 1;
        const mx = (1 << x) - 1;
        for (let i = 0; i < e; i++, q += L + x) {
          w = q >>> 5;
          o = q & 31;
          const t = (words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o));
          const j = t & mj;
          const lp = p0 + j * b;
          const lw = lp >>> 5;
          const lo = lp & 31;
          const z = (((words[lw]! >>> lo) | ((words[lw + 1]! << 1) << (31 - lo))) & mask) | (((t >>> L) & mx) << b);
          const v = ref[k + j]! + ((z >>> 1) ^ -(z & 1));
          bb |= v;
          out[k + j] = v;
        }
        this.left -= len;
      }
      bad |= bb;
      p = pEnd;
      k += len;
    }
    if (Math.ceil(p / 32) !== this.nw) throw new CodecError('invalid', this.base + 4 * Math.ceil(p / 32), `bitpack: ${this.nw - Math.ceil(p / 32)} trailing words after ${this.count} values`);
    this.p = p;
    this.len = 0;
    this.pos = 0;
    return bad;
  }

  /** Unpacks the next block (at most 2^L values) at buf[len...], still zigzag-coded, exceptions patched. */
  private unpack(): void {
    const words = this.words;
    const buf = this.buf;
    const L = this.L;
    let p = this.p;
    const len = Math.min(1 << L, this.left);
    const at = this.len;
    let w = p >>> 5;
    let o = p & 31;
    const h = (words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o));
    const b = h & 31;
    const x = (h >>> 5) & 31;
    const e = (h >>> 10) & ((2 << L) - 1);
    p += 11 + L;
    const groups = len >>> 5;
    if (groups > 0) UNPACK[b]!(words, p, buf, at, groups);
    p += 32 * groups * b;
    // the stream's last block may hold fewer than 32 · k values
    const mask = (1 << b) - 1;
    for (let j = at + 32 * groups, end = at + len; j < end; j++) {
      w = p >>> 5;
      o = p & 31;
      buf[j] = ((words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o))) & mask;
      p += b;
    }
    if (e > 0) {
      const mj = (1 << L) - 1;
      const mx = (1 << x) - 1;
      for (let k = 0; k < e; k++) {
        w = p >>> 5;
        o = p & 31;
        const v = (words[w]! >>> o) | ((words[w + 1]! << 1) << (31 - o));
        buf[at + (v & mj)]! |= ((v >>> L) & mx) << b;
        p += L + x;
      }
    }
    this.p = p;
    this.left -= len;
    this.len = at + len;
  }
}
