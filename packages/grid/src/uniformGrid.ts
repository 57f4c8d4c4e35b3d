/**
 * Compact uniform grid over spheres (Lagae & Dutré, "Compact, fast and robust grids for ray
 * tracing", 2008), as used for GPU ray casting of space-filling molecules.
 *
 * Layout (no per-cell arrays or objects):
 *   cells       Uint32Array, 2 per cell, cell id = ix + nx * (iy + ny * iz) (x fastest):
 *               cells[2 * id] = start into atomIndices, cells[2 * id + 1] = number of atoms.
 *   atomIndices Uint32Array, the concatenated per-cell atom lists, ascending atom index per cell.
 *
 * Construction is three linear passes: find every atom's cells (counted per cell, and recorded in
 * atom order, so the tests run once), exclusive prefix sum of the counts into the start offsets,
 * scatter the recorded references into the atom list (a cursor per cell, reusing a Uint32Array).
 * The cells may be built in z-slabs on several threads (gridLayout, buildGridSlab, mergeGridSlabs).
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

/**
 * Where the cells of a grid lie, and how atoms are assigned to them: everything a build needs
 * besides the atoms. Plain numbers, so it can be posted to another worker that builds a slab.
 */
export interface GridLayout {
  dims: [number, number, number];
  origin: [number, number, number];
  cellSize: [number, number, number];
  /** Added to every radius for assignment: the margin option plus a rounding guard. */
  pad: number;
  /** Exact sphere–box test ('sphere') or the bounding box's cells ('bbox'). */
  exact: boolean;
}

/**
 * The cells with z index in [k0, k1) of a grid (a slab): `cells` for those cells only (2 per
 * cell, ids relative to the slab's first cell), starts into the slab's own `atomIndices`.
 */
export interface GridSlab {
  k0: number;
  k1: number;
  cells: Uint32Array;
  atomIndices: Uint32Array;
  nonEmpty: number;
  maxPerCell: number;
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
  const layout = gridLayout(x, y, z, radii, opts);
  return mergeGridSlabs(layout, [buildGridSlab(layout, x, y, z, radii, 0, layout.dims[2])], t0);
}

/**
 * The layout buildGrid uses for these spheres and options (bounds of the spheres, resolution
 * from the density). Validates the input as buildGrid does.
 */
export function gridLayout(
  x: Float32Array,
  y: Float32Array,
  z: Float32Array,
  radii: Float32Array,
  opts: GridOptions = {},
): GridLayout {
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
  // Radii are grown by a millionth of a cell so that floating-point rounding at a cell face never
  // drops a cell the sphere touches (the renderer would show a cut there); at worst a cell the
  // sphere is tangent to within that tolerance gets the reference too.
  return {
    dims: [nx, ny, nz],
    origin: [lower[0], lower[1], lower[2]],
    cellSize: [sx, sy, sz],
    pad: margin + 1e-6 * Math.max(sx, sy, sz),
    exact: assign === 'sphere',
  };
}

/**
 * The slab of cells k0 ≤ iz < k1 of the grid of `layout` (the same spheres gridLayout saw):
 * exactly those cells of the full build, with starts into the slab's own atom list. Slabs of
 * one layout can be built on different threads and merged with mergeGridSlabs.
 */
