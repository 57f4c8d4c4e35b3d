/**
 * Payload of frame format 2 chain [1,5,6] (quantize-u16 > predict > bitpack; [1,5,6,4] is the
 * same payload Snappy-compressed). Predictors: predict.ts; bit streams: bitpack.ts.
 *
 * Payload, little-endian, at message offset 104 (4-aligned), offsets relative to its start:
 *
 *    0  1  u8  predictor p: 0 temporal, 1 spatial, 2 hybrid (key frames: 1; delta frames: 0 or 2)
 *    1  1  u8  0 (reserved)
 *    2  2  u16 near: hybrid/spatial class threshold in quantization steps (0 for temporal)
 *    4     (p = 1 only) class map: ceil(n / 16) × u32, 2 bits per atom LSB-first (atom i at
 *          bits 2·(i % 16) of word i / 16): 0, 1 or 2 (predict.ts); 3 is invalid, and so are
 *          class 1 for atom 0 and class 2 for atoms 0 and 1; unused bits 0
 *     .    stream A (class-0 residuals), then stream B (class-1/2 residuals), each:
 *            0  1  u8  L: block size 2^L values (5..8)
 *            1  3  0 (reserved)
 *            4  4  u32 value count m (3 × the atoms of that class)
 *            8  4  u32 word count w
 *           12 4w  bit stream of m zigzag residuals (bitpack.ts)
 *
 * Decoding (decodePackedPayload) checks both streams, then makes one pass over the atoms: classes
 * (from the map, from the reference for hybrid, none for temporal) and residuals pulled block by
 * block from the two streams (bitpack-stream.ts) straight into the Uint16 positions.
 * Where WebAssembly is available (backend 'auto', the default) the same checks run here and the
 * values are decoded by the SIMD kernel of frame2-wasm.ts instead: same positions, same errors.
 */
import { bestBlockSize, bitpackCost, bitpackEncode } from './bitpack.ts';
import { BitStream, bitpackCheck } from './bitpack-stream.ts';
import { LITTLE_ENDIAN_HOST } from './bytes.ts';
import { CodecError } from './errors.ts';
import { WasmStatus, wasmKernel, type DecodeBackend, type WasmStream } from './frame2-wasm.ts';
import { PREDICTOR_NAMES, Predictor, nearClasses, predictResiduals, type PredictorName, type Residuals } from './predict.ts';

export interface PackOptions {
  /** force a predictor (default: the smallest of those the frame allows) */
  predictor?: PredictorName;
  /** class thresholds to try, in quantization steps (default: from nearAngstrom and the step) */
  near?: number[];
  /** force the block size 2^log2Block (5..8; default: the smallest output per stream) */
  log2Block?: number;
}

/** Thresholds tried by default: bonded neighbours (≤ 1.25 Å: X–H, O–H; ≤ 1.9 Å: heavy-atom bonds). */
export const NEAR_ANGSTROM = [1.25, 1.9] as const;

/** Default thresholds in steps for a box with per-axis step `step` (Å per level). */
export function nearSteps(step: ArrayLike<number>): number[] {
  let s = 0;
  let k = 0;
  for (let a = 0; a < 3; a++) if (step[a]! > 0) (s += step[a]!), k++;
  if (k === 0) return [0];
  const mean = s / k;
  return [...new Set(NEAR_ANGSTROM.map((d) => Math.max(1, Math.min(65535, Math.round(d / mean)))))];
}

interface Plan {
  predictor: number;
  near: number;
  classes: Uint8Array;
  res: Residuals;
  bits: number;
  La: number;
  Lb: number;
}

function streamBytes(words: number): number {
  return 12 + 4 * words;
}

/**
 * Uint16[] (quantized frame) [+ reference] -> payload bytes (layout above). Without a reference
 * only the spatial predictor is possible (a key frame); with one, temporal and hybrid (and
 * spatial, which then makes it a key frame) are tried and the smallest kept.
 */
