/**
 * Unit cells and voxel-to-world placement. A crystallographic map samples its unit cell on a
 * grid of MX × MY × MZ intervals; voxel (i, j, k) (x fastest, after the MRC axis reorder) lies at
 * fractional coordinates ((i, j, k) + start) / (MX, MY, MZ), and the cell's orthogonalization
 * matrix takes fractional to Cartesian coordinates (Å). Convention (PDB SCALEn / CCP4 default):
 * a along x, b in the xy plane, c completing a right-handed frame:
 *
 *       | a   b·cosγ   c·cosβ                         |
 *   O = | 0   b·sinγ   c·(cosα − cosβ·cosγ) / sinγ    |
 *       | 0   0        V / (a·b·sinγ)                 |
 *
 *   V = a·b·c·√(1 − cos²α − cos²β − cos²γ + 2·cosα·cosβ·cosγ)
 *
 * Affine matrices here are row-major 3 × 4, [r00 r01 r02 t0 r10 r11 r12 t1 r20 r21 r22 t2]:
 * world = R · (i, j, k) + t, with (i, j, k) a voxel index (the voxel's centre).
 */
import { VolumeError, type Affine3x4, type Vec3, type Volume } from './model.ts';

export type { Affine3x4 };
export type Mat3 = [number, number, number, number, number, number, number, number, number];

const RAD = Math.PI / 180;

/** Cosine of an angle in degrees, exact at 90° (cos(π/2) is 6e-17 in floating point). */
function cosDeg(deg: number): number {
  return deg === 90 ? 0 : Math.cos(deg * RAD);
}

/** Row-major 3 × 3 fractional → Cartesian matrix of the cell (lengths in Å, angles in degrees). */
export function cellMatrix(lengths: Vec3, anglesDeg: Vec3, file = 'cell'): Mat3 {
  const [a, b, c] = lengths;
  const [al, be, ga] = anglesDeg;
  if (![a, b, c].every((x) => Number.isFinite(x) && x > 0)) throw new VolumeError(file, `bad cell lengths ${lengths.join(', ')} (must be positive)`);
  if (![al, be, ga].every((x) => Number.isFinite(x) && x > 0 && x < 180)) throw new VolumeError(file, `bad cell angles ${anglesDeg.join(', ')} (must be in (0°, 180°))`);
  const ca = cosDeg(al);
  const cb = cosDeg(be);
  const cg = cosDeg(ga);
  const sg = ga === 90 ? 1 : Math.sin(ga * RAD);
  const q = 1 - ca * ca - cb * cb - cg * cg + 2 * ca * cb * cg;
  if (!(q > 0)) throw new VolumeError(file, `cell angles ${anglesDeg.join(', ')} do not form a cell (zero or negative volume)`);
  const v = a * b * c * Math.sqrt(q);
  return [a, b * cg, c * cb, 0, b * sg, (c * (ca - cb * cg)) / sg, 0, 0, v / (a * b * sg)];
}

/** world = origin + index · spacing: the placement of an axis-aligned grid. */
export function orthogonalAffine(spacing: Vec3, origin: Vec3): Affine3x4 {
  return [spacing[0], 0, 0, origin[0], 0, spacing[1], 0, origin[1], 0, 0, spacing[2], origin[2]];
}

/**
 * A crystallographic map's placement: voxel index → fractional (index + start) / sampling →
 * Cartesian through the cell matrix, plus `shift` (the MRC2014 ORIGIN when it is used instead of
 * start).
 */
export function cellAffine(cell: Mat3, sampling: Vec3, start: Vec3, shift: Vec3 = [0, 0, 0]): Affine3x4 {
  const out = new Array<number>(12).fill(0) as Affine3x4;
  for (let r = 0; r < 3; r++) {
    let t = shift[r]!;
    for (let c = 0; c < 3; c++) {
      const m = cell[3 * r + c]! / sampling[c]!;
      out[4 * r + c] = m;
      t += m * start[c]!;
    }
    out[4 * r + 3] = t;
  }
  return out;
}

/** The volume's voxel → world matrix: its own (non-orthogonal cells) or origin + index · spacing. */
export function volumeAffine(v: Pick<Volume, 'spacing' | 'origin' | 'voxelToWorld'>): Affine3x4 {
  return v.voxelToWorld ? [...v.voxelToWorld] : orthogonalAffine(v.spacing, v.origin);
}

/** True when the matrix's 3 × 3 part is diagonal (an axis-aligned grid). */
export function isAxisAligned(m: Affine3x4, eps = 1e-9): boolean {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) if (r !== c && Math.abs(m[4 * r + c]!) > eps * Math.abs(m[4 * c + c]!)) return false;
  return true;
}

export function applyAffine(m: Affine3x4, p: readonly number[]): Vec3 {
  const [x, y, z] = [p[0]!, p[1]!, p[2]!];
  return [m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7], m[8] * x + m[9] * y + m[10] * z + m[11]];
}
