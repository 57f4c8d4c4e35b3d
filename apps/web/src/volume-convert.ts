/**
 * Brick voxels → the u8 values the textures hold. Format 1 and u8 bricks are already u8 (the
 * server normalized them); u16 bricks are 16-bit normalized (v · 255 / 65535); native bricks are
 * normalized here with the volume's value range, as the server does for u8.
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
