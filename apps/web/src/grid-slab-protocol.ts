/** Messages between the load worker and its grid-slab worker (grid-build-parallel.ts). */
import type { GridLayout, GridSlab } from '@vizstream/grid';

export interface SlabJob {
  id: number;
  layout: GridLayout;
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
  k0: number;
  k1: number;
}

export type SlabReply = { id: number; slab: GridSlab } | { id: number; error: string };
