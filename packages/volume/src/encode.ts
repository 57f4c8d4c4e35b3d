/**
 * Brick messages of a variant, encoded with @vizstream/codec (format 1 = thesis Figure 6.2,
 * format 2 = typed; byte layouts in packages/codec/src/brick.ts and docs/wire-format.md).
 * The voxels are the brick's clipped region (bricking.ts), x fastest. Format 1 carries brick
 * indices and level as u8, so a variant whose layout needs more than 256 bricks per axis is refused.
 * Snappy needs `ensureSnappy()` (codec) to have been awaited.
 */
import { encodeBrick1, encodeBrick2, type BrickData, type BrickDataType } from '@vizstream/codec';
import { extractBrick, type BrickLayout, type BrickRegion } from './bricking.ts';
import { VolumeError, type VolumeData, type VolumeDType } from './model.ts';
import { normalize, normalizationRange, type NormalizeBits } from './normalize.ts';
import type { Pyramid } from './pyramid.ts';
import type { Variant } from './variant.ts';

export interface EncodingInfo {
  /** Brick message format (1 thesis, 2 vizstream). */
  format: 1 | 2;
  /** Voxel type in the message. */
  dataType: BrickDataType;
  snappy: boolean;
  /** Normalization of u8/u16 encodings: v ≈ range[0] + q · (range[1] − range[0]) / (2^bits − 1). */
  normalization?: { bits: NormalizeBits; range: [number, number] };
}

const NATIVE: Record<VolumeDType, BrickDataType> = { uint8: 'u8', int8: 'i8', uint16: 'u16', int16: 'i16', float32: 'f32' };

export function encodingInfo(pyramid: Pyramid, v: Variant): EncodingInfo {
  const vol = pyramid.volume;
  switch (v.encoding) {
    case 'thesis':
      return { format: 1, dataType: 'u8', snappy: v.snappy, normalization: { bits: 8, range: normalizationRange(vol, 8) } };
    case 'u8':
      return { format: 2, dataType: 'u8', snappy: v.snappy, normalization: { bits: 8, range: normalizationRange(vol, 8) } };
    case 'u16':
      return { format: 2, dataType: 'u16', snappy: v.snappy, normalization: { bits: 16, range: normalizationRange(vol, 16) } };
    case 'native':
      return { format: 2, dataType: NATIVE[vol.dtype], snappy: v.snappy };
  }
}

/** Throws when the layout cannot be carried by the variant's format. */
export function checkEncodable(pyramid: Pyramid, layout: BrickLayout, v: Variant): void {
  const limit = v.encoding === 'thesis' ? 256 : 65536;
  for (const l of layout.levels) {
    if (l.bricks.some((b) => b > limit) || l.level >= 256) {
      throw new VolumeError(pyramid.volume.name, `variant ${v.brickSize}-${v.encoding} needs ${l.bricks.join('x')} bricks at level ${l.level}; brick format ${v.encoding === 'thesis' ? 1 : 2} allows ${limit} per axis (use larger bricks)`);
    }
  }
}

export function encodeBrickRegion(pyramid: Pyramid, r: BrickRegion, v: Variant, info: EncodingInfo = encodingInfo(pyramid, v)): Uint8Array {
  const voxels: VolumeData = extractBrick(pyramid, r);
  const data: BrickData = info.normalization ? normalize(voxels, info.normalization.range, info.normalization.bits) : voxels;
  if (info.format === 1) return encodeBrick1({ data: data as Uint8Array, brick: r.brick, level: r.level }, { snappy: v.snappy });
  return encodeBrick2({ brick: r.brick, level: r.level, dims: r.size, data }, { snappy: v.snappy });
}
