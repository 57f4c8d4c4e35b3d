/**
 * Level-0 z slabs of the no-upsampling scheme (volume-textures.ts planSlabs / slabParts): a level
 * 0 larger than one texture may be (1024³ u8 = 1 GiB, where SwiftShader loses the context) goes
 * into slabs of whole bricks with one apron plane per inner edge; every brick lands in every slab
 * that holds one of its planes, and every plane of the volume is in the core of exactly one slab.
 */
import { describe, expect, it } from 'vitest';
import { MAX_SLABS, SLAB_BUDGET, planSlabs, slabParts } from '../src/volume/volume-textures.ts';

describe('level-0 slabs', () => {
  it('no slabs while level 0 fits one texture (512³ u8, 256³ u16)', () => {
    expect(planSlabs([512, 512, 512], 64, 1)).toEqual([]);
    expect(planSlabs([256, 256, 256], 64, 2)).toEqual([]);
  });

  it('1024³ u8: no single texture above the budget, cores of whole bricks cover z once', () => {
    for (const S of [32, 64, 128]) {
      const slabs = planSlabs([1024, 1024, 1024], S, 1);
      expect(slabs.length).toBeGreaterThan(1);
      expect(slabs.length).toBeLessThanOrEqual(MAX_SLABS);
      let z = 0;
      for (const s of slabs) {
        expect(1024 * 1024 * s.size).toBeLessThanOrEqual(SLAB_BUDGET);
        expect(s.core0).toBe(z);
        expect(s.core0 % S).toBe(0);
        // One apron plane beyond each inner core edge, none beyond the volume.
        expect(s.start).toBe(Math.max(0, s.core0 - 1));
        expect(s.start + s.size).toBe(Math.min(1024, s.core1 + 1));
        z = s.core1;
      }
      expect(z).toBe(1024);
    }
  });

  it('a brick goes to every slab holding one of its planes, with its own plane range', () => {
    const slabs = planSlabs([48, 40, 36], 32, 1, 48 * 40 * 34);
    expect(slabs).toEqual([{ start: 0, size: 33, core0: 0, core1: 32 }, { start: 31, size: 5, core0: 32, core1: 36 }]);
    // Brick z 0 of level 0: planes 0..31 go to slab 0, plane 31 also to slab 1 (its apron).
    expect(slabParts(slabs, { min: [0, 0, 0], size: [32, 32, 32] })).toEqual([{ slab: 0, z: 0, planes: [0, 32] }, { slab: 1, z: 0, planes: [31, 32] }]);
    // Brick z 1: planes 32..35 to slab 1, plane 32 also to slab 0 (its apron).
    expect(slabParts(slabs, { min: [0, 0, 32], size: [32, 32, 4] })).toEqual([{ slab: 0, z: 32, planes: [0, 1] }, { slab: 1, z: 1, planes: [0, 4] }]);
  });

  it('refuses what no slab layout holds', () => {
    expect(() => planSlabs([4096, 4096, 4096], 64, 1)).toThrow(/budget|slabs/);
  });
});
