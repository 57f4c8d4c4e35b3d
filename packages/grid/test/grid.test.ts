import { describe, expect, it } from 'vitest';
import { buildGrid, gridResolution, GridBuildError, castRay, raySphere } from '../src/index.ts';
import type { UniformGrid } from '../src/index.ts';
import { cellAtoms, cellDistance2, expectCoverage, expectWellFormed, randomAtoms, rng } from './helpers.ts';

describe('buildGrid: coverage against brute force', () => {
  for (const assign of ['bbox', 'sphere'] as const) {
    it(`${assign}: every atom is listed in every cell its sphere overlaps`, () => {
      for (let seed = 1; seed <= 12; seed++) {
        const n = 5 + seed * 7;
        const atoms = randomAtoms(n, seed, [10 + seed, 14, 8 + 2 * seed], 0.3, 1.8 + seed * 0.1);
        for (const density of [0.5, 2, 5, 20]) {
          const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density, assign });
          expectWellFormed(g, n);
          const overlaps = expectCoverage(g, atoms);
          expect(overlaps).toBeGreaterThanOrEqual(n);
          if (assign === 'sphere') {
            // Exact assignment: every reference overlaps within the build tolerance (1e-6 cell).
            expect(g.stats.references).toBeLessThanOrEqual(overlaps + n);
          }
        }
      }
    });
  }

  it('bbox lists exactly the cells the bounding box touches', () => {
    const atoms = randomAtoms(60, 99);
    const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 8, assign: 'bbox' });
    const [nx, ny] = g.dims;
    for (let c = 0; c < g.dims[0] * g.dims[1] * g.dims[2]; c++) {
      const i = c % nx, j = Math.floor(c / nx) % ny, k = Math.floor(c / (nx * ny));
      for (const a of cellAtoms(g, c)) {
        const p = [atoms.x[a]!, atoms.y[a]!, atoms.z[a]!], r = atoms.radii[a]!;
        const cell = [i, j, k];
        for (let ax = 0; ax < 3; ax++) {
          const lo = g.origin[ax]! + cell[ax]! * g.cellSize[ax]!;
          const tol = 1e-5 * g.cellSize[ax]!;
          expect(p[ax]! + r + tol).toBeGreaterThanOrEqual(lo);
          expect(p[ax]! - r - tol).toBeLessThanOrEqual(lo + g.cellSize[ax]!);
        }
      }
    }
  });

  it('sphere mode references only overlapping cells and is a subset of bbox mode', () => {
    for (let seed = 20; seed < 26; seed++) {
      const atoms = randomAtoms(80, seed, [16, 16, 16], 0.8, 2.5);
      const box = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 10, assign: 'bbox' });
      const sph = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 10, assign: 'sphere' });
      expect(sph.dims).toEqual(box.dims);
      expect(sph.origin).toEqual(box.origin);
      expect(sph.stats.references).toBeLessThan(box.stats.references);
      const [nx, ny] = sph.dims;
      for (let c = 0; c < nx * ny * sph.dims[2]; c++) {
        const inBox = new Set(cellAtoms(box, c));
        const i = c % nx, j = Math.floor(c / nx) % ny, k = Math.floor(c / (nx * ny));
        for (const a of cellAtoms(sph, c)) {
          expect(inBox.has(a)).toBe(true);
          const r = atoms.radii[a]! + 1e-5 * Math.max(...sph.cellSize);
          expect(cellDistance2(sph, atoms.x[a]!, atoms.y[a]!, atoms.z[a]!, i, j, k)).toBeLessThanOrEqual(r * r);
        }
      }
    }
  });
});

