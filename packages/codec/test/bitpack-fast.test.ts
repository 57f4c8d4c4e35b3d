/**
 * The one-pass decoder of chain [1,5,6] (bitpack-stream.ts, bitpack-unpack.ts, frame2-pack.ts)
 * against the encoder's input: every frame decodes to exactly the quantized positions the
 * encoder was given, the Float32 positions stay within the requested error bound of the
 * original coordinates, and the streams match the reference unpacker (bitpackDecode) value for
 * value, for every width 0..17, every block size, short last blocks, exceptions, and values at
 * the edges of 0..65535.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CodecError, FrameDecoder, FrameEncoder, decodeFrame, dequantizePositions, encodeFrame2, float32ErrorBound, quantizeInterleaved, type Frame2 } from '../src/index.ts';
import { bitpackDecode, bitpackEncode } from '../src/bitpack.ts';
import { BitStream, bitpackCheck } from '../src/bitpack-stream.ts';
import { hasSharedData, loadAdk } from './helpers.ts';

function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/** Values of one stream: mostly `bits` wide, a share of wide outliers (exceptions). */
function values(count: number, bits: number, outliers: number, seed: number): Uint32Array {
  const r = rng(seed);
  const z = new Uint32Array(count);
  for (let i = 0; i < count; i++) z[i] = r() < outliers ? Math.floor(r() * 2 ** 17) : Math.floor(r() * 2 ** bits);
  return z;
}

describe('BitStream (one block at a time) = bitpackDecode', () => {
  it('every width 0..17, block size 2^5..2^8, short last blocks, exceptions', () => {
    for (let L = 5; L <= 8; L++) {
      for (const bits of [0, 1, 3, 5, 8, 11, 13, 16, 17]) {
        for (const count of [0, 1, 31, 32, 33, 257, 1000]) {
          const z = values(count, bits, bits === 17 ? 0 : 0.03, 1000 * L + 10 * bits + count);
          const words = bitpackEncode(z, count, L);
          bitpackCheck(words, count, L, 0);
          const ref = new Uint32Array(count);
          bitpackDecode(words, count, L, ref, 0);
          expect(ref).toEqual(z);
          const s = new BitStream();
          s.reset(words, count, L);
          const got: number[] = [];
          for (let len = s.next(); len > 0; len = s.next()) for (let j = 0; j < len; j++) got.push(s.buf[j]!);
          expect(Uint32Array.from(got)).toEqual(z);
          // refill(3) carrying remainders gives the same sequence
          s.reset(words, count, L);
          const got3: number[] = [];
          while (s.refill(3) > 0) {
            const take = Math.min(3, s.len);
            for (let j = 0; j < take; j++) got3.push(s.buf[j]!);
            s.pos = take;
          }
          expect(Uint32Array.from(got3)).toEqual(z);
        }
      }
    }
  });

  it('bitpackCheck raises what bitpackDecode raises (truncated, trailing words, bad index in a short block)', () => {
    const z = values(300, 6, 0.05, 7);
    const words = bitpackEncode(z, 300, 6);
    const errs = (f: () => void): { code: string; offset: number } | null => {
      try {
        f();
      } catch (e) {
        if (e instanceof CodecError) return { code: e.code, offset: e.offset };
        throw e;
      }
      return null;
    };
    const out = new Uint32Array(300);
    for (const bad of [words.subarray(0, words.length - 3), Uint32Array.from([...words, 0]), Uint32Array.from(words, (w, i) => (i === 0 ? w | 0x3ff : w))]) {
      expect(errs(() => bitpackCheck(bad, 300, 6, 1000))).toEqual(errs(() => bitpackDecode(bad, 300, 6, out, 1000)));
      expect(errs(() => bitpackCheck(bad, 300, 6, 1000))).not.toBeNull();
    }
  });
});

