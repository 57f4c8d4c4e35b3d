/** Importance measures and the order of the list (coarsest brick first, then by the measure). */
import { describe, expect, it } from 'vitest';
import { brickLayout, brickMeasures, buildPyramid, importanceDoc, makeVolume, measureBricks, sortByImportance, syntheticVolume, type Vec3 } from '../src/index.ts';

describe('importance', () => {
  it('entropy, variance and gradient on known bricks', () => {
    const flat = brickMeasures(new Uint8Array(64).fill(9), [4, 4, 4], 0, 255);
    expect(flat).toEqual({ entropy: 0, variance: 0, gradient: 0 });
    const all = brickMeasures(Uint8Array.from({ length: 256 }, (_, i) => i), [16, 16, 1], 0, 255);
    expect(all.entropy).toBeCloseTo(8, 10);
    const half = brickMeasures(Uint8Array.from({ length: 8 }, (_, i) => (i % 2 ? 255 : 0)), [2, 2, 2], 0, 255);
    expect(half.entropy).toBeCloseTo(1, 10);
    expect(half.variance).toBeCloseTo(0.25, 10);
    // Alternating along x only: 4 x-pairs with Δt = 1, 8 y/z pairs with Δt = 0 → 3 · 4 / 12 = 1
    expect(half.gradient).toBeCloseTo(1, 10);
    const ramp = brickMeasures(Float32Array.from([0, 1, 2, 3]), [4, 1, 1], 0, 3);
    expect(ramp.variance).toBeCloseTo((1 / 9) * 1.25, 6);
  });

  it('the coarsest brick comes first, then descending by the measure', () => {
    const v = syntheticVolume({ dims: [70, 40, 33], seed: 9 });
    const p = buildPyramid(v);
    const layout = brickLayout(p, 32);
    const m = measureBricks(p, layout);
    expect(m).toHaveLength(layout.brickCount);
    for (const measure of ['entropy', 'variance', 'gradient'] as const) {
      const s = sortByImportance(layout, m, measure);
      expect(s[0]!.level).toBe(layout.levels.length - 1);
      expect(s[0]!.brick).toEqual([0, 0, 0]);
      for (let i = 2; i < s.length; i++) expect(s[i - 1]![measure]).toBeGreaterThanOrEqual(s[i]![measure]);
      expect(new Set(s.map((b) => `${b.level}/${b.brick}`)).size).toBe(layout.brickCount);
    }
  });

  it('the coarsest brick is first even when it has the lowest entropy', () => {
    // Left half noise, right half constant: the single coarsest brick has low entropy after averaging.
    const dims: Vec3 = [16, 8, 8];
    const data = new Uint8Array(16 * 8 * 8).map((_, i) => (i % 16 < 8 ? (i * 97) % 256 : 0));
    const p = buildPyramid(makeVolume({ name: 'h', format: 'test', dims, dtype: 'uint8', spacing: [1, 1, 1], origin: [0, 0, 0], data }));
    const layout = brickLayout(p, 8);
    const m = measureBricks(p, layout);
    const top = m.find((b) => b.level === layout.levels.length - 1)!;
    expect(Math.max(...m.map((b) => b.entropy))).toBeGreaterThan(top.entropy);
    const doc = importanceDoc(layout, m, 'v1');
    expect(doc.bricks[0]!.slice(0, 4)).toEqual([layout.levels.length - 1, 0, 0, 0]);
    expect(doc.bricks[1]!.slice(0, 4)).toEqual([0, 0, 0, 0]);
    expect(doc.columns).toEqual(['level', 'x', 'y', 'z', 'entropy', 'variance', 'gradient']);
    // the constant right half at level 0 is least important
    expect(doc.bricks.slice(-1)[0]![4]).toBe(0);
  });
});
