import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CodecError,
  FrameDecoder,
  FrameEncoder,
  boxForErrorBound,
  decodeFrame,
  dequantizePositions,
  encodeFrame2,
  ensureSnappy,
  float32ErrorBound,
  quantizeInterleaved,
  type Frame2,
} from '../src/index.ts';
import { bitpackDecode, bitpackEncode } from '../src/bitpack.ts';
import { hasSharedData, loadAdk } from './helpers.ts';

function errorOf(f: () => unknown): CodecError | null {
  try {
    f();
  } catch (e) {
    if (e instanceof CodecError) return e;
    throw e;
  }
  return null;
}

/** A water-box-like trajectory: O, H, H triples (H within 1 Å of O) diffusing, plus a chain. */
function waterFrames(molecules: number, frames: number, seed: number, jump = 1.5): Float32Array[] {
  let s = seed >>> 0 || 1;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const o = Array.from({ length: 3 * molecules }, () => rnd() * 40 - 20);
  const out: Float32Array[] = [];
  for (let f = 0; f < frames; f++) {
    const xyz = new Float32Array(9 * molecules);
    for (let m = 0; m < molecules; m++) {
      for (let a = 0; a < 3; a++) {
        o[3 * m + a] = Math.max(-24, Math.min(24, o[3 * m + a]! + (rnd() - 0.5) * jump));
        xyz[9 * m + a] = o[3 * m + a]!;
        xyz[9 * m + 3 + a] = o[3 * m + a]! + (rnd() - 0.5) * 1.8;
        xyz[9 * m + 6 + a] = o[3 * m + a]! + (rnd() - 0.5) * 1.8;
      }
    }
    out.push(xyz);
  }
  return out;
}

const box = { bboxMin: [-25, -25, -25], bboxMax: [25, 25, 25] };

beforeAll(async () => {
  await ensureSnappy();
});

describe('bitpack stage (block bit-packing with exceptions)', () => {
  it('property: any values < 2^17 round-trip for every block size', () => {
    fc.assert(
      fc.property(fc.array(fc.oneof(fc.integer({ min: 0, max: 15 }), fc.integer({ min: 0, max: 2 ** 17 - 1 })), { maxLength: 700 }), fc.integer({ min: 5, max: 8 }), (vals, L) => {
        const z = new Uint32Array(vals);
        const words = bitpackEncode(z, z.length, L);
        const out = new Uint32Array(z.length);
        bitpackDecode(words, z.length, L, out, 0);
        expect(Array.from(out)).toEqual(vals);
      }),
      { numRuns: 300 },
    );
  });

  it('outliers become exceptions instead of widening the block', () => {
    const z = new Uint32Array(128).fill(3);
    z[17] = 100_000;
    const words = bitpackEncode(z, z.length, 7);
    // 19 header bits + 128 × 2 bits + one exception (7 + 15 bits) -> 297 bits, 10 words (not 128 × 17 bits)
    expect(words.length).toBe(10);
    const out = new Uint32Array(128);
    bitpackDecode(words, 128, 7, out, 0);
    expect(Array.from(out)).toEqual(Array.from(z));
  });

  it('malformed streams raise CodecError with the byte offset of the block', () => {
    const z = new Uint32Array(300).map((_, i) => (i * 7919) % 1000);
    const words = bitpackEncode(z, z.length, 6);
    const out = new Uint32Array(300);
    // truncated: drop the last words
    const cut = errorOf(() => bitpackDecode(words.subarray(0, words.length - 3), 300, 6, out, 1000));
    expect(cut?.code).toBe('truncated');
    expect(cut!.offset).toBeGreaterThanOrEqual(1000);
    expect(cut!.offset).toBeLessThan(1000 + 4 * words.length);
    // trailing words
    const longer = new Uint32Array(words.length + 2);
    longer.set(words);
    const trail = errorOf(() => bitpackDecode(longer, 300, 6, out, 1000));
    expect(trail?.code).toBe('invalid');
    expect(trail!.offset).toBe(1000 + 4 * words.length);
    // block 0 header: width 31 > 17
    const wide = words.slice();
    wide[0] = (wide[0]! & ~31) | 31;
    expect(errorOf(() => bitpackDecode(wide, 300, 6, out, 1000))).toMatchObject({ code: 'invalid', offset: 1000 });
    // block 0 header: 127 exceptions for 64 values
    const many = words.slice();
    many[0] = (many[0]! & ~(127 << 10)) | (127 << 10);
    expect(errorOf(() => bitpackDecode(many, 300, 6, out, 1000))).toMatchObject({ code: 'invalid', offset: 1000 });
    // a block size outside 2^5..2^8
    expect(errorOf(() => bitpackDecode(words, 300, 9, out, 1000))?.code).toBe('invalid');
  });
});

