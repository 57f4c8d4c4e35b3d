/**
 * Gaussian density of a set of atoms on a regular grid, computed slab by slab (z-slabs), so a
 * million-atom assembly at 1024³ never needs the whole grid in memory:
 *
 *   ρ(p) = Σ_i exp(−|p − a_i|² / (2 σ_i²)),  σ_i = hypot(sigmaScale · r_i, voxel / 2)
 *
 * (the voxel term keeps every atom resolved at coarse voxels), each kernel cut at `cutoff` σ_i.
 * Grid point (i, j, k) sits at origin + ((i, j, k) + 0.5) · voxel (cell centres, like the raw
 * volumes' unit coordinates). Stored as f = 1 − exp(−ρ / rho0) ∈ [0, 1): smooth, saturating
 * inside the molecule, exactly 0 far from every atom — mostly empty space for a virus capsid.
 * packages/surface's gaussianDensity builds the whole grid at once (for surfaces), so this is
 * the streaming sibling; atoms are sorted by z once and each slab visits only its atoms.
 */
import { VolumeError, type Vec3, type VolumeData } from './model.ts';

export interface DensityAtoms {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  /** Radius per atom, Å. */
  radius: Float32Array;
}

export interface AtomDensityOptions {
  /** Grid points per axis: the voxel is the smallest cube that fits the padded box (isotropic). */
  dims?: Vec3;
  /** Voxel edge, Å (instead of dims). */
  voxel?: number;
  /** Gaussian width as a fraction of the radius (default 0.5). */
  sigmaScale?: number;
  /** Kernel cut-off in σ (default 3). */
  cutoff?: number;
  /** Density that maps to 1 − 1/e (default 1). */
  rho0?: number;
}

export interface AtomDensityGrid {
  dims: Vec3;
  origin: Vec3;
  voxel: number;
}

export class AtomDensity {
  readonly grid: AtomDensityGrid;
  private readonly order: Uint32Array;
  private readonly sortedZ: Float64Array;
  private readonly sigma: Float64Array;
  private readonly cut: number;
  private readonly rho0: number;
  private readonly maxReach: number;

  constructor(private readonly atoms: DensityAtoms, opts: AtomDensityOptions = {}) {
    const n = atoms.x.length;
    if (n === 0) throw new VolumeError('atom density', 'no atoms');
    const sigmaScale = opts.sigmaScale ?? 0.5;
    this.cut = opts.cutoff ?? 3;
    this.rho0 = opts.rho0 ?? 1;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    let rMax = 0;
    const c = [atoms.x, atoms.y, atoms.z];
    for (let i = 0; i < n; i++) {
      for (let a = 0; a < 3; a++) {
        const v = c[a]![i]!;
        if (v < lo[a]!) lo[a] = v;
        if (v > hi[a]!) hi[a] = v;
      }
      if (atoms.radius[i]! > rMax) rMax = atoms.radius[i]!;
    }
    // The voxel depends on the padding and the padding on the voxel (σ has a voxel term): two passes settle it.
    let voxel = opts.voxel ?? 1;
    let dims: Vec3 = opts.dims ?? [1, 1, 1];
    for (let pass = 0; pass < 3; pass++) {
      const pad = this.cut * Math.hypot(sigmaScale * rMax, voxel / 2);
      const ext = [0, 1, 2].map((a) => hi[a]! - lo[a]! + 2 * pad);
      if (opts.dims) voxel = Math.max(...ext.map((e, a) => e / opts.dims![a]!));
      else if (opts.voxel) dims = ext.map((e) => Math.max(1, Math.ceil(e / voxel))) as Vec3;
      else throw new VolumeError('atom density', 'give dims or voxel');
    }
    if (!(voxel > 0) || !Number.isFinite(voxel)) throw new VolumeError('atom density', `bad voxel size ${voxel}`);
    const origin = [0, 1, 2].map((a) => (lo[a]! + hi[a]!) / 2 - (dims[a]! * voxel) / 2) as Vec3;
    this.grid = { dims, origin, voxel };
    this.sigma = new Float64Array(n);
    let sMax = 0;
    for (let i = 0; i < n; i++) {
      this.sigma[i] = Math.hypot(sigmaScale * atoms.radius[i]!, voxel / 2);
      if (this.sigma[i]! > sMax) sMax = this.sigma[i]!;
    }
    this.maxReach = this.cut * sMax;
    const idx = Array.from({ length: n }, (_, i) => i);
    idx.sort((a, b) => atoms.z[a]! - atoms.z[b]! || a - b);
    this.order = Uint32Array.from(idx);
    this.sortedZ = Float64Array.from(idx, (i) => atoms.z[i]!);
  }