describe('buildGrid: geometry and statistics', () => {
  it('bounds include the radii', () => {
    const atoms = randomAtoms(40, 5, [30, 5, 12], 1, 3);
    const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii);
    const coords = [atoms.x, atoms.y, atoms.z];
    for (let ax = 0; ax < 3; ax++) {
      let lo = Infinity, hi = -Infinity;
      for (let i = 0; i < 40; i++) {
        lo = Math.min(lo, coords[ax]![i]! - atoms.radii[i]!);
        hi = Math.max(hi, coords[ax]![i]! + atoms.radii[i]!);
      }
      expect(g.origin[ax]).toBeCloseTo(lo, 4);
      expect(g.origin[ax]! + g.dims[ax]! * g.cellSize[ax]!).toBeCloseTo(hi, 4);
    }
  });

  it('stats describe the lists', () => {
    const atoms = randomAtoms(200, 7);
    const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 3 });
    expectWellFormed(g, 200);
    expect(g.stats.cells).toEqual(g.dims);
    expect(g.stats.nonEmpty).toBeGreaterThan(0);
    expect(g.stats.nonEmpty).toBeLessThanOrEqual(g.dims[0] * g.dims[1] * g.dims[2]);
    expect(g.stats.references).toBeGreaterThanOrEqual(200);
    let max = 0;
    for (let c = 0; c < g.cells.length / 2; c++) max = Math.max(max, g.cells[2 * c + 1]!);
    expect(g.stats.maxPerCell).toBe(max);
  });

  it('density sets the number of cells (ρ = cells / atoms) with near-cubic cells', () => {
    const atoms = randomAtoms(1000, 11, [40, 20, 30]);
    let previous = 0;
    for (const density of [0.25, 1, 5, 20, 60]) {
      const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density });
      const cells = g.dims[0] * g.dims[1] * g.dims[2];
      expect(cells / 1000).toBeGreaterThan(density * 0.7);
      expect(cells / 1000).toBeLessThan(density * 1.4);
      expect(cells).toBeGreaterThan(previous);
      previous = cells;
      const sizes = g.cellSize;
      expect(Math.max(...sizes) / Math.min(...sizes)).toBeLessThan(1.5);
    }
  });

  it('resolution follows the box aspect', () => {
    expect(gridResolution([10, 10, 10], 1000)).toEqual([10, 10, 10]);
    expect(gridResolution([40, 20, 10], 8 * 64)).toEqual([16, 8, 4]);
    // A flat box: the thin axis gets one cell, the budget goes to the other two.
    expect(gridResolution([100, 100, 0.01], 400)).toEqual([20, 20, 1]);
    expect(gridResolution([100, 0.01, 0.01], 50)).toEqual([50, 1, 1]);
    expect(gridResolution([5, 5, 5], 0.5)).toEqual([1, 1, 1]);
  });

  it('maxCells caps the resolution', () => {
    const atoms = randomAtoms(500, 3);
    const g = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 100, maxCells: 1000 });
    const cells = g.dims[0] * g.dims[1] * g.dims[2];
    expect(cells).toBeLessThanOrEqual(1000);
    expect(cells).toBeGreaterThan(600);
    expectCoverage(g, atoms);
  });

  it('handles one atom, points of radius 0 and a flat layer', () => {
    const one = buildGrid(new Float32Array([1]), new Float32Array([2]), new Float32Array([3]), new Float32Array([1.5]));
    expect(one.stats.references).toBeGreaterThanOrEqual(1);
    expectWellFormed(one, 1);
    expectCoverage(one, { x: new Float32Array([1]), y: new Float32Array([2]), z: new Float32Array([3]), radii: new Float32Array([1.5]) });

    const point = buildGrid(new Float32Array([0]), new Float32Array([0]), new Float32Array([0]), new Float32Array([0]));
    expect(point.cells.length).toBeGreaterThanOrEqual(2);
    expect(point.atomIndices.length).toBeGreaterThanOrEqual(1);
    expect(point.atomIndices.every((a) => a === 0)).toBe(true);
    expect(point.cellSize.every((s) => s > 0 && Number.isFinite(s))).toBe(true);

    const n = 400, r = rng(8);
    const flat = { x: new Float32Array(n), y: new Float32Array(n), z: new Float32Array(n).fill(4), radii: new Float32Array(n).fill(0) };
    for (let i = 0; i < n; i++) { flat.x[i] = r() * 100; flat.y[i] = r() * 50; }
    const g = buildGrid(flat.x, flat.y, flat.z, flat.radii, { density: 2 });
    expect(g.dims[2]).toBe(1);
    expect(g.dims[0] * g.dims[1]).toBeGreaterThan(n);
    expect(g.dims[0] * g.dims[1]).toBeLessThan(3 * n);
    expectWellFormed(g, n);
    expect(g.stats.references).toBe(n);
  });
});

describe('buildGrid: errors', () => {
  const a = new Float32Array([0, 1]);
  const r = new Float32Array([1, 1]);
  it('rejects bad input with a clear message', () => {
    const e = new Float32Array(0);
    expect(() => buildGrid(e, e, e, e)).toThrow(/no atoms/);
    expect(() => buildGrid(a, a, new Float32Array([0, NaN]), r)).toThrow(/atom 1 has a non-finite coordinate/);
    expect(() => buildGrid(new Float32Array([Infinity, 0]), a, a, r)).toThrow(/non-finite/);
    expect(() => buildGrid(a, a, a, new Float32Array([1, -1]))).toThrow(/atom 1 has an invalid radius/);
    expect(() => buildGrid(a, a, a, new Float32Array([NaN, 1]))).toThrow(/invalid radius/);
    expect(() => buildGrid(a, a, new Float32Array([0]), r)).toThrow(/lengths differ/);
    for (const density of [0, -2, NaN, Infinity, 1e6]) {
      expect(() => buildGrid(a, a, a, r, { density })).toThrow(/density must be a number in \(0, 1000\]/);
    }
    expect(() => buildGrid(a, a, a, r, { assign: 'octree' as 'bbox' })).toThrow(/assign must be/);
    expect(() => buildGrid(a, a, a, r, { maxCells: 0 })).toThrow(/maxCells/);
    expect(() => buildGrid(a, a, a, r, { density: 1 })).not.toThrow();
    expect(() => buildGrid(e, e, e, e)).toThrow(GridBuildError);
  });
});