export function encodePackedPayload(q: Uint16Array, ref: Uint16Array | undefined, defaultNear: number[], o: PackOptions = {}): { payload: Uint8Array; predictor: PredictorName } {
  const n = q.length / 3;
  const near = o.near ?? defaultNear;
  for (const t of near) if (!(Number.isInteger(t) && t >= 0 && t <= 65535)) throw new CodecError('invalid', -1, `near threshold ${t} is not a u16`);
  const options: Array<[number, number]> = [];
  const want = o.predictor === undefined ? undefined : Predictor[o.predictor];
  if (want !== undefined && want !== Predictor.spatial && !ref) throw new CodecError('invalid', -1, `predictor ${o.predictor} needs a reference frame`);
  if (ref && ref.length !== q.length) throw new CodecError('invalid', -1, 'reference frame has another atom count');
  if (ref && (want === undefined || want === Predictor.temporal)) options.push([Predictor.temporal, 0]);
  if (ref && (want === undefined || want === Predictor.hybrid)) for (const t of near) options.push([Predictor.hybrid, t]);
  if (want === Predictor.spatial || (!ref && want === undefined)) for (const t of near) options.push([Predictor.spatial, t]);
  // the spatial predictor is also worth a try on a delta frame (it then becomes a key frame)
  if (ref && want === undefined) options.push([Predictor.spatial, near[near.length - 1] ?? 0]);
  const L0 = o.log2Block;
  const stream = (z: Uint32Array, count: number): { L: number; bits: number } => (L0 === undefined ? bestBlockSize(z, count) : { L: L0, bits: bitpackCost(z, count, L0) });
  // two sets of buffers: the best plan so far and the trial (swapped when the trial wins)
  const mk = (): Plan => ({ predictor: 0, near: 0, classes: new Uint8Array(n), res: { a: new Uint32Array(q.length), countA: 0, b: new Uint32Array(q.length), countB: 0 }, bits: Infinity, La: 0, Lb: 0 });
  let best = mk();
  let trial = mk();
  for (const [p, t] of options) {
    const classes = trial.classes;
    if (p === Predictor.temporal) classes.fill(0);
    else nearClasses(p === Predictor.spatial ? q : ref!, n, t, classes);
    predictResiduals(q, classes, p === Predictor.spatial, ref, trial.res);
    const sa = stream(trial.res.a, trial.res.countA);
    const sb = stream(trial.res.b, trial.res.countB);
    trial.bits = (p === Predictor.spatial ? 32 * Math.ceil(n / 16) : 0) + sa.bits + sb.bits;
    trial.predictor = p;
    trial.near = t;
    trial.La = sa.L;
    trial.Lb = sb.L;
    if (trial.bits < best.bits) [best, trial] = [trial, best];
  }
  const plan = best;
  const { res } = plan;
  const La = plan.La;
  const Lb = plan.Lb;
  const wa = bitpackEncode(res.a, res.countA, La);
  const wb = bitpackEncode(res.b, res.countB, Lb);
  const mapWords = plan.predictor === Predictor.spatial ? Math.ceil(n / 16) : 0;
  const size = 4 + 4 * mapWords + streamBytes(wa.length) + streamBytes(wb.length);
  const out = new Uint8Array(size);
  const v = new DataView(out.buffer);
  out[0] = plan.predictor;
  v.setUint16(2, plan.near, true);
  let off = 4;
  if (mapWords > 0) {
    const c = plan.classes!;
    for (let w = 0; w < mapWords; w++) {
      let word = 0;
      for (let j = 0; j < 16 && 16 * w + j < n; j++) word |= c[16 * w + j]! << (2 * j);
      v.setUint32(off, word >>> 0, true);
      off += 4;
    }
  }
  for (const [L, words, m] of [[La, wa, res.countA], [Lb, wb, res.countB]] as const) {
    out[off] = L;
    v.setUint32(off + 4, m, true);
    v.setUint32(off + 8, words.length, true);
    off += 12;
    for (let i = 0; i < words.length; i++, off += 4) v.setUint32(off, words[i]!, true);
  }
  return { payload: out, predictor: PREDICTOR_NAMES[plan.predictor]! };
}

