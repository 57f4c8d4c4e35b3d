/**
 * The WebAssembly position kernels (src/positions-wasm.ts, wasm/positions.wat). Quantization against the
 * definition of a level, Math.round((v - min) · scale) clamped to 0..65535 with NaN -> 0: bit for
 * bit on random coordinates, on values at and beyond the clamps, on NaN and ±Infinity, on exact
 * ties (k + 0.5, rounded up) and on t = 0.49999999999999994, where floor(t + 0.5) alone is wrong.
 * quantizeInterleaved gives the same levels through the kernel (large Float32Array) as through its
 * reference path (a plain array), every tail length included. Interleaving: the same floats and
 * bounds as a plain loop, NaN skipped in the bounds, all-NaN and empty axes 0..0, every tail length
 * through interleaveAxes. And the committed kernels are what scripts/gen-wasm.ts compiles.
 */
import { describe, expect, it } from 'vitest';
import { interleaveAxes, quantizeInterleaved } from '../src/index.ts';
import { INTERLEAVE_WASM_STEP, QUANTIZE_WASM_STEP, positionsKernel } from '../src/positions-wasm.ts';
import { fs, packageDir } from './helpers.ts';

function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/** The level of one coordinate by definition. */
function level(v: number, m: number, s: number): number {
  const t = (v - m) * s;
  if (!(t > 0)) return 0;
  if (t >= 65535) return 65535;
  return Math.round(t);
}

function reference(xyz: Float32Array, m: number[], s: number[]): number[] {
  return Array.from(xyz, (v, j) => level(v, m[j % 3]!, s[j % 3]!));
}

const kernel = positionsKernel();

describe.skipIf(!kernel)('u16 quantization: WebAssembly kernel = definition', () => {
  const run = (xyz: Float32Array, m: number[], s: number[]): number[] => {
    const q = new Uint16Array(xyz.length).fill(12345);
    const done = kernel!.quantize(xyz, m[0]!, m[1]!, m[2]!, s[0]!, s[1]!, s[2]!, q);
    expect(done).toBe(xyz.length - (xyz.length % QUANTIZE_WASM_STEP));
    // floats past the kernel's share are untouched (the caller does them)
    for (let j = done; j < xyz.length; j++) expect(q[j]).toBe(12345);
    return Array.from(q.subarray(0, done));
  };

  it('random coordinates with per-axis min and scale, inside and outside the box', () => {
    const r = rng(7);
    const xyz = Float32Array.from({ length: 3 * 20_000 + 6 }, () => (r() - 0.1) * 300);
    const m = [-12.25, 3.5, 40.125];
    const s = [65535 / 250, 65535 / 180.5, 65535 / 210];
    const ref = reference(xyz, m, s);
    expect(run(xyz, m, s)).toEqual(ref.slice(0, xyz.length - (xyz.length % 12)));
    // the data reach both clamps
    expect(ref).toContain(0);
    expect(ref).toContain(65535);
  });

  it('NaN, ±Infinity, -0, the clamps and huge values', () => {
    const vals = [NaN, Infinity, -Infinity, -0, 0, -1e-30, 1e30, -1e30, 65534.5, 65534.49, 65535, 65535.1, 2 ** 31, 2 ** 32 + 7, -(2 ** 31) - 5, 3.5, 2.5, 0.5, 1.5, 100.25, 7, 8, 9, 10];
    const xyz = Float32Array.from(vals);
    expect(run(xyz, [0, 0, 0], [1, 1, 1])).toEqual(reference(xyz, [0, 0, 0], [1, 1, 1]));
  });

  it('ties round up, and t = 0.49999999999999994 rounds to 0', () => {
    const xyz = new Float32Array(24).fill(1);
    const below = 0.49999999999999994; // the largest double below 0.5: floor(t + 0.5) is 1 in float64
    expect(Math.floor(below + 0.5)).toBe(1);
    const q = run(xyz, [0, 0, 0], [below, below, below]);
    expect(q).toEqual(new Array(24).fill(0));
    const ties = Float32Array.from({ length: 24 }, (_, j) => j + 0.5);
    expect(run(ties, [0, 0, 0], [1, 1, 1])).toEqual(Array.from(ties, (v) => v + 0.5));
  });

  it('a degenerate axis (scale 0) quantizes to 0', () => {
    const xyz = Float32Array.from({ length: 36 }, (_, j) => j * 1.5);
    const q = run(xyz, [0, 0, 0], [10, 0, 10]);
    for (let j = 1; j < 36; j += 3) expect(q[j]).toBe(0);
  });
});

