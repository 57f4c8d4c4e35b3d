export {
  buildGrid,
  gridLayout,
  buildGridSlab,
  mergeGridSlabs,
  mergeSlabArrays,
  slabStats,
  gridResolution,
  GridBuildError,
  DEFAULT_DENSITY,
  DEFAULT_MAX_CELLS,
  MAX_DENSITY,
} from './uniformGrid.ts';
export type { GridAssign, GridLayout, GridOptions, GridSlab, GridStats, SlabArrays, UniformGrid } from './uniformGrid.ts';
export {
  texture2DLayout,
  texelCoord,
  packCells,
  packAtomList,
  packAtoms,
  packAtomsQuantized,
  packColors,
  GridPackingError,
  FLOAT_EXACT_LIMIT,
} from './gridPacking.ts';
export type { Texture2DLayout, PackedTexture } from './gridPacking.ts';
export { castRay, raySphere, rayBox } from './gridTraversal.ts';
export type { GridGeometry, RayHit } from './gridTraversal.ts';
export { emptySpaceDistance, DEFAULT_MAX_EMPTY_DISTANCE } from './emptySpace.ts';
export { emptySpaceOctantDistance, DEFAULT_MAX_OCTANT_DISTANCE } from './emptySpaceOctant.ts';
