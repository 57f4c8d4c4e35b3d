/**
 * Position quantization: each coordinate becomes an unsigned 16-bit integer relative to an
 * axis-aligned box.
 *
 *   Float32[] x, y, z (Å) -> Uint16[] interleaved xyz        q = round((v - min) / step)
 *   step = (max - min) / 65535 per axis
 *
 * Decoding is v' = min + q · step, so |v - v'| <= step / 2 for every v inside the box (values
 * outside the box are clamped to it; NaN becomes 0, i.e. `min`). The Float32 output of
 * `dequantizePositions` adds at most half a float32 ulp of v (|v|·2^-24) on top of that.
 * An axis with zero (or negative / non-finite) extent is degenerate: its step is 0, every value
 * quantizes to 0 and decodes to `min` exactly.
 */

import { interleaveAxes } from './interleave.ts';
import { positionsKernel } from './positions-wasm.ts';

export type Vec3 = [number, number, number];
type Vec3Like = ArrayLike<number>;

/** Float32Array inputs of at least this many floats are quantized by the WebAssembly kernel (positions-wasm.ts). */
const WASM_MIN_FLOATS = 3 * 4096;

/** Largest u16 quantization level. */
export const U16_LEVELS = 65535;

function extent(bboxMin: Vec3Like, bboxMax: Vec3Like, axis: number): number {
  const e = bboxMax[axis]! - bboxMin[axis]!;
  return Number.isFinite(e) && e > 0 ? e : 0;
}

/** Per-axis quantization step of a box with `levels` (default 65535) intervals: (max - min) / levels; 0 for a degenerate axis. */
export function quantizationStep(bboxMin: Vec3Like, bboxMax: Vec3Like, levels = U16_LEVELS): Vec3 {
  return [extent(bboxMin, bboxMax, 0) / levels, extent(bboxMin, bboxMax, 1) / levels, extent(bboxMin, bboxMax, 2) / levels];
}

/** The error bound of u16 quantization as a function of the box: step / 2 per axis (Å). */
export function quantizationError(bboxMin: Vec3Like, bboxMax: Vec3Like): Vec3 {
  const s = quantizationStep(bboxMin, bboxMax);
  return [s[0] / 2, s[1] / 2, s[2] / 2];
}

/** Axis-aligned bounding box of coordinate arrays (NaN ignored); [0,0,0] for no atoms. */
export function boundingBox(x: ArrayLike<number>, y: ArrayLike<number>, z: ArrayLike<number>): { min: Vec3; max: Vec3 } {
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  const axes = [x, y, z];
  for (let a = 0; a < 3; a++) {
    const v = axes[a]!;
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = 0; i < v.length; i++) {
      const c = v[i]!;
      if (c < lo) lo = c;
      if (c > hi) hi = c;
    }
    min[a] = lo;
    max[a] = hi;
  }
  for (let a = 0; a < 3; a++) if (!(min[a]! <= max[a]!)) min[a] = max[a] = 0;
  return { min, max };
}

function scales(bboxMin: Vec3Like, bboxMax: Vec3Like): Vec3 {
  const s: Vec3 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const e = extent(bboxMin, bboxMax, a);
    s[a] = e > 0 ? U16_LEVELS / e : 0;
  }
  return s;
}

/**
 * Float32[] x, y, z -> Uint16[] interleaved (x0 y0 z0 x1 ...), 3 per atom.
 * `out` (length >= 3n) is filled when given, otherwise allocated.
 */
export function quantizePositions(
  x: ArrayLike<number>,
  y: ArrayLike<number>,
  z: ArrayLike<number>,
  bboxMin: Vec3Like,
  bboxMax: Vec3Like,
  out?: Uint16Array,
): Uint16Array {
  const n = x.length;
  if (y.length !== n || z.length !== n) throw new RangeError('quantizePositions: x, y, z lengths differ');
  const q = out ?? new Uint16Array(3 * n);
  if (q.length < 3 * n) throw new RangeError('quantizePositions: out is too short');
  if (x instanceof Float32Array && y instanceof Float32Array && z instanceof Float32Array && 3 * n >= WASM_MIN_FLOATS && positionsKernel()) {
    // Large float arrays: interleave, then quantize, both in the WebAssembly kernel (the same
    // levels bit for bit: interleaving copies the floats, quantizeInterleaved is this formula).
    return quantizeInterleaved(interleaveAxes(x, y, z).positions, bboxMin, bboxMax, q);
  }
  const [sx, sy, sz] = scales(bboxMin, bboxMax);
  const mx = bboxMin[0]!;
  const my = bboxMin[1]!;
  const mz = bboxMin[2]!;
  for (let i = 0, j = 0; i < n; i++, j += 3) {
    q[j] = clampRound((x[i]! - mx) * sx);
    q[j + 1] = clampRound((y[i]! - my) * sy);
    q[j + 2] = clampRound((z[i]! - mz) * sz);
  }
  return q;
}

