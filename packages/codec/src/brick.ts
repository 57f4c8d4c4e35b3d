/**
 * Volume bricks, two formats.
 *
 * ── Brick format 1 (kind 5, format 1, version 1): the thesis layout (Figure 6.2) ──
 *
 *   Uint8[] voxels + brick id + level -> Uint8Array
 *
 *    0  16  header, kind=5, format=1, version=1, flags bit 0: body Snappy-compressed
 *   16   4  u32 body length B (= voxelCount + 4)
 *   20   4  u32 stored length C (= B without Snappy)
 *   24   C  body, byte-for-byte Figure 6.2 (Snappy-compressed when flagged):
 *             voxelCount × u8 voxel data (x fastest), u8 id_x, u8 id_y, u8 id_z, u8 level
 *    .      zero padding to a multiple of 4
 *
 * ── Brick format 2 (kind 5, format 2, version 1) ──
 *
 *   typed voxels -> Uint8Array [-> Snappy]
 *
 *    0  16  header, kind=5, format=2, version=1, flags=0
 *   16   6  u16 × 3 brick index (x, y, z) within its level
 *   22   1  u8 level (0 = full resolution)
 *   23   1  u8 dataType: 1 u8, 2 i8, 3 u16, 4 i16, 5 f32
 *   24   6  u16 × 3 dims (voxels along x, y, z; x fastest)
 *   30   1  u8 codec: 0 raw, 4 snappy (codec ids as in frame chains)
 *   31   1  u8 0 (reserved)
 *   32   4  u32 payloadLength = dims product × sizeof(dataType)
 *   36   4  u32 storedLength
 *   40   .  voxel data (raw: a typed-array view straight into the message); zero padding to 4
 */
import { ByteReader, ByteWriter, MessageKind, align4, readHeader } from './bytes.ts';
import { CodecId } from './codecs.ts';
import { CodecError } from './errors.ts';
import { ensureSnappy, snappyCompress, snappyUncompress } from './snappy.ts';

export const BRICK_VERSION = 1;

export type BrickDataType = 'u8' | 'i8' | 'u16' | 'i16' | 'f32';
export type BrickData = Uint8Array | Int8Array | Uint16Array | Int16Array | Float32Array;
const TYPE_IDS: Record<BrickDataType, number> = { u8: 1, i8: 2, u16: 3, i16: 4, f32: 5 };
const TYPE_NAMES: Record<number, BrickDataType> = { 1: 'u8', 2: 'i8', 3: 'u16', 4: 'i16', 5: 'f32' };
const TYPE_SIZES: Record<BrickDataType, number> = { u8: 1, i8: 1, u16: 2, i16: 2, f32: 4 };

export function brickDataType(a: BrickData): BrickDataType {
  if (a instanceof Uint8Array) return 'u8';
  if (a instanceof Int8Array) return 'i8';
  if (a instanceof Uint16Array) return 'u16';
  if (a instanceof Int16Array) return 'i16';
  if (a instanceof Float32Array) return 'f32';
  throw new CodecError('invalid', -1, 'brick data must be Uint8, Int8, Uint16, Int16 or Float32');
}

export interface Brick1 {
  format: 1;
  brick: [number, number, number];
  level: number;
  /** voxelCount u8 voxels, a view into the message (or into the decompressed body) */
  data: Uint8Array;
}

export interface Brick2 {
  format: 2;
  brick: [number, number, number];
  level: number;
  dims: [number, number, number];
  dataType: BrickDataType;
  data: BrickData;
  codec: 'raw' | 'snappy';
}

export type BrickMessage = Brick1 | Brick2;

function need(ok: boolean, what: string): void {
  if (!ok) throw new CodecError('invalid', -1, what);
}

// Uint8[] voxels + brick id (3 × u8) + level (u8) -> Uint8Array (thesis Figure 6.2, optionally Snappy)
export function encodeBrick1(b: { data: Uint8Array; brick: ArrayLike<number>; level: number }, opts: { snappy?: boolean } = {}): Uint8Array {
  for (let a = 0; a < 3; a++) need(Number.isInteger(b.brick[a]) && b.brick[a]! >= 0 && b.brick[a]! < 256, 'format 1 brick ids are u8');
  need(Number.isInteger(b.level) && b.level >= 0 && b.level < 256, 'format 1 level is u8');
  const body = new Uint8Array(b.data.length + 4);
  body.set(b.data);
  body.set([b.brick[0]!, b.brick[1]!, b.brick[2]!, b.level], b.data.length);
  const stored = opts.snappy ? snappyCompress(body) : body;
  const w = new ByteWriter(align4(24 + stored.length));
  w.header(MessageKind.brick, 1, BRICK_VERSION, opts.snappy ? 1 : 0);
  w.u32(body.length);
  w.u32(stored.length);
  w.raw(stored);
  w.pad4();
  return w.finish();
}

export interface EncodeBrick2Input {
  brick: ArrayLike<number>;
  level: number;
  dims: ArrayLike<number>;
  data: BrickData;
}

