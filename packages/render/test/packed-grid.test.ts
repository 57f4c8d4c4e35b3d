import { describe, expect, it } from 'vitest';
import { buildGridSlab, gridLayout } from '@vizstream/grid';
import { packSpheres, dequantizeAtoms } from '../src/grid-textures.ts';
import { octantDistanceCodes } from '../src/empty-space-wasm.ts';
import { assemblePrepacked, packCells, packSlab, PAIR_BASE_ALIGN, pairBases, placedPairs, prepackedPairSpan, sphereWords, validatePrepacked, type PrepackedGrid } from '../src/packed-grid.ts';
import type { GridData, SceneData } from '../src/scene-renderer.ts';
import { gridArrays } from '../src/grid-arrays.ts';
import { randomScene } from './random-scene.ts';

function scene(n: number, seed: number): SceneData {
  return randomScene(n, seed, [-30, 3, 100], [34, 60, 170]);
}

/** The scene's grid built in z-slabs split at `splits`, each slab packed, then assembled. */
function slabbed(sc: SceneData, density: number, splits: number[]) {
  const a = dequantizeAtoms(sc);
  const n = sc.atomCount;
  const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n);
  for (let i = 0; i < n; i++) [x[i], y[i], z[i]] = [a[4 * i]!, a[4 * i + 1]!, a[4 * i + 2]!];
  const layout = gridLayout(x, y, z, sc.radii, { density });
  const [nx, ny, nz] = layout.dims;
  const bounds = [0, ...splits.filter((k) => k > 0 && k < nz), nz];
  const words = sphereWords(sc.positions, sc.radii);
  const slabs = bounds.slice(1).map((k1, i) => buildGridSlab(layout, x, y, z, sc.radii, bounds[i]!, k1));
  const whole = buildGridSlab(layout, x, y, z, sc.radii, 0, nz);
  const grid = { dims: layout.dims, origin: layout.origin, cellSize: layout.cellSize, cells: whole.cells, atomIndices: whole.atomIndices };
  const codes = octantDistanceCodes(layout.dims, whole.cells);
  const packed = slabs.map((s) => packSlab(s, nx * ny, words.words));
  const parts = placedPairs(packed); // before assembly, as the load worker sends them ahead
  return { grid, codes, parts, pre: assemblePrepacked(layout.dims, packed, codes, words.radiusScale, true) };
}

describe('sphere pairs placed ahead of the cells', () => {
  it('placedPairs puts every slab where assemblePrepacked puts it, sharing its arrays', () => {
    const sc = scene(900, 11);
    const { parts, pre } = slabbed(sc, 5, [2, 7]);
    expect(parts.length).toBe(pre.slabs.length);
    pre.slabs.forEach((s, i) => {
      expect(parts[i]!.pairBase).toBe(s.pairBase);
      expect(parts[i]!.pairs).toBe(s.pairs);
      expect(parts[i]!.spheres).toBe(s.spheres);
      expect(parts[i]!.atomList).toBe(s.atomList);
    });
  });

  it('pairBases: each base the previous one plus its pairs, rounded up to PAIR_BASE_ALIGN', () => {
    expect(pairBases([])).toEqual([]);
    expect(pairBases([{ pairs: 0 }, { pairs: 5 }, { pairs: PAIR_BASE_ALIGN }, { pairs: 1 }])).toEqual([0, 0, PAIR_BASE_ALIGN, 2 * PAIR_BASE_ALIGN]);
    expect(pairBases([{ pairs: PAIR_BASE_ALIGN + 1 }, { pairs: 3 }])).toEqual([0, 2 * PAIR_BASE_ALIGN]);
  });
});

