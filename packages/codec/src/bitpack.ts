/**
 * Block bit-packing of unsigned integers (codec id 6, `bitpack`), the integer stage of frame
 * chain [1,5,6]: replaces byte-granular varints with fixed-width blocks plus patched exceptions.
 *
 *   Uint32[] (zigzag residuals, each < 2^17) -> Uint32[] words (one LSB-first bit stream)
 *
 * The values are cut into blocks of B = 2^L values (L = 5..8, the last block may be shorter).
 * Every block is, in the bit stream (bit k of the stream is bit k % 32 of word k / 32; blocks are
 * not word-aligned, the stream is zero-padded to a whole word at its end):
 *
 *   5 bits      b   width of every value's low part (0..17)
 *   5 bits      x   width of an exception's high part (b + x <= 17; 0 when e = 0)
 *   L + 1 bits  e   exception count (0..len, len = values in this block)
 *   len × b     low parts: value j & (2^b - 1), j = 0..len-1
 *   e × (L + x) exceptions: L bits index j (< len), then x bits: value j >>> b
 *
 * so value j = low_j | (high_j << b) for an exception, low_j otherwise. The encoder picks for each
 * block the b that minimizes len·b + e·(L + x) (PFOR-style patching: a few large residuals, e.g.
 * an atom wrapped across the periodic box, do not widen their whole block).
 */
import { CodecError } from './errors.ts';

/** Widest value the stage carries: |residual| <= 65535, zigzag < 2^17. */
export const BITPACK_MAX_BITS = 17;
export const BITPACK_MIN_LOG2_BLOCK = 5;
export const BITPACK_MAX_LOG2_BLOCK = 8;

const bitLength = (z: number): number => 32 - Math.clz32(z);

const HB = BITPACK_MAX_BITS + 1; // histogram bins: bit lengths 0..17

/** Bits of one block from its histogram of bit lengths: the header plus the best (b, e) split. */
function planFromHist(h: Int32Array, at: number, len: number, L: number): { bits: number; b: number; x: number; e: number } {
  let maxb = HB - 1;
  while (maxb > 0 && h[at + maxb] === 0) maxb--;
  let best = len * maxb;
  let bestB = maxb;
  let bestE = 0;
  let above = 0; // values wider than b
  for (let b = maxb - 1; b >= 0; b--) {
    above += h[at + b + 1]!;
    const c = len * b + above * (L + maxb - b);
    if (c < best) {
      best = c;
      bestB = b;
      bestE = above;
    }
  }
  return { bits: 10 + L + 1 + best, b: bestB, x: bestE > 0 ? maxb - bestB : 0, e: bestE };
}

/** Histograms of bit lengths per 32 values (18 bins each); larger blocks sum them. */
function histograms32(z: ArrayLike<number>, count: number): Int32Array {
  const h = new Int32Array(Math.ceil(count / 32) * HB);
  for (let i = 0; i < count; i++) {
    const v = z[i]!;
    if (v >= 1 << BITPACK_MAX_BITS) throw new CodecError('invalid', -1, `bitpack: value ${i} (${v}) needs more than ${BITPACK_MAX_BITS} bits`);
    h[(i >>> 5) * HB + bitLength(v)]!++;
  }
  return h;
}

/** Histograms of blocks of 2^L values, merged from the 32-value ones. */
function mergeHistograms(h32: Int32Array, L: number): Int32Array {
  const f = 1 << (L - 5);
  const n32 = h32.length / HB;
  const out = new Int32Array(Math.ceil(n32 / f) * HB);
  for (let j = 0; j < n32; j++) {
    const o = Math.floor(j / f) * HB;
    for (let b = 0; b < HB; b++) out[o + b]! += h32[j * HB + b]!;
  }
  return out;
}

function costOf(h: Int32Array, count: number, L: number): number {
  const B = 1 << L;
  let bits = 0;
  for (let s = 0, k = 0; s < count; s += B, k += HB) bits += planFromHist(h, k, Math.min(B, count - s), L).bits;
  return bits;
}

/** Total bits of `count` values packed with block size 2^L. */
export function bitpackCost(z: ArrayLike<number>, count: number, L: number): number {
  return costOf(mergeHistograms(histograms32(z, count), L), count, L);
}

