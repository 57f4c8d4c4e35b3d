/**
 * The client-side grid build on two cores: the load worker builds the lower z-slab of the grid
 * while a second worker (grid-slab-worker.ts) builds the upper one, then the slabs are merged;
 * the result is exactly buildGrid's. The slabs are split where half the atom centres lie below,
 * so both halves take about as long. Small systems, and engines without nested workers, build in
 * one piece here; a failed or broken helper makes this build its slab too. Given the atoms'
 * packed words, each thread also packs its slab for the grid renderer (packSlab), so the page
 * uploads the slabs as they are instead of packing a million atoms on its own thread; then the
 * slabs stay unmerged (the page merges them only for a renderer that reads the plain grid,
 * @vizstream/render gridArrays), which saves the merge (~50 ms for a million atoms) before the
 * first frame.
 */
import { buildGrid, buildGridSlab, gridLayout, mergeGridSlabs, slabStats, type GridOptions, type GridSlab, type UniformGrid } from '@vizstream/grid';
import { packSlab, type SlabCells } from '@vizstream/render/grid-packing';
import type { SlabJob, SlabReply, SlabWarmup, SlabWorkerReady } from './grid-slab-protocol.ts';

export interface ParallelGrid {
  /** The grid; its cells and atomIndices are empty when `slabs` holds it. */
  grid: UniformGrid;
  /** The grid's two z-slabs, not merged (only when words were given and two threads built it); else null. */
  slabs: GridSlab[] | null;
  /** The slabs packed for the grid renderer, in z order; null when no words were given. */
  packed: SlabCells[] | null;
}

/** Below this many atoms one thread builds the grid (the helper's start and copies cost more than they save). */
export const PARALLEL_GRID_MIN_ATOMS = 200_000;

let helper: Worker | null | undefined;
/** Resolves true once the helper has said it is ready, false when it failed first (or there is none). */
let helperReady: Promise<boolean> = Promise.resolve(false);
let nextId = 1;
/** The waiting builds, by job id: the resolver of each one's reply. */
const pending = new Map<number, (r: SlabReply) => void>();

function slabWorker(): Worker | null {
  if (helper !== undefined) return helper;
  helper = null;
  if (typeof Worker === 'undefined') return null;
  try {
    const w = new Worker(new URL('./grid-slab-worker.ts', import.meta.url), { type: 'module', name: 'vizstream-grid-slab' });
    let ready!: (ok: boolean) => void;
    helperReady = new Promise<boolean>((r) => { ready = r; });
    w.onmessage = (e: MessageEvent<SlabReply | SlabWorkerReady>) => {
      if ('ready' in e.data) { ready(true); return; }
      const resolve = pending.get(e.data.id);
      pending.delete(e.data.id);
      resolve?.(e.data);
    };
    const fail = (why: string) => {
      // Every waiting job falls back to a local build; later builds run in one piece.
      for (const [id, resolve] of pending) resolve({ id, error: why });
      pending.clear();
      ready(false);
      helper = null;
      w.terminate();
    };
    w.onerror = (e) => { e.preventDefault(); fail(`grid slab worker failed: ${e.message}`); };
    w.onmessageerror = () => fail('grid slab worker: a message could not be read');
    helper = w;
  } catch {
    helper = null;
  }
  return helper;
}

/**
 * Starts the helper ahead of the first large build, so its start-up is not on that build's clock.
 * A nested worker starts only while the thread that created it is free to run tasks: a job posted
 * before then waits until that thread's own slab is done, so the build gets no second core.
 */
export function warmGridSlabWorker(): void {
  slabWorker();
}

/** Has the helper warm its slab code up (grid-build-warmup.ts); call while no build runs. */
export function warmGridSlabHelperCode(): void {
  const w = slabWorker();
  try {
    w?.postMessage({ warmup: true } satisfies SlabWarmup);
  } catch {
    /* only a warm-up */
  }
}