/** A Uint32 view of `count` words at `offset` of `b` (a copy when unaligned or big-endian). */
function wordsAt(b: Uint8Array, offset: number, count: number): Uint32Array {
  const abs = b.byteOffset + offset;
  if (abs % 4 === 0 && LITTLE_ENDIAN_HOST) return new Uint32Array(b.buffer, abs, count);
  const out = new Uint32Array(count);
  const dv = new DataView(b.buffer, abs, 4 * count);
  for (let i = 0; i < count; i++) out[i] = dv.getUint32(4 * i, true);
  return out;
}

const streamA = new BitStream();
const streamB = new BitStream();

export interface DecodePackedOptions {
  /** write the positions here (3n u16; must not be `ref`) instead of a fresh array */
  out?: Uint16Array;
  /** 'auto' (default): the WebAssembly kernel (frame2-wasm.ts) where available, else JavaScript; 'wasm' / 'js' force one */
  backend?: DecodeBackend;
}

let defaultBackend: DecodeBackend = 'auto';

/** Sets the backend of chain [1,5,6] decodes that do not name one (tests, benchmarks); returns the previous one. */
export function setDecodeBackend(b: DecodeBackend): DecodeBackend {
  const prev = defaultBackend;
  defaultBackend = b;
  return prev;
}

/** The backend a decode with option `b` uses now: 'wasm' or 'js' ('wasm' forced where unavailable: a codec-unavailable error). */
export function resolveDecodeBackend(b: DecodeBackend = defaultBackend): 'wasm' | 'js' {
  if (b === 'js') return 'js';
  if (wasmKernel()) return 'wasm';
  if (b === 'wasm') throw new CodecError('codec-unavailable', -1, 'the WebAssembly decoder is not available here (no WebAssembly with SIMD)');
  return 'js';
}

/**
 * Payload (layout above) -> Uint16[] positions (3n: `o.out` or freshly allocated). `key`: the
 * frame header says key frame (no reference index). `base`: message offset of the payload, for
 * errors.
 *
 * Decoding runs in one pass over the atoms: both streams are checked first (bitpackCheck: every
 * structural error, as bitpackDecode raises it), then the predictor pulls residuals from the two
 * streams block by block (BitStream: unpacked into an L1-sized buffer, zigzag undone) and writes
 * the u16 positions, the hybrid classes computed from the reference on the way.
 */
