/** Messages between the load worker and its grid-slab worker (grid-build-parallel.ts). */
import type { GridLayout, GridSlab } from '@vizstream/grid';
import type { SlabCells } from '@vizstream/render/grid-packing';

export interface SlabJob {
  id: number;
  layout: GridLayout;
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
  k0: number;
  k1: number;
  /** The atoms' packed words (sphereWords): pack the slab too; null: the grid slab only. */
  words: Uint32Array | null;
}

export type SlabReply = { id: number; slab: GridSlab; packed: SlabCells | null } | { id: number; error: string };

/** Posted once by the grid-slab worker when its module has run: it takes jobs from now on. */
export interface SlabWorkerReady { ready: true }

/** Sent once by the load worker while idle: run the warm-up build (grid-build-warmup.ts). */
export interface SlabWarmup { warmup: true }
