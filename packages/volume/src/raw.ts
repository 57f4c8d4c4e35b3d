/**
 * Raw volumes: headerless samples, x fastest, optionally gzip-compressed (detected from the
 * 1f 8b magic). Dimensions and type come from explicit options or from the file name:
 *
 *   <name>_<X>x<Y>x<Z>_<type>[_<endian>].raw[.gz]     e.g. lidc2_256x256x133_uint8.raw.gz
 *
 * type: uint8 | int8 | uint16 | int16 | float32 (also u8, i8, u16, i16, f32, float); endian:
 * le | be | little | big (default little). Explicit options override the name.
 * The byte count must equal X·Y·Z·sizeof(type) exactly; it is checked (for gzip: against the
 * trailer's ISIZE) before the volume is allocated.
 */
import { gunzipChecked, isGzip } from './gzip.ts';
import { checkDims, DEFAULT_MAX_VOXELS, DTYPE_SIZE, makeVolume, VolumeError, type Vec3, type Volume, type VolumeDType } from './model.ts';
import { decodeSamples } from './samples.ts';

export interface RawOptions {
  dims?: Vec3;
  dtype?: VolumeDType;
  endian?: 'little' | 'big';
  spacing?: Vec3;
  origin?: Vec3;
  maxVoxels?: number;
}

export interface RawLayout {
  dims: Vec3;
  dtype: VolumeDType;
  endian: 'little' | 'big';
  /** Uncompressed byte count. */
  bytes: number;
}

const TYPE_ALIASES: Record<string, VolumeDType> = {
  uint8: 'uint8',
  u8: 'uint8',
  uchar: 'uint8',
  int8: 'int8',
  i8: 'int8',
  uint16: 'uint16',
  u16: 'uint16',
  int16: 'int16',
  i16: 'int16',
  float32: 'float32',
  f32: 'float32',
  float: 'float32',
};

const NAME_RE = /_(\d+)x(\d+)x(\d+)_([a-z0-9]+?)(?:_(le|be|little|big))?\.raw(?:\.gz)?$/i;

/** Dims / type / endianness encoded in a raw file's name, or null when the name has none. */
export function rawLayoutFromName(fileName: string): { dims: Vec3; dtype: VolumeDType; endian: 'little' | 'big' } | null {
  const base = fileName.slice(fileName.lastIndexOf('/') + 1);
  const m = NAME_RE.exec(base);
  if (m === null) return null;
  const dtype = TYPE_ALIASES[m[4]!.toLowerCase()];
  if (dtype === undefined) return null;
  const e = m[5]?.toLowerCase();
  return { dims: [Number(m[1]), Number(m[2]), Number(m[3])], dtype, endian: e === 'be' || e === 'big' ? 'big' : 'little' };
}

/** The layout a raw file must have (options over name); throws when neither gives dims and type. */
export function rawLayout(fileName: string, opts: RawOptions = {}): RawLayout {
  const fromName = rawLayoutFromName(fileName);
  const dims = opts.dims ?? fromName?.dims;
  const dtype = opts.dtype ?? fromName?.dtype;
  if (dims === undefined || dtype === undefined) {
    throw new VolumeError(fileName, 'raw volume needs dimensions and type: name it <name>_<X>x<Y>x<Z>_<uint8|int8|uint16|int16|float32>.raw or pass them explicitly');
  }
  const n = checkDims(fileName, dims, opts.maxVoxels ?? DEFAULT_MAX_VOXELS);
  return { dims: [dims[0], dims[1], dims[2]], dtype, endian: opts.endian ?? fromName?.endian ?? 'little', bytes: n * DTYPE_SIZE[dtype] };
}

export function readRaw(bytes: Uint8Array, fileName: string, opts: RawOptions = {}): Volume {
  const layout = rawLayout(fileName, opts);
  let body = bytes;
  if (isGzip(bytes)) body = gunzipChecked(fileName, bytes, { maxBytes: layout.bytes, expectedBytes: layout.bytes });
  if (body.length !== layout.bytes) {
    throw new VolumeError(fileName, `size mismatch: ${layout.dims.join('x')} ${layout.dtype} needs ${layout.bytes} bytes, the data has ${body.length}`);
  }
  const count = layout.dims[0] * layout.dims[1] * layout.dims[2];
  const data = decodeSamples(fileName, body, 0, count, layout.dtype, layout.endian === 'little');
  return makeVolume({
    name: baseName(fileName),
    format: 'raw',
    dims: layout.dims,
    dtype: layout.dtype,
    spacing: opts.spacing ?? [1, 1, 1],
    origin: opts.origin ?? [0, 0, 0],
    data,
  });
}

export function baseName(fileName: string): string {
  return fileName.slice(Math.max(fileName.lastIndexOf('/'), fileName.lastIndexOf('\\')) + 1);
}
