/** Hand-built tiny volume files (MRC/CCP4, OpenDX, NRRD) for the reader tests. */
import { gzipSync } from 'fflate';

export interface MrcSpec {
  crs: [number, number, number];
  mode: number;
  /** Samples in stored order (columns fastest). */
  values: ArrayLike<number>;
  axes?: [number, number, number];
  start?: [number, number, number];
  sampling?: [number, number, number];
  cell?: [number, number, number];
  origin?: [number, number, number];
  nsymbt?: number;
  bigEndian?: boolean;
  /** Leave MACHST zero (old files): endianness is then guessed. */
  noMachst?: boolean;
  /** Override the data length (for truncation tests). */
  dataBytes?: number;
}

const MODE_SIZE: Record<number, number> = { 0: 1, 1: 2, 2: 4, 6: 2, 3: 4 };

export function buildMrc(s: MrcSpec): Uint8Array {
  const le = !s.bigEndian;
  const size = MODE_SIZE[s.mode] ?? 4;
  const n = s.values.length;
  const ext = s.nsymbt ?? 0;
  const dataBytes = s.dataBytes ?? n * size;
  const out = new Uint8Array(1024 + ext + dataBytes);
  const dv = new DataView(out.buffer);
  const i32 = (o: number, v: number) => dv.setInt32(o, v, le);
  const f32 = (o: number, v: number) => dv.setFloat32(o, v, le);
  s.crs.forEach((v, k) => i32(4 * k, v));
  i32(12, s.mode);
  (s.start ?? [0, 0, 0]).forEach((v, k) => i32(16 + 4 * k, v));
  const axes = s.axes ?? [1, 2, 3];
  // sampling along x, y, z = dims along x, y, z unless given
  const dims = [0, 0, 0];
  for (let k = 0; k < 3; k++) dims[axes[k]! - 1] = s.crs[k]!;
  const sampling = s.sampling ?? (dims as [number, number, number]);
  sampling.forEach((v, k) => i32(28 + 4 * k, v));
  (s.cell ?? (sampling.map((m) => m * 1.5) as [number, number, number])).forEach((v, k) => f32(40 + 4 * k, v));
  [90, 90, 90].forEach((v, k) => f32(52 + 4 * k, v));
  axes.forEach((v, k) => i32(64 + 4 * k, v));
  i32(92, ext);
  (s.origin ?? [0, 0, 0]).forEach((v, k) => f32(196 + 4 * k, v));
  out.set([0x4d, 0x41, 0x50, 0x20], 208);
  if (!s.noMachst) out.set(le ? [0x44, 0x44, 0, 0] : [0x11, 0x11, 0, 0], 212);
  const at = 1024 + ext;
  const count = Math.min(n, Math.floor(dataBytes / size));
  for (let i = 0; i < count; i++) {
    const v = s.values[i]!;
    const o = at + i * size;
    if (s.mode === 0) dv.setInt8(o, v);
    else if (s.mode === 1) dv.setInt16(o, v, le);
    else if (s.mode === 6) dv.setUint16(o, v, le);
    else dv.setFloat32(o, v, le);
  }
  return out;
}

/** An OpenDX file; `value(x, y, z)` gives the sample, written z fastest as DX requires. */
export function buildDx(dims: [number, number, number], value: (x: number, y: number, z: number) => number, opts: { origin?: number[]; delta?: number[][]; items?: number; drop?: number; header?: string } = {}): string {
  const [nx, ny, nz] = dims;
  const d = opts.delta ?? [
    [0.5, 0, 0],
    [0, 0.25, 0],
    [0, 0, 2],
  ];
  const vals: string[] = [];
  for (let x = 0; x < nx; x++) for (let y = 0; y < ny; y++) for (let z = 0; z < nz; z++) vals.push(String(value(x, y, z)));
  if (opts.drop) vals.splice(vals.length - opts.drop, opts.drop);
  const rows: string[] = [];
  for (let i = 0; i < vals.length; i += 3) rows.push(vals.slice(i, i + 3).join(' '));
  return [
    '# tiny test grid',
    `object 1 class gridpositions counts ${nx} ${ny} ${nz}`,
    `origin ${(opts.origin ?? [1, 2, 3]).join(' ')}`,
    ...d.map((r) => `delta ${r.join(' ')}`),
    `object 2 class gridconnections counts ${nx} ${ny} ${nz}`,
    opts.header ?? `object 3 class array type double rank 0 items ${opts.items ?? nx * ny * nz} data follows`,
    ...rows,
    'attribute "dep" string "positions"',
    'object "regular positions regular connections" class field',
    'component "positions" value 1',
    'component "connections" value 2',
    'component "data" value 3',
    '',
  ].join('\n');
}

export function buildNrrd(header: Record<string, string>, data: Uint8Array | string, opts: { gzip?: boolean } = {}): Uint8Array {
  const lines = ['NRRD0004', '# test', ...Object.entries(header).map(([k, v]) => `${k}: ${v}`), '', ''];
  const head = new TextEncoder().encode(lines.join('\n'));
  let body = typeof data === 'string' ? new TextEncoder().encode(data) : data;
  if (opts.gzip) body = gzipSync(body);
  const out = new Uint8Array(head.length + body.length);
  out.set(head);
  out.set(body, head.length);
  return out;
}

/** Little- or big-endian bytes of typed samples. */
export function sampleBytes(values: number[], type: 'uint8' | 'int8' | 'uint16' | 'int16' | 'float32', bigEndian = false): Uint8Array {
  const size = type === 'float32' ? 4 : type.endsWith('16') ? 2 : 1;
  const out = new Uint8Array(values.length * size);
  const dv = new DataView(out.buffer);
  values.forEach((v, i) => {
    const o = i * size;
    if (type === 'uint8') dv.setUint8(o, v);
    else if (type === 'int8') dv.setInt8(o, v);
    else if (type === 'uint16') dv.setUint16(o, v, !bigEndian);
    else if (type === 'int16') dv.setInt16(o, v, !bigEndian);
    else dv.setFloat32(o, v, !bigEndian);
  });
  return out;
}

export const idx = (dims: readonly number[], x: number, y: number, z: number) => x + dims[0]! * (y + dims[1]! * z);
