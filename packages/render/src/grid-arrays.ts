/**
 * The plain grid (cells and atom list) of a scene's GridData, merged from its z-slabs on first
 * use when it came as slabs (GridData.slabs): the grid renderer's prepacked path never needs it,
 * the WebGL 1 renderer and the page-side packing do.
 */
import { mergeSlabArrays } from '@vizstream/grid';
import type { GridData } from './scene-renderer.ts';

/** grid.cells and grid.atomIndices, merging grid.slabs into them first (once) when present. */
export function gridArrays(grid: GridData): { cells: Uint32Array; atomIndices: Uint32Array } {
  if (grid.slabs) {
    const merged = mergeSlabArrays(grid.dims, grid.slabs);
    grid.cells = merged.cells;
    grid.atomIndices = merged.atomIndices;
    grid.slabs = undefined;
  }
  return { cells: grid.cells, atomIndices: grid.atomIndices };
}