/**
 * Whether the helper is ready for a job, waiting for it (this thread free meanwhile) at most
 * `capMs`; call before a large build's long synchronous stretch.
 */
export async function gridSlabWorkerReady(capMs: number): Promise<boolean> {
  if (!slabWorker()) return false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const cap = new Promise<boolean>((r) => { timer = setTimeout(() => r(false), capMs); });
  try {
    return await Promise.race([helperReady, cap]);
  } finally {
    clearTimeout(timer);
  }
}

/** The z cell below which half the atom centres lie (at least 1, at most nz - 1). */
function medianSlab(z: Float32Array, originZ: number, cellZ: number, nz: number): number {
  const hist = new Uint32Array(nz);
  for (let i = 0; i < z.length; i++) {
    const k = Math.floor((z[i]! - originZ) / cellZ);
    hist[k < 0 ? 0 : k >= nz ? nz - 1 : k]!++;
  }
  let below = 0;
  for (let k = 0; k < nz; k++) {
    below += hist[k]!;
    if (2 * below >= z.length) return Math.min(Math.max(k + 1, 1), nz - 1);
  }
  return nz >> 1;
}

/**
 * buildGrid(x, y, z, radii, opts), on two threads when that pays; with `words` (sphereWords of
 * the same atoms) also the grid renderer's packed slabs.
 */
export async function buildGridParallel(x: Float32Array, y: Float32Array, z: Float32Array, radii: Float32Array, opts: GridOptions, words: Uint32Array | null = null): Promise<ParallelGrid> {
  const t0 = performance.now();
  const whole = (grid: UniformGrid): ParallelGrid => ({
    grid,
    slabs: null,
    packed: words ? [packSlab({ k0: 0, k1: grid.dims[2], cells: grid.cells, atomIndices: grid.atomIndices }, grid.dims[0] * grid.dims[1], words)] : null,
  });
  const w = x.length >= PARALLEL_GRID_MIN_ATOMS ? slabWorker() : null;
  if (!w) return whole(buildGrid(x, y, z, radii, opts));
  const layout = gridLayout(x, y, z, radii, opts);
  const [nx, ny, nz] = layout.dims;
  if (nz < 2) return whole(mergeGridSlabs(layout, [buildGridSlab(layout, x, y, z, radii, 0, nz)], t0));
  const split = medianSlab(z, layout.origin[2], layout.cellSize[2], nz);
  const id = nextId++;
  const job: SlabJob = { id, layout, x, y, z, radii, k0: split, k1: nz, words };
  const upper = new Promise<SlabReply>((resolve) => pending.set(id, resolve));
  try {
    w.postMessage(job); // copies the arrays: this worker reads them for its own slab meanwhile
  } catch {
    pending.delete(id);
    return whole(mergeGridSlabs(layout, [buildGridSlab(layout, x, y, z, radii, 0, nz)], t0));
  }
  const lower = buildGridSlab(layout, x, y, z, radii, 0, split);
  const lowerPack = words ? packSlab(lower, nx * ny, words) : null;
  const reply = await upper;
  const top = 'slab' in reply ? reply.slab : buildGridSlab(layout, x, y, z, radii, split, nz);
  let topPack: SlabCells | null = null;
  if (words) topPack = 'slab' in reply && reply.packed ? reply.packed : packSlab(top, nx * ny, words);
  if (!lowerPack || !topPack) return { grid: mergeGridSlabs(layout, [lower, top], t0), slabs: null, packed: null };
  const slabs = [lower, top];
  const grid: UniformGrid = {
    dims: [nx, ny, nz], origin: [...layout.origin], cellSize: [...layout.cellSize],
    cells: new Uint32Array(0), atomIndices: new Uint32Array(0), // in `slabs`
    stats: slabStats(layout.dims, slabs, t0),
  };
  return { grid, slabs, packed: [lowerPack, topPack] };
}
