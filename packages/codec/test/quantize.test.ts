import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { boundingBox, dequantizePositions, quantizationError, quantizationStep, quantizeInterleaved, quantizePositions } from '../src/index.ts';
import { hasSharedData, loadAdk, readPdbCoordinates, readText, sharedData } from './helpers.ts';

const f32 = (v: number) => Math.fround(v);
/** step/2 plus float32 rounding of the output and a little slack for the f64 arithmetic */
function bound(step: number, v: number): number {
  return step / 2 + Math.abs(v) * 2 ** -24 + 1e-12 * (1 + Math.abs(v));
}

describe('quantizationStep', () => {
  it('is extent / 65535 per axis, 0 for a degenerate axis', () => {
    expect(quantizationStep([0, -1, 5], [65535, 1, 5])).toEqual([1, 2 / 65535, 0]);
    expect(quantizationError([0, 0, 0], [131070, 0, 1])).toEqual([1, 0, 0.5 / 65535]);
    expect(quantizationStep([1, 1, 1], [0, NaN, Infinity])).toEqual([0, 0, 0]);
  });
});

describe('quantizePositions', () => {
  it('maps the box corners to 0 and 65535 and interleaves xyz', () => {
    const q = quantizePositions([0, 10], [-5, 5], [2, 2], [0, -5, 2], [10, 5, 2]);
    expect(Array.from(q)).toEqual([0, 0, 0, 65535, 65535, 0]);
  });
  it('clamps outside values and maps NaN to the box minimum', () => {
    const q = quantizePositions([-1, 11, NaN], [0, 0, 0], [0, 0, 0], [0, 0, 0], [10, 1, 1]);
    expect(Array.from(q)).toEqual([0, 0, 0, 65535, 0, 0, 0, 0, 0]);
  });
  it('degenerate axis decodes to min exactly', () => {
    const q = quantizePositions([3, 3], [1, 2], [7, 7], [3, 1, 7], [3, 2, 7]);
    const d = dequantizePositions(q, [3, 1, 7], [3, 2, 7]);
    expect(Array.from(d)).toEqual([3, 1, 7, 3, 2, 7]);
  });
  it('rejects mismatched lengths and short outputs', () => {
    expect(() => quantizePositions([1], [1, 2], [1], [0, 0, 0], [1, 1, 1])).toThrow(RangeError);
    expect(() => quantizePositions([1], [1], [1], [0, 0, 0], [1, 1, 1], new Uint16Array(2))).toThrow(RangeError);
  });

  it('property: |v - dequantize(quantize(v))| <= step/2 for values in the box', () => {
    const coord = fc.double({ min: -1e4, max: 1e4, noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(fc.array(fc.tuple(coord, coord, coord), { minLength: 1, maxLength: 200 }), (pts) => {
        const x = new Float32Array(pts.map((p) => p[0]));
        const y = new Float32Array(pts.map((p) => p[1]));
        const z = new Float32Array(pts.map((p) => p[2]));
        const { min, max } = boundingBox(x, y, z);
        const step = quantizationStep(min, max);
        const q = quantizePositions(x, y, z, min, max);
        const d = dequantizePositions(q, min, max);
        const inter = quantizeInterleaved(Float32Array.from(pts.flat().map(f32)), min, max);
        expect(inter).toEqual(q);
        for (let i = 0; i < x.length; i++) {
          const axes = [x[i]!, y[i]!, z[i]!];
          for (let a = 0; a < 3; a++) {
            const err = Math.abs(d[3 * i + a]! - axes[a]!);
            if (err > bound(step[a]!, axes[a]!)) return false;
          }
        }
        return true;
      }),
      { numRuns: 300 },
    );
  });

  it.skipIf(!hasSharedData)('real data: every adk frame and a PDB structure stay within step/2', () => {
    const { frames } = loadAdk();
    let worst = 0;
    let violations = 0;
    for (const f of frames) {
      const x = f.filter((_, i) => i % 3 === 0);
      const y = f.filter((_, i) => i % 3 === 1);
      const z = f.filter((_, i) => i % 3 === 2);
      const { min, max } = boundingBox(x, y, z);
      const step = quantizationStep(min, max);
      const d = dequantizePositions(quantizePositions(x, y, z, min, max), min, max);
      for (let j = 0; j < f.length; j++) {
        const err = Math.abs(d[j]! - f[j]!);
        if (err > bound(step[j % 3]!, f[j]!)) violations++;
        worst = Math.max(worst, err / step[j % 3]!);
      }
    }
    expect(violations).toBe(0);
    expect(worst).toBeGreaterThan(0.4); // the bound is tight, not vacuous
    const pdb = readPdbCoordinates(readText(sharedData + '/structures/3sn6.pdb'));
    expect(pdb.x.length).toBe(10274);
    const { min, max } = boundingBox(pdb.x, pdb.y, pdb.z);
    const d = dequantizePositions(quantizePositions(pdb.x, pdb.y, pdb.z, min, max), min, max);
    const step = quantizationStep(min, max);
    let bad = 0;
    for (let i = 0; i < pdb.x.length; i++) if (Math.abs(d[3 * i]! - pdb.x[i]!) > bound(step[0], pdb.x[i]!)) bad++;
    expect(bad).toBe(0);
  });
});


describe('quantizeInterleaved on Float32Array (the fast loop) against a plain array (the generic loop)', () => {
  it('gives the same levels for in-box, edge, outside, NaN, infinite and degenerate-axis values', () => {
    const edge = [0, 10, 5, 1e-9, 10 - 1e-6, -1e-30, -3, 13, NaN, Infinity, -Infinity, 10 * (0.5 / 65535), 10 * (1.5 / 65535)];
    const xyz = new Float32Array(3 * 400);
    for (let i = 0; i < xyz.length; i++) xyz[i] = i < 3 * edge.length ? edge[Math.floor(i / 3)]! : Math.sin(i * 12.9898) * 8 + 5;
    for (const [min, max] of [[[0, 0, 0], [10, 10, 10]], [[-2, 3, 5], [11, 3, 6]], [[1, 1, 1], [0, NaN, Infinity]]] as const) {
      const fast = quantizeInterleaved(xyz, min, max);
      const generic = quantizeInterleaved(Array.from(xyz), min, max);
      expect(Array.from(fast)).toEqual(Array.from(generic));
    }
  });
  it('property: identical for random frames and boxes', () => {
    fc.assert(
      fc.property(fc.float32Array({ minLength: 0, maxLength: 60 }).map((a) => a.subarray(0, a.length - (a.length % 3))), fc.tuple(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: 0, max: 200, noNaN: true })), (xyz, [lo, ext]) => {
        const min = [lo, lo - 1, lo + 1];
        const max = [lo + ext, lo - 1 + ext / 2, lo + 1 + ext * 2];
        expect(Array.from(quantizeInterleaved(xyz, min, max))).toEqual(Array.from(quantizeInterleaved(Array.from(xyz), min, max)));
      }),
    );
  });
});

