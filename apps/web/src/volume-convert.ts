/**
 * Brick voxels → the values the textures hold.
 *
 * 8-bit path (`brickToU8`): format 1 and u8 bricks are already u8 (the server normalized them);
 * u16 bricks are 16-bit normalized (v · 255 / 65535); native bricks are normalized here with the
 * volume's value range, as the server does for u8.
 *
 * 16-bit path (`brickToU16`): u16 = round((value − lo) / (hi − lo) · 65535), clamped, NaN → 0, with
 * [lo, hi] = the volume's value range — so a 12-bit CT in a uint16 file (which the u16 encoding
 * passes through unchanged as 0 … 65535) spreads over the whole 16 bits. u16 bricks are first
 * mapped back to values through their normalization range; u8 bricks can only give v · 257.
 */
import type { BrickMessage } from '@vizstream/codec';
import type { VolumeMetaDoc } from './volume-meta.ts';

export function brickToU8(b: BrickMessage, meta: VolumeMetaDoc): Uint8Array {
  if (b.format === 1 || b.dataType === 'u8') {
    return b.data as Uint8Array;
  }
  const src = b.data;
  const out = new Uint8Array(src.length);
  if (b.dataType === 'u16' && meta.encoding.normalization?.bits === 16) {
    for (let i = 0; i < src.length; i++) out[i] = Math.round((src[i]! * 255) / 65535);
    return out;
  }
  const [lo, hi] = meta.valueRange;
  const scale = hi > lo ? 255 / (hi - lo) : 0;
  for (let i = 0; i < src.length; i++) {
    const v = (src[i]! - lo) * scale;
    out[i] = v > 0 ? (v < 255 ? Math.round(v) : 255) : 0; // NaN → 0
  }
  return out;
}

export function brickToU16(b: BrickMessage, meta: VolumeMetaDoc): Uint16Array {
  const src = b.data;
  const out = new Uint16Array(src.length);
  if (b.format === 1 || b.dataType === 'u8') {
    for (let i = 0; i < src.length; i++) out[i] = src[i]! * 257;
    return out;
  }
  const [lo, hi] = meta.valueRange;
  // Value of a stored sample: u16 encodings through their normalization range, native as is.
  let a = 1;
  let c = 0;
  const n = meta.encoding.normalization;
  if (b.dataType === 'u16' && n?.bits === 16) {
    a = (n.range[1] - n.range[0]) / 65535;
    c = n.range[0];
  }
  const scale = hi > lo ? 65535 / (hi - lo) : 0;
  const k = a * scale;
  const off = (c - lo) * scale;
  for (let i = 0; i < src.length; i++) {
    const v = src[i]! * k + off;
    out[i] = v > 0 ? (v < 65535 ? Math.round(v) : 65535) : 0; // NaN → 0
  }
  return out;
}
