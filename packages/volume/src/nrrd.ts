/**
 * NRRD (teem) 3-D scalar volumes.
 *
 *   NRRD0004                      magic line, NRRD0001…NRRD0005
 *   # comment
 *   type: short                   int8/uint8/int16/uint16/int32/uint32/float/double (C names too)
 *   dimension: 3
 *   sizes: 256 256 133            x fastest
 *   endian: little                required for multi-byte raw/gzip data
 *   encoding: gzip                raw | gzip (gz) | ascii (text, txt)
 *   spacings: 1 1 2.5             or: space directions: (1,0,0) (0,1,0) (0,0,2.5)
 *   space origin: (0,0,0)
 *   byte skip: 0                  raw only; -1 = the data is the last bytes of the file
 *   data file: x.raw              detached data (.nhdr): passed in as `detached`
 *   <empty line>                  attached data follows
 *
 * int32/uint32/double are stored as float32. Space directions must be axis-aligned.
 */
import { gunzipChecked } from './gzip.ts';
import { checkDims, DEFAULT_MAX_VOXELS, makeVolume, VolumeError, type Vec3, type Volume } from './model.ts';
import { baseName } from './raw.ts';
import { decodeSamples, modelType, STORED_SIZE, type StoredType } from './samples.ts';
import { TextCursor } from './text-scan.ts';

const TYPES: Record<string, StoredType> = {};
for (const [t, names] of Object.entries({
  int8: ['signed char', 'int8', 'int8_t'],
  uint8: ['uchar', 'unsigned char', 'uint8', 'uint8_t'],
  int16: ['short', 'short int', 'signed short', 'signed short int', 'int16', 'int16_t'],
  uint16: ['ushort', 'unsigned short', 'unsigned short int', 'uint16', 'uint16_t'],
  int32: ['int', 'signed int', 'int32', 'int32_t'],
  uint32: ['uint', 'unsigned int', 'uint32', 'uint32_t'],
  float32: ['float'],
  float64: ['double'],
})) {
  for (const n of names) TYPES[n] = t as StoredType;
}

export interface NrrdHeader {
  type: StoredType;
  dims: Vec3;
  encoding: 'raw' | 'gzip' | 'ascii';
  littleEndian: boolean;
  spacing: Vec3;
  origin: Vec3;
  byteSkip: number;
  lineSkip: number;
  /** Detached data file named by the header, or undefined when the data is attached. */
  dataFile?: string;
  /** Offset of attached data (just after the blank line). */
  dataOffset: number;
}

export interface NrrdOptions {
  maxVoxels?: number;
  /** Bytes of the detached data file (`data file:`), read by the caller. */
  detached?: Uint8Array;
}

function vector(s: string, file: string): number[] | null {
  const t = s.trim();
  if (t === 'none') return null;
  const m = /^\(([^)]*)\)$/.exec(t);
  if (m === null) throw new VolumeError(file, `bad NRRD vector "${s}"`);
  const v = m[1]!.split(',').map((x) => Number(x.trim()));
  if (v.some((x) => !Number.isFinite(x))) throw new VolumeError(file, `bad NRRD vector "${s}"`);
  return v;
}