describe('quantizeInterleaved rounding', () => {
  it('rounds exactly like Math.round next to every half level, including t = 0.5 - 2^-54', () => {
    // box [0, 65535]: t = x exactly, so the float32 input is the level to round
    const vals: number[] = [0.49999997, 0.5, 0.50000006, 1.4999999, 1.5, 2.5, 65534.5, 65534.496, 65534.504, 65535, 65536];
    const xyz = new Float32Array(vals.flatMap((v) => [v, v, v]));
    const got = Array.from(quantizeInterleaved(xyz, [0, 0, 0], [65535, 65535, 65535]));
    expect(got).toEqual(Array.from(xyz, (v) => Math.min(65535, Math.round(v))));
    // t just below one half in float64 (not a float32 value), where trunc(t + 0.5) alone gives 1:
    // made through the box's scale (65535 / extent = t exactly, checked)
    const t = 0.5 - 2 ** -54;
    const e = 65535 / t;
    expect(65535 / e).toBe(t);
    expect((t + 0.5) | 0).toBe(1);
    expect(Array.from(quantizeInterleaved(new Float32Array([1, 1, 1]), [0, 0, 0], [e, e, e]))).toEqual([0, 0, 0]);
  });
});

describe('quantizePositions on large Float32Arrays (WebAssembly interleave + quantize)', () => {
  it('gives the JavaScript levels bit for bit, out-of-box values, NaN and ±Infinity included', () => {
    let s = 12345;
    const rnd = () => ((s = (s * 1103515245 + 12345) >>> 0) / 4294967296);
    for (const n of [4096, 5003, 20000]) {
      const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n);
      for (let i = 0; i < n; i++) { x[i] = rnd() * 120 - 10; y[i] = rnd() * 80 - 40; z[i] = rnd() * 60 + 5; }
      x[7] = NaN; y[100] = Infinity; z[2000] = -Infinity; x[n - 1] = -1e9; y[n - 2] = 1e9;
      const lo = [0, -30, 10], hi = [100, 30, 60];
      const fast = quantizePositions(x, y, z, lo, hi);
      const js = quantizePositions(Array.from(x), Array.from(y), Array.from(z), lo, hi);
      expect(Array.from(fast)).toEqual(Array.from(js));
      const into = new Uint16Array(3 * n + 5);
      expect(quantizePositions(x, y, z, lo, hi, into)).toBe(into);
      expect(Array.from(into.subarray(0, 3 * n))).toEqual(Array.from(js));
    }
  });
});
