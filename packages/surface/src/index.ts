/**
 * @vizstream/surface — molecular surfaces on the server (or in a worker): Gaussian density of a
 * selection on a grid, marching cubes, normals from the density gradient, colours from the nearest
 * atom, quantized into the codec's mesh message. Pure TypeScript (no DOM, no Node built-ins).
 */
export {
  gaussianDensity,
  defaultIsoLevel,
  cutoffSigmas,
  DEFAULT_SPACING,
  DEFAULT_SIGMA_SCALE,
  DEFAULT_MAX_CELLS,
  KERNEL_CUTOFF_FRACTION,
  type DensityAtoms,
  type DensityOptions,
  type DensityGrid,
} from './density.ts';
export { SurfaceTooLargeError } from './errors.ts';
export { marchingCubes, type IsoSurface } from './marching-cubes.ts';
export { TRI_OFFSETS, TRI_EDGES, EDGE_CORNERS, EDGE_AXIS } from './mc-tables.ts';
export { gradientAt } from './gradient.ts';
export { NearestAtom } from './nearest.ts';
export { computeSurface, type SurfaceOptions, type SurfaceMesh, type SurfaceTimings } from './surface.ts';
export { encodeSurfaceMesh, vertexBox, type MeshArrays, type MeshIndexMode, type EncodedSurface } from './encode.ts';
export { moleculeSurface, selectionAtoms, type MoleculeSurface, type MoleculeSurfaceOptions } from './molecule-surface.ts';
