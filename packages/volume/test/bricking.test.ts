/** Brick layout: coverage (each voxel of each level in exactly one brick), regions, clipping, levels. */
import { describe, expect, it } from 'vitest';
import { allBricks, brickLayout, brickOrdinal, brickRegion, buildPyramid, extractBrick, isBrickSize, syntheticVolume, type Vec3 } from '../src/index.ts';

describe('bricks', () => {
  const cases: [Vec3, number][] = [
    [[13, 9, 6], 4],
    [[5, 3, 7], 4],
    [[70, 40, 33], 32],
    [[64, 64, 64], 32],
    [[100, 69, 59], 64],
  ];

  it('every voxel of every level is in exactly one brick, with the right value', () => {
    for (const [dims, S] of cases) {
      const p = buildPyramid(syntheticVolume({ dims, seed: 5, dtype: 'uint16' }));
      const layout = brickLayout(p, S);
      const hits = layout.levels.map((l) => new Uint8Array(l.dims[0] * l.dims[1] * l.dims[2]));
      let count = 0;
      let wrong = 0;
      for (const r of allBricks(layout)) {
        expect(brickOrdinal(layout, r)).toBe(count++);
        const lv = p.levels[r.level]!;
        const data = extractBrick(p, r);
        expect(data.length).toBe(r.size[0] * r.size[1] * r.size[2]);
        let i = 0;
        for (let z = 0; z < r.size[2]; z++)
          for (let y = 0; y < r.size[1]; y++)
            for (let x = 0; x < r.size[0]; x++) {
              const g = r.min[0] + x + lv.dims[0] * (r.min[1] + y + lv.dims[1] * (r.min[2] + z));
              hits[r.level]![g]!++;
              if (data[i++] !== lv.data[g]) wrong++;
            }
      }
      expect(wrong).toBe(0);
      expect(count).toBe(layout.brickCount);
      for (const h of hits) expect(h.every((c) => c === 1)).toBe(true);
    }
  });

  it('levels stop at the first that fits one brick; edge bricks are clipped', () => {
    const p = buildPyramid(syntheticVolume({ dims: [70, 40, 33], seed: 1 }));
    const l32 = brickLayout(p, 32);
    expect(l32.levels.map((l) => l.dims)).toEqual([[70, 40, 33], [35, 20, 17], [18, 10, 9]]);
    expect(l32.levels.map((l) => l.bricks)).toEqual([[3, 2, 2], [2, 1, 1], [1, 1, 1]]);
    expect(l32.brickCount).toBe(12 + 2 + 1);
    expect(brickRegion(l32, 0, [2, 1, 1])).toEqual({ level: 0, brick: [2, 1, 1], min: [64, 32, 32], size: [6, 8, 1] });
    expect(brickRegion(l32, 2, [0, 0, 0])!.size).toEqual([18, 10, 9]);
    expect(brickLayout(p, 128).levels).toHaveLength(1);
    const one = buildPyramid(syntheticVolume({ dims: [1, 1, 1], seed: 1 }));
    expect(brickLayout(one, 32).brickCount).toBe(1);
  });

  it('out-of-range regions are null; only powers of two in [4, 512] are brick sizes', () => {
    const p = buildPyramid(syntheticVolume({ dims: [70, 40, 33], seed: 1 }));
    const l = brickLayout(p, 32);
    expect(brickRegion(l, 0, [3, 0, 0])).toBeNull();
    expect(brickRegion(l, 3, [0, 0, 0])).toBeNull();
    expect(brickRegion(l, -1, [0, 0, 0])).toBeNull();
    expect(brickRegion(l, 0, [0.5, 0, 0])).toBeNull();
    expect([2, 4, 32, 48, 64, 128, 256, 512, 1024].map(isBrickSize)).toEqual([false, true, true, false, true, true, true, true, false]);
    expect(() => brickLayout(p, 48)).toThrow(/power of two/);
  });
});
