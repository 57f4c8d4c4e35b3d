/** 4×4 helpers the volume renderer needs beyond math/mat4.ts (column-major, WebGL convention). */

/** General inverse (cofactors); throws on a singular matrix. */
export function mat4Invert(m: ArrayLike<number>, out: Float32Array = new Float32Array(16)): Float32Array {
  const a = Array.from({ length: 16 }, (_, i) => m[i]!);
  const inv = new Float64Array(16);
  inv[0] = a[5]! * a[10]! * a[15]! - a[5]! * a[11]! * a[14]! - a[9]! * a[6]! * a[15]! + a[9]! * a[7]! * a[14]! + a[13]! * a[6]! * a[11]! - a[13]! * a[7]! * a[10]!;
  inv[4] = -a[4]! * a[10]! * a[15]! + a[4]! * a[11]! * a[14]! + a[8]! * a[6]! * a[15]! - a[8]! * a[7]! * a[14]! - a[12]! * a[6]! * a[11]! + a[12]! * a[7]! * a[10]!;
  inv[8] = a[4]! * a[9]! * a[15]! - a[4]! * a[11]! * a[13]! - a[8]! * a[5]! * a[15]! + a[8]! * a[7]! * a[13]! + a[12]! * a[5]! * a[11]! - a[12]! * a[7]! * a[9]!;
  inv[12] = -a[4]! * a[9]! * a[14]! + a[4]! * a[10]! * a[13]! + a[8]! * a[5]! * a[14]! - a[8]! * a[6]! * a[13]! - a[12]! * a[5]! * a[10]! + a[12]! * a[6]! * a[9]!;
  inv[1] = -a[1]! * a[10]! * a[15]! + a[1]! * a[11]! * a[14]! + a[9]! * a[2]! * a[15]! - a[9]! * a[3]! * a[14]! - a[13]! * a[2]! * a[11]! + a[13]! * a[3]! * a[10]!;
  inv[5] = a[0]! * a[10]! * a[15]! - a[0]! * a[11]! * a[14]! - a[8]! * a[2]! * a[15]! + a[8]! * a[3]! * a[14]! + a[12]! * a[2]! * a[11]! - a[12]! * a[3]! * a[10]!;
  inv[9] = -a[0]! * a[9]! * a[15]! + a[0]! * a[11]! * a[13]! + a[8]! * a[1]! * a[15]! - a[8]! * a[3]! * a[13]! - a[12]! * a[1]! * a[11]! + a[12]! * a[3]! * a[9]!;
  inv[13] = a[0]! * a[9]! * a[14]! - a[0]! * a[10]! * a[13]! - a[8]! * a[1]! * a[14]! + a[8]! * a[2]! * a[13]! + a[12]! * a[1]! * a[10]! - a[12]! * a[2]! * a[9]!;
  inv[2] = a[1]! * a[6]! * a[15]! - a[1]! * a[7]! * a[14]! - a[5]! * a[2]! * a[15]! + a[5]! * a[3]! * a[14]! + a[13]! * a[2]! * a[7]! - a[13]! * a[3]! * a[6]!;
  inv[6] = -a[0]! * a[6]! * a[15]! + a[0]! * a[7]! * a[14]! + a[4]! * a[2]! * a[15]! - a[4]! * a[3]! * a[14]! - a[12]! * a[2]! * a[7]! + a[12]! * a[3]! * a[6]!;
  inv[10] = a[0]! * a[5]! * a[15]! - a[0]! * a[7]! * a[13]! - a[4]! * a[1]! * a[15]! + a[4]! * a[3]! * a[13]! + a[12]! * a[1]! * a[7]! - a[12]! * a[3]! * a[5]!;
  inv[14] = -a[0]! * a[5]! * a[14]! + a[0]! * a[6]! * a[13]! + a[4]! * a[1]! * a[14]! - a[4]! * a[2]! * a[13]! - a[12]! * a[1]! * a[6]! + a[12]! * a[2]! * a[5]!;
  inv[3] = -a[1]! * a[6]! * a[11]! + a[1]! * a[7]! * a[10]! + a[5]! * a[2]! * a[11]! - a[5]! * a[3]! * a[10]! - a[9]! * a[2]! * a[7]! + a[9]! * a[3]! * a[6]!;
  inv[7] = a[0]! * a[6]! * a[11]! - a[0]! * a[7]! * a[10]! - a[4]! * a[2]! * a[11]! + a[4]! * a[3]! * a[10]! + a[8]! * a[2]! * a[7]! - a[8]! * a[3]! * a[6]!;
  inv[11] = -a[0]! * a[5]! * a[11]! + a[0]! * a[7]! * a[9]! + a[4]! * a[1]! * a[11]! - a[4]! * a[3]! * a[9]! - a[8]! * a[1]! * a[7]! + a[8]! * a[3]! * a[5]!;
  inv[15] = a[0]! * a[5]! * a[10]! - a[0]! * a[6]! * a[9]! - a[4]! * a[1]! * a[10]! + a[4]! * a[2]! * a[9]! + a[8]! * a[1]! * a[6]! - a[8]! * a[2]! * a[5]!;
  const det = a[0]! * inv[0]! + a[1]! * inv[4]! + a[2]! * inv[8]! + a[3]! * inv[12]!;
  if (!Number.isFinite(det) || Math.abs(det) < 1e-30) throw new Error('matrix is singular');
  for (let i = 0; i < 16; i++) out[i] = inv[i]! / det;
  return out;
}

