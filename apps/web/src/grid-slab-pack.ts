/**
 * One z-slab of a client-side grid packed for the grid renderer (@vizstream/render/grid-packing
 * packCells), on the thread that built the slab: the load worker or its grid-slab worker.
 */
import type { GridSlab } from '@vizstream/grid';
import { packCells, type PackedCells } from '@vizstream/render/grid-packing';

/** A packed z-slab of the grid (cells k0 ≤ iz < k1), pairs counted from the slab's start. */
export type SlabPack = PackedCells & { k0: number; k1: number };

/** One slab packed: its cells against its own atom list; `layer` = nx · ny. */
export function packSlab(slab: Pick<GridSlab, 'k0' | 'k1' | 'cells' | 'atomIndices'>, layer: number, words: Uint32Array): SlabPack {
  return { ...packCells(slab.cells, slab.atomIndices, layer * (slab.k1 - slab.k0), words), k0: slab.k0, k1: slab.k1 };
}