export function buildGridSlab(
  layout: GridLayout,
  x: Float32Array,
  y: Float32Array,
  z: Float32Array,
  radii: Float32Array,
  k0: number,
  k1: number,
): GridSlab {
  const [nx, ny, nz] = layout.dims;
  if (!(Number.isInteger(k0) && Number.isInteger(k1) && 0 <= k0 && k0 < k1 && k1 <= nz)) {
    throw new GridBuildError(`buildGridSlab: slab ${k0}..${k1} is not within the grid's 0..${nz} z cells`);
  }
  if (y.length !== x.length || z.length !== x.length || radii.length !== x.length) {
    throw new GridBuildError(`buildGridSlab: array lengths differ (x ${x.length}, y ${y.length}, z ${z.length}, radii ${radii.length})`);
  }
  const n = x.length;
  const [ox, oy, oz] = layout.origin;
  const [sx, sy, sz] = layout.cellSize;
  const nCells = nx * ny * (k1 - k0);
  const geometry: SweepGeometry = {
    x, y, z, radii, pad: layout.pad, exact: layout.exact,
    ox, oy, oz, sx, sy, sz, nx, ny, k0, k1,
  };

  // Pass 1: the cells of every atom, in atom order (`refs.cells`, atom a's run ending at
  // refs.atomEnd[a]), counted per cell into `cursor`.
  const cursor = new Uint32Array(nCells);
  const refs = sweep(geometry, cursor);
  const references = refs.count;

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

  // Pass 3: scatter the recorded references (atoms in ascending order, so each cell's list is sorted).
  const atomIndices = new Uint32Array(references);
  const refCells = refs.cells, atomEnd = refs.atomEnd;
  for (let a = 0, r = 0; a < n; a++) {
    for (const end = atomEnd[a]!; r < end; r++) atomIndices[cursor[refCells[r]!]!++] = a;
  }

  return { k0, k1, cells, atomIndices, nonEmpty, maxPerCell };
}

/**
 * The grid of z-slabs built by buildGridSlab over one layout (in z order, covering every z
 * cell): the slabs' cells and atom lists joined (mergeSlabArrays) and their statistics
 * (slabStats), exactly buildGrid's result. `t0` is the build's start (for buildMs).
 */
export function mergeGridSlabs(layout: GridLayout, slabs: readonly GridSlab[], t0: number = clock.now()): UniformGrid {
  const { cells, atomIndices } = mergeSlabArrays(layout.dims, slabs);
  return {
    dims: [...layout.dims],
    origin: [...layout.origin],
    cellSize: [...layout.cellSize],
    cells,
    atomIndices,
    stats: slabStats(layout.dims, slabs, t0),
  };
}

/** A z-slab's cells (2 u32 per cell: start into its own atom list, count) and that list. */
export interface SlabArrays {
  k0: number;
  k1: number;
  cells: Uint32Array;
  atomIndices: Uint32Array;
}

/** Throws unless the slabs continue one another from z cell 0 to nz with cells for every z layer. */
function checkSlabs(dims: readonly [number, number, number], slabs: readonly SlabArrays[]): void {
  const [nx, ny, nz] = dims;
  let k = 0;
  for (const s of slabs) {
    if (s.k0 !== k || s.k1 <= s.k0 || s.cells.length !== 2 * nx * ny * (s.k1 - s.k0)) {
      throw new GridBuildError(`mergeGridSlabs: slab ${s.k0}..${s.k1} (${s.cells.length / 2} cells) does not continue at z cell ${k} of ${nx}×${ny}×${nz}`);
    }
    k = s.k1;
  }
  if (k !== nz) throw new GridBuildError(`mergeGridSlabs: the slabs end at z cell ${k}, the grid has ${nz}`);
}

/**
 * The whole grid's `cells` and `atomIndices` from its z-slabs (one slab: its own arrays, not
 * copied): each slab's list appended, its starts shifted by the references before it.
 */
export function mergeSlabArrays(dims: readonly [number, number, number], slabs: readonly SlabArrays[]): { cells: Uint32Array; atomIndices: Uint32Array } {
  checkSlabs(dims, slabs);
  if (slabs.length === 1) return { cells: slabs[0]!.cells, atomIndices: slabs[0]!.atomIndices };
  let references = 0;
  for (const s of slabs) references += s.atomIndices.length;
  const cells = new Uint32Array(2 * dims[0] * dims[1] * dims[2]);
  const atomIndices = new Uint32Array(references);
  let c = 0, r = 0;
  for (const s of slabs) {
    cells.set(s.cells, c);
    for (let i = c; i < c + s.cells.length; i += 2) cells[i] = cells[i]! + r;
    atomIndices.set(s.atomIndices, r);
    c += s.cells.length;
    r += s.atomIndices.length;
  }
  return { cells, atomIndices };
}

