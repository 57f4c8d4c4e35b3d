export * from './core.ts';
export { VolumeRenderer, DEFAULT_VOLUME_SETTINGS, type VolumeMode, type VolumeRenderSettings, type VolumePlacement, type VolumeSetup, type VolumeDrawOptions, type VolumeDrawResult } from './volume-renderer.ts';
export { VolumeTextures } from './volume-textures.ts';
export { voxelFormat, voxelCaps } from './voxel-format.ts';
export { voxelToWorldMatrix } from './affine.ts';
