/**
 * Compact uniform grid over spheres (Lagae & Dutré, "Compact, fast and robust grids for ray
 * tracing", 2008), as used for GPU ray casting of space-filling molecules.
 *
 * Layout (no per-cell arrays or objects):
 *   cells       Uint32Array, 2 per cell, cell id = ix + nx * (iy + ny * iz) (x fastest):
 *               cells[2 * id] = start into atomIndices, cells[2 * id + 1] = number of atoms.
 *   atomIndices Uint32Array, the concatenated per-cell atom lists, ascending atom index per cell.
 *
 * Construction is three linear passes: count references per cell, exclusive prefix sum of the
 * counts into the start offsets, fill the atom list (a cursor per cell, reusing a Uint32Array).
 *
 * Assignment:
 *   'bbox'   (default) an atom goes into every cell its axis-aligned bounding box touches
 *            (Pharr & Humphreys): no per-cell test, a few more references.
 *   'sphere' the same cells filtered by an exact sphere–box overlap test (Arvo 1990; Larsson et
 *            al. 2007): squared distance from the centre to the box ≤ r².
 * Every cell the sphere overlaps is referenced in both modes; 'sphere' references are a subset
 * of 'bbox' references.
 */

export type GridAssign = 'bbox' | 'sphere';

export interface GridOptions {
  /** ρ = target number of cells / number of atoms (default 5). Must be in (0, MAX_DENSITY]. */
  density?: number;
  /** Cell assignment (default 'bbox'). */
  assign?: GridAssign;
  /** Upper bound on nx·ny·nz (default 2^24); the resolution is scaled down to fit. */
  maxCells?: number;
  /**
   * Extra margin in Å added to every radius for bounds and assignment (default 0). Use half the
   * quantization step × √3 when the renderer draws dequantized positions but the grid is built
   * from the exact ones.
   */
  margin?: number;
}

export interface GridStats {
  cells: [number, number, number];
  /** Cells holding at least one atom. */
  nonEmpty: number;
  /** Largest number of atoms in one cell. */
  maxPerCell: number;
  /** Length of atomIndices (sum of the per-cell counts). */
  references: number;
  /** Wall time of the build in milliseconds (bounds, resolution and the three passes). */
  buildMs: number;
}

export interface UniformGrid {
  dims: [number, number, number];
  /** Lower corner of the grid box (includes the radii), Å. */
  origin: [number, number, number];
  /** Edge lengths of one cell, Å. The grid box is origin + dims × cellSize. */
  cellSize: [number, number, number];
  /** start, count per cell; x fastest, then y, then z. */
  cells: Uint32Array;
  atomIndices: Uint32Array;
  stats: GridStats;
}

export const DEFAULT_DENSITY = 5;
/** Densities above this are rejected: a thousand cells per atom is already far past useful. */
export const MAX_DENSITY = 1000;
export const DEFAULT_MAX_CELLS = 1 << 24;
/** atomIndices is a Uint32Array indexed by plain numbers; refuse lists that would not fit. */
const MAX_REFERENCES = 0xffffffff;

/** A clock that exists in Node 20, browsers and workers, without requiring DOM or Node typings. */
const clock: { now(): number } =
  (globalThis as { performance?: { now(): number } }).performance ?? { now: () => Date.now() };

export class GridBuildError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'GridBuildError';
  }
}

/**
 * Grid resolution for a box with the given extents and a target number of cells: cells as close
 * to cubes as possible (edge = cbrt(volume / target)), at least one cell per axis. Axes thinner
 * than one cell are fixed at 1 and the remaining cell budget is spread over the other axes, so a
 * flat box does not blow up the cell count.
 */
export function gridResolution(
  extent: [number, number, number],
  targetCells: number,
): [number, number, number] {
  const dims: [number, number, number] = [1, 1, 1];
  if (!(targetCells > 1)) return dims;
  const maxExtent = Math.max(extent[0], extent[1], extent[2]);
  if (!(maxExtent > 0)) return dims;
  const active = [0, 1, 2].filter((a) => extent[a]! > maxExtent * 1e-9);
  const fixed = new Set<number>();
  for (;;) {
    const free = active.filter((a) => !fixed.has(a));
    if (free.length === 0) break;
    let volume = 1;
    for (const a of free) volume *= extent[a]!;
    const perUnit = Math.pow(targetCells / volume, 1 / free.length);
    const thin = free.filter((a) => extent[a]! * perUnit < 1);
    if (thin.length > 0) {
      for (const a of thin) fixed.add(a);
      continue;
    }
    for (const a of free) dims[a] = Math.max(1, Math.round(extent[a]! * perUnit));
    break;
  }
  return dims;
}

