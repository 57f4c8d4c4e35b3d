/**
 * Atoms -> Gaussian iso-surface: density grid, marching cubes, normals, nearest atom per vertex.
 */
import { type DensityAtoms, type DensityOptions, DEFAULT_SIGMA_SCALE, defaultIsoLevel, gaussianDensity } from './density.ts';
import { now } from './clock.ts';
import { marchingCubes } from './marching-cubes.ts';
import { NearestAtom } from './nearest.ts';

export interface SurfaceOptions extends DensityOptions {
  /** Skip the nearest-atom search (no colours needed). */
  nearest?: boolean;
}

export interface SurfaceTimings {
  densityMs: number;
  /** marching cubes including vertex normals */
  marchMs: number;
  nearestMs: number;
}

export interface SurfaceMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  /** index into the input atoms of the atom nearest each vertex (empty when `nearest: false`) */
  nearestAtom: Uint32Array;
  grid: { dims: [number, number, number]; origin: [number, number, number]; spacing: number };
  iso: number;
  timings: SurfaceTimings;
}

export function computeSurface(atoms: DensityAtoms, opts: SurfaceOptions = {}): SurfaceMesh {
  const iso = opts.iso ?? defaultIsoLevel(opts.sigmaScale ?? DEFAULT_SIGMA_SCALE);
  const t0 = now();
  const grid = gaussianDensity(atoms, { ...opts, iso });
  const t1 = now();
  const iso3 = marchingCubes(grid, iso);
  const t2 = now();
  const V = iso3.positions.length / 3;
  const nearestAtom = new Uint32Array(opts.nearest === false ? 0 : V);
  if (opts.nearest !== false && V > 0) {
    const finder = new NearestAtom(atoms);
    const p = iso3.positions;
    for (let i = 0; i < V; i++) nearestAtom[i] = finder.query(p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!);
  }
  const t3 = now();
  return {
    ...iso3,
    nearestAtom,
    grid: { dims: grid.dims, origin: grid.origin, spacing: grid.spacing },
    iso,
    timings: { densityMs: t1 - t0, marchMs: t2 - t1, nearestMs: t3 - t2 },
  };
}
