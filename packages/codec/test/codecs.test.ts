import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CodecError, colorPack, colorRGB8, normalXY, octNormal, packRGB, quantizeU16, setSnappy, getSnappy, snappy, temporalDelta, unpackRGB, zigzagVarint, ensureSnappy } from '../src/index.ts';

describe('elementary codecs', () => {
  it('zigzag-varint: known bytes and property round trip', () => {
    expect(Array.from(zigzagVarint.encode(new Int32Array([0, -1, 1, -64, 64, 300]), undefined as never))).toEqual([0, 1, 2, 127, 0x80, 1, 0xd8, 4]);
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -(2 ** 31), max: 2 ** 31 - 1 })), (xs) => {
        const a = Int32Array.from(xs);
        expect(zigzagVarint.decode(zigzagVarint.encode(a, { count: a.length }), { count: a.length })).toEqual(a);
      }),
    );
    expect(() => zigzagVarint.decode(new Uint8Array([0x80]), { count: 1 })).toThrow(CodecError);
    expect(() => zigzagVarint.decode(new Uint8Array([0xff, 0xff, 0xff, 0xff, 0x7f]), { count: 1 })).toThrow(CodecError);
    expect(() => zigzagVarint.decode(new Uint8Array([1, 2]), { count: 1 })).toThrow(CodecError);
  });
  it('temporal delta round-trips and refuses out-of-range results', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.integer({ min: 0, max: 65535 }), fc.integer({ min: 0, max: 65535 }))), (pairs) => {
        const q = Uint16Array.from(pairs.map((p) => p[0]));
        const reference = Uint16Array.from(pairs.map((p) => p[1]));
        expect(temporalDelta.decode(temporalDelta.encode(q, { reference }), { reference })).toEqual(q);
      }),
    );
    expect(() => temporalDelta.decode(new Int32Array([-2]), { reference: new Uint16Array([1]) })).toThrow(CodecError);
  });
  it('colours and normals', () => {
    expect(Array.from(colorPack.encode(new Uint32Array([0xff8000, 0x0000ff]), undefined))).toEqual([255, 128, 0, 0, 0, 255]);
    expect(Array.from(colorPack.decode(new Uint8Array([255, 128, 0]), undefined))).toEqual([0xff8000]);
    expect(unpackRGB(packRGB(1, 2, 3))).toEqual([1, 2, 3]);
    expect(Array.from(colorRGB8.encode(new Float32Array([0, 0.5, 1, 2, -1]), undefined))).toEqual([0, 128, 255, 255, 0]);
    const n = new Float32Array([0, 0, -1, 0.6, -0.8, 0]);
    const d = octNormal.decode(octNormal.encode(n, undefined), undefined);
    for (let i = 0; i < 6; i++) expect(d[i]).toBeCloseTo(n[i]!, 4);
    const xy = normalXY.decode(normalXY.encode(new Float32Array([0.6, 0, 0.8]), undefined), undefined);
    expect(xy[2]).toBeCloseTo(0.8, 6);
    expect(Array.from(quantizeU16.encode(new Float32Array([0, 5, 10]), { bboxMin: [0, 0, 0], bboxMax: [10, 10, 10] }))).toEqual([0, 32768, 65535]);
  });
  it('snappy codec needs a loaded implementation', async () => {
    const saved = getSnappy();
    setSnappy(undefined);
    try {
      snappy.encode(new Uint8Array(3), undefined as never);
      expect.unreachable();
    } catch (e) {
      expect((e as CodecError).code).toBe('codec-unavailable');
    }
    setSnappy(saved);
    await ensureSnappy();
    const data = new Uint8Array(1000).map((_, i) => i % 7);
    const c = snappy.encode(data, { length: 1000 });
    expect(c.length).toBeLessThan(200);
    expect(snappy.decode(c, { length: 1000 })).toEqual(data);
    expect(() => snappy.decode(c, { length: 999 })).toThrow(CodecError);
  });
});

import { decodeDeltaVarint } from '../src/index.ts';
describe('fused delta-varint decode', () => {
  it('equals zigzagVarint.decode + temporalDelta.decode, same errors', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.integer({ min: 0, max: 65535 }), fc.integer({ min: 0, max: 65535 }))), (pairs) => {
        const q = Uint16Array.from(pairs.map((p) => p[0]));
        const reference = Uint16Array.from(pairs.map((p) => p[1]));
        const bytes = zigzagVarint.encode(temporalDelta.encode(q, { reference }), { count: q.length });
        expect(decodeDeltaVarint(bytes, reference)).toEqual(q);
        if (bytes.length > 0) expect(() => decodeDeltaVarint(bytes.subarray(0, bytes.length - 1), reference)).toThrow(CodecError);
      }),
    );
    expect(() => decodeDeltaVarint(new Uint8Array([3]), new Uint16Array([0]))).toThrow(CodecError); // -2: outside u16
    expect(() => decodeDeltaVarint(new Uint8Array([0, 0]), new Uint16Array([0]))).toThrow(CodecError);
  });
});
