import type { UniformGrid } from '../src/index.ts';

/** Small deterministic PRNG (mulberry32) so failures reproduce. */
export function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Grid cells (start, count pairs) with a share `fill` of non-empty cells holding 1..3 atoms. */
export function randomCells(dims: [number, number, number], fill: number, seed: number): Uint32Array {
  const next = rng(seed);
  const n = dims[0] * dims[1] * dims[2];
  const cells = new Uint32Array(2 * n);
  for (let c = 0; c < n; c++) cells[2 * c + 1] = next() < fill ? 1 + Math.floor(next() * 3) : 0;
  return cells;
}

export interface Atoms {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
}

export function randomAtoms(n: number, seed: number, box: [number, number, number] = [20, 20, 20], rMin = 0.5, rMax = 2): Atoms {
  const r = rng(seed);
  const atoms = { x: new Float32Array(n), y: new Float32Array(n), z: new Float32Array(n), radii: new Float32Array(n) };
  for (let i = 0; i < n; i++) {
    atoms.x[i] = (r() - 0.5) * box[0];
    atoms.y[i] = (r() - 0.5) * box[1] + 3;
    atoms.z[i] = (r() - 0.5) * box[2] - 7;
    atoms.radii[i] = rMin + r() * (rMax - rMin);
  }
  return atoms;
}

/** Squared distance from a point to cell (i, j, k) of the grid, computed from the grid geometry. */
export function cellDistance2(g: UniformGrid, px: number, py: number, pz: number, i: number, j: number, k: number): number {
  const c = [i, j, k], p = [px, py, pz];
  let d2 = 0;
  for (let a = 0; a < 3; a++) {
    const lo = g.origin[a]! + c[a]! * g.cellSize[a]!;
    const hi = lo + g.cellSize[a]!;
    if (p[a]! < lo) d2 += (lo - p[a]!) ** 2;
    else if (p[a]! > hi) d2 += (p[a]! - hi) ** 2;
  }
  return d2;
}

/** The atom list of cell id, as a plain array. */
export function cellAtoms(g: UniformGrid, id: number): Uint32Array {
  const start = g.cells[2 * id]!, count = g.cells[2 * id + 1]!;
  return g.atomIndices.subarray(start, start + count);
}

/** Binary search in a sorted Uint32Array. */
export function contains(sorted: Uint32Array, v: number): boolean {
  let lo = 0, hi = sorted.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const m = sorted[mid]!;
    if (m === v) return true;
    if (m < v) lo = mid + 1;
    else hi = mid - 1;
  }
  return false;
}

/**
 * Checks that every cell the sphere of every atom overlaps lists that atom. Only the cells around
 * each atom are tested exactly (the rest cannot overlap), so it runs on real structures too.
 * Returns the number of (atom, cell) overlaps found.
 */
export function expectCoverage(g: UniformGrid, atoms: Atoms): number {
  const [nx, ny, nz] = g.dims;
  let overlaps = 0;
  for (let a = 0; a < atoms.x.length; a++) {
    const px = atoms.x[a]!, py = atoms.y[a]!, pz = atoms.z[a]!, r = atoms.radii[a]!;
    // A generous window (one extra cell each side) so an off-by-one in the grid would show.
    const lo = [px - r, py - r, pz - r].map((v, ax) => Math.floor((v - g.origin[ax]!) / g.cellSize[ax]!) - 1);
    const hi = [px + r, py + r, pz + r].map((v, ax) => Math.floor((v - g.origin[ax]!) / g.cellSize[ax]!) + 1);
    for (let k = Math.max(0, lo[2]!); k <= Math.min(nz - 1, hi[2]!); k++) {
      for (let j = Math.max(0, lo[1]!); j <= Math.min(ny - 1, hi[1]!); j++) {
        for (let i = Math.max(0, lo[0]!); i <= Math.min(nx - 1, hi[0]!); i++) {
          if (cellDistance2(g, px, py, pz, i, j, k) <= r * r) {
            overlaps++;
            const id = i + nx * (j + ny * k);
            if (!contains(cellAtoms(g, id), a)) {
              throw new Error(`atom ${a} overlaps cell (${i}, ${j}, ${k}) but is not listed there`);
            }
          }
        }
      }
    }
  }
  return overlaps;
}

/** Structural invariants of a compact grid: prefix-sum starts, sorted unique lists, stats. */
export function expectWellFormed(g: UniformGrid, atomCount: number): void {
  const nCells = g.dims[0] * g.dims[1] * g.dims[2];
  if (g.cells.length !== 2 * nCells) throw new Error(`cells length ${g.cells.length} != 2 × ${nCells}`);
  let expectedStart = 0, nonEmpty = 0, maxPerCell = 0;
  for (let c = 0; c < nCells; c++) {
    const start = g.cells[2 * c]!, count = g.cells[2 * c + 1]!;
    if (start !== expectedStart) throw new Error(`cell ${c} starts at ${start}, expected ${expectedStart}`);
    expectedStart += count;
    if (count > 0) nonEmpty++;
    maxPerCell = Math.max(maxPerCell, count);
    for (let k = 0; k < count; k++) {
      const v = g.atomIndices[start + k]!;
      if (v >= atomCount) throw new Error(`cell ${c} lists atom ${v} of ${atomCount}`);
      if (k > 0 && v <= g.atomIndices[start + k - 1]!) throw new Error(`cell ${c} list is not strictly ascending`);
    }
  }
  if (expectedStart !== g.atomIndices.length) throw new Error(`counts sum to ${expectedStart}, list has ${g.atomIndices.length}`);
  const s = g.stats;
  if (s.references !== g.atomIndices.length) throw new Error(`stats.references ${s.references} != ${g.atomIndices.length}`);
  if (s.nonEmpty !== nonEmpty) throw new Error(`stats.nonEmpty ${s.nonEmpty} != ${nonEmpty}`);
  if (s.maxPerCell !== maxPerCell) throw new Error(`stats.maxPerCell ${s.maxPerCell} != ${maxPerCell}`);
  if (s.cells.join() !== g.dims.join()) throw new Error(`stats.cells ${s.cells} != dims ${g.dims}`);
  if (!(s.buildMs >= 0 && Number.isFinite(s.buildMs))) throw new Error(`stats.buildMs ${s.buildMs}`);
}
