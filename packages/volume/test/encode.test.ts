/** Brick messages of every variant decode (packages/codec) to the right voxels; normalization. */
import { decodeBrick, ensureSnappy } from '@vizstream/codec';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  allBricks,
  brickLayout,
  buildPyramid,
  checkEncodable,
  encodeBrickRegion,
  extractBrick,
  makeVolume,
  normalize,
  normalizationRange,
  parseVariant,
  syntheticVolume,
  variantName,
  type Variant,
} from '../src/index.ts';

beforeAll(async () => {
  await ensureSnappy();
});

describe('normalize', () => {
  it('maps [lo, hi] linearly onto 8 or 16 bits, clamps, NaN → 0', () => {
    const d = Float32Array.from([-1, 0, 0.5, 1, 2, NaN]);
    expect(Array.from(normalize(d, [0, 1], 8))).toEqual([0, 0, 128, 255, 255, 0]);
    expect(Array.from(normalize(d, [0, 1], 16))).toEqual([0, 0, 32768, 65535, 65535, 0]);
    expect(Array.from(normalize(Int16Array.from([-1024, 0, 3071]), [-1024, 3071], 16))).toEqual([0, Math.round(1024 * (65535 / 4095)), 65535]);
    expect(Array.from(normalize(Uint8Array.from([3, 200]), [0, 255], 8))).toEqual([3, 200]);
    expect(Array.from(normalize(Float32Array.from([5, 5]), [5, 5], 8))).toEqual([0, 0]);
  });

  it('uint8 at 8 bits and uint16 at 16 bits pass through; everything else uses the value range', () => {
    expect(normalizationRange({ dtype: 'uint8', valueRange: [3, 200] }, 8)).toEqual([0, 255]);
    expect(normalizationRange({ dtype: 'uint8', valueRange: [3, 200] }, 16)).toEqual([3, 200]);
    expect(normalizationRange({ dtype: 'uint16', valueRange: [3, 200] }, 16)).toEqual([0, 65535]);
    expect(normalizationRange({ dtype: 'float32', valueRange: [-1, 2] }, 8)).toEqual([-1, 2]);
  });
});

describe('variants', () => {
  it('names round-trip; bad names are null', () => {
    for (const n of ['64-thesis', '32-u8-snappy', '128-u16', '64-native-snappy']) expect(variantName(parseVariant(n)!)).toBe(n);
    for (const n of ['48-thesis', '64-png', '64-thesis-zip', 'thesis', '064-thesis']) expect(parseVariant(n)).toBeNull();
  });

  it('every encoding decodes to the brick voxels', () => {
    const v = syntheticVolume({ dims: [40, 21, 19], seed: 4, dtype: 'float32' });
    const p = buildPyramid(v);
    const [lo, hi] = v.valueRange;
    for (const name of ['32-thesis', '32-thesis-snappy', '32-u8', '32-u16-snappy', '32-native', '32-native-snappy']) {
      const variant = parseVariant(name)!;
      const layout = brickLayout(p, 32);
      for (const r of allBricks(layout)) {
        const msg = decodeBrick(encodeBrickRegion(p, r, variant));
        const raw = extractBrick(p, r);
        expect([msg.brick, msg.level]).toEqual([r.brick, r.level]);
        const bits = variant.encoding === 'u16' ? 16 : 8;
        const top = 2 ** bits - 1;
        const want = variant.encoding === 'native' ? Array.from(raw) : Array.from(raw, (x) => Math.min(top, Math.max(0, Math.round(((x - lo) / (hi - lo)) * top))));
        expect(Array.from(msg.data)).toEqual(want);
        if (msg.format === 2) {
          expect(msg.dims).toEqual(r.size);
          expect(msg.dataType).toBe(variant.encoding === 'native' ? 'f32' : variant.encoding);
          expect(msg.codec).toBe(variant.snappy ? 'snappy' : 'raw');
        } else expect(variant.encoding).toBe('thesis');
      }
    }
  });

  it('native keeps integer types; format 1 refuses more than 256 bricks per axis', () => {
    const data = Int16Array.from({ length: 6 }, (_, i) => i * 1000 - 2000);
    const p = buildPyramid(makeVolume({ name: 'ct', format: 'test', dims: [6, 1, 1], dtype: 'int16', spacing: [1, 1, 1], origin: [0, 0, 0], data }));
    const layout = brickLayout(p, 4);
    const m = decodeBrick(encodeBrickRegion(p, [...allBricks(layout)][1]!, { brickSize: 4, encoding: 'native', snappy: false }));
    expect(m.format === 2 && m.dataType).toBe('i16');
    expect(Array.from(m.data)).toEqual([2000, 3000]);
    const wide = buildPyramid(makeVolume({ name: 'w', format: 'test', dims: [1028, 1, 1], dtype: 'uint8', spacing: [1, 1, 1], origin: [0, 0, 0], data: new Uint8Array(1028) }));
    const thesis: Variant = { brickSize: 4, encoding: 'thesis', snappy: false };
    expect(() => checkEncodable(wide, brickLayout(wide, 4), thesis)).toThrow(/allows 256 per axis/);
    expect(() => checkEncodable(wide, brickLayout(wide, 4), { ...thesis, encoding: 'u8' })).not.toThrow();
  });
});
