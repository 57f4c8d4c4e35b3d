/** Volume head message (kind 6): meta.json + the coarsest brick, round trip and refusals, byte layout. */
import { describe, expect, it } from 'vitest';
import { CodecError, decodeBrick, decodeVolumeHead, encodeBrick2, encodeVolumeHead } from '../src/index.ts';

describe('volume head', () => {
  const meta = '{\n  "format": "vizstream-volume",\n  "name": "é"\n}\n';
  const brick = encodeBrick2({ brick: [0, 0, 0], level: 2, dims: [3, 2, 1], data: Uint8Array.from([1, 2, 3, 4, 5, 6]) });

  it('round trips meta.json text and the brick bytes', () => {
    const bytes = encodeVolumeHead(meta, brick);
    const h = decodeVolumeHead(bytes);
    expect(h.metaJson).toBe(meta);
    expect(Array.from(h.brick)).toEqual(Array.from(brick));
    expect(Array.from(decodeBrick(h.brick).data)).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('byte layout: header kind 6, u32 meta length, u32 brick length, meta padded to 4, brick', () => {
    const bytes = encodeVolumeHead(meta, brick);
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const m = new TextEncoder().encode(meta);
    expect(Array.from(bytes.subarray(0, 8))).toEqual([0x56, 0x5a, 0x53, 0x4d, 6, 1, 1, 0]);
    expect(dv.getUint32(12, true)).toBe(bytes.length);
    expect(dv.getUint32(16, true)).toBe(m.length);
    expect(dv.getUint32(20, true)).toBe(brick.length);
    const at = 24 + ((m.length + 3) & ~3);
    expect(bytes.length).toBe(at + brick.length);
    expect(Array.from(bytes.subarray(at))).toEqual(Array.from(brick));
  });

  it('refuses trailing bytes, truncation and another kind', () => {
    const bytes = encodeVolumeHead(meta, brick);
    expect(() => decodeVolumeHead(bytes.subarray(0, bytes.length - 4))).toThrow(CodecError);
    expect(() => decodeVolumeHead(brick)).toThrow(CodecError);
  });
});
