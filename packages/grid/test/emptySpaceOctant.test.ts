import { describe, expect, it } from 'vitest';
import { emptySpaceDistance, emptySpaceOctantDistance } from '../src/index.ts';

import { randomCells } from './helpers.ts';

/** The definition: the largest k ≤ cap such that the k³ cube c + s·[0, k)³ holds no atom (beyond the grid: empty). */
function bruteForce(dims: [number, number, number], cells: Uint32Array, octant: number, cap: number): Uint8Array {
  const [nx, ny, nz] = dims;
  const s = [octant & 1 ? -1 : 1, octant & 2 ? -1 : 1, octant & 4 ? -1 : 1];
  const full = (x: number, y: number, z: number) => x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz && cells[2 * (x + nx * (y + ny * z)) + 1]! > 0;
  const out = new Uint8Array(nx * ny * nz);
  for (let z = 0; z < nz; z++) for (let y = 0; y < ny; y++) for (let x = 0; x < nx; x++) {
    let k = 0;
    const big = Math.max(nx, ny, nz);
    grow: while (k < cap) {
      if (k >= big) { k = cap; break; } // every new shell lies beyond the grid

      // the cube of edge k + 1 is empty iff the cube of edge k is and its new shell is
      for (let c = 0; c <= k; c++) for (let b = 0; b <= k; b++) for (let a = 0; a <= k; a++) {
        if (a < k && b < k && c < k) continue;
        if (full(x + s[0]! * a, y + s[1]! * b, z + s[2]! * c)) break grow;
      }
      k++;
    }
    out[x + nx * (y + ny * z)] = k;
  }
  return out;
}

describe('emptySpaceOctantDistance', () => {
  it('is the largest empty forward cube, for every octant, on random grids and caps', () => {
    let seed = 3;
    for (const dims of [[1, 1, 1], [7, 1, 1], [1, 6, 5], [9, 8, 7], [13, 4, 11]] as [number, number, number][]) {
      for (const fill of [0, 0.02, 0.15, 0.5, 1]) {
        for (const cap of [1, 3, 255]) {
          const cells = randomCells(dims, fill, seed++);
          for (let o = 0; o < 8; o++) {
            const got = emptySpaceOctantDistance(dims, cells, o, cap);
            expect(Array.from(got), `${dims.join('x')} fill ${fill} cap ${cap} octant ${o}`).toEqual(Array.from(bruteForce(dims, cells, o, cap)));
          }
        }
      }
    }
  });

  it('is never below the direction-free chessboard distance (so either may be stored)', () => {
    const dims: [number, number, number] = [24, 19, 17];
    const cells = randomCells(dims, 0.01, 99);
    const sym = emptySpaceDistance(dims, cells, 255);
    for (let o = 0; o < 8; o++) {
      const oct = emptySpaceOctantDistance(dims, cells, o);
      for (let c = 0; c < sym.length; c++) if (oct[c]! < sym[c]!) throw new Error(`octant ${o} cell ${c}: ${oct[c]} < ${sym[c]}`);
    }
  });

  it('reuses `out` and rejects bad arguments', () => {
    const dims: [number, number, number] = [4, 4, 4];
    const cells = randomCells(dims, 0.1, 5);
    const out = new Uint8Array(64);
    expect(emptySpaceOctantDistance(dims, cells, 7, 255, out)).toBe(out);
    expect(() => emptySpaceOctantDistance(dims, cells, 8)).toThrow(/octant 8/);
    expect(() => emptySpaceOctantDistance(dims, cells, 0, 255, new Uint8Array(10))).toThrow(/out holds 10/);
    expect(() => emptySpaceOctantDistance([4, 4, 0], cells, 0)).toThrow(/bad dims/);
    expect(() => emptySpaceOctantDistance(dims, new Uint32Array(10), 0)).toThrow(/10 cell values/);
  });
});