/** A protein-like chain moving by random steps, every coordinate inside [lo, hi]. */
function chainFrames(atoms: number, frames: number, seed: number, lo: number, hi: number, step: number): Float32Array[] {
  const r = rng(seed);
  const cur = new Float32Array(3 * atoms);
  for (let i = 0; i < 3 * atoms; i++) cur[i] = i < 3 ? lo + (hi - lo) / 2 : Math.min(hi, Math.max(lo, cur[i - 3]! + (r() - 0.5) * 3));
  const out: Float32Array[] = [];
  for (let f = 0; f < frames; f++) {
    for (let i = 0; i < 3 * atoms; i++) {
      // a few atoms jump far (exceptions in their block)
      const d = r() < 0.01 ? (r() - 0.5) * 40 * step : (r() - 0.5) * step;
      cur[i] = Math.min(hi, Math.max(lo, cur[i]! + d));
    }
    out.push(cur.slice());
  }
  return out;
}

/** -1 when equal, else the first index that differs (typed-array deep equality is slow in expect). */
function firstDiff(a: Uint16Array, b: Uint16Array): number {
  if (a.length !== b.length) return -2;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return i;
  return -1;
}

function checkTrajectory(frames: Float32Array[], bboxMin: number[], bboxMax: number[], e: number): void {
  const bound = float32ErrorBound(e, bboxMin, bboxMax);
  const enc = new FrameEncoder({ bboxMin, bboxMax, keyInterval: 10, errorBound: bound, pack: 'bitpack' });
  const dec = new FrameDecoder();
  const reuse = new FrameDecoder({ reuse: true });
  const box = enc.quantizationBox(frames[0]!);
  let prev: Uint16Array | undefined;
  frames.forEach((xyz, i) => {
    const msg = enc.encode(xyz, i);
    const want = quantizeInterleaved(xyz, box.bboxMin, box.bboxMax);
    const f = dec.decode(msg) as Frame2;
    expect(f.chain).toEqual(['quantize-u16', 'predict', 'bitpack']);
    expect(firstDiff(f.positions, want)).toBe(-1);
    const g = reuse.decode(msg) as Frame2;
    expect(firstDiff(g.positions, want)).toBe(-1);
    // the reused buffer is not the reference the frame was decoded against
    if (prev) expect(g.positions).not.toBe(prev);
    prev = g.positions;
    const back = dequantizePositions(f.positions, f.bboxMin, f.bboxMax);
    let maxErr = 0;
    for (let k = 0; k < xyz.length; k++) maxErr = Math.max(maxErr, Math.abs(back[k]! - xyz[k]!));
    expect(maxErr).toBeLessThanOrEqual(e);
  });
}