describe('castRay (JS twin of the shader traversal)', () => {
  function bruteForce(atoms: ReturnType<typeof randomAtoms>, o: [number, number, number], d: [number, number, number], tMin: number) {
    let best = Infinity, atom = -1;
    for (let i = 0; i < atoms.x.length; i++) {
      const t = raySphere(o, d, atoms.x[i]!, atoms.y[i]!, atoms.z[i]!, atoms.radii[i]!);
      if (t >= tMin && t < best) { best = t; atom = i; }
    }
    return atom < 0 ? null : { atom, t: best };
  }

  for (const assign of ['bbox', 'sphere'] as const) {
    it(`${assign}: finds the nearest sphere like brute force`, () => {
      const r = rng(1234);
      let hits = 0, multiCell = 0;
      for (let scene = 0; scene < 6; scene++) {
        const atoms = randomAtoms(150, 500 + scene, [24, 18, 20], 0.6, 2.2);
        const g: UniformGrid = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 4 + scene * 3, assign });
        for (let k = 0; k < 400; k++) {
          // Origins outside and inside the box; some axis-aligned directions.
          const o: [number, number, number] = [(r() - 0.5) * 70, (r() - 0.5) * 70 + 3, (r() - 0.5) * 70 - 7];
          const target = [(r() - 0.5) * 20, (r() - 0.5) * 16 + 3, (r() - 0.5) * 18 - 7];
          const d: [number, number, number] = [target[0]! - o[0], target[1]! - o[1], target[2]! - o[2]];
          if (k % 25 === 0) { d[(k / 25) % 3] = 0; d[((k / 25) + 1) % 3] = 0; }
          if (d[0] === 0 && d[1] === 0 && d[2] === 0) continue;
          const got = castRay(g, atoms, o, d);
          const want = bruteForce(atoms, o, d, 0);
          if (want === null) {
            expect(got).toBeNull();
          } else {
            expect(got).not.toBeNull();
            expect(got!.atom).toBe(want.atom);
            expect(got!.t).toBeCloseTo(want.t, 9);
            hits++;
            if (got!.cellsVisited > 1) multiCell++;
          }
        }
      }
      expect(hits).toBeGreaterThan(500);
      expect(multiCell).toBeGreaterThan(100);
    });
  }

  it('accepts a hit only inside the current cell: a big sphere listed early does not hide a nearer one later', () => {
    // Along the x axis: sphere A (big, off-axis) is listed in the cells from x = 6.5 on but the ray
    // hits it only at x ≈ 8.2; sphere B, in later cells only, is hit at x = 7.65. Taking the
    // nearest hit of the first cell with any hit would return A.
    const x = new Float32Array([10, 7.9, 0, 20]), y = new Float32Array([3, 0, 0, 0]), z = new Float32Array([0, 0, 0, 0]);
    const radii = new Float32Array([3.5, 0.25, 0.1, 0.1]);
    const atoms = { x, y, z, radii };
    const g = buildGrid(x, y, z, radii, { density: 40, assign: 'sphere' });
    const cellOf = (px: number) => {
      const i = Math.floor((px - g.origin[0]) / g.cellSize[0]);
      const j = Math.floor((0 - g.origin[1]) / g.cellSize[1]);
      const k = Math.floor((0 - g.origin[2]) / g.cellSize[2]);
      return i + g.dims[0] * (j + g.dims[1] * k);
    };
    const early = Array.from(cellAtoms(g, cellOf(6.6)));
    expect(early).toContain(0);
    expect(early).not.toContain(1);
    const o: [number, number, number] = [-5, 0, 0], d: [number, number, number] = [1, 0, 0];
    expect(castRay(g, atoms, o, d)?.atom).toBe(2); // the tiny sphere at the origin comes first
    const hit = castRay(g, atoms, o, d, 5.2); // start beyond it
    expect(hit?.atom).toBe(1);
    expect(hit!.t).toBeCloseTo(7.9 - 0.25 + 5, 5);
    expect(hit!.cellsVisited).toBeGreaterThan(1);
  });
});
