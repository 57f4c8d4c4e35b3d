/** The pack layout (paths, meta.json, importance.json) and the synthetic generator. */
import { decodeVolumeHead, decodeBrick } from '@vizstream/codec';
import { describe, expect, it } from 'vitest';
import { brickLayout, buildPyramid, fillSyntheticSlab, measureBricks, packEntries, syntheticVolume, volumeMeta, type VolumeMeta } from '../src/index.ts';

describe('pack layout', () => {
  it('meta.json, importance.json, then one file per brick with the documented paths', () => {
    const v = syntheticVolume({ dims: [70, 40, 33], seed: 2, spacing: [0.5, 0.5, 2] });
    const p = buildPyramid(v);
    const layout = brickLayout(p, 32);
    const variant = { brickSize: 32, encoding: 'thesis' as const, snappy: false };
    const entries = [...packEntries(p, variant, 'abcdef0123456789', measureBricks(p, layout))];
    expect(entries.map((e) => e.path).slice(0, 4)).toEqual(['meta.json', 'importance.json', 'head.bin', 'bricks/0/0_0_0.bin']);
    expect(entries).toHaveLength(3 + layout.brickCount);
    const meta = JSON.parse(entries[0]!.body as string) as VolumeMeta;
    expect(meta).toMatchObject({
      format: 'vizstream-volume',
      name: v.name,
      version: 'abcdef0123456789',
      variant: '32-thesis',
      dims: [70, 40, 33],
      dtype: 'uint8',
      spacing: [0.5, 0.5, 2],
      brickSize: 32,
      edge: 'clipped',
      levelCount: 3,
      brickCount: 15,
      brickUrl: 'bricks/{level}/{x}_{y}_{z}.bin?v=abcdef0123456789',
      encoding: { format: 1, dataType: 'u8', snappy: false, normalization: { bits: 8, range: [0, 255] } },
    });
    expect(meta.levels[2]).toEqual({ level: 2, dims: [18, 10, 9], bricks: [1, 1, 1], voxelSize: [2, 2, 8] });
    expect(meta.overhead).toBeCloseTo((70 * 40 * 33 + 35 * 20 * 17 + 18 * 10 * 9) / (70 * 40 * 33), 12);
    for (const e of entries.slice(3)) {
      const m = decodeBrick(e.body as Uint8Array);
      expect(e.path).toBe(`bricks/${m.level}/${m.brick.join('_')}.bin`);
    }
    // head.bin: meta.json and the coarsest brick, byte for byte.
    const head = decodeVolumeHead(entries[2]!.body as Uint8Array);
    expect(head.metaJson).toBe(entries[0]!.body);
    expect(Array.from(head.brick)).toEqual(Array.from(entries.find((e) => e.path === 'bricks/2/0_0_0.bin')!.body as Uint8Array));
    expect(JSON.stringify(volumeMeta(p, layout, variant, 'x'))).not.toContain('/work');
  });
});

describe('synthetic volumes', () => {
  it('are deterministic, seed-dependent, and identical slab by slab', () => {
    const a = syntheticVolume({ dims: [20, 17, 11], seed: 42 });
    const b = syntheticVolume({ dims: [20, 17, 11], seed: 42 });
    const c = syntheticVolume({ dims: [20, 17, 11], seed: 43 });
    expect(a.data).toEqual(b.data);
    expect(a.data).not.toEqual(c.data);
    const slabbed = new Uint8Array(20 * 17 * 11);
    for (let z = 0; z < 11; z += 4) {
      const z1 = Math.min(11, z + 4);
      const slab = new Uint8Array(20 * 17 * (z1 - z));
      fillSyntheticSlab({ dims: [20, 17, 11], seed: 42 }, z, z1, slab);
      slabbed.set(slab, 20 * 17 * z);
    }
    expect(slabbed).toEqual(a.data);
    expect(a.valueRange[1]).toBeGreaterThan(a.valueRange[0] + 100);
    const f = syntheticVolume({ dims: [8, 8, 8], seed: 1, dtype: 'float32' });
    expect(f.valueRange[0]).toBeGreaterThanOrEqual(0);
    expect(f.valueRange[1]).toBeLessThanOrEqual(1);
    expect(syntheticVolume({ dims: [8, 8, 8], seed: 1, dtype: 'uint16' }).dtype).toBe('uint16');
  });
});
