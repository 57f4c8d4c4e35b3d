/**
 * Nearest atom to a point, measured to the atom's surface (distance − radius), through a uniform
 * hash of the atoms into cubic bins searched ring by ring: after ring r every atom not yet seen is
 * at least r · bin − maxRadius away, so the search stops as soon as the best score is below that.
 */
import type { DensityAtoms } from './density.ts';

export class NearestAtom {
  private readonly origin: [number, number, number];
  private readonly dims: [number, number, number];
  private readonly bin: number;
  private readonly starts: Uint32Array;
  private readonly order: Uint32Array;
  private readonly maxRadius: number;

  constructor(
    private readonly atoms: DensityAtoms,
    bin = 2.5,
  ) {
    const n = atoms.x.length;
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    const c = [atoms.x, atoms.y, atoms.z];
    let maxRadius = 0;
    for (let i = 0; i < n; i++) {
      for (let a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a]!, c[a]![i]!);
        hi[a] = Math.max(hi[a]!, c[a]![i]!);
      }
      maxRadius = Math.max(maxRadius, atoms.radius[i]!);
    }
    // keep the bin count near the atom count at most
    let size = bin;
    const count = (s: number) => [0, 1, 2].reduce((p, a) => p * (Math.floor((hi[a]! - lo[a]!) / s) + 1), 1);
    while (count(size) > Math.max(64, 2 * n)) size *= 1.5;
    this.bin = size;
    this.maxRadius = maxRadius;
    this.origin = [lo[0]!, lo[1]!, lo[2]!];
    this.dims = [0, 1, 2].map((a) => Math.floor((hi[a]! - lo[a]!) / size) + 1) as [number, number, number];
    const cells = this.dims[0] * this.dims[1] * this.dims[2];
    const cellOf = new Uint32Array(n);
    const starts = new Uint32Array(cells + 1);
    for (let i = 0; i < n; i++) {
      const cell = this.cellIndex(this.binOf(atoms.x[i]!, 0), this.binOf(atoms.y[i]!, 1), this.binOf(atoms.z[i]!, 2));
      cellOf[i] = cell;
      starts[cell + 1]!++;
    }
    for (let k = 0; k < cells; k++) starts[k + 1] = starts[k + 1]! + starts[k]!;
    const fill = starts.slice(0, cells);
    const order = new Uint32Array(n);
    for (let i = 0; i < n; i++) order[fill[cellOf[i]!]!++] = i;
    this.starts = starts;
    this.order = order;
  }

  private binOf(v: number, axis: number): number {
    const b = Math.floor((v - this.origin[axis]!) / this.bin);
    return Math.min(this.dims[axis]! - 1, Math.max(0, b));
  }

  private cellIndex(i: number, j: number, k: number): number {
    return (k * this.dims[1] + j) * this.dims[0] + i;
  }

  /** Index of the atom whose surface is nearest to (px, py, pz); ties go to the lower index. */
  query(px: number, py: number, pz: number): number {
    const { x, y, z, radius } = this.atoms;
    const [dx, dy, dz] = this.dims;
    // distance from the point to the grid's box, so points outside it still get a valid bound
    const outside = Math.hypot(
      Math.max(0, this.origin[0] - px, px - (this.origin[0] + dx * this.bin)),
      Math.max(0, this.origin[1] - py, py - (this.origin[1] + dy * this.bin)),
      Math.max(0, this.origin[2] - pz, pz - (this.origin[2] + dz * this.bin)),
    );
    const bi = this.binOf(px, 0);
    const bj = this.binOf(py, 1);
    const bk = this.binOf(pz, 2);
    const maxRing = Math.max(bi, dx - 1 - bi, bj, dy - 1 - bj, bk, dz - 1 - bk);
    let best = -1;
    let bestScore = Infinity;
    for (let r = 0; r <= maxRing; r++) {
      for (let k = Math.max(0, bk - r); k <= Math.min(dz - 1, bk + r); k++) {
        for (let j = Math.max(0, bj - r); j <= Math.min(dy - 1, bj + r); j++) {
          const shell = Math.abs(k - bk) === r || Math.abs(j - bj) === r;
          for (let i = Math.max(0, bi - r); i <= Math.min(dx - 1, bi + r); i++) {
            if (!shell && Math.abs(i - bi) !== r) continue;
            const cell = this.cellIndex(i, j, k);
            for (let t = this.starts[cell]!; t < this.starts[cell + 1]!; t++) {
              const a = this.order[t]!;
              const ex = x[a]! - px;
              const ey = y[a]! - py;
              const ez = z[a]! - pz;
              const score = Math.sqrt(ex * ex + ey * ey + ez * ez) - radius[a]!;
              if (score < bestScore || (score === bestScore && a < best)) {
                bestScore = score;
                best = a;
              }
            }
          }
        }
      }
      if (best >= 0 && bestScore <= Math.max(outside, r * this.bin) - this.maxRadius) break;
    }
    return best;
  }
}
