import { describe, expect, it } from 'vitest';
import { buildGrid, emptySpaceDistance } from '../src/index.ts';
import { randomAtoms, randomCells, rng } from './helpers.ts';

/** Brute-force chessboard distance to the nearest non-empty cell, capped. */
function bruteForce(dims: readonly [number, number, number], cells: Uint32Array, cap: number): number[] {
  const [nx, ny, nz] = dims;
  const full: [number, number, number][] = [];
  for (let c = 0; c < nx * ny * nz; c++) {
    if (cells[2 * c + 1]! > 0) full.push([c % nx, Math.floor(c / nx) % ny, Math.floor(c / (nx * ny))]);
  }
  const out: number[] = [];
  for (let c = 0; c < nx * ny * nz; c++) {
    const i = c % nx, j = Math.floor(c / nx) % ny, k = Math.floor(c / (nx * ny));
    let d = cap;
    for (const [a, b, e] of full) d = Math.min(d, Math.max(Math.abs(a - i), Math.abs(b - j), Math.abs(e - k)));
    out.push(d);
  }
  return out;
}

describe('emptySpaceDistance', () => {
  it('matches brute force on random occupancy, shapes and caps', () => {
    const shapes: [number, number, number][] = [[1, 1, 1], [7, 1, 1], [1, 9, 1], [1, 1, 6], [5, 4, 3], [12, 7, 9], [3, 16, 2], [20, 20, 20]];
    let seed = 1;
    for (const dims of shapes) {
      for (const fill of [0.002, 0.02, 0.2, 0.7]) {
        for (const cap of [1, 3, 255, 1000]) {
          const cells = randomCells(dims, fill, seed++);
          const got = emptySpaceDistance(dims, cells, cap);
          expect(Array.from(got)).toEqual(bruteForce(dims, cells, Math.min(cap, 65535)));
        }
      }
    }
  });

  it('single occupied cell: distances are the chessboard metric', () => {
    const dims: [number, number, number] = [9, 8, 7];
    const cells = new Uint32Array(2 * 9 * 8 * 7);
    const at = 2 + 9 * (5 + 8 * 3);
    cells[2 * at + 1] = 4;
    expect(Array.from(emptySpaceDistance(dims, cells))).toEqual(bruteForce(dims, cells, 255));
  });

  it('no occupied cell gives the cap everywhere; empty cells are ≥ 1 and the cube below the distance is empty', () => {
    expect(Array.from(emptySpaceDistance([3, 2, 2], new Uint32Array(24), 17))).toEqual(new Array(12).fill(17));
    const atoms = randomAtoms(200, 7, [30, 18, 25], 0.8, 1.9);
    const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 20 });
    const d = emptySpaceDistance(g.dims, g.cells);
    const [nx, ny, nz] = g.dims;
    for (let c = 0; c < nx * ny * nz; c++) {
      const count = g.cells[2 * c + 1]!;
      expect(d[c] === 0).toBe(count > 0);
    }
    expect(Array.from(d)).toEqual(bruteForce(g.dims, g.cells, 255));
  });

  it('rejects bad input', () => {
    expect(() => emptySpaceDistance([0, 1, 1], new Uint32Array(0))).toThrow(RangeError);
    expect(() => emptySpaceDistance([2, 2, 2], new Uint32Array(10))).toThrow(RangeError);
  });
});