/** The statistics of the grid the slabs make up (no merge needed); `t0` is the build's start. */
export function slabStats(dims: readonly [number, number, number], slabs: readonly GridSlab[], t0: number = clock.now()): GridStats {
  checkSlabs(dims, slabs);
  let nonEmpty = 0, maxPerCell = 0, references = 0;
  for (const s of slabs) {
    nonEmpty += s.nonEmpty;
    references += s.atomIndices.length;
    if (s.maxPerCell > maxPerCell) maxPerCell = s.maxPerCell;
  }
  return { cells: [dims[0], dims[1], dims[2]], nonEmpty, maxPerCell, references, buildMs: clock.now() - t0 };
}

interface SweepGeometry {
  x: Float32Array; y: Float32Array; z: Float32Array; radii: Float32Array;
  /** Added to every radius: the margin option plus the rounding guard. */
  pad: number;
  /** Sphere–box test per cell ('sphere'), or every cell of the bounding box ('bbox'). */
  exact: boolean;
  ox: number; oy: number; oz: number;
  sx: number; sy: number; sz: number;
  nx: number; ny: number;
  /** The slab: z cells k0 ≤ iz < k1; cell ids relative to its first cell. */
  k0: number; k1: number;
}

/**
 * Visits, for every atom in order, the cells it is assigned to: counts them into `cursor` and
 * records them (cell ids in atom order, atom a's run ending at atomEnd[a]), so the fill pass only
 * scatters instead of repeating the tests. Everything hot is a local.
 *
 * The sphere test is Arvo's (squared distance from the centre to the box ≤ r²), separable per
 * axis: dz² is computed once per slab, dy² once per row, so a row is cut short as soon as the
 * partial sum exceeds r².
 */
function sweep(g: SweepGeometry, cursor: Uint32Array): { cells: Uint32Array; atomEnd: Uint32Array; count: number } {
  const { x, y, z, radii, pad, exact, ox, oy, oz, sx, sy, sz, nx, ny, k0: slab0, k1: slab1 } = g;
  const invX = 1 / sx, invY = 1 / sy, invZ = 1 / sz;
  const nxy = nx * ny;
  const n = x.length;
  let references = 0;
  // Grown by half when full; about 5 references per atom at the default density.
  let rec = new Uint32Array(Math.max(1024, 8 * n));
  const atomEnd = new Uint32Array(n);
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
    if (k0 < slab0) k0 = slab0;
    if (k1 >= slab1) k1 = slab1 - 1;
    const r2 = r * r;
    // At most the bounding box's cells; make room for them before the loops.
    const most = (i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1);
    if (most > 0 && references + most > rec.length) {
      const grown = new Uint32Array(Math.max(Math.ceil(rec.length * 1.5), references + most));
      grown.set(rec.subarray(0, references));
      rec = grown;
    }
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
        const row = nx * j + nxy * (k - slab0);
        for (let i = i0; i <= i1; i++) {
          if (exact) {
            const lo = ox + i * sx;
            const dx2 = cx < lo ? (lo - cx) * (lo - cx) : cx > lo + sx ? (cx - lo - sx) * (cx - lo - sx) : 0;
            if (dyz2 + dx2 > r2) continue;
          }
          cursor[row + i]!++;
          rec[references++] = row + i;
        }
      }
    }
    atomEnd[a] = references;
    if (references > MAX_REFERENCES) {
      throw new GridBuildError(
        `buildGrid: more than ${MAX_REFERENCES} atom references (cells far smaller than atoms); lower the density`,
      );
    }
  }
  return { cells: rec, atomEnd, count: references };
}
