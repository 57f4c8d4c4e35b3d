/**
 * MRC2014 / CCP4 maps. Header: 1024 bytes of 4-byte words (then NSYMBT bytes of extended
 * header, then the data):
 *
 *   off  word      field
 *     0  1–3       NC, NR, NS       i32 columns, rows, sections (data order: columns fastest)
 *    12  4         MODE             0 int8, 1 int16, 2 float32, 6 uint16 (others refused)
 *    16  5–7       NCSTART, NRSTART, NSSTART   i32 index of the first column/row/section
 *    28  8–10      MX, MY, MZ       i32 sampling intervals along x, y, z of the unit cell
 *    40  11–13     CELLA            f32 cell lengths x, y, z (Å)     spacing = CELLA / M
 *    52  14–16     CELLB            f32 cell angles α, β, γ (°)
 *    64  17–19     MAPC, MAPR, MAPS i32 axis (1 x, 2 y, 3 z) of columns, rows, sections
 *    76  20–22     DMIN, DMAX, DMEAN
 *    92  24        NSYMBT           i32 extended-header bytes after the 1024
 *   196  50–52     ORIGIN           f32 x, y, z (MRC2014)
 *   208  53        MAP              'MAP '
 *   212  54        MACHST           44 44 00 00 / 44 41 00 00 little-endian, 11 11 00 00 big-endian
 *
 * Endianness: from MACHST; when MACHST is not one of those, the byte order in which MODE and MAPC
 * make sense. The data is reordered to x fastest: dims[MAPC−1] = NC, dims[MAPR−1] = NR,
 * dims[MAPS−1] = NS. Origin: ORIGIN when the 'MAP ' stamp is present and ORIGIN is non-zero,
 * otherwise start × spacing (start[MAPC−1] = NCSTART, …). A cell with an angle ≠ 90° also gets
 * `voxelToWorld` (cell.ts): fractional (index + start) / sampling through the cell's
 * orthogonalization matrix (plus ORIGIN when that is used instead of start), so the map overlays
 * its model; spacing / origin keep the axis-aligned approximation. gzip (.ccp4.gz, .map.gz) is
 * inflated first.
 */
import { cellAffine, cellMatrix } from './cell.ts';
import { gunzipChecked, isGzip } from './gzip.ts';
import { checkDims, DEFAULT_MAX_VOXELS, dtypeOf, makeVolume, VolumeError, type Vec3, type Volume, type VolumeData } from './model.ts';
import { baseName } from './raw.ts';
import { decodeSamples, STORED_SIZE, type StoredType } from './samples.ts';

const MODES: Record<number, StoredType> = { 0: 'int8', 1: 'int16', 2: 'float32', 6: 'uint16' };

export interface MrcOptions {
  maxVoxels?: number;
}

export interface MrcHeader {
  littleEndian: boolean;
  crs: Vec3;
  mode: number;
  start: Vec3;
  sampling: Vec3;
  cell: Vec3;
  angles: Vec3;
  axes: Vec3;
  nsymbt: number;
  origin: Vec3;
  hasMapStamp: boolean;
}

export function readMrcHeader(bytes: Uint8Array, file: string): MrcHeader {
  if (bytes.length < 1024) throw new VolumeError(file, `MRC/CCP4 header truncated: ${bytes.length} of 1024 bytes`);
  const dv = new DataView(bytes.buffer, bytes.byteOffset, 1024);
  const m0 = bytes[212];
  const m1 = bytes[213];
  let le: boolean;
  if (m0 === 0x44 && (m1 === 0x44 || m1 === 0x41)) le = true;
  else if (m0 === 0x11 && m1 === 0x11) le = false;
  else {
    const plausible = (little: boolean) => {
      const mode = dv.getInt32(12, little);
      const mapc = dv.getInt32(64, little);
      return mode >= 0 && mode < 1000 && mapc >= 1 && mapc <= 3;
    };
    le = plausible(true) || !plausible(false);
  }
  const i32 = (o: number) => dv.getInt32(o, le);
  const f32 = (o: number) => dv.getFloat32(o, le);
  const v3i = (o: number): Vec3 => [i32(o), i32(o + 4), i32(o + 8)];
  const v3f = (o: number): Vec3 => [f32(o), f32(o + 4), f32(o + 8)];
  return {
    littleEndian: le,
    crs: v3i(0),
    mode: i32(12),
    start: v3i(16),
    sampling: v3i(28),
    cell: v3f(40),
    angles: v3f(52),
    axes: v3i(64),
    nsymbt: i32(92),
    origin: v3f(196),
    hasMapStamp: bytes[208] === 0x4d && bytes[209] === 0x41 && bytes[210] === 0x50,
  };
}

