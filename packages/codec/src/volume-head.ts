/**
 * Volume head (kind 6, format 1, version 1): a bricked volume variant's meta.json and its single
 * coarsest brick in one message, so a client reaches its first image in one round trip instead
 * of two (meta.json, then the brick). Served as `head.bin` next to meta.json; both parts are byte
 * for byte the files they stand for (the brick stays available at its own immutable URL).
 *
 *    0  16  header, kind=6, format=1, version=1, flags=0
 *   16   4  u32 metaLength M: bytes of meta.json (UTF-8)
 *   20   4  u32 brickLength B: bytes of the brick message (a multiple of 4)
 *   24   M  meta.json, UTF-8; zero padding to 4
 *    .   B  the coarsest brick's message (bricks/<L>/0_0_0.bin: kind 5, format 1 or 2)
 */
import { ByteReader, ByteWriter, MessageKind, align4, decodeUtf8, encodeUtf8, readHeader } from './bytes.ts';
import { CodecError } from './errors.ts';

export const VOLUME_HEAD_VERSION = 1;

export interface VolumeHead {
  /** meta.json as text. */
  metaJson: string;
  /** The coarsest brick's message (a view into the input where aligned). */
  brick: Uint8Array;
}

export function encodeVolumeHead(metaJson: string | Uint8Array, brick: Uint8Array): Uint8Array {
  const meta = typeof metaJson === 'string' ? encodeUtf8(metaJson) : metaJson;
  if (brick.length % 4 !== 0) throw new CodecError('invalid', -1, 'a brick message is a multiple of 4 bytes');
  const w = new ByteWriter(24 + align4(meta.length) + brick.length);
  w.header(MessageKind.volumeHead, 1, VOLUME_HEAD_VERSION, 0);
  w.u32(meta.length);
  w.u32(brick.length);
  w.raw(meta);
  w.pad4();
  w.raw(brick);
  return w.finish();
}

export function decodeVolumeHead(bytes: ArrayBuffer | Uint8Array): VolumeHead {
  const r = new ByteReader(bytes);
  const h = readHeader(r, MessageKind.volumeHead, { 1: VOLUME_HEAD_VERSION });
  if (h.flags !== 0) throw new CodecError('unknown-codec', 8, `unknown volume head flags 0x${h.flags.toString(16)}`);
  const metaLength = r.u32('metaLength');
  const brickLength = r.u32('brickLength');
  const meta = r.rawView(metaLength, 'meta.json');
  r.pad4();
  if (brickLength % 4 !== 0) throw new CodecError('invalid', 20, 'brick length is not a multiple of 4');
  const brick = r.rawView(brickLength, 'brick');
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the volume head');
  return { metaJson: decodeUtf8(meta), brick };
}
