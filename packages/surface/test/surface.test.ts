import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { computeSurface, defaultIsoLevel, marchingCubes, gaussianDensity, type DensityGrid } from '../src/index.ts';
import { atoms, components, edgeReport, randomAtoms, volumeAndArea } from './helpers.ts';

describe('single atom', () => {
  for (const spacing of [0.5, 0.25]) {
    it(`is a closed sphere of the atom's radius at the default iso level (spacing ${spacing})`, () => {
      const R = 1.7;
      const m = computeSurface(atoms([[1, -2, 3, R]]), { spacing, nearest: false });
      const { volume, area } = volumeAndArea(m.positions, m.indices);
      const tol = spacing === 0.25 ? 0.015 : 0.05;
      expect(Math.abs(volume / ((4 / 3) * Math.PI * R ** 3) - 1)).toBeLessThan(tol);
      expect(Math.abs(area / (4 * Math.PI * R * R) - 1)).toBeLessThan(tol);
      expect(edgeReport(m.indices)).toEqual({ undirectedNotTwice: 0, directedRepeated: 0, unpaired: 0, degenerate: 0 });
      expect(components(m.positions.length / 3, m.indices)).toBe(1);
      for (let v = 0; v < m.positions.length / 3; v++) {
        const d = [m.positions[3 * v]! - 1, m.positions[3 * v + 1]! + 2, m.positions[3 * v + 2]! - 3];
        const r = Math.hypot(...d);
        expect(Math.abs(r - R)).toBeLessThan(0.25 * spacing * spacing); // linear interpolation along edges: O(h²)
        const dot = (d[0]! * m.normals[3 * v]! + d[1]! * m.normals[3 * v + 1]! + d[2]! * m.normals[3 * v + 2]!) / r;
        expect(dot).toBeGreaterThan(0.995);
      }
    });
  }

  it('follows the iso level: radius σ·sqrt(-2 ln c)', () => {
    const R = 1.5;
    const iso = 0.3;
    const m = computeSurface(atoms([[0, 0, 0, R]]), { spacing: 0.2, iso, sigmaScale: 0.6, nearest: false });
    const r = 0.6 * R * Math.sqrt(-2 * Math.log(iso));
    const { volume, area } = volumeAndArea(m.positions, m.indices);
    expect(Math.abs(volume / ((4 / 3) * Math.PI * r ** 3) - 1)).toBeLessThan(0.015);
    expect(Math.abs(area / (4 * Math.PI * r * r) - 1)).toBeLessThan(0.015);
    expect(m.iso).toBe(iso);
  });

  it('default iso level puts a lone atom at its radius', () => {
    expect(defaultIsoLevel(0.5)).toBeCloseTo(Math.exp(-2), 12);
  });
});

describe('random atoms', () => {
  it('are watertight, consistently wound and face outward', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 40 }), fc.integer({ min: 0, max: 2 ** 31 - 1 }), fc.constantFrom(0.35, 0.5, 0.8), (n, seed, spacing) => {
        const m = computeSurface(randomAtoms(n, seed, 10), { spacing, nearest: false });
        expect(m.indices.length).toBeGreaterThan(0);
        expect(edgeReport(m.indices)).toEqual({ undirectedNotTwice: 0, directedRepeated: 0, unpaired: 0, degenerate: 0 });
        expect(volumeAndArea(m.positions, m.indices).volume).toBeGreaterThan(0);
        // vertex normals (density gradient) agree with the winding of the triangles around them
        const V = m.positions.length / 3;
        const acc = new Float64Array(3 * V);
        const p = m.positions;
        for (let t = 0; t < m.indices.length; t += 3) {
          const [a, b, c] = [m.indices[t]!, m.indices[t + 1]!, m.indices[t + 2]!];
          const u = [p[3 * b]! - p[3 * a]!, p[3 * b + 1]! - p[3 * a + 1]!, p[3 * b + 2]! - p[3 * a + 2]!];
          const w = [p[3 * c]! - p[3 * a]!, p[3 * c + 1]! - p[3 * a + 1]!, p[3 * c + 2]! - p[3 * a + 2]!];
          const f = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
          for (const v of [a, b, c]) for (let k = 0; k < 3; k++) acc[3 * v + k]! += f[k]!;
        }
        let agree = 0;
        for (let v = 0; v < V; v++) {
          const d = acc[3 * v]! * m.normals[3 * v]! + acc[3 * v + 1]! * m.normals[3 * v + 1]! + acc[3 * v + 2]! * m.normals[3 * v + 2]!;
          if (d > 0) agree++;
          expect(Math.hypot(m.normals[3 * v]!, m.normals[3 * v + 1]!, m.normals[3 * v + 2]!)).toBeCloseTo(1, 5);
        }
        expect(agree / V).toBeGreaterThan(0.99);
      }),
      { numRuns: 25, seed: 4 },
    );
  });

  it('is deterministic', () => {
    const a = computeSurface(randomAtoms(30, 7), { spacing: 0.4 });
    const b = computeSurface(randomAtoms(30, 7), { spacing: 0.4 });
    expect(b.positions).toEqual(a.positions);
    expect(b.normals).toEqual(a.normals);
    expect(b.indices).toEqual(a.indices);
    expect(b.nearestAtom).toEqual(a.nearestAtom);
  });

  it('two far-apart atoms give two closed components', () => {
    const m = computeSurface(atoms([[0, 0, 0, 1.5], [20, 0, 0, 1.5]]), { spacing: 0.5, nearest: false });
    expect(components(m.positions.length / 3, m.indices)).toBe(2);
    expect(edgeReport(m.indices).undirectedNotTwice).toBe(0);
  });
});