/** Column-major voxel-to-world matrix of an axis-aligned grid: world = origin + (u − ½) · spacing. */
export function voxelToWorldMatrix(spacing: ArrayLike<number>, origin: ArrayLike<number>): Float32Array {
  const m = new Float32Array(16);
  m[0] = spacing[0]!;
  m[5] = spacing[1]!;
  m[10] = spacing[2]!;
  m[12] = origin[0]! - 0.5 * spacing[0]!;
  m[13] = origin[1]! - 0.5 * spacing[1]!;
  m[14] = origin[2]! - 0.5 * spacing[2]!;
  m[15] = 1;
  return m;
}

/**
 * Column-major box → world matrix from a row-major 3 × 4 voxel-index → world affine (meta.json
 * `voxelToWorld`: world = R · index + t, index at the voxel's centre). The ray marcher's box
 * coordinate u ∈ [0, dims] has voxel i's centre at u = i + ½, so world = R · (u − ½) + t.
 */
export function boxToWorldFromAffine(a: ArrayLike<number>): Float32Array {
  if (a.length !== 12 || !Array.from({ length: 12 }, (_, i) => a[i]!).every(Number.isFinite)) throw new Error('voxelToWorld must be 12 finite numbers (row-major 3 × 4)');
  const m = new Float32Array(16);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) m[4 * c + r] = a[4 * r + c]!;
    m[12 + r] = a[4 * r + 3]! - 0.5 * (a[4 * r]! + a[4 * r + 1]! + a[4 * r + 2]!);
  }
  m[15] = 1;
  return m;
}

/**
 * Where a ray stops at opaque geometry (the same arithmetic as DEPTH_INPUT in volume.frag): the
 * window depth `d` ∈ [0, 1] of pixel `frag` (window coordinates, pixel centre) unprojected with
 * `clipToVoxel` (inverse of projection · view · boxToWorld) gives a box-space point; its distance
 * along the ray (origin `ro`, unit direction `dir`, both box space) is returned. d = 1 (nothing
 * drawn) gives Infinity.
 */
export function depthToRayDistance(d: number, frag: [number, number], viewport: [number, number], clipToVoxel: ArrayLike<number>, ro: ArrayLike<number>, dir: ArrayLike<number>): number {
  if (!(d < 1)) return Infinity;
  const ndc = [(frag[0] / viewport[0]) * 2 - 1, (frag[1] / viewport[1]) * 2 - 1, d * 2 - 1];
  const hit = transformPoint(clipToVoxel, ndc);
  return (hit[0] - ro[0]!) * dir[0]! + (hit[1] - ro[1]!) * dir[1]! + (hit[2] - ro[2]!) * dir[2]!;
}

export function transformPoint(m: ArrayLike<number>, p: ArrayLike<number>): [number, number, number] {
  const x = p[0]!, y = p[1]!, z = p[2]!;
  const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
  return [(m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w, (m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w, (m[2]! * x + m[6]! * y + m[10]! * z + m[14]!) / w];
}

export function transformDirection(m: ArrayLike<number>, d: ArrayLike<number>): [number, number, number] {
  const x = d[0]!, y = d[1]!, z = d[2]!;
  return [m[0]! * x + m[4]! * y + m[8]! * z, m[1]! * x + m[5]! * y + m[9]! * z, m[2]! * x + m[6]! * y + m[10]! * z];
}
