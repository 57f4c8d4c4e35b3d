/** Unit cells: the orthogonalization matrix against hand-derived ones, and map placement. */
import { describe, expect, it } from 'vitest';
import { applyAffine, cellAffine, cellMatrix, isAxisAligned, orthogonalAffine, volumeAffine, VolumeError } from '../src/index.ts';

function close(a: readonly number[], b: readonly number[], digits = 9): void {
  expect(a.length).toBe(b.length);
  a.forEach((v, i) => expect(v, `element ${i}`).toBeCloseTo(b[i]!, digits));
}

describe('cellMatrix', () => {
  it('orthogonal cell: diag(a, b, c), off-diagonal exactly 0', () => {
    const m = cellMatrix([10, 20, 30], [90, 90, 90]);
    expect(m).toEqual([10, 0, 0, 0, 20, 0, 0, 0, 30]);
  });

  it('hexagonal γ = 120° (3pqr: a = b = 241.55, c = 109.8625): hand-derived matrix', () => {
    const a = 241.55;
    const c = 109.8625;
    // a = (a, 0, 0); b = (a·cos120°, a·sin120°, 0) = (−a/2, a·√3/2, 0); c = (0, 0, c).
    close(cellMatrix([a, a, c], [90, 90, 120]), [a, -a / 2, 0, 0, (a * Math.sqrt(3)) / 2, 0, 0, 0, c], 6);
  });

  it('triclinic: the columns have the cell lengths and the cell angles between them', () => {
    const m = cellMatrix([7, 9, 11], [80, 95, 103]);
    const col = (k: number) => [m[k]!, m[3 + k]!, m[6 + k]!];
    const len = (v: number[]) => Math.hypot(...v);
    const ang = (u: number[], v: number[]) => (Math.acos((u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!) / (len(u) * len(v))) * 180) / Math.PI;
    const [A, B, C] = [col(0), col(1), col(2)];
    expect(len(A)).toBeCloseTo(7, 9);
    expect(len(B)).toBeCloseTo(9, 9);
    expect(len(C)).toBeCloseTo(11, 9);
    expect(ang(B, C)).toBeCloseTo(80, 9);
    expect(ang(A, C)).toBeCloseTo(95, 9);
    expect(ang(A, B)).toBeCloseTo(103, 9);
    expect(m[3]).toBe(0); // a along x, b in the xy plane
    expect(m[6]).toBe(0);
    expect(m[7]).toBe(0);
  });

  it('refuses impossible cells with a clear error', () => {
    expect(() => cellMatrix([10, 10, 10], [90, 90, 0], 'x.ccp4')).toThrow(VolumeError);
    expect(() => cellMatrix([10, 10, 10], [60, 60, 180 - 1e-9])).toThrow(/do not form a cell|must be in/);
    expect(() => cellMatrix([0, 10, 10], [90, 90, 90])).toThrow(/cell lengths/);
  });
});

describe('cellAffine', () => {
  it('voxel index → fractional (index + start) / sampling → Cartesian', () => {
    const a = 241.55;
    const c = 109.8625;
    const cell = cellMatrix([a, a, c], [90, 90, 120]);
    const m = cellAffine(cell, [252, 252, 120], [-98, -43, 13]);
    // Voxel (98, 43, -13) is the cell origin.
    close(applyAffine(m, [98, 43, -13]), [0, 0, 0], 9);
    // One full cell along a is the a vector, along b the b vector.
    close(applyAffine(m, [98 + 252, 43, -13]), [a, 0, 0], 6);
    close(applyAffine(m, [98, 43 + 252, -13]), [-a / 2, (a * Math.sqrt(3)) / 2, 0], 6);
    close(applyAffine(m, [98, 43, -13 + 120]), [0, 0, c], 6);
    expect(isAxisAligned(m)).toBe(false);
  });

  it('orthogonal placement equals origin + index · spacing', () => {
    const m = cellAffine(cellMatrix([40, 50, 60], [90, 90, 90]), [40, 25, 30], [2, 4, 6]);
    close(m, orthogonalAffine([1, 2, 2], [2, 8, 12]));
    expect(isAxisAligned(m)).toBe(true);
    close(volumeAffine({ spacing: [1, 2, 3], origin: [4, 5, 6] }), [1, 0, 0, 4, 0, 2, 0, 5, 0, 0, 3, 6]);
  });
});
