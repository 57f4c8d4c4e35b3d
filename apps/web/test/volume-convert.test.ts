/** The 16-bit texture path's normalization: brick voxels → u16 over the volume's value range. */
import type { BrickMessage } from '@vizstream/codec';
import { describe, expect, it } from 'vitest';
import { brickToU16, brickToU8 } from '../src/volume-convert.ts';
import type { VolumeMetaDoc } from '../src/volume-meta.ts';
import { sixteenBitVariant } from '../src/volume-url.ts';

function meta(valueRange: [number, number], normalization?: { bits: number; range: [number, number] }): VolumeMetaDoc {
  return { valueRange, encoding: { format: 2, dataType: 'u16', snappy: false, ...(normalization ? { normalization } : {}) } } as unknown as VolumeMetaDoc;
}

const brick2 = (dataType: 'u8' | 'u16' | 'i16' | 'f32', data: ArrayLike<number>): BrickMessage => {
  const arr = dataType === 'u8' ? Uint8Array.from(data) : dataType === 'u16' ? Uint16Array.from(data) : dataType === 'i16' ? Int16Array.from(data) : Float32Array.from(data);
  return { format: 2, brick: [0, 0, 0], level: 0, dims: [arr.length, 1, 1], dataType, data: arr, codec: 'raw' } as BrickMessage;
};

describe('brickToU16', () => {
  it('a 12-bit CT in uint16 (u16 encoding passes 0 … 65535 through): spread over the value range', () => {
    // valueRange [0, 4095]; stored u16 = raw values (normalization range [0, 65535]).
    const out = brickToU16(brick2('u16', [0, 1, 2048, 4095, 5000]), meta([0, 4095], { bits: 16, range: [0, 65535] }));
    expect(Array.from(out)).toEqual([0, 16, Math.round((2048 * 65535) / 4095), 65535, 65535]);
    // Two neighbouring CT values stay apart (they merge at 8 bits).
    const u8 = brickToU8(brick2('u16', [1000, 1001]), meta([0, 4095], { bits: 16, range: [0, 65535] }));
    expect(u8[0]).toBe(u8[1]);
    const u16 = brickToU16(brick2('u16', [1000, 1001]), meta([0, 4095], { bits: 16, range: [0, 65535] }));
    expect(u16[1]! - u16[0]!).toBe(16);
  });

  it('u16 bricks normalized over another range are mapped back to values, then to the value range', () => {
    // int16 CT, value range [-1024, 3071], encoded as round((v + 1024) / 4095 · 65535).
    const range: [number, number] = [-1024, 3071];
    const enc = (v: number) => Math.round(((v - range[0]) / (range[1] - range[0])) * 65535);
    const out = brickToU16(brick2('u16', [enc(-1024), enc(0), enc(3071)]), meta(range, { bits: 16, range }));
    expect(Array.from(out)).toEqual([0, enc(0), 65535]);
  });

  it('native int16 and float32: value-range normalization, clamped, NaN → 0', () => {
    expect(Array.from(brickToU16(brick2('i16', [-1024, -2000, 1023, 3071, 4000]), meta([-1024, 3071])))).toEqual([0, 0, Math.round((2047 / 4095) * 65535), 65535, 65535]);
    expect(Array.from(brickToU16(brick2('f32', [0.25, NaN, -1, 2]), meta([0, 1])))).toEqual([16384, 0, 0, 65535]);
    expect(Array.from(brickToU16(brick2('f32', [5, 5]), meta([5, 5])))).toEqual([0, 0]);
  });

  it('u8 and format-1 bricks: v · 257 (0 → 0, 255 → 65535)', () => {
    expect(Array.from(brickToU16(brick2('u8', [0, 1, 255]), meta([0, 255])))).toEqual([0, 257, 65535]);
    const b1: BrickMessage = { format: 1, brick: [0, 0, 0], level: 0, data: Uint8Array.from([128]) };
    expect(Array.from(brickToU16(b1, meta([0, 255])))).toEqual([128 * 257]);
  });
});

describe('sixteenBitVariant', () => {
  it('thesis and u8 variants become u16 of the same brick size; others stay', () => {
    expect(sixteenBitVariant('64-thesis')).toBe('64-u16');
    expect(sixteenBitVariant('32-u8-snappy')).toBe('32-u16-snappy');
    expect(sixteenBitVariant('128-native')).toBe('128-native');
    expect(sixteenBitVariant('64-u16')).toBe('64-u16');
  });
});
