/**
 * The level-of-detail pyramid (thesis §6.2.1, MIP-map-like). Level 0 is the volume itself; level
 * l+1 has dims ceil(n/2) per axis and each of its voxels is the mean of the 2×2×2 cell of level l
 * it covers. Cells at an odd edge are partial (2×2×1, 2×1×1, …) and are averaged over the voxels
 * that exist: no voxel is lost, none is invented. Integer types store the mean rounded half up
 * (Math.round); float32 stores the mean of float64 sums. Level l's voxel i therefore covers the
 * level-0 voxels [i·2^l, min((i+1)·2^l, n)) along each axis.
 *
 * The pyramid goes down to 1×1×1; a brick layout uses the levels down to the first that fits in
 * one brick (bricking.ts).
 */
import { allocate, dtypeOf, type Vec3, type Volume, type VolumeData } from './model.ts';

export interface Level {
  level: number;
  dims: Vec3;
  data: VolumeData;
}

export interface Pyramid {
  volume: Volume;
  /** levels[0] holds volume.data; the last level is 1×1×1. */
  levels: Level[];
  /** Total voxels over all levels. */
  voxels: number;
  buildMs: number;
}

export function halfDims(d: Vec3): Vec3 {
  return [Math.ceil(d[0] / 2), Math.ceil(d[1] / 2), Math.ceil(d[2] / 2)];
}

/** One 2×2×2 averaging step. */
export function downsample(src: VolumeData, dims: Vec3): { data: VolumeData; dims: Vec3 } {
  const [nx, ny, nz] = dims;
  const out = halfDims(dims);
  const [mx, my, mz] = out;
  const dst = allocate(dtypeOf(src), mx * my * mz);
  const round = !(src instanceof Float32Array);
  const rows = [0, 0, 0, 0];
  let o = 0;
  for (let Z = 0; Z < mz; Z++) {
    const z0 = 2 * Z;
    const z1 = z0 + 1 < nz ? z0 + 1 : -1;
    for (let Y = 0; Y < my; Y++) {
      const y0 = 2 * Y;
      const y1 = y0 + 1 < ny ? y0 + 1 : -1;
      let nr = 0;
      rows[nr++] = (z0 * ny + y0) * nx;
      if (y1 >= 0) rows[nr++] = (z0 * ny + y1) * nx;
      if (z1 >= 0) {
        rows[nr++] = (z1 * ny + y0) * nx;
        if (y1 >= 0) rows[nr++] = (z1 * ny + y1) * nx;
      }
      for (let X = 0; X < mx; X++) {
        const x0 = 2 * X;
        const pair = x0 + 1 < nx;
        let sum = 0;
        for (let r = 0; r < nr; r++) {
          const base = rows[r]! + x0;
          sum += src[base]!;
          if (pair) sum += src[base + 1]!;
        }
        const mean = sum / (pair ? 2 * nr : nr);
        dst[o++] = round ? Math.round(mean) : mean;
      }
    }
  }
  return { data: dst, dims: out };
}

export function buildPyramid(volume: Volume, now: () => number = () => Date.now()): Pyramid {
  const t0 = now();
  const levels: Level[] = [{ level: 0, dims: volume.dims, data: volume.data }];
  let voxels = volume.data.length;
  for (;;) {
    const top = levels[levels.length - 1]!;
    if (top.dims[0] === 1 && top.dims[1] === 1 && top.dims[2] === 1) break;
    const next = downsample(top.data, top.dims);
    levels.push({ level: top.level + 1, dims: next.dims, data: next.data });
    voxels += next.data.length;
  }
  return { volume, levels, voxels, buildMs: now() - t0 };
}
