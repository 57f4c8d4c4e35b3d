/**
 * A variant says how bricks are cut and encoded; it is one URL path segment (and the choice of a
 * static pack):
 *
 *   <brickSize>-<encoding>[-snappy]        e.g. 64-thesis, 64-thesis-snappy, 32-u16, 128-native
 *
 *   encoding  thesis  brick format 1 (thesis Figure 6.2), u8 normalized (normalize.ts, 8 bits)
 *             u8      brick format 2, u8 normalized (8 bits)
 *             u16     brick format 2, u16 normalized (16 bits, for CT)
 *             native  brick format 2 in the volume's own type (u8/i8/u16/i16/f32)
 *   snappy    the body (format 1) or the voxel data (format 2) Snappy-compressed
 */
import { VolumeError } from './model.ts';

export type BrickEncoding = 'thesis' | 'u8' | 'u16' | 'native';
export const BRICK_ENCODINGS: readonly BrickEncoding[] = ['thesis', 'u8', 'u16', 'native'];

export interface Variant {
  brickSize: number;
  encoding: BrickEncoding;
  snappy: boolean;
}

export const DEFAULT_VARIANT: Variant = { brickSize: 64, encoding: 'thesis', snappy: false };

/** Brick sizes the server and the CLI offer (256 and 512: whole-volume bricks for the transfer benchmark). */
export const BRICK_SIZES: readonly number[] = [32, 64, 128, 256, 512];

export function variantName(v: Variant): string {
  return `${v.brickSize}-${v.encoding}${v.snappy ? '-snappy' : ''}`;
}

/** Parses a variant segment; null when it is not one (sizes limited to `sizes`). */
export function parseVariant(s: string, sizes: readonly number[] = BRICK_SIZES): Variant | null {
  const m = /^([1-9][0-9]{0,2})-(thesis|u8|u16|native)(-snappy)?$/.exec(s);
  if (m === null) return null;
  const brickSize = Number(m[1]);
  if (!sizes.includes(brickSize)) return null;
  return { brickSize, encoding: m[2] as BrickEncoding, snappy: m[3] !== undefined };
}

export function checkVariant(file: string, v: Variant): void {
  if (!BRICK_ENCODINGS.includes(v.encoding)) throw new VolumeError(file, `unknown brick encoding "${v.encoding}"`);
}
