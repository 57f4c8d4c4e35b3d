/**
 * Value-range normalization for textures: samples are mapped linearly from [lo, hi] onto the
 * integers 0 … 2^bits − 1, q = round((v − lo) / (hi − lo) · (2^bits − 1)), clamped; NaN → 0;
 * all 0 when hi = lo. bits = 8 is the thesis' u8 texture; bits = 16 keeps CT detail (R16 / R16UI
 * textures, or 16-bit bricks decoded to float). A client recovers v ≈ lo + q · (hi − lo) / (2^bits − 1).
 *
 * [lo, hi] is the volume's value range, except that uint8 data at 8 bits and uint16 data at 16 bits
 * are passed through unchanged ([0, 255] / [0, 65535]).
 */
import type { Volume, VolumeData } from './model.ts';

export type NormalizeBits = 8 | 16;

export function normalizationRange(volume: Pick<Volume, 'dtype' | 'valueRange'>, bits: NormalizeBits): [number, number] {
  if (bits === 8 && volume.dtype === 'uint8') return [0, 255];
  if (bits === 16 && volume.dtype === 'uint16') return [0, 65535];
  return [volume.valueRange[0], volume.valueRange[1]];
}

export function normalize(data: VolumeData, range: readonly [number, number], bits: 8): Uint8Array;
export function normalize(data: VolumeData, range: readonly [number, number], bits: 16): Uint16Array;
export function normalize(data: VolumeData, range: readonly [number, number], bits: NormalizeBits): Uint8Array | Uint16Array;
export function normalize(data: VolumeData, range: readonly [number, number], bits: NormalizeBits): Uint8Array | Uint16Array {
  const n = data.length;
  const out = bits === 8 ? new Uint8Array(n) : new Uint16Array(n);
  const [lo, hi] = range;
  const top = bits === 8 ? 255 : 65535;
  if ((bits === 8 && data instanceof Uint8Array && lo === 0 && hi === 255) || (bits === 16 && data instanceof Uint16Array && lo === 0 && hi === 65535)) {
    out.set(data);
    return out;
  }
  if (!(hi > lo)) return out;
  const k = top / (hi - lo);
  for (let i = 0; i < n; i++) {
    const q = Math.round((data[i]! - lo) * k);
    out[i] = q > 0 ? (q < top ? q : top) : 0; // NaN → 0
  }
  return out;
}