export function decodePackedPayload(b: Uint8Array, n: number, key: boolean, ref: Uint16Array | undefined, base: number, frameIndex: number, refIndex: number, o: DecodePackedOptions = {}): { positions: Uint16Array; predictor: PredictorName } {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const need = (off: number, bytes: number, what: string): void => {
    if (off + bytes > b.length) throw new CodecError('truncated', base + Math.min(off, b.length), `${what}: needs ${bytes} bytes, ${Math.max(0, b.length - off)} left in the payload`);
  };
  need(0, 4, 'predictor header');
  const p = b[0]!;
  if (p > 2) throw new CodecError('unknown-codec', base, `predictor ${p} is not known (0 temporal, 1 spatial, 2 hybrid)`);
  if (b[1] !== 0) throw new CodecError('invalid', base + 1, 'reserved byte is not 0');
  const near = dv.getUint16(2, true);
  if (key !== (p === Predictor.spatial)) {
    throw new CodecError('invalid', base, key ? `key frame with the ${PREDICTOR_NAMES[p]} predictor (needs a reference)` : 'delta frame (reference index set) with the spatial predictor');
  }
  if (!key) {
    if (!ref) throw new CodecError('missing-reference', 24, `frame ${frameIndex} is coded against frame ${refIndex}: decode from its key frame`);
    if (ref.length !== 3 * n) throw new CodecError('invalid', 20, `reference has ${ref.length / 3} atoms, frame ${n}`);
  }
  if (o.out && (o.out.length !== 3 * n || o.out === ref || (ref && o.out.buffer === ref.buffer && o.out.byteOffset < ref.byteOffset + ref.byteLength && ref.byteOffset < o.out.byteOffset + o.out.byteLength))) {
    throw new CodecError('invalid', -1, `out must hold ${3 * n} u16 and not overlap the reference`);
  }
  let off = 4;
  let map: Uint32Array | null = null;
  let farAtoms = n;
  if (p === Predictor.spatial) {
    const mapWords = Math.ceil(n / 16);
    need(off, 4 * mapWords, 'class map');
    map = wordsAt(b, off, mapWords);
    farAtoms = 0;
    for (let w = 0; w < mapWords; w++) {
      const word = map[w]!;
      if (w === 0 || w === mapWords - 1 || (word & (word >>> 1) & 0x55555555) !== 0) {
        // atoms 0 and 1, the unused bits of the last word, class 3: atom by atom
        for (let j = 0; j < 16; j++) {
          const i = 16 * w + j;
          const c = (word >>> (2 * j)) & 3;
          if (i >= n) {
            if (c !== 0) throw new CodecError('invalid', base + off + 4 * w, 'class map: unused bits are not 0');
            continue;
          }
          if (c === 3 || c > i) throw new CodecError('invalid', base + off + 4 * w, `class map: atom ${i} has class ${c}`);
          if (c === 0) farAtoms++;
        }
      } else {
        // class 0 = both bits clear: 16 minus the pairs with a bit set
        let t = (word | (word >>> 1)) & 0x55555555;
        t = (t & 0x33333333) + ((t >>> 2) & 0x33333333);
        t = (t + (t >>> 4)) & 0x0f0f0f0f;
        farAtoms += 16 - ((Math.imul(t, 0x01010101) >>> 24));
      }
    }
    off += 4 * mapWords;
  }
  const hybrid = p === Predictor.hybrid;
  // hybrid: the classes are computed from the reference while reconstructing (which checks the
  // stream sizes against them); the two streams together hold 3n values
  const counts = [3 * farAtoms, 3 * (n - farAtoms)];
  const wasm = resolveDecodeBackend(o.backend) === 'wasm';
  const streams: Array<WasmStream | undefined> = [undefined, undefined];
  let wordsA: Uint32Array | undefined;
  const offA = off + 12;
  for (let s = 0; s < 2; s++) {
    need(off, 12, `stream ${'AB'[s]} header`);
    const L = b[off]!;
    if (b[off + 1] !== 0 || b[off + 2] !== 0 || b[off + 3] !== 0) throw new CodecError('invalid', base + off + 1, `stream ${'AB'[s]}: reserved bytes are not 0`);
    const m = dv.getUint32(off + 4, true);
    const w = dv.getUint32(off + 8, true);
    if (hybrid ? m % 3 !== 0 || m > 3 * n || (s === 1 && m + counts[0]! !== 3 * n) : m !== counts[s]) {
      throw new CodecError('invalid', base + off + 4, `stream ${'AB'[s]} has ${m} values, the classes need ${hybrid ? (s === 0 ? 'a multiple of 3, at most 3n' : 3 * n - counts[0]!) : counts[s]}`);
    }
    if (hybrid && s === 0) counts[0] = m;
    off += 12;
    if (w > (b.length - off) / 4) throw new CodecError('truncated', base + off - 4, `stream ${'AB'[s]}: ${w} words, ${Math.floor((b.length - off) / 4)} left in the payload`);
    const words = wordsAt(b, off, w);
    // temporal: stream A is checked block by block while it is decoded (BitStream.temporal; the
    // WebAssembly path checks it after the trailing bytes, below, which is the same order)
    if (!(s === 0 && p === Predictor.temporal)) bitpackCheck(words, m, L, base + off);
    if (wasm) {
      streams[s] = { bytes: b.subarray(off, off + 4 * w), count: m, L };
      if (s === 0) wordsA = words;
    } else (s === 0 ? streamA : streamB).reset(words, m, L, base + off);
    off += 4 * w;
  }
  if (off !== b.length) throw new CodecError('invalid', base + off, `${b.length - off} trailing bytes in the payload`);
  const positions = o.out ?? new Uint16Array(3 * n);
  if (wasm) {
    const [A, B] = streams as [WasmStream, WasmStream];
    if (p === Predictor.temporal) bitpackCheck(wordsA!, A.count, A.L, base + offA);
    const mapBytes = map ? b.subarray(4, 4 + 4 * map.length) : null;
    const status = wasmKernel()!.decode({ predictor: p, n, near, a: A, b: B, map: mapBytes, ref, out: positions });
    // a corrupt temporal stream the kernel cannot decode as BitStream.temporal does: decode it so
    if (status === WasmStatus.useJs) return decodePackedPayload(b, n, key, ref, base, frameIndex, refIndex, { ...o, out: positions, backend: 'js' });
    if (status === WasmStatus.outside) throw outside(base);
    if (status === WasmStatus.hybridAEnds) throw new CodecError('invalid', base, `hybrid: stream A has ${A.count} values, the classes need more`);
    if (status === WasmStatus.hybridBEnds) throw new CodecError('invalid', base, `hybrid: stream B has ${B.count} values, the classes need more`);
    return { positions, predictor: PREDICTOR_NAMES[p]! };
  }
  if (hybrid) reconstructHybridStreams(streamA, counts[0]!, streamB, 3 * n - counts[0]!, ref!, near, n, positions, base);
  else if (p === Predictor.temporal) reconstructTemporalStream(streamA, ref!, n, positions, base);
  else reconstructSpatialStreams(streamA, streamB, map!, n, positions, base);
  return { positions, predictor: PREDICTOR_NAMES[p]! };
}