  private lowerBound(v: number): number {
    let lo = 0, hi = this.sortedZ.length;
    while (lo < hi) {
      const m = (lo + hi) >> 1;
      if (this.sortedZ[m]! < v) lo = m + 1;
      else hi = m;
    }
    return lo;
  }

  /** Writes grid points z in [z0, z1) into `out` (length nx·ny·(z1 − z0), x fastest). */
  fillSlab(z0: number, z1: number, out: VolumeData): void {
    const [nx, ny] = this.grid.dims;
    const { origin, voxel: h } = this.grid;
    const slice = nx * ny;
    const rho = new Float64Array(slice * (z1 - z0));
    const { x: X, y: Y, z: Z } = this.atoms;
    const zLo = origin[2] + (z0 + 0.5) * h - this.maxReach;
    const zHi = origin[2] + (z1 - 0.5) * h + this.maxReach;
    const gx = new Float64Array(nx), gy = new Float64Array(ny), gz = new Float64Array(z1 - z0);
    for (let s = this.lowerBound(zLo); s < this.sortedZ.length && this.sortedZ[s]! <= zHi; s++) {
      const i = this.order[s]!;
      const sg = this.sigma[i]!;
      const r = this.cut * sg;
      const k = -1 / (2 * sg * sg);
      const range = (p: number, o: number, lo0: number, hi0: number): [number, number] => [
        Math.max(lo0, Math.ceil((p - r - o) / h - 0.5)),
        Math.min(hi0 - 1, Math.floor((p + r - o) / h - 0.5)),
      ];
      const [x0, x1] = range(X[i]!, origin[0], 0, nx);
      const [y0, y1] = range(Y[i]!, origin[1], 0, ny);
      const [w0, w1] = range(Z[i]!, origin[2], z0, z1);
      if (x0 > x1 || y0 > y1 || w0 > w1) continue;
      for (let x = x0; x <= x1; x++) { const d = origin[0] + (x + 0.5) * h - X[i]!; gx[x] = Math.exp(k * d * d); }
      for (let y = y0; y <= y1; y++) { const d = origin[1] + (y + 0.5) * h - Y[i]!; gy[y] = Math.exp(k * d * d); }
      for (let z = w0; z <= w1; z++) { const d = origin[2] + (z + 0.5) * h - Z[i]!; gz[z - z0] = Math.exp(k * d * d); }
      for (let z = w0; z <= w1; z++) {
        const fz = gz[z - z0]!;
        for (let y = y0; y <= y1; y++) {
          const fyz = fz * gy[y]!;
          const row = (z - z0) * slice + y * nx;
          for (let x = x0; x <= x1; x++) rho[row + x]! += fyz * gx[x]!;
        }
      }
    }
    const top = out instanceof Uint8Array ? 255 : out instanceof Uint16Array ? 65535 : 0;
    for (let j = 0; j < rho.length; j++) {
      const f = 1 - Math.exp(-rho[j]! / this.rho0);
      out[j] = top === 0 ? f : Math.round(f * top);
    }
  }

  /** f at grid point (x, y, z) by the plain sum over every atom within the cut-off (for tests). */
  value(x: number, y: number, z: number): number {
    const { origin, voxel: h } = this.grid;
    const p = [origin[0] + (x + 0.5) * h, origin[1] + (y + 0.5) * h, origin[2] + (z + 0.5) * h];
    let rho = 0;
    for (let i = 0; i < this.atoms.x.length; i++) {
      const d2 = (p[0]! - this.atoms.x[i]!) ** 2 + (p[1]! - this.atoms.y[i]!) ** 2 + (p[2]! - this.atoms.z[i]!) ** 2;
      const s = this.sigma[i]!;
      // Separable cut: each axis within cutoff·σ (a cube, like fillSlab).
      if ([0, 1, 2].some((a) => Math.abs(p[a]! - [this.atoms.x, this.atoms.y, this.atoms.z][a]![i]!) > this.cut * s)) continue;
      rho += Math.exp(-d2 / (2 * s * s));
    }
    return 1 - Math.exp(-rho / this.rho0);
  }
}
