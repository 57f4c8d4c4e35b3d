/**
 * Gaussian density of a set of atoms on a regular grid.
 *
 *   ρ(p) = Σ_i exp(-|p - a_i|² / (2 σ_i²)),  σ_i = sigmaScale · r_i
 *
 * A lone atom's iso-surface ρ = c is the sphere of radius σ_i·sqrt(-2 ln c); the default iso level
 * exp(-1 / (2 sigmaScale²)) puts it at the atom's own radius. Each kernel is cut off where it falls
 * below 1 % of the iso level (bounded support), and the grid is padded by that cut-off plus one
 * cell, so the outermost grid points are exactly 0 and the iso-surface is always closed.
 * The kernel is separable: per atom only 3 short exp tables are computed, cells multiply them.
 */
import { SurfaceTooLargeError } from './errors.ts';

export interface DensityAtoms {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  /** Radius per atom, Å (van der Waals). */
  radius: Float32Array;
}

export interface DensityOptions {
  /** Grid spacing, Å (default 0.5). */
  spacing?: number;
  /** Gaussian width as a fraction of the radius (default 0.5). */
  sigmaScale?: number;
  /** Iso level the surface is extracted at; sets the kernel cut-off (default defaultIsoLevel(sigmaScale)). */
  iso?: number;
  /** Largest number of grid points (default 32 Mi); above it SurfaceTooLargeError. */
  maxCells?: number;
}

export interface DensityGrid {
  /** Grid points per axis (x fastest in `values`). */
  dims: [number, number, number];
  /** Position of grid point (0, 0, 0), Å. */
  origin: [number, number, number];
  spacing: number;
  values: Float32Array;
}

export const DEFAULT_SPACING = 0.5;
export const DEFAULT_SIGMA_SCALE = 0.5;
export const DEFAULT_MAX_CELLS = 32 * 1024 * 1024;
/** Kernels are cut where they fall below this fraction of the iso level. */
export const KERNEL_CUTOFF_FRACTION = 0.01;

/** The iso level at which a lone atom's surface lies at its radius. */
export function defaultIsoLevel(sigmaScale = DEFAULT_SIGMA_SCALE): number {
  return Math.exp(-1 / (2 * sigmaScale * sigmaScale));
}

/** Cut-off radius in units of σ for an iso level. */
export function cutoffSigmas(iso: number): number {
  const floor = iso * KERNEL_CUTOFF_FRACTION;
  return floor < 1 ? Math.max(1, Math.sqrt(-2 * Math.log(floor))) : 1;
}

export function gaussianDensity(atoms: DensityAtoms, opts: DensityOptions = {}): DensityGrid {
  const h = opts.spacing ?? DEFAULT_SPACING;
  const sigmaScale = opts.sigmaScale ?? DEFAULT_SIGMA_SCALE;
  const iso = opts.iso ?? defaultIsoLevel(sigmaScale);
  const maxCells = opts.maxCells ?? DEFAULT_MAX_CELLS;
  if (!(h > 0) || !Number.isFinite(h)) throw new RangeError(`spacing must be a positive number, got ${h}`);
  if (!(sigmaScale > 0) || !Number.isFinite(sigmaScale)) throw new RangeError(`sigmaScale must be a positive number, got ${sigmaScale}`);
  if (!(iso > 0) || !Number.isFinite(iso)) throw new RangeError(`iso must be a positive number, got ${iso}`);
  const n = atoms.x.length;
  if (n === 0) throw new RangeError('gaussianDensity: no atoms');
  const cut = cutoffSigmas(iso);

  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  let maxCut = 0;
  const coords = [atoms.x, atoms.y, atoms.z];
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < 3; a++) {
      const v = coords[a]![i]!;
      if (v < lo[a]!) lo[a] = v;
      if (v > hi[a]!) hi[a] = v;
    }
    maxCut = Math.max(maxCut, cut * sigmaScale * atoms.radius[i]!);
  }
  const pad = maxCut + h;
  const origin: [number, number, number] = [lo[0]! - pad, lo[1]! - pad, lo[2]! - pad];
  const dims = [0, 1, 2].map((a) => Math.ceil((hi[a]! - lo[a]! + 2 * pad) / h) + 1) as [number, number, number];
  if (!dims.every(Number.isFinite) || dims[0] * dims[1] * dims[2] > maxCells) throw new SurfaceTooLargeError(dims, maxCells, h);
  const [nx, ny, nz] = dims;
  const values = new Float32Array(nx * ny * nz);

  const window = Math.ceil((2 * maxCut) / h) + 2;
  const ex = new Float64Array(window);
  const ey = new Float64Array(window);
  const ez = new Float64Array(window);
  const dx2 = new Float64Array(window);
  const dy2 = new Float64Array(window);
  const dz2 = new Float64Array(window);
  const axis = (c: number, o: number, size: number, rc: number, inv2s2: number, e: Float64Array, d2: Float64Array): [number, number] => {
    const first = Math.max(0, Math.ceil((c - rc - o) / h));
    const last = Math.min(size - 1, Math.floor((c + rc - o) / h));
    for (let t = first; t <= last; t++) {
      const d = o + t * h - c;
      d2[t - first] = d * d;
      e[t - first] = Math.exp(-d * d * inv2s2);
    }
    return [first, last];
  };

  for (let i = 0; i < n; i++) {
    const sigma = sigmaScale * atoms.radius[i]!;
    if (!(sigma > 0)) continue;
    const rc = cut * sigma;
    const rc2 = rc * rc;
    const inv2s2 = 1 / (2 * sigma * sigma);
    const [x0, x1] = axis(atoms.x[i]!, origin[0], nx, rc, inv2s2, ex, dx2);
    const [y0, y1] = axis(atoms.y[i]!, origin[1], ny, rc, inv2s2, ey, dy2);
    const [z0, z1] = axis(atoms.z[i]!, origin[2], nz, rc, inv2s2, ez, dz2);
    for (let k = z0; k <= z1; k++) {
      const kz = k - z0;
      const fz = ez[kz]!;
      const rz = dz2[kz]!;
      for (let j = y0; j <= y1; j++) {
        const jy = j - y0;
        const ryz = rz + dy2[jy]!;
        if (ryz > rc2) continue;
        const fyz = fz * ey[jy]!;
        const row = (k * ny + j) * nx;
        for (let t = x0; t <= x1; t++) {
          const ix = t - x0;
          if (ryz + dx2[ix]! <= rc2) values[row + t] = values[row + t]! + fyz * ex[ix]!;
        }
      }
    }
  }
  return { dims, origin, spacing: h, values };
}