const outside = (at: number): CodecError => new CodecError('invalid', at, 'predict: a coordinate reconstructs outside 0..65535 (corrupt residual stream)');

/** Temporal: q = ref + residual over the whole stream A (which holds exactly 3n values, checked by the caller). */
function reconstructTemporalStream(A: BitStream, ref: Uint16Array, n: number, out: Uint16Array, at: number): void {
  if (A.left !== 3 * n) throw new CodecError('invalid', at, `temporal: stream A does not hold ${3 * n} values`);
  const bad = A.temporal(ref, out);
  if (bad & ~0xffff) throw outside(at);
}

/** Spatial (key frames): classes from the map (2 bits per atom, checked by the caller); class 0 from atom i - 1 (stream A), class c from atom i - c (stream B). */
function reconstructSpatialStreams(A: BitStream, B: BitStream, map: Uint32Array, n: number, out: Uint16Array, at: number): void {
  let bad = 0;
  let word = 0;
  const bufA = A.buf;
  const bufB = B.buf;
  let ia = 0, la = 0, ib = 0, lb = 0;
  if (n === 0) return;
  // atom 0 (class 0: checked) predicts 0
  la = A.refill(3);
  if (la < 3) throw new CodecError('invalid', at, 'spatial: stream A ends before the classes do');
  for (let a = 0; a < 3; a++) {
    const r = bufA[a]!;
    const v = (r >>> 1) ^ -(r & 1);
    bad |= v;
    out[a] = v;
  }
  ia = 3;
  word = map[0]! >>> 2;
  for (let i = 1, k = 3; i < n; i++, k += 3) {
    if ((i & 15) === 0) word = map[i >>> 4]!;
    const c = word & 3;
    word >>>= 2;
    let r0: number, r1: number, r2: number, q: number;
    if (c === 0) {
      if (ia + 3 > la) {
        A.pos = ia;
        la = A.refill(3);
        ia = 0;
        if (la < 3) throw new CodecError('invalid', at, 'spatial: stream A ends before the classes do');
      }
      r0 = bufA[ia]!;
      r1 = bufA[ia + 1]!;
      r2 = bufA[ia + 2]!;
      r0 = (r0 >>> 1) ^ -(r0 & 1);
      r1 = (r1 >>> 1) ^ -(r1 & 1);
      r2 = (r2 >>> 1) ^ -(r2 & 1);
      ia += 3;
      q = k - 3;
    } else {
      if (ib + 3 > lb) {
        B.pos = ib;
        lb = B.refill(3);
        ib = 0;
        if (lb < 3) throw new CodecError('invalid', at, 'spatial: stream B ends before the classes do');
      }
      r0 = bufB[ib]!;
      r1 = bufB[ib + 1]!;
      r2 = bufB[ib + 2]!;
      r0 = (r0 >>> 1) ^ -(r0 & 1);
      r1 = (r1 >>> 1) ^ -(r1 & 1);
      r2 = (r2 >>> 1) ^ -(r2 & 1);
      ib += 3;
      q = k - 3 * c;
    }
    const v0 = out[q]! + r0;
    const v1 = out[q + 1]! + r1;
    const v2 = out[q + 2]! + r2;
    bad |= v0 | v1 | v2;
    out[k] = v0;
    out[k + 1] = v1;
    out[k + 2] = v2;
  }
  if (bad & ~0xffff) throw outside(at);
}

