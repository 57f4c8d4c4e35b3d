import { describe, expect, it } from 'vitest';
import { buildGrid, emptySpaceDistance } from '@vizstream/grid';
import { cellsWithDistances, dequantizeAtoms, packedPairCount, packSpheres } from '../src/grid-textures.ts';
import { replicatedCodes } from '../src/empty-space-wasm.ts';
import type { SceneData } from '../src/scene-renderer.ts';
import { randomScene } from './random-scene.ts';

function scene(n: number, seed: number): SceneData {
  return randomScene(n, seed, [-12, 3, 100], [14, 20, 130]);
}

function withGrid(sc: SceneData, density: number): SceneData {
  const a = dequantizeAtoms(sc);
  const n = sc.atomCount;
  const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n);
  for (let i = 0; i < n; i++) [x[i], y[i], z[i]] = [a[4 * i]!, a[4 * i + 1]!, a[4 * i + 2]!];
  const g = buildGrid(x, y, z, sc.radii, { density });
  return { ...sc, grid: { dims: g.dims, origin: g.origin, cellSize: g.cellSize, cells: g.cells, atomIndices: g.atomIndices } };
}

describe('grid textures: packed sphere lists', () => {
  for (const density of [0.3, 2, 5]) {
    it(`density ${density}: every cell lists its atoms, decodable to the dequantized spheres`, () => {
      const sc = withGrid(scene(300, 11 + density), density);
      const grid = sc.grid!;
      const p = packSpheres(sc, grid);
      expect(p.pairs).toBe(packedPairCount(grid));
      const local = dequantizeAtoms(sc, grid.origin);
      const codes = replicatedCodes(emptySpaceDistance(grid.dims, grid.cells));
      const off = [0, 1, 2].map((a) => sc.bboxMin[a]! - grid.origin[a]!);
      const scale = [0, 1, 2].map((a) => (sc.bboxMax[a]! - sc.bboxMin[a]!) / 65535);
      const nCells = grid.dims[0] * grid.dims[1] * grid.dims[2];
      let pairs = 0;
      for (let c = 0; c < nCells; c++) {
        const count = grid.cells[2 * c + 1]!;
        expect(p.cells[2 * c + 1]).toBe(count);
        if (count === 0) {
          expect(p.cells[2 * c]).toBe(codes[c]);
          continue;
        }
        expect(p.cells[2 * c]).toBe(pairs);
        for (let k = 0; k < count; k++) {
          const atom = grid.atomIndices[grid.cells[2 * c]! + k]!;
          const e = 2 * pairs + k;
          expect(p.atomList[e]).toBe(atom);
          const w0 = p.spheres[2 * e]!, w1 = p.spheres[2 * e + 1]!;
          const q = [w0 & 0xffff, w0 >>> 16, w1 & 0xffff];
          for (let a = 0; a < 3; a++) expect(off[a]! + q[a]! * scale[a]!).toBeCloseTo(local[4 * atom + a]!, 4);
          expect(Math.abs((w1 >>> 16) * p.radiusScale - sc.radii[atom]!)).toBeLessThanOrEqual(1.81 / 65535);
        }
        pairs += (count + 1) >> 1;
      }
      expect(pairs).toBe(p.pairs);
    });
  }

  it('indirect layout: empty cells carry the distance codes, non-empty cells are unchanged', () => {
    const sc = withGrid(scene(120, 5), 8);
    const grid = sc.grid!;
    const cells = cellsWithDistances(grid);
    const dist = replicatedCodes(emptySpaceDistance(grid.dims, grid.cells));
    for (let c = 0; c < cells.length / 2; c++) {
      expect(cells[2 * c + 1]).toBe(grid.cells[2 * c + 1]);
      expect(cells[2 * c]).toBe(grid.cells[2 * c + 1]! > 0 ? grid.cells[2 * c] : dist[c]);
    }
  });
});
