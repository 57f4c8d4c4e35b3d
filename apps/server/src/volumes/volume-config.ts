/** Knobs of the volume routes (optional members of the app config), with their defaults. */
export interface VolumeConfig {
  /** Budget of built pyramids in memory, bytes of voxels over all levels (default 2 GiB). */
  volumeCacheBytes?: number;
  /** Budget of encoded brick messages, bytes (default 256 MiB, ≤ 100 000 entries). */
  brickCacheBytes?: number;
  /** Largest volume accepted, voxels (default 1024³). */
  maxVolumeVoxels?: number;
  /** Largest volume file read, bytes (default 4 GiB). */
  maxVolumeFileBytes?: number;
}

export const VOLUME_DEFAULTS: Required<VolumeConfig> = {
  volumeCacheBytes: 2 * 1024 ** 3,
  brickCacheBytes: 256 * 1024 ** 2,
  maxVolumeVoxels: 1024 ** 3,
  maxVolumeFileBytes: 4 * 1024 ** 3,
};