describe('packed grid built slab by slab', () => {
  for (const [density, splits] of [[0.5, [3]], [5, [2, 7]], [5, [1]]] as const) {
    it(`density ${density}, slabs split at ${splits.join(', ')}: every cell's spheres as packSpheres packs them, empty cells with the octant codes`, () => {
      const sc = scene(900, 7 + density);
      const { grid, codes, pre } = slabbed(sc, density, [...splits]);
      validatePrepacked(pre, grid.dims, 'test');
      const ref = packSpheres({ ...sc, grid }, grid);
      expect(pre.radiusScale).toBe(ref.radiusScale);
      const layer = grid.dims[0] * grid.dims[1];
      for (const s of pre.slabs) {
        expect(s.pairBase % PAIR_BASE_ALIGN).toBe(0);
        for (let c = 0; c < layer * (s.k1 - s.k0); c++) {
          const g = layer * s.k0 + c;
          const count = ref.cells[2 * g + 1]!;
          expect(s.cells[2 * c + 1]).toBe(count);
          if (count === 0) {
            expect(s.cells[2 * c]).toBe(codes[g]);
            continue;
          }
          const mine = s.cells[2 * c]! - s.pairBase, theirs = ref.cells[2 * g]!;
          for (let e = 0; e < 2 * ((count + 1) >> 1); e++) {
            expect(s.atomList[2 * mine + e]).toBe(ref.atomList[2 * theirs + e]);
            expect(s.spheres[4 * mine + 2 * e]).toBe(ref.spheres[4 * theirs + 2 * e]);
            expect(s.spheres[4 * mine + 2 * e + 1]).toBe(ref.spheres[4 * theirs + 2 * e + 1]);
          }
        }
      }
      const total = pre.slabs.reduce((t, s) => t + s.pairs, 0);
      expect(total).toBe(ref.pairs);
      expect(prepackedPairSpan(pre)).toBeGreaterThanOrEqual(total);
    });
  }

  it('validatePrepacked names what does not fit', () => {
    const sc = scene(400, 3);
    const { grid, pre } = slabbed(sc, 2, [2]);
    const bad = (f: (p: PrepackedGrid) => PrepackedGrid) => () => validatePrepacked(f(structuredClone(pre)), grid.dims, 'grid renderer');
    expect(bad((p) => p)).not.toThrow();
    expect(bad((p) => ({ ...p, slabs: [p.slabs[1]!, p.slabs[0]!] }))).toThrow(/does not continue at z cell 0/);
    expect(bad((p) => ({ ...p, slabs: p.slabs.slice(0, 1) }))).toThrow(/end at z cell 2/);
    expect(bad((p) => { p.slabs[1]!.pairBase += 1; return p; })).toThrow(/not a multiple of 4096/);
    expect(bad((p) => { p.slabs[0]!.cells = p.slabs[0]!.cells.subarray(2); return p; })).toThrow(/cells, expected/);
    expect(bad((p) => { p.slabs[0]!.pairs += 1; return p; })).toThrow(/pairs but/);
    expect(bad((p) => ({ ...p, radiusScale: NaN }))).toThrow(/radius scale/);
  });

  it('packCells refuses lists that run past the atom list or name atoms without words', () => {
    const words = new Uint32Array(4); // two atoms
    expect(() => packCells(new Uint32Array([0, 3]), new Uint32Array([0, 1]), 1, words)).toThrow(/lists atoms 0..2, the list has 2/);
    expect(() => packCells(new Uint32Array([0, 2]), new Uint32Array([0, 5]), 1, words)).toThrow(/lists atom 5, there are 2/);
    const p = packCells(new Uint32Array([0, 0, 0, 3]), new Uint32Array([1, 0, 1]), 2, new Uint32Array([1, 2, 3, 4]));
    expect(p.pairs).toBe(2);
    expect([...p.cells]).toEqual([0, 0, 0, 3]);
    expect([...p.atomList]).toEqual([1, 0, 1, 0]);
    expect([...p.spheres]).toEqual([3, 4, 1, 2, 3, 4, 0, 0]); // the padding sphere is all zero
  });
});

describe('a grid sent as unmerged z-slabs (GridData.slabs)', () => {
  it('gridArrays merges the slabs once into the plain grid; the packing from it equals the merged grid\'s', () => {
    const sc = scene(700, 23);
    const { grid } = slabbed(sc, 5, []);
    const a = dequantizeAtoms(sc);
    const n = sc.atomCount;
    const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n);
    for (let i = 0; i < n; i++) [x[i], y[i], z[i]] = [a[4 * i]!, a[4 * i + 1]!, a[4 * i + 2]!];
    const layout = gridLayout(x, y, z, sc.radii, { density: 5 });
    const nz = layout.dims[2];
    const parts = [0, 3, 8, nz].map((k, i, b) => (i + 1 < b.length ? buildGridSlab(layout, x, y, z, sc.radii, k, b[i + 1]!) : null)).filter((s) => s !== null);
    const slabbedGrid: GridData = { dims: layout.dims, origin: layout.origin, cellSize: layout.cellSize, cells: new Uint32Array(0), atomIndices: new Uint32Array(0), slabs: parts };
    const fromSlabs = packSpheres({ ...sc, grid: slabbedGrid }, slabbedGrid);
    expect(slabbedGrid.slabs).toBeUndefined();
    expect(Array.from(slabbedGrid.cells)).toEqual(Array.from(grid.cells));
    expect(Array.from(slabbedGrid.atomIndices)).toEqual(Array.from(grid.atomIndices));
    const fromWhole = packSpheres({ ...sc, grid }, grid);
    expect(Array.from(fromSlabs.cells)).toEqual(Array.from(fromWhole.cells));
    expect(Array.from(fromSlabs.spheres)).toEqual(Array.from(fromWhole.spheres));
    const again = gridArrays(slabbedGrid);
    expect(again.cells).toBe(slabbedGrid.cells); // merged once
    const plain: GridData = { ...grid };
    expect(gridArrays(plain).cells).toBe(grid.cells); // a plain grid is returned as it is
    const broken: GridData = { ...slabbedGrid, slabs: [parts[0]!, parts[2]!] };
    expect(() => gridArrays(broken)).toThrow(/does not continue at z cell 3/);
  });
});
