import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { BitReader, decodeXtcInts, memoryByteSource, openTrajectory, openXtc, sizeOfInts, XtcBitsError } from '../../src/trajectory/index.ts';
import { BitWriter, compressInts, encodeXtcFrame, quantize, type XtcFrameIn } from './xtc-encoder.ts';
import { expectFrameError, rng } from './helpers.ts';

function concat(parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((s, p) => s + p.byteLength, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.byteLength;
  }
  return out;
}

/** Water-like clusters (runs of close atoms) scattered in a box, nm. */
function moleculeLike(natoms: number, seed: number, span = 6): Float32Array {
  const r = rng(seed);
  const x = new Float32Array(3 * natoms);
  let c = [r() * span, r() * span, r() * span];
  for (let i = 0; i < natoms; i++) {
    if (r() < 0.3) c = [r() * span, r() * span, r() * span];
    for (let k = 0; k < 3; k++) x[3 * i + k] = c[k]! + (r() - 0.5) * 0.2;
  }
  return x;
}

/** What a reader must return for coordinates written at `precision`: the C decoder's float, in Å. */
function expectedAngstrom(x: ArrayLike<number>, precision: number): Float32Array {
  const inv = Math.fround(1 / precision);
  return Float32Array.from({ length: x.length }, (_, j) => Math.fround(quantize(x[j]!, precision) * inv) * 10);
}

const box = [6, 0, 0, 0, 6, 0, 0, 0, 6];

describe('XTC bit coding', () => {
  it('reads bits most significant first and mixed-radix triples', () => {
    const w = new BitWriter();
    w.bits(3, 5);
    w.bits(13, 4097);
    w.ints3(sizeOfInts([100, 200, 300]), [100, 200, 300], [99, 0, 299]);
    w.ints3(70, [2 ** 23, 2 ** 23, 2 ** 23], [2 ** 23 - 1, 12345, 7]);
    w.bits(32, 0xdeadbeef);
    const r = new BitReader(w.finish());
    expect(r.bits(3)).toBe(5);
    expect(r.bits(13)).toBe(4097);
    const out = new Int32Array(3);
    r.ints3(sizeOfInts([100, 200, 300]), 100, 200, 300, out, 0);
    expect(Array.from(out)).toEqual([99, 0, 299]);
    r.ints3(70, 2 ** 23, 2 ** 23, 2 ** 23, out, 0);
    expect(Array.from(out)).toEqual([2 ** 23 - 1, 12345, 7]);
    expect(r.bits(32)).toBe(0xdeadbeef);
    expect(() => r.bits(9)).toThrow(XtcBitsError);
  });

  it('sizeOfInts is the bit length of the product', () => {
    expect(sizeOfInts([8, 8, 8])).toBe(10);
    expect(sizeOfInts([7, 8, 9])).toBe(9);
    expect(sizeOfInts([0xffffff, 0xffffff, 0xffffff])).toBe(72);
  });

  it('round-trips random quantized coordinates through the compression (property)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 10, max: 400 }),
        fc.integer({ min: 1, max: 1e9 }),
        fc.constantFrom(0.2, 6, 60, 2000, 40000),
        (natoms, seed, span) => {
          const x = moleculeLike(natoms, seed, span);
          const ints = Int32Array.from(x, (v) => quantize(v, 1000));
          const c = compressInts(ints);
          const back = new Int32Array(3 * natoms);
          decodeXtcInts(c.data, c.data.byteLength, natoms, c, back);
          expect(Array.from(back)).toEqual(Array.from(ints));
        },
      ),
      { numRuns: 150 },
    );
  });
});

