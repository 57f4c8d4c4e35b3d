/**
 * Every elementary codec of the package, each an object with `kind`, `encode` and `decode`.
 * The messages (molecule, frame, mesh, brick) are chains of these. The comment above each codec
 * states the type change it performs.
 *
 * Codecs that can appear in a frame's or brick's codec chain also have a wire `id` (the byte the
 * message header lists; see docs/wire-format.md):
 *
 *   1 quantize-u16   2 delta   3 zigzag-varint   4 snappy   5 predict   6 bitpack
 *
 * (5 and 6 are the frame stages of predict.ts and bitpack.ts; they appear only together, in
 * chain [1,5,6], whose payload frame2-pack.ts lays out.)
 */
import { CodecError } from './errors.ts';
import { dequantizePositions, quantizeInterleaved, quantizationStep, U16_LEVELS, type Vec3 } from './quantize.ts';
import { snappyCompress, snappyUncompress } from './snappy.ts';

export interface Codec<Decoded, Encoded, Params = void> {
  /** stable name, e.g. 'quantize-u16' */
  readonly kind: string;
  /** byte used in codec chains, 0 for codecs that never appear in a chain */
  readonly id: number;
  encode(input: Decoded, params: Params): Encoded;
  decode(input: Encoded, params: Params): Decoded;
}

export const CodecId = { quantizeU16: 1, delta: 2, zigzagVarint: 3, snappy: 4, predict: 5, bitpack: 6 } as const;

export interface BoxParams {
  bboxMin: ArrayLike<number>;
  bboxMax: ArrayLike<number>;
}

// Float32[] xyz interleaved -> Uint16[] xyz interleaved (relative to a box, error <= step/2, see quantize.ts)
export const quantizeU16: Codec<Float32Array, Uint16Array, BoxParams> = {
  kind: 'quantize-u16',
  id: CodecId.quantizeU16,
  encode: (xyz, p) => quantizeInterleaved(xyz, p.bboxMin, p.bboxMax),
  decode: (q, p) => dequantizePositions(q, p.bboxMin, p.bboxMax),
};

/**
 * The quantization box whose u16 step is `2 · errorBound` on every axis, anchored at `dataMin`,
 * so that quantizing data inside [dataMin, dataMax] has |error| <= errorBound. Raises 'invalid'
 * when the requested bound is finer than u16 can hold for that extent.
 */
export function boxForErrorBound(dataMin: ArrayLike<number>, dataMax: ArrayLike<number>, errorBound: number): { bboxMin: Vec3; bboxMax: Vec3 } {
  if (!(errorBound > 0) || !Number.isFinite(errorBound)) throw new CodecError('invalid', -1, `error bound ${errorBound} must be a positive number`);
  const step = 2 * errorBound;
  const bboxMin: Vec3 = [dataMin[0]!, dataMin[1]!, dataMin[2]!];
  const bboxMax: Vec3 = [0, 0, 0];
  const u16 = quantizationStep(dataMin, dataMax);
  for (let a = 0; a < 3; a++) {
    if (u16[a]! > step) {
      throw new CodecError('invalid', -1, `error bound ${errorBound} Å is finer than u16 allows on axis ${a} (step/2 = ${u16[a]! / 2})`);
    }
    bboxMax[a] = bboxMin[a]! + step * U16_LEVELS;
  }
  return { bboxMin, bboxMax };
}

export interface DeltaParams {
  /** the previous frame's quantized positions (same length) */
  reference: Uint16Array;
}

// Uint16[] (frame) -> Int32[] (frame - reference, element-wise); decode adds the reference back
export const temporalDelta: Codec<Uint16Array, Int32Array, DeltaParams> = {
  kind: 'delta',
  id: CodecId.delta,
  encode(q, { reference }) {
    if (reference.length !== q.length) throw new CodecError('invalid', -1, `delta: reference has ${reference.length} values, frame ${q.length}`);
    const d = new Int32Array(q.length);
    for (let i = 0; i < q.length; i++) d[i] = q[i]! - reference[i]!;
    return d;
  },
  decode(d, { reference }) {
    if (reference.length !== d.length) throw new CodecError('invalid', -1, `delta: reference has ${reference.length} values, frame ${d.length}`);
    const q = new Uint16Array(d.length);
    let bad = 0;
    for (let i = 0; i < d.length; i++) {
      const v = reference[i]! + d[i]!;
      bad |= v; // any negative or > 0xffff value sets a bit outside 0..0xffff
      q[i] = v;
    }
    if (bad & ~0xffff) throw new CodecError('invalid', -1, 'delta: reconstructed value outside u16');
    return q;
  },
};

export interface CountParams {
  /** number of integers to decode */
  count: number;
}