function validate(x: Float32Array, y: Float32Array, z: Float32Array, radii: Float32Array): void {
  const n = x.length;
  if (n === 0) throw new GridBuildError('buildGrid: no atoms (need at least one)');
  if (y.length !== n || z.length !== n || radii.length !== n) {
    throw new GridBuildError(
      `buildGrid: array lengths differ (x ${n}, y ${y.length}, z ${z.length}, radii ${radii.length})`,
    );
  }
  for (let i = 0; i < n; i++) {
    const xi = x[i]!, yi = y[i]!, zi = z[i]!, ri = radii[i]!;
    // x - x is NaN for NaN and ±Infinity alike: one test per coordinate.
    if (xi - xi !== 0 || yi - yi !== 0 || zi - zi !== 0) {
      throw new GridBuildError(`buildGrid: atom ${i} has a non-finite coordinate (${xi}, ${yi}, ${zi})`);
    }
    if (!(ri >= 0) || ri === Infinity) {
      throw new GridBuildError(`buildGrid: atom ${i} has an invalid radius ${ri}`);
    }
  }
}

/** Build the compact uniform grid of the spheres (x[i], y[i], z[i], radii[i]). */
export function buildGrid(
  x: Float32Array,
  y: Float32Array,
  z: Float32Array,
  radii: Float32Array,
  opts: GridOptions = {},
): UniformGrid {
  const t0 = clock.now();
  const density = opts.density ?? DEFAULT_DENSITY;
  const assign = opts.assign ?? 'bbox';
  const maxCells = opts.maxCells ?? DEFAULT_MAX_CELLS;
  const margin = opts.margin ?? 0;
  if (typeof density !== 'number' || !Number.isFinite(density) || density <= 0 || density > MAX_DENSITY) {
    throw new GridBuildError(`buildGrid: density must be a number in (0, ${MAX_DENSITY}], got ${density}`);
  }
  if (assign !== 'bbox' && assign !== 'sphere') {
    throw new GridBuildError(`buildGrid: assign must be 'bbox' or 'sphere', got ${String(assign)}`);
  }
  if (!Number.isFinite(maxCells) || maxCells < 1) {
    throw new GridBuildError(`buildGrid: maxCells must be a finite number ≥ 1, got ${maxCells}`);
  }
  if (!Number.isFinite(margin) || margin < 0) {
    throw new GridBuildError(`buildGrid: margin must be a finite number ≥ 0, got ${margin}`);
  }
  validate(x, y, z, radii);
  const n = x.length;

  // Bounds of the spheres (not just the centres).
  let minX = Infinity, minY = Infinity, minZ = Infinity;
  let maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  let maxR = 0;
  for (let i = 0; i < n; i++) {
    const r = radii[i]! + margin;
    const xi = x[i]!, yi = y[i]!, zi = z[i]!;
    if (xi - r < minX) minX = xi - r;
    if (yi - r < minY) minY = yi - r;
    if (zi - r < minZ) minZ = zi - r;
    if (xi + r > maxX) maxX = xi + r;
    if (yi + r > maxY) maxY = yi + r;
    if (zi + r > maxZ) maxZ = zi + r;
    if (r > maxR) maxR = r;
  }
  // A degenerate box (one atom of radius 0, or all atoms on a plane) still needs a volume.
  const span = Math.max(maxX - minX, maxY - minY, maxZ - minZ);
  const minExtent = Math.max(span * 1e-6, maxR * 1e-3, 1e-4);
  const extent: [number, number, number] = [maxX - minX, maxY - minY, maxZ - minZ];
  const lower: [number, number, number] = [minX, minY, minZ];
  for (let a = 0; a < 3; a++) {
    if (extent[a]! < minExtent) {
      lower[a] = lower[a]! - (minExtent - extent[a]!) / 2;
      extent[a] = minExtent;
    }
  }

  let dims = gridResolution(extent, Math.min(n * density, maxCells));
  while (dims[0] * dims[1] * dims[2] > maxCells) {
    // Rounding can overshoot the cap by a little: shrink the largest axis until it fits.
    const a = dims[0] >= dims[1] && dims[0] >= dims[2] ? 0 : dims[1] >= dims[2] ? 1 : 2;
    dims[a] = dims[a]! - 1;
  }
  dims = [Math.max(1, dims[0]), Math.max(1, dims[1]), Math.max(1, dims[2])];
  const [nx, ny, nz] = dims;
  const sx = extent[0] / nx, sy = extent[1] / ny, sz = extent[2] / nz;
  const ox = lower[0], oy = lower[1], oz = lower[2];
  const nCells = nx * ny * nz;
  const exact = assign === 'sphere';

  // Radii are grown by a millionth of a cell so that floating-point rounding at a cell face never
  // drops a cell the sphere touches (the renderer would show a cut there); at worst a cell the
  // sphere is tangent to within that tolerance gets the reference too.
  const geometry: SweepGeometry = {
    x, y, z, radii, pad: margin + 1e-6 * Math.max(sx, sy, sz), exact,
    ox, oy, oz, sx, sy, sz, nx, ny, nz,
  };

  // Pass 1: count references per cell (cursor doubles as the counts, then the fill positions).
  const cursor = new Uint32Array(nCells);
  const references = sweep(geometry, cursor, null);

  // Pass 2: exclusive prefix sum into the start offsets; statistics on the way.
  const cells = new Uint32Array(2 * nCells);
  let start = 0, nonEmpty = 0, maxPerCell = 0;
  for (let c = 0; c < nCells; c++) {
    const count = cursor[c]!;
    cells[2 * c] = start;
    cells[2 * c + 1] = count;
    cursor[c] = start;
    start += count;
    if (count > 0) nonEmpty++;
    if (count > maxPerCell) maxPerCell = count;
  }

  // Pass 3: fill (atoms in ascending order, so each cell's list is sorted).
  const atomIndices = new Uint32Array(references);
  sweep(geometry, cursor, atomIndices);

  return {
    dims: [nx, ny, nz],
    origin: [ox, oy, oz],
    cellSize: [sx, sy, sz],
    cells,
    atomIndices,
    stats: {
      cells: [nx, ny, nz],
      nonEmpty,
      maxPerCell,
      references,
      buildMs: clock.now() - t0,
    },
  };
}