describe('XTC files', () => {
  it('reads frames with at most 9 atoms (stored uncompressed)', async () => {
    const r0 = rng(3);
    const frames: XtcFrameIn[] = [0, 1].map((i) => ({ step: 10 * i, time: 0.5 * i, box, x: Float32Array.from({ length: 3 * 9 }, () => r0() * 5) }));
    const bytes = concat(frames.map(encodeXtcFrame));
    expect(bytes.byteLength).toBe(2 * (56 + 12 * 9));
    const r = await openXtc(memoryByteSource(bytes), 'small.xtc');
    expect(r.atomCount).toBe(9);
    expect(r.frameCount).toBe(2);
    expect(r.timestep).toBe(0.5);
    const f = await r.readFrame(1);
    expect(Array.from(f.positions)).toEqual(Array.from(frames[1]!.x, (v) => Math.fround(Math.fround(v) * 10)));
    expect(f.step).toBe(10);
    expect(Array.from(f.box!)).toEqual([60, 0, 0, 0, 60, 0, 0, 0, 60]);
  });

  it('round-trips compressed multi-frame files with random access', async () => {
    const natoms = 500;
    const frames: XtcFrameIn[] = Array.from({ length: 40 }, (_, i) => ({
      step: 1000 * i,
      time: 2 * i,
      box: [5 + i * 0.01, 0, 0, 0.5, 5, 0, 0.2, 0.3, 5],
      x: moleculeLike(natoms, 100 + i),
      precision: i % 2 ? 100 : 1000,
    }));
    const bytes = concat(frames.map(encodeXtcFrame));
    const r = await openTrajectory(memoryByteSource(bytes), 'multi.xtc');
    expect(r.format).toBe('xtc');
    expect(r.frameCount).toBe(40);
    expect(r.timestep).toBe(2);
    const a = await r.readFrame(37);
    const b = await r.readFrame(3);
    const c = await r.readFrame(37);
    expect(Array.from(c.positions)).toEqual(Array.from(a.positions));
    expect(Array.from(a.positions)).toEqual(Array.from(expectedAngstrom(frames[37]!.x, 100)));
    expect(Array.from(b.positions)).toEqual(Array.from(expectedAngstrom(frames[3]!.x, 100)));
    expect(a.time).toBe(74);
    expect(a.step).toBe(37000);
    expect(a.box![0]).toBeCloseTo(53.7, 5);
    expect(a.box![3]).toBeCloseTo(5, 5);
    for (let i = 0; i < 40; i += 7) {
      const f = await r.readFrame(i);
      expect(Array.from(f.positions)).toEqual(Array.from(expectedAngstrom(frames[i]!.x, frames[i]!.precision!)));
    }
  });

  it('decodes huge coordinate ranges (three bit fields) and wide small-integer codes', async () => {
    // Ranges above 2^24 units use separate bit fields; scattered atoms give a large smallidx.
    const r0 = rng(9);
    const x = Float32Array.from({ length: 3 * 50 }, () => (r0() - 0.5) * 40000);
    const f = await (await openXtc(memoryByteSource(encodeXtcFrame({ step: 0, time: 0, box, x })), 'wide.xtc')).readFrame(0);
    expect(Array.from(f.positions)).toEqual(Array.from(expectedAngstrom(x, 1000)));
  });

  it('reports a truncated frame; frames before it stay readable', async () => {
    const frames = Array.from({ length: 5 }, (_, i) => encodeXtcFrame({ step: i, time: i, box, x: moleculeLike(100, i + 1) }));
    const start3 = frames.slice(0, 3).reduce((s, f) => s + f.byteLength, 0);
    const bytes = concat(frames).subarray(0, start3 + 100);
    const r = await openXtc(memoryByteSource(bytes), 'cut.xtc');
    expect(r.frameCount).toBe(3);
    expect(r.frameOffset(3)).toBe(start3);
    await r.readFrame(2);
    await expectFrameError(r.readFrame(3), { file: 'cut.xtc', frame: 3, byteOffset: start3, match: /truncated frame: needs \d+ bytes, the file has 100 left/ });
    // Cut inside the header too.
    const r2 = await openXtc(memoryByteSource(concat(frames).subarray(0, start3 + 20)), 'cut2.xtc');
    expect(r2.frameCount).toBe(3);
    await expectFrameError(r2.readFrame(3), { file: 'cut2.xtc', frame: 3, byteOffset: start3 });
  });

  it('reports corrupt compressed data only on its frame, and a broken header ends the index', async () => {
    const frames = Array.from({ length: 4 }, (_, i) => encodeXtcFrame({ step: i, time: i, box, x: moleculeLike(200, i + 20) }));
    const offs = [0];
    for (const f of frames) offs.push(offs[offs.length - 1]! + f.byteLength);
    const bad = concat(frames);
    bad.fill(0xff, offs[1]! + 92, offs[2]! - 4);
    const r = await openXtc(memoryByteSource(bad), 'bad.xtc');
    expect(r.frameCount).toBe(4);
    const err = await expectFrameError(r.readFrame(1), { file: 'bad.xtc', frame: 1, match: /corrupt compressed coordinates/ });
    expect(err.byteOffset).toBeGreaterThanOrEqual(offs[1]! + 92);
    expect(err.byteOffset).toBeLessThan(offs[2]!);
    await r.readFrame(0);
    await r.readFrame(2);

    const broken = concat(frames);
    new DataView(broken.buffer).setInt32(offs[2]!, 1234, false);
    const r2 = await openXtc(memoryByteSource(broken), 'magic.xtc');
    expect(r2.frameCount).toBe(2);
    await expectFrameError(r2.readFrame(2), { file: 'magic.xtc', frame: 2, byteOffset: offs[2]!, match: /magic 1995 expected, found 1234/ });
    expect((await r2.readFrame(1)).step).toBe(1);
  });

  it('rejects an impossible atom count for the compressed size before allocating', async () => {
    const f = encodeXtcFrame({ step: 0, time: 0, box, x: moleculeLike(20, 5) });
    const dv = new DataView(f.buffer);
    dv.setInt32(4, 2 ** 30, false);
    dv.setInt32(52, 2 ** 30, false);
    const r = await openXtc(memoryByteSource(f), 'huge.xtc');
    await expectFrameError(r.readFrame(0), { file: 'huge.xtc', frame: 0, match: /too small for 1073741824 atoms/ });
  });
});