// typed voxels (u8/i8/u16/i16/f32) -> Uint8Array (format 2 header + raw or Snappy data)
export function encodeBrick2(b: EncodeBrick2Input, opts: { snappy?: boolean } = {}): Uint8Array {
  for (let a = 0; a < 3; a++) {
    need(Number.isInteger(b.brick[a]) && b.brick[a]! >= 0 && b.brick[a]! <= 0xffff, 'brick index is u16');
    need(Number.isInteger(b.dims[a]) && b.dims[a]! >= 0 && b.dims[a]! <= 0xffff, 'brick dims are u16');
  }
  need(Number.isInteger(b.level) && b.level >= 0 && b.level < 256, 'level is u8');
  const type = brickDataType(b.data);
  need(b.data.length === b.dims[0]! * b.dims[1]! * b.dims[2]!, 'data length != dims product');
  const raw = new Uint8Array(b.data.buffer, b.data.byteOffset, b.data.byteLength);
  const stored = opts.snappy ? snappyCompress(raw) : raw;
  const w = new ByteWriter(align4(40 + stored.length));
  w.header(MessageKind.brick, 2, BRICK_VERSION, 0);
  for (let a = 0; a < 3; a++) w.u16(b.brick[a]!);
  w.u8(b.level);
  w.u8(TYPE_IDS[type]);
  for (let a = 0; a < 3; a++) w.u16(b.dims[a]!);
  w.u8(opts.snappy ? CodecId.snappy : 0);
  w.u8(0);
  w.u32(raw.length);
  w.u32(stored.length);
  w.raw(stored);
  w.pad4();
  return w.finish();
}

/** Uint8Array -> Brick1 | Brick2; voxel data is a view into the input when not compressed. */
export function decodeBrick(bytes: ArrayBuffer | Uint8Array): BrickMessage {
  const r = new ByteReader(bytes);
  const h = readHeader(r, MessageKind.brick, { 1: BRICK_VERSION, 2: BRICK_VERSION });
  if (h.format === 1) {
    if (h.flags & ~1) throw new CodecError('unknown-codec', 8, `unknown brick flags 0x${h.flags.toString(16)}`);
    const length = r.u32('body length');
    const storedLength = r.u32('stored length');
    if (length < 4) throw new CodecError('invalid', 16, 'body shorter than the brick id and level');
    const at = r.offset;
    const stored = r.rawView(storedLength, 'body');
    r.pad4();
    if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the brick');
    let body: Uint8Array = stored;
    if (h.flags & 1) body = snappyUncompress(stored, length, at);
    else if (storedLength !== length) throw new CodecError('invalid', 20, 'stored length != body length without Snappy');
    const n = length - 4;
    return { format: 1, data: body.subarray(0, n), brick: [body[n]!, body[n + 1]!, body[n + 2]!], level: body[n + 3]! };
  }
  if (h.flags !== 0) throw new CodecError('unknown-codec', 8, `unknown brick flags 0x${h.flags.toString(16)}`);
  const brick: [number, number, number] = [r.u16(), r.u16(), r.u16()];
  const level = r.u8();
  const typeId = r.u8();
  const dims: [number, number, number] = [r.u16(), r.u16(), r.u16()];
  const codec = r.u8();
  r.u8();
  const payloadLength = r.u32('payloadLength');
  const storedLength = r.u32('storedLength');
  const dataType = TYPE_NAMES[typeId];
  if (!dataType) throw new CodecError('unknown-codec', 23, `data type ${typeId} is not known`);
  if (codec !== 0 && codec !== CodecId.snappy) throw new CodecError('unknown-codec', 30, `brick codec ${codec} is not known`);
  const count = dims[0] * dims[1] * dims[2];
  if (payloadLength !== count * TYPE_SIZES[dataType]) throw new CodecError('out-of-bounds', 32, `payloadLength ${payloadLength} != ${count} voxels × ${TYPE_SIZES[dataType]}`);
  if (codec === 0 && storedLength !== payloadLength) throw new CodecError('invalid', 36, 'storedLength != payloadLength for raw data');
  const at = r.offset;
  const stored = r.rawView(storedLength, 'voxel data');
  r.pad4();
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the brick');
  const raw = codec === CodecId.snappy ? snappyUncompress(stored, payloadLength, at) : stored;
  return { format: 2, brick, level, dims, dataType, data: typedView(dataType, raw, count), codec: codec === 0 ? 'raw' : 'snappy' };
}

function typedView(type: BrickDataType, b: Uint8Array, count: number): BrickData {
  const size = TYPE_SIZES[type];
  const src = b.byteOffset % size === 0 ? b : b.slice();
  switch (type) {
    case 'u8':
      return src;
    case 'i8':
      return new Int8Array(src.buffer, src.byteOffset, count);
    case 'u16':
      return new Uint16Array(src.buffer, src.byteOffset, count);
    case 'i16':
      return new Int16Array(src.buffer, src.byteOffset, count);
    case 'f32':
      return new Float32Array(src.buffer, src.byteOffset, count);
  }
}

/** decodeBrick after loading Snappy when the message needs it. */
export async function decodeBrickAsync(bytes: ArrayBuffer | Uint8Array): Promise<BrickMessage> {
  const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (b.length >= 31 && b[4] === MessageKind.brick && ((b[5] === 1 && (b[8]! & 1) === 1) || (b[5] === 2 && b[30] === CodecId.snappy))) await ensureSnappy();
  return decodeBrick(bytes);
}