describe('marchingCubes on hand-made grids', () => {
  it('stays watertight on ambiguous configurations (random ±1 grids)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 ** 31 - 1 }), (seed) => {
        let s = seed;
        const n = 7;
        const values = new Float32Array(n * n * n);
        for (let z = 1; z < n - 1; z++) {
          for (let y = 1; y < n - 1; y++) {
            for (let x = 1; x < n - 1; x++) {
              s = (Math.imul(s, 1103515245) + 12345) >>> 0;
              values[(z * n + y) * n + x] = (s >>> 16) & 1 ? 1 : 0.1 * ((s >>> 8) & 7);
            }
          }
        }
        const g: DensityGrid = { dims: [n, n, n], origin: [0, 0, 0], spacing: 1, values };
        const m = marchingCubes(g, 0.75);
        expect(edgeReport(m.indices)).toEqual({ undirectedNotTwice: 0, directedRepeated: 0, unpaired: 0, degenerate: 0 });
        if (m.indices.length > 0) expect(volumeAndArea(m.positions, m.indices).volume).toBeGreaterThan(0);
      }),
      { numRuns: 200, seed: 11 },
    );
  });

  it('puts vertices where the density crosses the iso level', () => {
    const n = 4;
    const values = new Float32Array(n * n * n);
    values[(1 * n + 1) * n + 1] = 1; // one inside point, neighbours at 0
    const m = marchingCubes({ dims: [n, n, n], origin: [10, 20, 30], spacing: 2, values }, 0.25);
    expect(m.positions.length / 3).toBe(6); // the 6 edges around the point
    for (let v = 0; v < 6; v++) {
      const d = Math.hypot(m.positions[3 * v]! - 12, m.positions[3 * v + 1]! - 22, m.positions[3 * v + 2]! - 32);
      expect(d).toBeCloseTo(2 * 0.75, 5); // t = (0.25 - 1) / (0 - 1)
    }
    expect(m.indices.length / 3).toBe(8); // an octahedron
  });
});

describe('gaussianDensity', () => {
  it('matches the analytic sum inside the cut-off and is zero on the grid border', () => {
    const a = randomAtoms(12, 3, 6);
    const g = gaussianDensity(a, { spacing: 0.5 });
    const [nx, ny, nz] = g.dims;
    let worst = 0;
    for (let c = 0; c < g.values.length; c += 97) {
      const i = c % nx;
      const j = Math.floor(c / nx) % ny;
      const k = Math.floor(c / (nx * ny));
      const p = [g.origin[0] + i * g.spacing, g.origin[1] + j * g.spacing, g.origin[2] + k * g.spacing];
      let exact = 0;
      for (let t = 0; t < 12; t++) {
        const s = 0.5 * a.radius[t]!;
        const d2 = (p[0]! - a.x[t]!) ** 2 + (p[1]! - a.y[t]!) ** 2 + (p[2]! - a.z[t]!) ** 2;
        exact += Math.exp(-d2 / (2 * s * s));
      }
      worst = Math.max(worst, Math.abs(exact - g.values[c]!));
    }
    // every kernel is cut below 1 % of the iso level
    expect(worst).toBeLessThan(12 * 0.01 * defaultIsoLevel());
    for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
      expect(g.values[j * nx + i]).toBe(0);
      expect(g.values[((nz - 1) * ny + j) * nx + i]).toBe(0);
    }
  });

  it('refuses a grid over the cell budget, suggesting a spacing that fits', () => {
    const a = atoms([[0, 0, 0, 1.5], [100, 100, 100, 1.5]]);
    let err: unknown;
    try {
      gaussianDensity(a, { spacing: 0.5, maxCells: 1_000_000 });
    } catch (e) {
      err = e;
    }
    expect((err as Error).name).toBe('SurfaceTooLargeError');
    expect((err as Error).message).toMatch(/exceeds the limit of 1000000 cells/);
    const spacing = (err as { suggestedSpacing: number }).suggestedSpacing;
    expect(() => gaussianDensity(a, { spacing, maxCells: 1_000_000 })).not.toThrow();
  });

  it('rejects non-positive parameters', () => {
    const a = atoms([[0, 0, 0, 1.5]]);
    expect(() => gaussianDensity(a, { spacing: 0 })).toThrow(/spacing/);
    expect(() => gaussianDensity(a, { iso: -1 })).toThrow(/iso/);
    expect(() => gaussianDensity(atoms([]), {})).toThrow(/no atoms/);
  });
});
