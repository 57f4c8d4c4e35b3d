/**
 * The worker-safe part of the grid renderer's data preparation (no WebGL, no DOM): the packed
 * sphere layout built slab by slab (packed-grid.ts) and the octant empty-space codes
 * (empty-space-wasm.ts). Imported as `@vizstream/render/grid-packing` by the page's load worker.
 */
export { PAIR_BASE_ALIGN, sphereWords, pairCount, packCells, packSlab, assemblePrepacked, pairBases, placedPairs, prepackedPairSpan, validatePrepacked, type SphereWords, type PackedCells, type SlabCells, type PackedSlab, type PrepackedGrid, type PlacedPairs } from './packed-grid.ts';
export { octantDistanceCodes, octantDistanceCodesOfSlabs, OCTANT_CODE_DISTANCES, type CellSlab } from './empty-space-wasm.ts';
