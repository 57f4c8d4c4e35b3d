/**
 * The WebAssembly (SIMD) position kernels (wasm/positions.wat, compiled into
 * positions-wasm-bytes.ts by scripts/gen-wasm.ts), behind interleaveAxes (interleave.ts) and
 * quantizeInterleaved (quantize.ts) for large frames. Both give exactly what their JavaScript
 * loops give; they exist because those loops are the server's per-frame cost at ~1 M atoms.
 * Measured at 959 k atoms on the 2-core dev machine, copies in and out included:
 *
 *   interleave + bounds   ~5 ms    against ~6 (interleave) + ~5–13 (bounds) in JavaScript
 *   quantize              ~5–6 ms  against ~10–20 (the JavaScript clamp branches mispredict on
 *                                  coordinates in no particular order)
 *
 * Memory: one WebAssembly.Memory, grown when a frame needs more (never shrunk); each call lays out
 * its inputs from byte 0, each region 16-aligned, copies them in, and copies the results out into
 * the caller's arrays, so nothing of a call survives it.
 */
import { POSITIONS_WASM_BASE64 } from './positions-wasm-bytes.ts';
import { lazyKernel, type WasmMemory } from './wasm-instance.ts';

interface PositionsExports {
  memory: WasmMemory;
  quantize(src: number, n3: number, dst: number, mx: number, my: number, mz: number, sx: number, sy: number, sz: number): void;
  interleave(x: number, y: number, z: number, n: number, dst: number, acc: number): void;
}

/** Floats `quantize` handles per step (4 atoms); the rest is left to the caller. */
export const QUANTIZE_WASM_STEP = 12;
/** Atoms `interleave` handles per step; the rest is left to the caller. */
export const INTERLEAVE_WASM_STEP = 4;

const align16 = (v: number): number => (v + 15) & ~15;

export class PositionsKernel {
  constructor(private readonly x: PositionsExports) {}

  private ensure(bytes: number): ArrayBuffer {
    const mem = this.x.memory;
    if (mem.buffer.byteLength < bytes) mem.grow(Math.ceil((bytes - mem.buffer.byteLength) / 65536));
    return mem.buffer;
  }

  /**
   * q[j] = level((xyz[j] - m[axis]) · s[axis]) for j < the largest multiple of 12 in xyz.length;
   * returns that count (the caller quantizes the remaining 0..9 floats).
   */
  quantize(xyz: Float32Array, mx: number, my: number, mz: number, sx: number, sy: number, sz: number, q: Uint16Array): number {
    const n3 = xyz.length - (xyz.length % QUANTIZE_WASM_STEP);
    if (n3 === 0) return 0;
    const dst = align16(4 * n3);
    const buf = this.ensure(dst + 2 * n3);
    new Float32Array(buf, 0, n3).set(xyz.subarray(0, n3));
    this.x.quantize(0, n3, dst, mx, my, mz, sx, sy, sz);
    q.set(new Uint16Array(buf, dst, n3));
    return n3;
  }

  /**
   * out[3j..3j+2] = x[j], y[j], z[j] for j < the largest multiple of 4 in x.length, and the
   * per-axis min and max of those atoms (NaN skipped; ±Infinity when an axis had no number);
   * returns that atom count (the caller does the remaining 0..3 atoms).
   */
  interleave(x: Float32Array, y: Float32Array, z: Float32Array, out: Float32Array, min: number[], max: number[]): number {
    const n = x.length - (x.length % INTERLEAVE_WASM_STEP);
    if (n === 0) return 0;
    const block = align16(4 * n);
    const dst = 3 * block;
    const acc = align16(dst + 12 * n);
    const buf = this.ensure(acc + 96);
    const f = new Float32Array(buf);
    f.set(x.subarray(0, n), 0);
    f.set(y.subarray(0, n), block >>> 2);
    f.set(z.subarray(0, n), (2 * block) >>> 2);
    this.x.interleave(0, block, 2 * block, n, dst, acc);
    out.set(f.subarray(dst >>> 2, (dst >>> 2) + 3 * n));
    const a = acc >>> 2;
    for (let axis = 0; axis < 3; axis++) {
      let lo = min[axis]!;
      let hi = max[axis]!;
      for (let l = 0; l < 4; l++) {
        lo = Math.min(lo, f[a + 4 * axis + l]!);
        hi = Math.max(hi, f[a + 12 + 4 * axis + l]!);
      }
      min[axis] = lo;
      max[axis] = hi;
    }
    return n;
  }
}

/** The kernels (instantiated on first call), or null where WebAssembly with SIMD is unavailable. */
export const positionsKernel: () => PositionsKernel | null = lazyKernel(POSITIONS_WASM_BASE64, (x: PositionsExports) => new PositionsKernel(x));
