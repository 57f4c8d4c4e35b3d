/**
 * The pure half of the volume renderer (no DOM, no WebGL): layout, the level map, upsampling,
 * occupancy and upload plans, transfer functions. Exported as `@vizstream/render/volume-core` so
 * the brick-fetch worker can build upload plans without loading any WebGL code.
 */
export { makeLayout, brickBox, boxVoxels, totalBricks, halfDims, type VolumeLayout, type Box, type Vec3i } from './layout.ts';
export { LevelMap, NOT_RESIDENT, type Claim } from './level-map.ts';
export { upsampleBrick, type VoxelArray } from './upsample.ts';
export { chooseVoxelFormat, u16ToUnitFloat, type VoxelPrecision, type VoxelFormatName, type VoxelCaps } from './voxel-format.ts';
export { OccupancyGrid, occupancyCellSize, rangeOpacityTable } from './occupancy.ts';
export { previewScale } from './preview-scale.ts';
export { BrickResidency, RESIDENCY_SCHEMES, type ResidencyScheme, type UploadPlan, type BoxData } from './residency.ts';
export { TF_PRESETS, transferFunctionPreset, transferFunctionFromRow, isTransferFunctionPreset, type TransferFunctionPreset } from './transfer-function.ts';
export { boxToWorldFromAffine, depthToRayDistance, mat4Invert, transformPoint, transformDirection } from './affine.ts';
