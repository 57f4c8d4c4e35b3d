/** Knobs of the volume routes (optional members of the app config), with their defaults. */
import type { Vec3 } from '@vizstream/volume';

export interface VolumeConfig {
  /**
   * Voxel spacing of raw volumes (whose files carry none), by file name (`lidc2_256x256x133_uint8.raw.gz`)
   * or volume id; default 1, 1, 1. CLI: `serve --raw-spacing NAME=SX,SY,SZ` (repeatable).
   */
  rawSpacing?: Record<string, Vec3>;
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
  rawSpacing: {},
  volumeCacheBytes: 2 * 1024 ** 3,
  brickCacheBytes: 256 * 1024 ** 2,
  maxVolumeVoxels: 1024 ** 3,
  maxVolumeFileBytes: 4 * 1024 ** 3,
};

/** `NAME=SX,SY,SZ` values (the --raw-spacing flag) → rawSpacing; throws a one-line message on a bad one. */
export function parseRawSpacing(values: readonly string[]): Record<string, Vec3> {
  const out: Record<string, Vec3> = {};
  for (const v of values) {
    const m = /^(.+)=([^=]+)$/.exec(v);
    const s = m ? m[2]!.split(',').map(Number) : [];
    if (!m || s.length !== 3 || s.some((x) => !(x > 0) || !Number.isFinite(x))) throw new Error(`--raw-spacing must be NAME=SX,SY,SZ (positive numbers), got "${v}"`);
    out[m[1]!] = [s[0]!, s[1]!, s[2]!];
  }
  return out;
}