/**
 * Hybrid: the classes (nearClasses of `ref`, predict.ts) computed on the fly; class 0 from the
 * reference (stream A), class c from atom i - c of this frame (stream B). Raises 'invalid' when
 * the streams do not hold exactly mA and mB values for those classes.
 */
function reconstructHybridStreams(A: BitStream, mA: number, B: BitStream, mB: number, ref: Uint16Array, near: number, n: number, out: Uint16Array, at: number): void {
  const bufA = A.buf;
  const bufB = B.buf;
  let ia = 0, la = 0, ib = 0, lb = 0;
  let usedA = 0, usedB = 0;
  let bad = 0;
  let x1 = 0x40000, y1 = 0x40000, z1 = 0x40000;
  let x2 = 0x40000, y2 = 0x40000, z2 = 0x40000;
  for (let i = 0, k = 0; i < n; i++, k += 3) {
    const x = ref[k]!;
    const y = ref[k + 1]!;
    const z = ref[k + 2]!;
    let t = x - x1;
    let m = t >> 31;
    let d1 = (t ^ m) - m;
    t = y - y1;
    m = t >> 31;
    t = (t ^ m) - m;
    d1 = d1 > t ? d1 : t;
    t = z - z1;
    m = t >> 31;
    t = (t ^ m) - m;
    d1 = d1 > t ? d1 : t;
    t = x - x2;
    m = t >> 31;
    let d2 = (t ^ m) - m;
    t = y - y2;
    m = t >> 31;
    t = (t ^ m) - m;
    d2 = d2 > t ? d2 : t;
    t = z - z2;
    m = t >> 31;
    t = (t ^ m) - m;
    d2 = d2 > t ? d2 : t;
    const c = d2 < d1 ? (d2 <= near ? 2 : 0) : d1 <= near ? 1 : 0;
    x2 = x1;
    y2 = y1;
    z2 = z1;
    x1 = x;
    y1 = y;
    z1 = z;
    let v0: number, v1: number, v2: number;
    if (c === 0) {
      if (ia + 3 > la) {
        A.pos = ia;
        la = A.refill(3);
        ia = 0;
        if (la < 3) throw new CodecError('invalid', at, `hybrid: stream A has ${mA} values, the classes need more`);
      }
      const a0 = bufA[ia]!, a1 = bufA[ia + 1]!, a2 = bufA[ia + 2]!;
      v0 = x + ((a0 >>> 1) ^ -(a0 & 1));
      v1 = y + ((a1 >>> 1) ^ -(a1 & 1));
      v2 = z + ((a2 >>> 1) ^ -(a2 & 1));
      ia += 3;
      usedA += 3;
    } else {
      if (ib + 3 > lb) {
        B.pos = ib;
        lb = B.refill(3);
        ib = 0;
        if (lb < 3) throw new CodecError('invalid', at, `hybrid: stream B has ${mB} values, the classes need more`);
      }
      const q = k - 3 * c;
      const b0 = bufB[ib]!, b1 = bufB[ib + 1]!, b2 = bufB[ib + 2]!;
      v0 = out[q]! + ((b0 >>> 1) ^ -(b0 & 1));
      v1 = out[q + 1]! + ((b1 >>> 1) ^ -(b1 & 1));
      v2 = out[q + 2]! + ((b2 >>> 1) ^ -(b2 & 1));
      ib += 3;
      usedB += 3;
    }
    bad |= v0 | v1 | v2;
    out[k] = v0;
    out[k + 1] = v1;
    out[k + 2] = v2;
  }
  if (usedA !== mA || usedB !== mB) throw new CodecError('invalid', at, `hybrid: streams hold ${mA} + ${mB} values, the classes use ${usedA} + ${usedB}`);
  if (bad & ~0xffff) throw outside(at);
}
