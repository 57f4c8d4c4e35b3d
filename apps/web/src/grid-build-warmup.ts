/**
 * JIT warm-up of the client-side grid build: a page's workers are fresh, and their first large
 * build would run its hot loops in V8's baseline tiers (interpreter, Liftoff for the WebAssembly
 * kernel) until they are optimized part-way through. A small synthetic build through the same
 * functions, run once while the workers are idle after the page's first structure, gets them
 * optimized before the user opens a large one. It runs as separate tasks (a load that arrives
 * meanwhile waits for one step at most) and never before the first load, which it would delay.
 * Deterministic data, nothing kept, errors ignored (it only warms).
 */
import { buildGridSlab, gridLayout, slabStats } from '@vizstream/grid';
import { assemblePrepacked, octantDistanceCodesOfSlabs, packSlab, sphereWords } from '@vizstream/render/grid-packing';
import { quantizePositions } from '@vizstream/codec';

/** Atoms of the synthetic build (~10 ms): its grid is wide enough (≥ 16 cells) for the WebAssembly kernel. */
const WARMUP_ATOMS = 24_000;

export interface WarmupAtoms {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
}

/** A shell of atoms (as a capsid's), spread by a fixed linear congruential sequence. */
export function warmupAtoms(n = WARMUP_ATOMS): WarmupAtoms {
  const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n), radii = new Float32Array(n);
  let s = 12345;
  const next = (): number => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296);
  for (let i = 0; i < n; i++) {
    const u = 2 * next() - 1, t = 2 * Math.PI * next(), r = 60 + 8 * next();
    const w = Math.sqrt(1 - u * u);
    x[i] = r * w * Math.cos(t);
    y[i] = r * w * Math.sin(t);
    z[i] = r * u;
    radii[i] = 1.2 + 0.8 * next();
  }
  return { x, y, z, radii };
}

/** The load worker's part as steps: words, layout, both slabs packed, octant codes, assembly. */
export function gridBuildWarmupSteps(): (() => void)[] {
  const a = warmupAtoms();
  const lo: [number, number, number] = [-70, -70, -70], hi: [number, number, number] = [70, 70, 70];
  const layout = gridLayout(a.x, a.y, a.z, a.radii, {});
  const [nx, ny, nz] = layout.dims;
  const split = nz >> 1;
  let words: Uint32Array = new Uint32Array(0);
  let radiusScale = 0;
  const slabs: ReturnType<typeof buildGridSlab>[] = [];
  const packed: ReturnType<typeof packSlab>[] = [];
  return [
    () => { const w = sphereWords(quantizePositions(a.x, a.y, a.z, lo, hi), a.radii); words = w.words; radiusScale = w.radiusScale; },
    () => { slabs.push(buildGridSlab(layout, a.x, a.y, a.z, a.radii, 0, split)); },
    () => { slabs.push(buildGridSlab(layout, a.x, a.y, a.z, a.radii, split, nz)); slabStats(layout.dims, slabs); },
    () => { for (const s of slabs) packed.push(packSlab(s, nx * ny, words)); },
    () => { assemblePrepacked(layout.dims, packed, octantDistanceCodesOfSlabs(layout.dims, packed), radiusScale, true); },
  ];
}

/** The slab helper's part as steps: one slab built, then packed. */
export function slabBuildWarmupSteps(): (() => void)[] {
  const a = warmupAtoms();
  const layout = gridLayout(a.x, a.y, a.z, a.radii, {});
  const [nx, ny, nz] = layout.dims;
  let slab: ReturnType<typeof buildGridSlab> | null = null;
  return [
    () => { slab = buildGridSlab(layout, a.x, a.y, a.z, a.radii, nz >> 1, nz); },
    () => { if (slab) packSlab(slab, nx * ny, new Uint32Array(2 * a.x.length)); },
  ];
}

/** Runs the steps one task each (setTimeout 0), stopping at the first error. */
export function runSteps(steps: (() => void)[]): void {
  let i = 0;
  const next = (): void => {
    if (i >= steps.length) return;
    try {
      steps[i++]!();
    } catch {
      return; // only a warm-up
    }
    setTimeout(next, 0);
  };
  setTimeout(next, 0);
}