describe('chain [1,5,6] one-pass decode against the encoder input', () => {
  it('round-trips exactly (u16) and within the error bound (Float32), key and delta frames', () => {
    checkTrajectory(chainFrames(2000, 12, 3, -30, 30, 0.8), [-30, -30, -30], [30, 30, 30], 0.02);
  });

  it('coordinates at the edges of the box (q = 0 and q near 65535) with exceptions', () => {
    // with e = 0.5 Å the box spans 65535 steps of 1 Å from lo: atoms sit at q = 0 and move by exceptions
    const lo = -10;
    const frames = chainFrames(700, 8, 11, lo, lo + 6, 3);
    checkTrajectory(frames, [lo, lo, lo], [lo + 6, lo + 6, lo + 6], 0.5);
    // and at the top of the u16 range: a box exactly as large as the data at the u16 step
    const hiFrames = chainFrames(700, 8, 12, 0, 50, 2);
    const enc = new FrameEncoder({ bboxMin: [0, 0, 0], bboxMax: [50, 50, 50], keyInterval: 5, pack: 'bitpack' });
    const dec = new FrameDecoder({ reuse: true });
    hiFrames.forEach((xyz, i) => {
      const f = dec.decode(enc.encode(xyz, i)) as Frame2;
      expect(firstDiff(f.positions, quantizeInterleaved(xyz, [0, 0, 0], [50, 50, 50]))).toBe(-1);
    });
  });

  it('property: random frames with references near 0 and 65535 decode to the encoder input', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 400 }), fc.integer({ min: 1, max: 2 ** 31 }), fc.constantFrom(5, 6, 7, 8), (n, seed, L) => {
        const r = rng(seed);
        const edge = () => (r() < 0.5 ? Math.floor(r() * 40) : 65535 - Math.floor(r() * 40));
        const ref = Uint16Array.from({ length: 3 * n }, edge);
        const q = Uint16Array.from(ref, (v) => {
          const d = r() < 0.1 ? Math.floor((r() - 0.5) * 60000) : Math.floor((r() - 0.5) * 30);
          return Math.max(0, Math.min(65535, v + d));
        });
        for (const predictor of ['temporal', 'hybrid', 'spatial'] as const) {
          const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor, log2Block: L } });
          const out = new Uint16Array(3 * n);
          const f = decodeFrame(msg, ref, { out }) as Frame2;
          expect(f.positions).toBe(out);
          expect(firstDiff(out, q)).toBe(-1);
        }
      }),
      { numRuns: 60 },
    );
  });

  it('a corrupt residual that really leaves 0..65535 is still refused', () => {
    const n = 64;
    const ref = new Uint16Array(3 * n).fill(3);
    const q = new Uint16Array(3 * n).fill(5);
    q[7] = 60000; // an exception in the first block
    const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor: 'temporal' } });
    expect(Array.from((decodeFrame(msg, ref) as Frame2).positions)).toEqual(Array.from(q));
    // the same stream against a reference near the top: every coordinate leaves the range
    const high = new Uint16Array(3 * n).fill(65534);
    let err: unknown = null;
    try {
      decodeFrame(msg, high);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(CodecError);
    expect((err as CodecError).code).toBe('invalid');
  });

  it('a corrupt temporal stream (checked while it is decoded) raises what bitpackCheck raises, at the same offset', () => {
    const n = 300;
    const r = rng(9);
    const ref = Uint16Array.from({ length: 3 * n }, () => 1000 + Math.floor(r() * 100));
    const q = Uint16Array.from(ref, (v) => v + Math.floor((r() - 0.5) * 20));
    const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor: 'temporal', log2Block: 5 } });
    const dv = new DataView(msg.buffer, msg.byteOffset, msg.byteLength);
    // payload at 104: 4 bytes predictor header, stream A header at 108 (L, 3 × 0, m, w), words at 120
    const L = msg[108]!;
    const m = dv.getUint32(112, true);
    const w = dv.getUint32(116, true);
    const cases: Array<(words: Uint32Array) => void> = [
      (words) => { words[0] = (words[0]! & ~0x3ff) | 17 | (5 << 5); }, // b + x > 17 in block 0
      (words) => { words[0] = words[0]! | (0x3f << 10); }, // more exceptions than values in block 0
    ];
    for (const corrupt of cases) {
      const bad = msg.slice();
      const words = new Uint32Array(bad.buffer, 120, w);
      corrupt(words);
      let want: CodecError | null = null;
      try {
        bitpackCheck(words, m, L, 120);
      } catch (e) {
        want = e as CodecError;
      }
      expect(want).toBeInstanceOf(CodecError);
      let got: unknown = null;
      try {
        decodeFrame(bad, ref);
      } catch (e) {
        got = e;
      }
      expect(got).toBeInstanceOf(CodecError);
      expect({ code: (got as CodecError).code, offset: (got as CodecError).offset, message: (got as CodecError).message }).toEqual({ code: want!.code, offset: want!.offset, message: want!.message });
    }
  });

  it.skipIf(!hasSharedData)('adk_dims.dcd at 0.02 Å: every frame equals the encoder input, Float32 error <= 0.02 Å', () => {
    const { frames } = loadAdk();
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const f of frames) for (let i = 0; i < f.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3]!, f[i]!);
      hi[i % 3] = Math.max(hi[i % 3]!, f[i]!);
    }
    checkTrajectory(frames, lo, hi, 0.02);
  });
});

describe('generated unpackers', () => {
  it('src/bitpack-unpack.ts is what scripts/gen-unpack.ts writes', async () => {
    const { generateUnpack } = await import('../scripts/gen-unpack.ts');
    const { fs, packageDir } = await import('./helpers.ts');
    const { decodeUtf8 } = await import('../src/bytes.ts');
    expect(decodeUtf8(fs.readFileSync(packageDir + '/src/bitpack-unpack.ts'))).toBe(generateUnpack());
  });
});
