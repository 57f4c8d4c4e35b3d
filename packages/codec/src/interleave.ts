/**
 * Planar coordinates (x[], y[], z[]: how DCD stores a frame) -> interleaved xyz (x0 y0 z0 x1 ...),
 * with the per-axis bounding box in the same pass: what a trajectory server does to every frame
 * it reads, so large frames go through the WebAssembly kernel (positions-wasm.ts).
 *
 * Bounds: NaN coordinates are skipped; an axis with no number (no atoms, or only NaN) gets 0..0,
 * as boundingBox does.
 */
import { positionsKernel } from './positions-wasm.ts';
import type { Vec3 } from './quantize.ts';

/** Frames of at least this many atoms go through the WebAssembly kernel. */
const WASM_MIN_ATOMS = 4096;

export interface InterleavedPositions {
  positions: Float32Array;
  min: Vec3;
  max: Vec3;
}

/** x, y, z (equal lengths n) -> 3n interleaved floats in `out` (allocated when absent) and their bounds. */
export function interleaveAxes(x: Float32Array, y: Float32Array, z: Float32Array, out?: Float32Array): InterleavedPositions {
  const n = x.length;
  if (y.length !== n || z.length !== n) throw new RangeError('interleaveAxes: x, y, z lengths differ');
  const positions = out ?? new Float32Array(3 * n);
  if (positions.length < 3 * n) throw new RangeError('interleaveAxes: out is too short');
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  const kernel = n >= WASM_MIN_ATOMS ? positionsKernel() : null;
  const done = kernel ? kernel.interleave(x, y, z, positions, lo, hi) : 0;
  interleaveRest(x, y, z, done, positions, lo, hi);
  const min: Vec3 = [0, 0, 0];
  const max: Vec3 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    if (lo[a]! <= hi[a]!) {
      min[a] = lo[a]!;
      max[a] = hi[a]!;
    }
  }
  return { positions, min, max };
}

/** The JavaScript loop: atoms from `from` on, bounds folded into lo / hi. */
function interleaveRest(x: Float32Array, y: Float32Array, z: Float32Array, from: number, p: Float32Array, lo: number[], hi: number[]): void {
  let x0 = lo[0]!, y0 = lo[1]!, z0 = lo[2]!, x1 = hi[0]!, y1 = hi[1]!, z1 = hi[2]!;
  const n = x.length;
  for (let j = from, k = 3 * from; j < n; j++, k += 3) {
    const a = x[j]!;
    const b = y[j]!;
    const c = z[j]!;
    p[k] = a;
    p[k + 1] = b;
    p[k + 2] = c;
    if (a === a) {
      x0 = Math.min(x0, a);
      x1 = Math.max(x1, a);
    }
    if (b === b) {
      y0 = Math.min(y0, b);
      y1 = Math.max(y1, b);
    }
    if (c === c) {
      z0 = Math.min(z0, c);
      z1 = Math.max(z1, c);
    }
  }
  lo[0] = x0; lo[1] = y0; lo[2] = z0;
  hi[0] = x1; hi[1] = y1; hi[2] = z1;
}