// Int32[] -> Uint8[] (zigzag: 0,-1,1,-2,.. -> 0,1,2,3,..; then LEB128 varint, 7 bits per byte, low first)
export const zigzagVarint: Codec<Int32Array, Uint8Array, CountParams> = {
  kind: 'zigzag-varint',
  id: CodecId.zigzagVarint,
  encode(d) {
    const out = new Uint8Array(5 * d.length);
    let o = 0;
    for (let i = 0; i < d.length; i++) {
      let z = ((d[i]! << 1) ^ (d[i]! >> 31)) >>> 0;
      while (z >= 0x80) {
        out[o++] = (z & 0x7f) | 0x80;
        z >>>= 7;
      }
      out[o++] = z;
    }
    return out.slice(0, o);
  },
  decode(b, { count }) {
    const out = new Int32Array(count);
    const n = b.length;
    let o = 0;
    for (let i = 0; i < count; i++) {
      if (o >= n) throw new CodecError('truncated', o, `zigzag-varint: ${count - i} of ${count} integers missing`);
      let byte = b[o++]!;
      let z = byte & 0x7f;
      if (byte >= 0x80) {
        let shift = 7;
        do {
          if (o >= n) throw new CodecError('truncated', o, 'zigzag-varint: stream ends inside an integer');
          byte = b[o++]!;
          if (shift === 28 && byte > 0x0f) throw new CodecError('invalid', o - 1, 'zigzag-varint: integer does not fit 32 bits');
          z |= (byte & 0x7f) << shift;
          shift += 7;
        } while (byte >= 0x80);
      }
      out[i] = (z >>> 1) ^ -(z & 1);
    }
    if (o !== n) throw new CodecError('invalid', o, `zigzag-varint: ${n - o} trailing bytes`);
    return out;
  },
};

export interface LengthParams {
  /** exact uncompressed length (from the message header) */
  length: number;
}

// Uint8[] -> Uint8[] (Snappy raw block; needs ensureSnappy() / setSnappy(), see snappy.ts)
export const snappy: Codec<Uint8Array, Uint8Array, LengthParams> = {
  kind: 'snappy',
  id: CodecId.snappy,
  encode: (b) => snappyCompress(b),
  decode: (b, { length }) => snappyUncompress(b, length, -1),
};

// Float32[] rgb in [0, 1] -> Uint8[] rgb (round(c · 255), clamped); decode c = b / 255
export const colorRGB8: Codec<Float32Array, Uint8Array> = {
  kind: 'color-rgb8',
  id: 0,
  encode(c) {
    const out = new Uint8Array(c.length);
    for (let i = 0; i < c.length; i++) {
      const v = c[i]!;
      out[i] = v > 0 ? (v >= 1 ? 255 : Math.round(v * 255)) : 0;
    }
    return out;
  },
  decode(b) {
    const out = new Float32Array(b.length);
    for (let i = 0; i < b.length; i++) out[i] = b[i]! / 255;
    return out;
  },
};

// Uint32[] 0xRRGGBB -> Uint8[] r, g, b (3 per colour); decode packs back
export const colorPack: Codec<Uint32Array, Uint8Array> = {
  kind: 'color-pack-rgb',
  id: 0,
  encode(c) {
    const out = new Uint8Array(3 * c.length);
    for (let i = 0, j = 0; i < c.length; i++, j += 3) {
      const v = c[i]!;
      out[j] = (v >>> 16) & 255;
      out[j + 1] = (v >>> 8) & 255;
      out[j + 2] = v & 255;
    }
    return out;
  },
  decode(b) {
    if (b.length % 3 !== 0) throw new CodecError('invalid', -1, 'color-pack-rgb: length is not a multiple of 3');
    const out = new Uint32Array(b.length / 3);
    for (let i = 0, j = 0; i < out.length; i++, j += 3) out[i] = (b[j]! << 16) | (b[j + 1]! << 8) | b[j + 2]!;
    return out;
  },
};

/** 0xRRGGBB -> RGB bytes of one colour. */
export function unpackRGB(rgb: number): [number, number, number] {
  return [(rgb >>> 16) & 255, (rgb >>> 8) & 255, rgb & 255];
}
/** RGB bytes -> 0xRRGGBB. */
export function packRGB(r: number, g: number, b: number): number {
  return ((r & 255) << 16) | ((g & 255) << 8) | (b & 255);
}

const SNORM16 = 32767;
const toSnorm = (v: number) => Math.round(Math.max(-1, Math.min(1, v)) * SNORM16);
const signNotZero = (v: number) => (v < 0 ? -1 : 1);

/**
 * Octahedral normal encoding: the unit sphere is projected onto the octahedron |x|+|y|+|z| = 1
 * and unfolded onto [-1, 1]^2, stored as two snorm16 (WebGL: gl.SHORT, normalized = true).
 * Angular error <= ~0.0001 rad; a zero vector decodes to (0, 0, 1).
 */