export function readMrc(input: Uint8Array, fileName: string, opts: MrcOptions = {}): Volume {
  const maxVoxels = opts.maxVoxels ?? DEFAULT_MAX_VOXELS;
  const bytes = isGzip(input) ? gunzipChecked(fileName, input, { maxBytes: maxVoxels * 4 + 1024 + (1 << 24) }) : input;
  const h = readMrcHeader(bytes, fileName);
  const type = MODES[h.mode];
  if (type === undefined) throw new VolumeError(fileName, `unsupported MRC mode ${h.mode} (supported: 0 int8, 1 int16, 2 float32, 6 uint16)`);
  const axes = h.axes;
  if (![1, 2, 3].every((a) => axes.includes(a))) throw new VolumeError(fileName, `bad axis order MAPC,MAPR,MAPS = ${axes.join(',')} (must be a permutation of 1,2,3)`);
  const count = checkDims(fileName, h.crs, maxVoxels);
  if (h.nsymbt < 0 || h.nsymbt > bytes.length) throw new VolumeError(fileName, `bad extended header length NSYMBT = ${h.nsymbt}`);
  const offset = 1024 + h.nsymbt;
  const need = offset + count * STORED_SIZE[type];
  if (bytes.length !== need) {
    throw new VolumeError(fileName, `size mismatch: ${h.crs.join('x')} mode ${h.mode} needs ${need} bytes (header ${offset} + data), the file has ${bytes.length}`);
  }
  const stored = decodeSamples(fileName, bytes, offset, count, type, h.littleEndian);
  const dims: Vec3 = [0, 0, 0];
  const start: Vec3 = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    dims[axes[k]! - 1] = h.crs[k]!;
    start[axes[k]! - 1] = h.start[k]!;
  }
  const data = reorder(stored, h.crs, axes, dims);
  const spacing: Vec3 = [0, 1, 2].map((a) => {
    const s = h.cell[a]! / h.sampling[a]!;
    return Number.isFinite(s) && s > 0 ? s : 1;
  }) as Vec3;
  const useOrigin = h.hasMapStamp && h.origin.some((o) => o !== 0 && Number.isFinite(o));
  const origin: Vec3 = useOrigin ? [h.origin[0], h.origin[1], h.origin[2]] : [start[0] * spacing[0], start[1] * spacing[1], start[2] * spacing[2]];
  const vol = makeVolume({ name: baseName(fileName), format: 'mrc', dims, dtype: dtypeOf(stored), spacing, origin, data });
  const oblique = h.angles.some((a) => Math.abs(a - 90) > 1e-3);
  const sampled = h.sampling.every((m) => Number.isInteger(m) && m > 0) && h.cell.every((c) => Number.isFinite(c) && c > 0);
  if (oblique && sampled) {
    const cell = cellMatrix(h.cell, h.angles, fileName);
    vol.voxelToWorld = useOrigin ? cellAffine(cell, h.sampling, [0, 0, 0], origin) : cellAffine(cell, h.sampling, start);
  }
  return vol;
}

/** Stored (columns fastest) → x fastest. Identity order returns the input. */
function reorder(src: VolumeData, crs: Vec3, axes: Vec3, dims: Vec3): VolumeData {
  if (axes[0] === 1 && axes[1] === 2 && axes[2] === 3) return src;
  const stride = [1, dims[0], dims[0] * dims[1]];
  const sc = stride[axes[0] - 1]!;
  const sr = stride[axes[1] - 1]!;
  const ss = stride[axes[2] - 1]!;
  const out = new (src.constructor as new (n: number) => VolumeData)(src.length);
  const [nc, nr, ns] = crs;
  let i = 0;
  for (let s = 0; s < ns; s++) {
    for (let r = 0; r < nr; r++) {
      let d = s * ss + r * sr;
      for (let c = 0; c < nc; c++, d += sc) out[d] = src[i++]!;
    }
  }
  return out;
}