/** The block size exponent L (5..8) giving the fewest bits, and those bits: one pass over the values. */
export function bestBlockSize(z: ArrayLike<number>, count: number): { L: number; bits: number } {
  const h32 = histograms32(z, count);
  let bestL = BITPACK_MIN_LOG2_BLOCK;
  let best = Infinity;
  for (let L = BITPACK_MIN_LOG2_BLOCK; L <= BITPACK_MAX_LOG2_BLOCK; L++) {
    const c = costOf(L === 5 ? h32 : mergeHistograms(h32, L), count, L);
    if (c < best) {
      best = c;
      bestL = L;
    }
  }
  return { L: bestL, bits: best };
}

class BitWriter {
  words: Uint32Array;
  bit = 0;
  constructor(capacityBits: number) {
    this.words = new Uint32Array(Math.max(1, Math.ceil(capacityBits / 32) + 1));
  }
  /** v < 2^n, n <= 25 */
  put(v: number, n: number): void {
    if (n === 0) return;
    const w = this.bit >>> 5;
    const o = this.bit & 31;
    this.words[w]! |= v << o;
    if (o + n > 32) this.words[w + 1] = v >>> (32 - o);
    this.bit += n;
  }
}

// Uint32[] zigzag values (each < 2^17) -> Uint32[] bit stream (layout above)
export function bitpackEncode(z: ArrayLike<number>, count: number, L: number): Uint32Array {
  if (!(L >= BITPACK_MIN_LOG2_BLOCK && L <= BITPACK_MAX_LOG2_BLOCK)) throw new CodecError('invalid', -1, `bitpack: block size 2^${L} is outside 2^5..2^8`);
  const B = 1 << L;
  const h = mergeHistograms(histograms32(z, count), L);
  const w = new BitWriter(costOf(h, count, L));
  for (let s = 0, k = 0; s < count; s += B, k += HB) {
    const len = Math.min(B, count - s);
    const p = planFromHist(h, k, len, L);
    w.put(p.b, 5);
    w.put(p.x, 5);
    w.put(p.e, L + 1);
    const mask = p.b === 0 ? 0 : (1 << p.b) - 1;
    for (let j = 0; j < len; j++) w.put(z[s + j]! & mask, p.b);
    if (p.e > 0) {
      for (let j = 0; j < len; j++) {
        const v = z[s + j]!;
        if (v >>> p.b !== 0) {
          w.put(j, L);
          w.put(v >>> p.b, p.x);
        }
      }
    }
  }
  return w.words.slice(0, Math.ceil(w.bit / 32));
}

/**
 * Uint32[] bit stream -> Uint32[] values (still zigzag-coded) in `out[0..count)`.
 * `base` is the byte offset of `words[0]` in the message, for error offsets. Every block's size
 * is checked against the stream before it is read; the stream must end in its last word.
 */
export function bitpackDecode(words: Uint32Array, count: number, L: number, out: Uint32Array, base: number): void {
  if (!(L >= BITPACK_MIN_LOG2_BLOCK && L <= BITPACK_MAX_LOG2_BLOCK)) throw new CodecError('invalid', base, `bitpack: block size 2^${L} is outside 2^5..2^8`);
  if (out.length < count) throw new CodecError('invalid', base, 'bitpack: out is too short');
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
    if (b === 0) {
      out.fill(0, s, s + len);
    } else {
      // word-at-a-time: cur holds the word with bit p; a value may straddle into the next word
      const mask = (1 << b) - 1;
      let w = p >>> 5;
      let o = p & 31;
      let cur = words[w]!;
      for (let j = s, end = s + len; j < end; j++) {
        let v = cur >>> o;
        o += b;
        if (o >= 32) {
          w++;
          cur = w < nw ? words[w]! : 0;
          o -= 32;
          if (o > 0) v |= cur << (b - o);
        }
        out[j] = v & mask;
      }
      p += len * b;
    }
    for (let k = 0; k < e; k++) {
      const j = read(words, p, L);
      if (j >= len) throw new CodecError('invalid', base + 4 * (p >>> 5), `bitpack: exception index ${j} outside block ${s >>> L} (${len} values)`);
      out[s + j]! |= read(words, p + L, x) << b;
      p += L + x;
    }
  }
  if (Math.ceil(p / 32) !== nw) throw new CodecError('invalid', base + 4 * Math.ceil(p / 32), `bitpack: ${nw - Math.ceil(p / 32)} trailing words after ${count} values`);
}

/** n (<= 25) bits at bit position p; the caller has checked that they lie inside `words`. */
function read(words: Uint32Array, p: number, n: number): number {
  if (n === 0) return 0;
  const w = p >>> 5;
  const o = p & 31;
  let v = words[w]! >>> o;
  if (o + n > 32) v |= words[w + 1]! << (32 - o);
  return n === 32 ? v >>> 0 : v & ((1 << n) - 1);
}