describe('frame format 2 chain [1,5,6] (predict > bitpack)', () => {
  it('property: random water-like trajectories round-trip exactly; Float32 error <= the requested bound', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 30 }),
        fc.integer({ min: 1, max: 6 }),
        fc.integer({ min: 1, max: 4 }),
        fc.boolean(),
        fc.boolean(),
        fc.integer(),
        fc.double({ min: 0.002, max: 0.2, noNaN: true }),
        (molecules, nframes, keyInterval, snappy, delta, seed, e) => {
          const frames = waterFrames(molecules, nframes, seed);
          const bound = float32ErrorBound(e, box.bboxMin, box.bboxMax);
          const enc = new FrameEncoder({ ...box, errorBound: bound, keyInterval, snappy, delta, pack: 'bitpack' });
          const dec = new FrameDecoder();
          frames.forEach((f, i) => {
            const qb = enc.quantizationBox(f);
            const d = dec.decode(enc.encode(f, i)) as Frame2;
            expect(d.chain).toEqual(snappy ? ['quantize-u16', 'predict', 'bitpack', 'snappy'] : ['quantize-u16', 'predict', 'bitpack']);
            expect(d.positions).toEqual(quantizeInterleaved(f, qb.bboxMin, qb.bboxMax));
            if (d.referenceFrame === -1) expect(d.predictor).toBe('spatial');
            else expect(['temporal', 'hybrid']).toContain(d.predictor);
            const v = dequantizePositions(d.positions, d.bboxMin, d.bboxMax);
            for (let k = 0; k < v.length; k++) expect(Math.abs(v[k]! - f[k]!)).toBeLessThanOrEqual(e);
          });
        },
      ),
      { numRuns: 120 },
    );
  });

  it('each predictor can be forced and decodes; key frames use the spatial one', () => {
    const frames = waterFrames(40, 2, 7);
    const q = frames.map((f) => quantizeInterleaved(f, box.bboxMin, box.bboxMax));
    const reference = { frameIndex: 0, positions: q[0]! };
    for (const predictor of ['temporal', 'hybrid', 'spatial'] as const) {
      for (const log2Block of [5, 8]) {
        const bytes = encodeFrame2(q[1]!, { frameIndex: 1, ...box, pack: 'bitpack', reference, packOptions: { predictor, log2Block, near: [30] } });
        const d = decodeFrame(bytes, q[0]) as Frame2;
        expect(d.predictor).toBe(predictor);
        expect(d.referenceFrame).toBe(predictor === 'spatial' ? -1 : 0);
        expect(d.positions).toEqual(q[1]);
      }
    }
    const key = decodeFrame(encodeFrame2(q[0]!, { frameIndex: 0, ...box, pack: 'bitpack' })) as Frame2;
    expect(key).toMatchObject({ predictor: 'spatial', referenceFrame: -1 });
    expect(key.positions).toEqual(q[0]);
    expect(() => encodeFrame2(q[0]!, { frameIndex: 0, ...box, pack: 'bitpack', packOptions: { predictor: 'temporal' } })).toThrow(CodecError);
  });

  it('the hybrid predictor beats plain temporal deltas on diffusing water, and bitpack beats varint', () => {
    const frames = waterFrames(400, 4, 3, 6);
    const size = (pack: 'varint' | 'bitpack') => {
      const enc = new FrameEncoder({ ...box, pack, keyInterval: 4 });
      return frames.map((f, i) => enc.encode(f, i).length);
    };
    const v = size('varint');
    const b = size('bitpack');
    for (let i = 0; i < 4; i++) expect(b[i]!).toBeLessThan(v[i]!);
    const q = frames.map((f) => quantizeInterleaved(f, box.bboxMin, box.bboxMax));
    const reference = { frameIndex: 0, positions: q[0]! };
    const t = encodeFrame2(q[1]!, { frameIndex: 1, ...box, pack: 'bitpack', reference, packOptions: { predictor: 'temporal' } });
    const h = encodeFrame2(q[1]!, { frameIndex: 1, ...box, pack: 'bitpack', reference, packOptions: { predictor: 'hybrid' } });
    expect(h.length).toBeLessThan(t.length);
  });

  it('missing reference, truncated and corrupt payloads raise CodecError with byte offsets', () => {
    const frames = waterFrames(30, 2, 11);
    const enc = new FrameEncoder({ ...box, pack: 'bitpack' });
    const keyMsg = enc.encode(frames[0]!, 0);
    const deltaMsg = enc.encode(frames[1]!, 1);
    const ref = (decodeFrame(keyMsg) as Frame2).positions;
    expect(errorOf(() => decodeFrame(deltaMsg))).toMatchObject({ code: 'missing-reference', offset: 24 });
    // a payload cut short, with the header lengths adjusted so only the payload is inconsistent
    const shorten = (m: Uint8Array, by: number): Uint8Array => {
      const stored = new DataView(m.buffer, m.byteOffset).getUint32(32, true);
      const keep = stored - by;
      const out = new Uint8Array(104 + ((keep + 3) & ~3));
      out.set(m.subarray(0, 104 + keep));
      const v = new DataView(out.buffer);
      v.setUint32(12, out.length, true);
      v.setUint32(28, keep, true);
      v.setUint32(32, keep, true);
      return out;
    };
    for (const [m, r] of [[keyMsg, undefined], [deltaMsg, ref]] as const) {
      const stored = new DataView(m.buffer, m.byteOffset).getUint32(32, true);
      for (let by = 4; by <= stored - 28; by += 4) {
        const e = errorOf(() => decodeFrame(shorten(m, by), r));
        expect(e, `cut ${by}`).not.toBeNull();
        expect(['truncated', 'invalid', 'out-of-bounds']).toContain(e!.code);
        expect(e!.offset, `cut ${by}: ${e!.message}`).toBeGreaterThanOrEqual(24);
      }
    }
    // hybrid: the streams must hold exactly what the classes (from the reference) need
    const q = frames.map((f) => quantizeInterleaved(f, box.bboxMin, box.bboxMax));
    const hyb = encodeFrame2(q[1]!, { frameIndex: 1, ...box, pack: 'bitpack', reference: { frameIndex: 0, positions: q[0]! }, packOptions: { predictor: 'hybrid', near: [30] } });
    expect((decodeFrame(hyb, q[0]) as Frame2).positions).toEqual(q[1]);
    const hv = new DataView(hyb.buffer);
    const mA = hv.getUint32(112, true);
    const bAt = 108 + 12 + 4 * hv.getUint32(116, true);
    expect(mA % 3).toBe(0);
    const moved = hyb.slice();
    const mv = new DataView(moved.buffer);
    mv.setUint32(112, mA - 3, true);
    mv.setUint32(bAt + 4, mv.getUint32(bAt + 4, true) + 3, true);
    expect(['invalid', 'truncated']).toContain(errorOf(() => decodeFrame(moved, q[0]))?.code);
    const uneven = hyb.slice();
    new DataView(uneven.buffer).setUint32(112, mA + 1, true);
    expect(errorOf(() => decodeFrame(uneven, q[0]))).toMatchObject({ code: 'invalid', offset: 112 });
    // an unknown predictor byte (payload offset 0 = message offset 104)
    const badPredictor = keyMsg.slice();
    badPredictor[104] = 7;
    expect(errorOf(() => decodeFrame(badPredictor))).toMatchObject({ code: 'unknown-codec', offset: 104 });
    // a key frame claiming the temporal predictor
    const keyTemporal = keyMsg.slice();
    keyTemporal[104] = 0;
    expect(errorOf(() => decodeFrame(keyTemporal))).toMatchObject({ code: 'invalid', offset: 104 });
    // class map: atom 0 with class 1 (map word 0 at 108)
    const badClass = keyMsg.slice();
    badClass[108] = (badClass[108]! & ~3) | 1;
    expect(errorOf(() => decodeFrame(badClass))).toMatchObject({ code: 'invalid', offset: 108 });
    // random byte changes: a CodecError or a frame, never another exception
    fc.assert(
      fc.property(fc.boolean(), fc.integer({ min: 0, max: 10_000 }), fc.integer({ min: 0, max: 255 }), (isKey, at, val) => {
        const m = (isKey ? keyMsg : deltaMsg).slice();
        m[at % m.length] = val;
        try {
          decodeFrame(m, isKey ? undefined : ref);
        } catch (e) {
          if (!(e instanceof CodecError)) throw e;
        }
      }),
      { numRuns: 2000 },
    );
  });

  it.skipIf(!hasSharedData)(`adk_dims.dcd: <= 3 bytes per atom per frame at 0.02 Å (and below the varint chain)${hasSharedData ? '' : ' (../shared/data absent: skipped)'}`, () => {
    const { atomCount, frames } = loadAdk();
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const f of frames) for (let i = 0; i < f.length; i++) (lo[i % 3] = Math.min(lo[i % 3]!, f[i]!)), (hi[i % 3] = Math.max(hi[i % 3]!, f[i]!));
    const bound = float32ErrorBound(0.02, lo, hi);
    const qbox = boxForErrorBound(lo, hi, bound);
    const bytes = { varint: 0, bitpack: 0 };
    const keyBytes = { varint: 0, bitpack: 0 };
    let maxErr = 0;
    for (const pack of ['varint', 'bitpack'] as const) {
      const enc = new FrameEncoder({ ...qbox, pack, keyInterval: 10 });
      const dec = new FrameDecoder();
      frames.forEach((f, i) => {
        const m = enc.encode(f, i);
        bytes[pack] += m.length;
        if (i === 0) keyBytes[pack] = m.length;
        const d = dec.decode(m) as Frame2;
        const v = dequantizePositions(d.positions, d.bboxMin, d.bboxMax);
        for (let k = 0; k < v.length; k++) maxErr = Math.max(maxErr, Math.abs(v[k]! - f[k]!));
      });
    }
    const perAtom = bytes.bitpack / frames.length / atomCount;
    expect(maxErr).toBeLessThanOrEqual(0.02);
    expect(perAtom).toBeLessThanOrEqual(3);
    expect(bytes.bitpack).toBeLessThan(bytes.varint);
    // key frames shrink too: the spatial predictor against the raw u16 key frame (6 bytes per atom)
    expect(keyBytes.varint).toBeGreaterThan(6 * atomCount);
    expect(keyBytes.bitpack).toBeLessThan(0.6 * keyBytes.varint);
  });
});
