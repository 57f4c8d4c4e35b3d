/**
 * The volume model: one scalar per voxel on a regular grid.
 *
 *   dims     [nx, ny, nz] voxels
 *   data     typed array of nx·ny·nz samples, x fastest: index = x + nx·(y + ny·z)
 *   dtype    sample type of `data` (file types that have no counterpart — float64, int32 — are
 *            converted to float32 by the readers)
 *   spacing  voxel size along x, y, z (Å for MRC/CCP4/DX, file units otherwise; 1 when unknown)
 *   origin   position of voxel (0,0,0)'s centre, same units
 *   valueRange [min, max] over the finite samples ([0, 0] when there are none)
 *   voxelToWorld  optional row-major 3 × 4 affine, world = R · (i, j, k) + t for voxel index
 *            (i, j, k): set for non-orthogonal crystallographic cells (cell.ts), where it
 *            supersedes spacing / origin (which then keep the axis-aligned approximation)
 */

export type VolumeDType = 'uint8' | 'int8' | 'uint16' | 'int16' | 'float32';
export type VolumeData = Uint8Array | Int8Array | Uint16Array | Int16Array | Float32Array;
export type Vec3 = [number, number, number];
/** Row-major 3 × 4 affine [r00 r01 r02 t0 r10 r11 r12 t1 r20 r21 r22 t2]. */
export type Affine3x4 = [number, number, number, number, number, number, number, number, number, number, number, number];

export interface Volume {
  /** Display name (usually the file's base name). */
  name: string;
  /** File format the volume came from (`raw`, `mrc`, `dx`, `nrrd`, `synthetic`). */
  format: string;
  dims: Vec3;
  dtype: VolumeDType;
  spacing: Vec3;
  origin: Vec3;
  data: VolumeData;
  valueRange: [number, number];
  voxelToWorld?: Affine3x4;
}

export const DTYPE_SIZE: Record<VolumeDType, number> = { uint8: 1, int8: 1, uint16: 2, int16: 2, float32: 4 };

export const DTYPES: readonly VolumeDType[] = ['uint8', 'int8', 'uint16', 'int16', 'float32'];

/** Default bound on voxels per volume: 1024³ (larger volumes are refused before allocating). */
export const DEFAULT_MAX_VOXELS = 1024 ** 3;

/** Errors of the readers and builders: `file: what`, one line. */
export class VolumeError extends Error {
  constructor(
    readonly file: string,
    readonly what: string,
  ) {
    super(`${file}: ${what}`);
    this.name = 'VolumeError';
  }
}

export function isDType(s: string): s is VolumeDType {
  return (DTYPES as readonly string[]).includes(s);
}

export function allocate(dtype: VolumeDType, n: number): VolumeData {
  switch (dtype) {
    case 'uint8':
      return new Uint8Array(n);
    case 'int8':
      return new Int8Array(n);
    case 'uint16':
      return new Uint16Array(n);
    case 'int16':
      return new Int16Array(n);
    case 'float32':
      return new Float32Array(n);
  }
}

/**
 * Checks dims before anything is allocated: three positive integers whose product stays within
 * `maxVoxels`. Returns the voxel count.
 */
export function checkDims(file: string, dims: readonly number[], maxVoxels = DEFAULT_MAX_VOXELS): number {
  if (dims.length !== 3) throw new VolumeError(file, `expected 3 dimensions, got ${dims.length}`);
  for (const d of dims) {
    if (!Number.isInteger(d) || d < 1) throw new VolumeError(file, `bad dimensions ${dims.join('x')}: each must be a positive integer`);
  }
  const n = dims[0]! * dims[1]! * dims[2]!;
  if (!(n <= maxVoxels)) {
    throw new VolumeError(file, `dimensions ${dims.join('x')} (${n.toExponential(2)} voxels) exceed the limit of ${maxVoxels} voxels`);
  }
  return n;
}

/** [min, max] over the finite values; [0, 0] when none are finite. */
export function valueRangeOf(data: VolumeData): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  if (data instanceof Float32Array) {
    for (let i = 0; i < data.length; i++) {
      const v = data[i]!;
      if (v < lo) lo = v;
      if (v > hi) hi = v; // NaN compares false both ways and is skipped; ±Inf filtered below
    }
    if (lo === -Infinity || hi === Infinity) {
      lo = Infinity;
      hi = -Infinity;
      for (let i = 0; i < data.length; i++) {
        const v = data[i]!;
        if (!Number.isFinite(v)) continue;
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
  } else {
    for (let i = 0; i < data.length; i++) {
      const v = data[i]!;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return lo <= hi ? [lo, hi] : [0, 0];
}

export function makeVolume(v: Omit<Volume, 'valueRange'> & { valueRange?: [number, number] }): Volume {
  return { ...v, valueRange: v.valueRange ?? valueRangeOf(v.data) };
}

export function dtypeOf(data: VolumeData): VolumeDType {
  if (data instanceof Uint8Array) return 'uint8';
  if (data instanceof Int8Array) return 'int8';
  if (data instanceof Uint16Array) return 'uint16';
  if (data instanceof Int16Array) return 'int16';
  return 'float32';
}
