import { describe, expect, it } from 'vitest';
import { buildGrid, buildGridSlab, gridLayout, GridBuildError, mergeGridSlabs } from '../src/index.ts';
import { randomAtoms } from './helpers.ts';

describe('grid slabs (a build split along z, e.g. over two workers)', () => {
  it('merged slabs equal the single build, cell for cell and reference for reference', () => {
    for (const [n, seed, density, assign] of [[500, 1, 5, 'sphere'], [2000, 2, 5, 'bbox'], [3000, 3, 20, 'sphere'], [50, 4, 1, 'bbox']] as const) {
      const a = randomAtoms(n, seed, [40, 25, 33], 0.8, 2);
      const opts = { density, assign };
      const whole = buildGrid(a.x, a.y, a.z, a.radii, opts);
      const layout = gridLayout(a.x, a.y, a.z, a.radii, opts);
      expect(layout.dims).toEqual(whole.dims);
      const nz = layout.dims[2];
      for (const cuts of [[0, nz], [0, 1, nz], [0, nz >> 1, nz], [0, 2, nz >> 1, nz - 1, nz]]) {
        const bounds = [...new Set(cuts)].filter((k) => k >= 0 && k <= nz).sort((p, q) => p - q);
        const slabs = [];
        for (let i = 0; i + 1 < bounds.length; i++) slabs.push(buildGridSlab(layout, a.x, a.y, a.z, a.radii, bounds[i]!, bounds[i + 1]!));
        const merged = mergeGridSlabs(layout, slabs);
        expect(merged.dims).toEqual(whole.dims);
        expect(merged.origin).toEqual(whole.origin);
        expect(merged.cellSize).toEqual(whole.cellSize);
        expect(Array.from(merged.cells)).toEqual(Array.from(whole.cells));
        expect(Array.from(merged.atomIndices)).toEqual(Array.from(whole.atomIndices));
        expect(merged.stats.nonEmpty).toBe(whole.stats.nonEmpty);
        expect(merged.stats.maxPerCell).toBe(whole.stats.maxPerCell);
        expect(merged.stats.references).toBe(whole.stats.references);
      }
    }
  });

  it('the layout is plain data (survives a structured clone to another worker)', () => {
    const a = randomAtoms(300, 5);
    const layout = gridLayout(a.x, a.y, a.z, a.radii, { assign: 'sphere' });
    const copy = structuredClone(layout);
    expect(copy).toEqual(layout);
    const whole = buildGrid(a.x, a.y, a.z, a.radii, { assign: 'sphere' });
    const merged = mergeGridSlabs(copy, [buildGridSlab(copy, a.x, a.y, a.z, a.radii, 0, copy.dims[2])]);
    expect(Array.from(merged.cells)).toEqual(Array.from(whole.cells));
  });

  it('rejects slabs outside the grid, gaps, overlaps and short covers', () => {
    const a = randomAtoms(400, 6);
    const layout = gridLayout(a.x, a.y, a.z, a.radii);
    const nz = layout.dims[2];
    const slab = (k0: number, k1: number) => buildGridSlab(layout, a.x, a.y, a.z, a.radii, k0, k1);
    expect(() => slab(-1, 2)).toThrow(GridBuildError);
    expect(() => slab(2, 2)).toThrow(GridBuildError);
    expect(() => slab(0, nz + 1)).toThrow(GridBuildError);
    expect(() => slab(0.5, 2)).toThrow(GridBuildError);
    expect(() => buildGridSlab(layout, a.x, a.y.subarray(1), a.z, a.radii, 0, nz)).toThrow(/lengths differ/);
    expect(() => mergeGridSlabs(layout, [slab(0, 2), slab(3, nz)])).toThrow(/does not continue at z cell 2/);
    expect(() => mergeGridSlabs(layout, [slab(0, 3), slab(2, nz)])).toThrow(/does not continue/);
    expect(() => mergeGridSlabs(layout, [slab(0, nz - 1)])).toThrow(/end at z cell/);
    expect(() => mergeGridSlabs(layout, [])).toThrow(/end at z cell 0/);
  });
});