export function parseNrrdHeader(bytes: Uint8Array, file: string, maxVoxels = DEFAULT_MAX_VOXELS): NrrdHeader {
  const cur = new TextCursor(bytes);
  const magic = cur.line(64);
  if (magic === null || !/^NRRD000[1-5]$/.test(magic)) throw new VolumeError(file, 'not a NRRD file (first line must be NRRD0001…NRRD0005)');
  const fields = new Map<string, string>();
  let lines = 1;
  for (;;) {
    const line = cur.line(1 << 16);
    if (line === null) break; // detached header: ends at EOF
    if (++lines > 4096) throw new VolumeError(file, 'NRRD header too long (no blank line before the data?)');
    if (line === '') break;
    if (line.startsWith('#')) continue;
    if (line.includes(':=')) continue; // key/value pairs: ignored
    const k = line.indexOf(': ');
    if (k < 0) throw new VolumeError(file, `bad NRRD header line "${line.slice(0, 80)}"`);
    fields.set(line.slice(0, k).trim().toLowerCase(), line.slice(k + 2).trim());
  }
  const get = (name: string) => fields.get(name);
  const typeName = get('type');
  const type = typeName === undefined ? undefined : TYPES[typeName.toLowerCase()];
  if (type === undefined) throw new VolumeError(file, `unsupported or missing NRRD type "${typeName ?? ''}"`);
  if (get('dimension') !== '3') throw new VolumeError(file, `only 3-dimensional NRRD volumes are supported (dimension: ${get('dimension') ?? 'missing'})`);
  const sizes = (get('sizes') ?? '').split(/\s+/).filter((s) => s !== '').map(Number);
  checkDims(file, sizes, maxVoxels);
  const enc = (get('encoding') ?? '').toLowerCase();
  const encoding = enc === 'raw' ? 'raw' : enc === 'gzip' || enc === 'gz' ? 'gzip' : enc === 'ascii' || enc === 'text' || enc === 'txt' ? 'ascii' : null;
  if (encoding === null) throw new VolumeError(file, `unsupported NRRD encoding "${enc}" (raw, gzip and ascii are)`);
  const endian = get('endian')?.toLowerCase();
  if (endian !== undefined && endian !== 'little' && endian !== 'big') throw new VolumeError(file, `bad NRRD endian "${endian}"`);
  if (endian === undefined && STORED_SIZE[type] > 1 && encoding !== 'ascii') throw new VolumeError(file, 'NRRD endian field missing for multi-byte data');
  let spacing: Vec3 = [1, 1, 1];
  const spacings = get('spacings');
  if (spacings !== undefined) {
    const s = spacings.split(/\s+/).map(Number);
    if (s.length !== 3) throw new VolumeError(file, `bad NRRD spacings "${spacings}"`);
    spacing = s.map((v) => (Number.isFinite(v) && v > 0 ? v : 1)) as Vec3;
  }
  const dirs = get('space directions');
  if (dirs !== undefined) {
    const vs = dirs.match(/\([^)]*\)|none/g) ?? [];
    if (vs.length !== 3) throw new VolumeError(file, `bad NRRD space directions "${dirs}"`);
    vs.forEach((v, a) => {
      const d = vector(v, file);
      if (d === null) return;
      if (d.length !== 3 || d.some((x, b) => b !== a && x !== 0)) throw new VolumeError(file, 'non-axis-aligned NRRD space directions are not supported');
      spacing[a] = Math.abs(d[a]!) || 1;
    });
  }
  const so = get('space origin');
  const o = so === undefined ? null : vector(so, file);
  if (o !== null && o.length !== 3) throw new VolumeError(file, `bad NRRD space origin "${so}"`);
  const byteSkip = Number(get('byte skip') ?? 0);
  const lineSkip = Number(get('line skip') ?? 0);
  if (!Number.isInteger(byteSkip) || byteSkip < -1) throw new VolumeError(file, 'bad NRRD byte skip');
  if (!Number.isInteger(lineSkip) || lineSkip < 0) throw new VolumeError(file, 'bad NRRD line skip');
  if (byteSkip === -1 && encoding !== 'raw') throw new VolumeError(file, 'byte skip: -1 is only allowed with raw encoding');
  const dataFile = get('data file') ?? get('datafile');
  return {
    type,
    dims: [sizes[0]!, sizes[1]!, sizes[2]!],
    encoding,
    littleEndian: endian !== 'big',
    spacing,
    origin: o === null ? [0, 0, 0] : [o[0]!, o[1]!, o[2]!],
    byteSkip,
    lineSkip,
    dataFile,
    dataOffset: cur.pos,
  };
}

export function readNrrd(bytes: Uint8Array, fileName: string, opts: NrrdOptions = {}): Volume {
  const maxVoxels = opts.maxVoxels ?? DEFAULT_MAX_VOXELS;
  const h = parseNrrdHeader(bytes, fileName, maxVoxels);
  let src: Uint8Array;
  if (h.dataFile !== undefined) {
    if (opts.detached === undefined) throw new VolumeError(fileName, `detached NRRD data file "${h.dataFile}" was not provided`);
    src = opts.detached;
  } else src = bytes.subarray(h.dataOffset);
  const count = h.dims[0] * h.dims[1] * h.dims[2];
  const need = count * STORED_SIZE[h.type];
  if (h.lineSkip > 0) {
    const cur = new TextCursor(src);
    for (let k = 0; k < h.lineSkip; k++) if (cur.line(1 << 30) === null) throw new VolumeError(fileName, 'NRRD line skip beyond the data');
    src = src.subarray(cur.pos);
  }
  let data;
  if (h.encoding === 'ascii') {
    const cur = new TextCursor(src);
    const out = new Float64Array(count);
    for (let i = 0; i < count; i++) {
      const v = cur.number();
      if (v === undefined) throw new VolumeError(fileName, `ASCII NRRD data truncated: value ${i + 1} of ${count} missing`);
      out[i] = v;
    }
    if (cur.number() !== undefined) throw new VolumeError(fileName, `more than ${count} values in the ASCII NRRD data`);
    const t = modelType(h.type);
    data = t === 'float32' ? new Float32Array(out) : t === 'uint8' ? Uint8Array.from(out) : t === 'int8' ? Int8Array.from(out) : t === 'uint16' ? Uint16Array.from(out) : Int16Array.from(out);
  } else {
    if (h.encoding === 'gzip') src = gunzipChecked(fileName, src.subarray(Math.max(0, h.byteSkip)), { maxBytes: need, expectedBytes: need });
    else if (h.byteSkip === -1) {
      if (src.length < need) throw new VolumeError(fileName, `size mismatch: ${h.dims.join('x')} ${h.type} needs ${need} bytes, the data has ${src.length}`);
      src = src.subarray(src.length - need);
    } else src = src.subarray(Math.min(h.byteSkip, src.length));
    if (src.length !== need) throw new VolumeError(fileName, `size mismatch: ${h.dims.join('x')} ${h.type} needs ${need} bytes, the data has ${src.length}`);
    data = decodeSamples(fileName, src, 0, count, h.type, h.littleEndian);
  }
  return makeVolume({ name: baseName(fileName), format: 'nrrd', dims: h.dims, dtype: modelType(h.type), spacing: h.spacing, origin: h.origin, data });
}