describe('quantizeInterleaved: the kernel path = the reference path', () => {
  it('large Float32Array frames, every tail length', () => {
    const r = rng(11);
    const lo = [10.5, -20, 3];
    const hi = [250, 80.75, 190];
    for (const atoms of [4096, 4097, 4098, 4099, 5000]) {
      const xyz = Float32Array.from({ length: 3 * atoms }, (_, j) => (j === 7 ? NaN : lo[j % 3]! - 5 + r() * (hi[j % 3]! - lo[j % 3]! + 10)));
      const viaKernel = quantizeInterleaved(xyz, lo, hi);
      const viaArray = quantizeInterleaved(Array.from(xyz), lo, hi);
      expect(Array.from(viaKernel)).toEqual(Array.from(viaArray));
    }
  });
});

/** Interleaved floats and NaN-skipping bounds by a plain loop (0..0 for an axis with no number). */
function interleaveByLoop(x: Float32Array, y: Float32Array, z: Float32Array): { positions: number[]; min: number[]; max: number[] } {
  const positions: number[] = [];
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let j = 0; j < x.length; j++) {
    const v = [x[j]!, y[j]!, z[j]!];
    positions.push(...v);
    v.forEach((c, a) => {
      if (c < lo[a]!) lo[a] = c;
      if (c > hi[a]!) hi[a] = c;
    });
  }
  const ok = (a: number): boolean => lo[a]! <= hi[a]!;
  return { positions, min: [0, 1, 2].map((a) => (ok(a) ? lo[a]! : 0)), max: [0, 1, 2].map((a) => (ok(a) ? hi[a]! : 0)) };
}

describe.skipIf(!kernel)('interleave: WebAssembly kernel = plain loop', () => {
  it('the kernel leaves the last atoms to the caller and reduces its bounds', () => {
    const r = rng(3);
    const n = 4 * 1000 + 3;
    const [x, y, z] = [0, 1, 2].map(() => Float32Array.from({ length: n }, () => (r() - 0.5) * 500));
    const out = new Float32Array(3 * n).fill(-7);
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    const done = kernel!.interleave(x!, y!, z!, out, min, max);
    expect(done).toBe(n - (n % INTERLEAVE_WASM_STEP));
    const ref = interleaveByLoop(x!.subarray(0, done), y!.subarray(0, done), z!.subarray(0, done));
    expect(Array.from(out.subarray(0, 3 * done))).toEqual(ref.positions);
    expect(Array.from(out.subarray(3 * done))).toEqual(new Array(9).fill(-7));
    expect(min).toEqual(ref.min);
    expect(max).toEqual(ref.max);
  });

  it('interleaveAxes: every tail length, NaN and ±Infinity, the extremes anywhere', () => {
    const r = rng(5);
    for (const n of [4096, 4097, 4098, 4099, 6001]) {
      const [x, y, z] = [0, 1, 2].map(() => Float32Array.from({ length: n }, () => 20 + r() * 100));
      x![17] = NaN;
      y![n - 1] = -1e6; // the minimum in the JavaScript tail (or the last kernel step)
      z![2] = Infinity;
      x![n - 2] = NaN;
      const got = interleaveAxes(x!, y!, z!);
      const ref = interleaveByLoop(x!, y!, z!);
      expect(Array.from(got.positions)).toEqual(ref.positions);
      expect(got.min).toEqual(ref.min);
      expect(got.max).toEqual(ref.max);
    }
  });

  it('an axis of NaN only, and no atoms at all, give 0..0', () => {
    const n = 5000;
    const x = new Float32Array(n).fill(NaN);
    const y = Float32Array.from({ length: n }, (_, j) => j - 10);
    const z = Float32Array.from({ length: n }, (_, j) => 1 - j);
    const got = interleaveAxes(x, y, z);
    expect(got.min).toEqual([0, -10, 2 - n]);
    expect(got.max).toEqual([0, n - 11, 1]);
    const empty = interleaveAxes(new Float32Array(0), new Float32Array(0), new Float32Array(0));
    expect(empty).toEqual({ positions: new Float32Array(0), min: [0, 0, 0], max: [0, 0, 0] });
    expect(() => interleaveAxes(new Float32Array(2), new Float32Array(3), new Float32Array(2))).toThrow(/lengths differ/);
  });
});

describe('generated position kernels', () => {
  it('src/positions-wasm-bytes.ts is what scripts/gen-wasm.ts writes', async () => {
    const { generateWasmModule, WASM_MODULES } = await import('../scripts/gen-wasm.ts');
    const { decodeUtf8 } = await import('../src/bytes.ts');
    expect(decodeUtf8(fs.readFileSync(packageDir + '/src/positions-wasm-bytes.ts'))).toBe(await generateWasmModule(WASM_MODULES.positions));
  });
});