interface SweepGeometry {
  x: Float32Array; y: Float32Array; z: Float32Array; radii: Float32Array;
  /** Added to every radius: the margin option plus the rounding guard. */
  pad: number;
  /** Sphere–box test per cell ('sphere'), or every cell of the bounding box ('bbox'). */
  exact: boolean;
  ox: number; oy: number; oz: number;
  sx: number; sy: number; sz: number;
  nx: number; ny: number; nz: number;
}

/**
 * Visits, for every atom in order, the cells it is assigned to. Without `fill`, counts them into
 * `cursor`; with `fill`, writes the atom at `cursor[cell]++` of `fill`. Returns the number of
 * references. One function for both passes so they cannot disagree; everything hot is a local.
 *
 * The sphere test is Arvo's (squared distance from the centre to the box ≤ r²), separable per
 * axis: dz² is computed once per slab, dy² once per row, so a row is cut short as soon as the
 * partial sum exceeds r².
 */
function sweep(g: SweepGeometry, cursor: Uint32Array, fill: Uint32Array | null): number {
  const { x, y, z, radii, pad, exact, ox, oy, oz, sx, sy, sz, nx, ny, nz } = g;
  const invX = 1 / sx, invY = 1 / sy, invZ = 1 / sz;
  const nxy = nx * ny;
  const n = x.length;
  let references = 0;
  for (let a = 0; a < n; a++) {
    const r = radii[a]! + pad;
    const cx = x[a]!, cy = y[a]!, cz = z[a]!;
    let i0 = Math.floor((cx - r - ox) * invX), i1 = Math.floor((cx + r - ox) * invX);
    let j0 = Math.floor((cy - r - oy) * invY), j1 = Math.floor((cy + r - oy) * invY);
    let k0 = Math.floor((cz - r - oz) * invZ), k1 = Math.floor((cz + r - oz) * invZ);
    if (i0 < 0) i0 = 0;
    if (i1 >= nx) i1 = nx - 1;
    if (j0 < 0) j0 = 0;
    if (j1 >= ny) j1 = ny - 1;
    if (k0 < 0) k0 = 0;
    if (k1 >= nz) k1 = nz - 1;
    const r2 = r * r;
    for (let k = k0; k <= k1; k++) {
      let dz2 = 0;
      if (exact) {
        const lo = oz + k * sz;
        dz2 = cz < lo ? (lo - cz) * (lo - cz) : cz > lo + sz ? (cz - lo - sz) * (cz - lo - sz) : 0;
        if (dz2 > r2) continue;
      }
      for (let j = j0; j <= j1; j++) {
        let dyz2 = dz2;
        if (exact) {
          const lo = oy + j * sy;
          dyz2 += cy < lo ? (lo - cy) * (lo - cy) : cy > lo + sy ? (cy - lo - sy) * (cy - lo - sy) : 0;
          if (dyz2 > r2) continue;
        }
        const row = nx * j + nxy * k;
        for (let i = i0; i <= i1; i++) {
          if (exact) {
            const lo = ox + i * sx;
            const dx2 = cx < lo ? (lo - cx) * (lo - cx) : cx > lo + sx ? (cx - lo - sx) * (cx - lo - sx) : 0;
            if (dyz2 + dx2 > r2) continue;
          }
          if (fill) fill[cursor[row + i]!++] = a;
          else cursor[row + i]!++;
          references++;
        }
      }
    }
    if (references > MAX_REFERENCES) {
      throw new GridBuildError(
        `buildGrid: more than ${MAX_REFERENCES} atom references (cells far smaller than atoms); lower the density`,
      );
    }
  }
  return references;
}