/** Float32[] interleaved xyz -> Uint16[] interleaved xyz (same as quantizePositions for packed input). */
export function quantizeInterleaved(xyz: ArrayLike<number>, bboxMin: Vec3Like, bboxMax: Vec3Like, out?: Uint16Array): Uint16Array {
  if (xyz.length % 3 !== 0) throw new RangeError('quantizeInterleaved: length is not a multiple of 3');
  const q = out ?? new Uint16Array(xyz.length);
  if (q.length < xyz.length) throw new RangeError('quantizeInterleaved: out is too short');
  const [sx, sy, sz] = scales(bboxMin, bboxMax);
  const mx = bboxMin[0]!;
  const my = bboxMin[1]!;
  const mz = bboxMin[2]!;
  if (xyz instanceof Float32Array) {
    // Large frames go through the WebAssembly kernel (same levels, bit for bit); its last 0..3
    // atoms and small arrays (where the copies in and out cost more than they save) stay here.
    const kernel = xyz.length >= WASM_MIN_FLOATS ? positionsKernel() : null;
    const done = kernel ? kernel.quantize(xyz, mx, my, mz, sx, sy, sz, q) : 0;
    quantizeFloat32(xyz, done, mx, my, mz, sx, sy, sz, q);
    return q;
  }
  for (let j = 0; j < xyz.length; j += 3) {
    q[j] = clampRound((xyz[j]! - mx) * sx);
    q[j + 1] = clampRound((xyz[j + 1]! - my) * sy);
    q[j + 2] = clampRound((xyz[j + 2]! - mz) * sz);
  }
  return q;
}

/**
 * The same levels as clampRound, in a loop that only ever sees Float32Array and Uint16Array and
 * rounds without Math.round (which costs ~2.5× the rest of the loop in V8): for 0 < t < 65535,
 * r = trunc(t + 0.5) is floor(t + 0.5) = Math.round(t) unless t + 0.5 rounded up to the integer r
 * in float64 (t just below 0.5, e.g. 0.49999999999999994); then r - 0.5 > t, which is exact for
 * an integer r >= 1, and r - 1 is the right level. 959 k atoms: ~14 ms instead of ~40 on this
 * machine (loaded).
 */
function quantizeFloat32(xyz: Float32Array, from: number, mx: number, my: number, mz: number, sx: number, sy: number, sz: number, q: Uint16Array): void {
  const n = xyz.length;
  for (let j = from; j < n; j += 3) {
    q[j] = level((xyz[j]! - mx) * sx);
    q[j + 1] = level((xyz[j + 1]! - my) * sy);
    q[j + 2] = level((xyz[j + 2]! - mz) * sz);
  }
}

/** clampRound(t) without Math.round (see quantizeFloat32). */
function level(t: number): number {
  if (!(t > 0)) return 0;
  if (!(t < U16_LEVELS)) return U16_LEVELS;
  const r = (t + 0.5) | 0;
  return r - 0.5 > t ? r - 1 : r;
}

function clampRound(t: number): number {
  // t >= 0 for values inside the box; NaN fails both comparisons and yields 0.
  if (!(t > 0)) return 0;
  if (t >= U16_LEVELS) return U16_LEVELS;
  return Math.round(t);
}

/** Uint16[] interleaved xyz -> Float32[] interleaved xyz (Å): min + q · step. */
export function dequantizePositions(q: ArrayLike<number>, bboxMin: Vec3Like, bboxMax: Vec3Like, out?: Float32Array): Float32Array {
  if (q.length % 3 !== 0) throw new RangeError('dequantizePositions: length is not a multiple of 3');
  const v = out ?? new Float32Array(q.length);
  if (v.length < q.length) throw new RangeError('dequantizePositions: out is too short');
  const [sx, sy, sz] = quantizationStep(bboxMin, bboxMax);
  const mx = bboxMin[0]!;
  const my = bboxMin[1]!;
  const mz = bboxMin[2]!;
  for (let j = 0; j < q.length; j += 3) {
    v[j] = mx + q[j]! * sx;
    v[j + 1] = my + q[j + 1]! * sy;
    v[j + 2] = mz + q[j + 2]! * sz;
  }
  return v;
}

/**
 * The bound to quantize with so that positions decoded to Float32 (min + q·step, rounded to
 * float32) are still within `errorBound` of inputs inside [dataMin, dataMax]: the requested bound
 * less half a float32 ulp of the largest decoded magnitude, (max |coordinate| + e)·2⁻²⁴. Pass it
 * as FrameEncoder's errorBound; the result is <= 0 when e is too small for the coordinates.
 */
export function float32ErrorBound(errorBound: number, dataMin: Vec3Like, dataMax: Vec3Like): number {
  let big = 0;
  for (let a = 0; a < 3; a++) big = Math.max(big, Math.abs(dataMin[a]!), Math.abs(dataMax[a]!));
  return errorBound - (big + errorBound) * 2 ** -24;
}
