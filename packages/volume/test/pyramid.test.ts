/** Pyramid exactness against brute force, level count, and the memory overhead bound. */
import { describe, expect, it } from 'vitest';
import { brickLayout, buildPyramid, downsample, makeVolume, syntheticVolume, type Vec3, type VolumeData } from '../src/index.ts';

function bruteHalf(src: ArrayLike<number>, dims: Vec3, round: boolean): { data: number[]; dims: Vec3 } {
  const out: Vec3 = [Math.ceil(dims[0] / 2), Math.ceil(dims[1] / 2), Math.ceil(dims[2] / 2)];
  const data: number[] = [];
  for (let Z = 0; Z < out[2]; Z++)
    for (let Y = 0; Y < out[1]; Y++)
      for (let X = 0; X < out[0]; X++) {
        let sum = 0;
        let n = 0;
        for (let dz = 0; dz < 2; dz++)
          for (let dy = 0; dy < 2; dy++)
            for (let dx = 0; dx < 2; dx++) {
              const x = 2 * X + dx;
              const y = 2 * Y + dy;
              const z = 2 * Z + dz;
              if (x >= dims[0] || y >= dims[1] || z >= dims[2]) continue;
              sum += src[x + dims[0] * (y + dims[1] * z)]!;
              n++;
            }
        data.push(round ? Math.floor(sum / n + 0.5) : Math.fround(sum / n));
      }
  return { data, dims: out };
}

function volumeOf(data: VolumeData, dims: Vec3) {
  return makeVolume({ name: 't', format: 'test', dims, dtype: data instanceof Float32Array ? 'float32' : data instanceof Uint8Array ? 'uint8' : 'int16', spacing: [1, 1, 1], origin: [0, 0, 0], data });
}

describe('pyramid', () => {
  const shapes: Vec3[] = [
    [5, 3, 7],
    [1, 1, 9],
    [8, 8, 8],
    [6, 1, 3],
    [2, 7, 1],
  ];

  it('each level is the brute-force 2×2×2 mean of the one below (odd sizes: partial cells)', () => {
    for (const dims of shapes) {
      const n = dims[0] * dims[1] * dims[2];
      const f32 = new Float32Array(n).map((_, i) => Math.sin(i * 1.7) * 10 + i * 0.01);
      const u8 = new Uint8Array(n).map((_, i) => (i * 37) % 256);
      const i16 = new Int16Array(n).map((_, i) => ((i * 7919) % 2001) - 1000);
      for (const data of [f32, u8, i16]) {
        const p = buildPyramid(volumeOf(data, dims));
        expect(p.levels[p.levels.length - 1]!.dims).toEqual([1, 1, 1]);
        for (let l = 1; l < p.levels.length; l++) {
          const below = p.levels[l - 1]!;
          const want = bruteHalf(below.data, below.dims, !(data instanceof Float32Array));
          expect(p.levels[l]!.dims).toEqual(want.dims);
          expect(Array.from(p.levels[l]!.data)).toEqual(want.data);
          expect(p.levels[l]!.data.constructor).toBe(data.constructor);
        }
      }
    }
  });

  it('5×3×7 by hand: level 1 is 3×2×4, the corner cell averages 2 voxels', () => {
    const dims: Vec3 = [5, 3, 7];
    const data = new Float32Array(105).map((_, i) => i);
    const { data: d1, dims: e1 } = downsample(data, dims);
    expect(e1).toEqual([3, 2, 4]);
    // Cell (2,1,3): x ∈ {4}, y ∈ {2}, z ∈ {6} → a single voxel
    expect(d1[2 + 3 * (1 + 2 * 3)]).toBe(4 + 5 * (2 + 3 * 6));
    // Cell (2,0,0): x ∈ {4}, y ∈ {0,1}, z ∈ {0,1} → 4 voxels
    expect(d1[2]).toBe((4 + 9 + 19 + 24) / 4);
    // Cell (0,0,0): full 2×2×2
    expect(d1[0]).toBe((0 + 1 + 5 + 6 + 15 + 16 + 20 + 21) / 8);
  });

  it('constant volumes stay constant at every level (nothing invented at the edges)', () => {
    const p = buildPyramid(volumeOf(new Uint8Array(5 * 3 * 7).fill(77), [5, 3, 7]));
    for (const l of p.levels) expect(new Set(l.data)).toEqual(new Set([77]));
  });

  it('overhead: levels above 0 add at most 1/7 for powers of two, and the ceil bound otherwise', () => {
    for (const dims of [[64, 64, 64], [128, 64, 32], [100, 69, 59], [256, 256, 133], [33, 17, 5]] as Vec3[]) {
      const p = buildPyramid(volumeOf(new Uint8Array(dims[0] * dims[1] * dims[2]), dims));
      for (const S of [4, 32, 64]) {
        const layout = brickLayout(p, S);
        let total = 0;
        let bound = 0;
        layout.levels.forEach((l) => {
          total += l.dims[0] * l.dims[1] * l.dims[2];
          // ceil(n / 2^l) ≤ (n + 2^l − 1) / 2^l: the "+ padding" of odd sizes
          const k = 2 ** l.level;
          bound += ((dims[0] + k - 1) / k) * ((dims[1] + k - 1) / k) * ((dims[2] + k - 1) / k);
        });
        const n0 = dims[0] * dims[1] * dims[2];
        expect(total).toBeLessThanOrEqual(bound + 1e-9);
        const pow2 = dims.every((d) => (d & (d - 1)) === 0);
        if (pow2) expect(total / n0).toBeLessThanOrEqual(1 + 1 / 7);
        // Large volumes: the rounding excess is small.
        if (n0 > 100_000) expect(total / n0).toBeLessThan(1 + 1 / 7 + 0.02);
      }
    }
  });

  it('synthetic 64³: mean is preserved through the levels for powers of two', () => {
    const v = syntheticVolume({ dims: [64, 64, 64], seed: 3, dtype: 'float32' });
    const p = buildPyramid(v);
    const mean = (d: ArrayLike<number>) => Array.from(d).reduce((a, b) => a + b, 0) / d.length;
    const m0 = mean(p.levels[0]!.data);
    for (const l of p.levels) expect(mean(l.data)).toBeCloseTo(m0, 5);
  });
});