// Float32[] xyz (3 per normal) -> Int16[] (2 per normal, snorm16 octahedral)
export const octNormal: Codec<Float32Array, Int16Array> = {
  kind: 'normal-oct16',
  id: 0,
  encode(n) {
    if (n.length % 3 !== 0) throw new CodecError('invalid', -1, 'normal-oct16: length is not a multiple of 3');
    const out = new Int16Array((n.length / 3) * 2);
    for (let i = 0, j = 0; i < n.length; i += 3, j += 2) {
      const x = n[i]!;
      const y = n[i + 1]!;
      const z = n[i + 2]!;
      const l1 = Math.abs(x) + Math.abs(y) + Math.abs(z);
      if (!(l1 > 0)) {
        out[j] = 0;
        out[j + 1] = 0;
        continue;
      }
      let u = x / l1;
      let v = y / l1;
      if (z < 0) {
        const pu = u;
        u = (1 - Math.abs(v)) * signNotZero(pu);
        v = (1 - Math.abs(pu)) * signNotZero(v);
      }
      out[j] = toSnorm(u);
      out[j + 1] = toSnorm(v);
    }
    return out;
  },
  decode(e) {
    if (e.length % 2 !== 0) throw new CodecError('invalid', -1, 'normal-oct16: length is not a multiple of 2');
    const out = new Float32Array((e.length / 2) * 3);
    for (let i = 0, j = 0; i < e.length; i += 2, j += 3) {
      let x = Math.max(-1, e[i]! / SNORM16);
      let y = Math.max(-1, e[i + 1]! / SNORM16);
      const z = 1 - Math.abs(x) - Math.abs(y);
      if (z < 0) {
        const px = x;
        x = (1 - Math.abs(y)) * signNotZero(px);
        y = (1 - Math.abs(px)) * signNotZero(y);
      }
      const len = Math.hypot(x, y, z);
      out[j] = x / len;
      out[j + 1] = y / len;
      out[j + 2] = z / len;
    }
    return out;
  },
};

// Float32[] xyz (3 per normal) -> Float32[] xy (2 per normal): the thesis layout (Figure 5.2);
// z is reconstructed as +sqrt(1 - x² - y²), so normals with z < 0 come back mirrored to z >= 0.
export const normalXY: Codec<Float32Array, Float32Array> = {
  kind: 'normal-xy-f32',
  id: 0,
  encode(n) {
    if (n.length % 3 !== 0) throw new CodecError('invalid', -1, 'normal-xy-f32: length is not a multiple of 3');
    const out = new Float32Array((n.length / 3) * 2);
    for (let i = 0, j = 0; i < n.length; i += 3, j += 2) {
      out[j] = n[i]!;
      out[j + 1] = n[i + 1]!;
    }
    return out;
  },
  decode(e) {
    if (e.length % 2 !== 0) throw new CodecError('invalid', -1, 'normal-xy-f32: length is not a multiple of 2');
    const out = new Float32Array((e.length / 2) * 3);
    for (let i = 0, j = 0; i < e.length; i += 2, j += 3) {
      const x = e[i]!;
      const y = e[i + 1]!;
      out[j] = x;
      out[j + 1] = y;
      out[j + 2] = Math.sqrt(Math.max(0, 1 - x * x - y * y));
    }
    return out;
  },
};

/** All codecs by kind (for introspection and docs). */
export const codecs = { quantizeU16, temporalDelta, zigzagVarint, snappy, colorRGB8, colorPack, octNormal, normalXY } as const;

/**
 * Fused decode of the [delta, zigzag-varint] pair (what frame format 2 uses): one pass, no Int32
 * intermediate. Same bytes and same errors as zigzagVarint.decode followed by temporalDelta.decode.
 */
// Uint8[] (zigzag-varint of frame - reference) -> Uint16[] (frame)
export function decodeDeltaVarint(b: Uint8Array, reference: Uint16Array, out: Uint16Array = new Uint16Array(reference.length)): Uint16Array {
  const count = reference.length;
  if (out.length < count) throw new CodecError('invalid', -1, 'delta-varint: out is too short');
  const n = b.length;
  let o = 0;
  let bad = 0;
  for (let i = 0; i < count; i++) {
    let z: number;
    const b0 = o < n ? b[o]! : -1;
    if (b0 < 0) throw new CodecError('truncated', o, `zigzag-varint: ${count - i} of ${count} integers missing`);
    if (b0 < 0x80) {
      z = b0;
      o += 1;
    } else if (o + 1 < n && b[o + 1]! < 0x80) {
      z = (b0 & 0x7f) | (b[o + 1]! << 7);
      o += 2;
    } else {
      // general path: 3 to 5 bytes, every read checked
      o++;
      z = b0 & 0x7f;
      let byte = b0;
      let shift = 7;
      while (byte >= 0x80) {
        if (o >= n) throw new CodecError('truncated', o, 'zigzag-varint: stream ends inside an integer');
        byte = b[o++]!;
        if (shift === 28 && byte > 0x0f) throw new CodecError('invalid', o - 1, 'zigzag-varint: integer does not fit 32 bits');
        z |= (byte & 0x7f) << shift;
        shift += 7;
      }
    }
    const v = reference[i]! + ((z >>> 1) ^ -(z & 1));
    bad |= v;
    out[i] = v;
  }
  if (o !== n) throw new CodecError('invalid', o, `zigzag-varint: ${n - o} trailing bytes`);
  if (bad & ~0xffff) throw new CodecError('invalid', -1, 'delta: reconstructed value outside u16');
  return out;
}
