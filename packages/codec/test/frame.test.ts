import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CodecError,
  FrameDecoder,
  FrameEncoder,
  decodeAtomTable,
  decodeFrame,
  decodeFrameAsync,
  dequantizePositions,
  encodeAtomTable,
  encodeFrame1,
  encodeFrame2,
  ensureSnappy,
  frameError,
  quantizeInterleaved,
  type Frame1,
  type Frame2,
} from '../src/index.ts';
import { hasSharedData, loadAdk } from './helpers.ts';

function codeOf(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    if (e instanceof CodecError) return e.code;
    throw e;
  }
  return 'no error';
}

function same(a: Uint16Array, b: Uint16Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function randomFrames(atoms: number, frames: number, seed = 1): Float32Array[] {
  let s = seed >>> 0;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const out: Float32Array[] = [];
  let cur = new Float32Array(3 * atoms).map(() => rnd() * 50 - 25);
  for (let f = 0; f < frames; f++) {
    cur = cur.map((v) => Math.max(-30, Math.min(30, v + (rnd() - 0.5) * 0.4)));
    out.push(cur.slice());
  }
  return out;
}

const trajBox = { bboxMin: [-30, -30, -30], bboxMax: [30, 30, 30] };

beforeAll(async () => {
  await ensureSnappy();
});

describe('frame format 2', () => {
  it('raw chain decodes to a zero-copy view and respects the error bound', () => {
    const [f] = randomFrames(101, 1);
    const enc = new FrameEncoder({ ...trajBox, keyInterval: 1 });
    const bytes = enc.encode(f!, 7, 1.5);
    const d = decodeFrame(bytes) as Frame2;
    expect(d.format).toBe(2);
    expect(d.frameIndex).toBe(7);
    expect(d.time).toBe(1.5);
    expect(d.chain).toEqual(['quantize-u16']);
    expect(d.referenceFrame).toBe(-1);
    expect(d.positions.buffer).toBe(bytes.buffer);
    expect(d.positions.byteOffset).toBe(104);
    const v = dequantizePositions(d.positions, d.bboxMin, d.bboxMax);
    const e = frameError(d);
    for (let i = 0; i < v.length; i++) expect(Math.abs(v[i]! - f![i]!)).toBeLessThanOrEqual(e[i % 3]! + 1e-5);
  });

  it('delta + varint (+ snappy) chains round-trip exactly to the quantized positions, key frames every N', () => {
    const frames = randomFrames(333, 25);
    for (const snappy of [false, true]) {
      const enc = new FrameEncoder({ ...trajBox, keyInterval: 8, snappy });
      const dec = new FrameDecoder();
      frames.forEach((f, i) => {
        const bytes = enc.encode(f, i);
        const d = dec.decode(bytes) as Frame2;
        expect(d.positions).toEqual(quantizeInterleaved(f, trajBox.bboxMin, trajBox.bboxMax));
        expect(d.referenceFrame).toBe(i % 8 === 0 ? -1 : i - 1);
        const chain = i % 8 === 0 ? ['quantize-u16'] : ['quantize-u16', 'delta', 'zigzag-varint'];
        expect(d.chain).toEqual(snappy ? [...chain, 'snappy'] : chain);
      });
    }
  });

  it('requested error bound: step = 2·bound, error <= bound', () => {
    const frames = randomFrames(50, 3);
    const enc = new FrameEncoder({ box: 'frame', errorBound: 0.01 });
    const dec = new FrameDecoder();
    for (let i = 0; i < frames.length; i++) {
      const d = dec.decode(enc.encode(frames[i]!, i)) as Frame2;
      expect(frameError(d)[0]).toBeCloseTo(0.01, 12);
      const v = dequantizePositions(d.positions, d.bboxMin, d.bboxMax);
      for (let j = 0; j < v.length; j++) expect(Math.abs(v[j]! - frames[i]![j]!)).toBeLessThanOrEqual(0.01 + 1e-5);
    }
    expect(codeOf(() => new FrameEncoder({ box: 'frame', errorBound: 1e-6 }).encode(frames[0]!, 0))).toBe('invalid');
  });

  it('a delta frame without its reference raises missing-reference; seeking from a key frame works', () => {
    const frames = randomFrames(20, 12);
    const enc = new FrameEncoder({ ...trajBox, keyInterval: 5 });
    const msgs = frames.map((f, i) => enc.encode(f, i));
    expect(codeOf(() => decodeFrame(msgs[3]!))).toBe('missing-reference');
    expect(codeOf(() => new FrameDecoder().decode(msgs[3]!))).toBe('missing-reference');
    const dec = new FrameDecoder();
    let last: Frame2 | undefined;
    for (let i = 5; i <= 8; i++) last = dec.decode(msgs[i]!) as Frame2;
    expect(last!.positions).toEqual(quantizeInterleaved(frames[8]!, trajBox.bboxMin, trajBox.bboxMax));
  });

  it('property: random trajectories and encoder options round-trip', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 40 }),
        fc.integer({ min: 1, max: 6 }),
        fc.integer({ min: 1, max: 4 }),
        fc.boolean(),
        fc.boolean(),
        fc.integer(),
        (atoms, nframes, keyInterval, snappy, perFrame, seed) => {
          const frames = randomFrames(atoms, nframes, seed);
          const enc = new FrameEncoder(perFrame ? { box: 'frame', keyInterval, snappy } : { ...trajBox, keyInterval, snappy });
          const dec = new FrameDecoder();
          frames.forEach((f, i) => {
            const box = enc.quantizationBox(f);
            const d = dec.decode(enc.encode(f, i)) as Frame2;
            expect(d.atomCount).toBe(atoms);
            expect(d.positions).toEqual(quantizeInterleaved(f, box.bboxMin, box.bboxMax));
          });
        },
      ),
      { numRuns: 150 },
    );
  });

  it('typed errors for hostile headers: unknown chain, newer version, truncation, oversized lengths', () => {
    const frames = randomFrames(30, 2);
    const enc = new FrameEncoder({ ...trajBox, snappy: true });
    enc.encode(frames[0]!, 0);
    const delta = enc.encode(frames[1]!, 1);
    const mut = (f: (v: DataView, b: Uint8Array) => void) => {
      const b = delta.slice();
      f(new DataView(b.buffer), b);
      return b;
    };
    expect(codeOf(() => decodeFrame(mut((_, b) => (b[38] = 9))))).toBe('unknown-codec');
    expect(codeOf(() => decodeFrame(mut((_, b) => (b[36] = 2))))).toBe('unknown-codec');
    expect(codeOf(() => decodeFrame(mut((_, b) => (b[6] = 2))))).toBe('newer-version');
    expect(codeOf(() => decodeFrame(mut((_, b) => (b[5] = 3))))).toBe('unknown-codec');
    expect(codeOf(() => decodeFrame(mut((v) => v.setUint32(20, 0x40000000, true)), new Uint16Array(90)))).toBe('out-of-bounds');
    expect(codeOf(() => decodeFrame(mut((v) => v.setUint32(32, 0x7fffffff, true)), new Uint16Array(90)))).toBe('out-of-bounds');
    // a payload length the Snappy stream cannot back
    expect(['invalid', 'out-of-bounds']).toContain(codeOf(() => decodeFrame(mut((v) => v.setUint32(28, 270, true)), new Uint16Array(90))));
    for (let cut = 0; cut < delta.length; cut += 3) expect(codeOf(() => decodeFrame(delta.subarray(0, cut), new Uint16Array(90)))).toBe('truncated');
    fc.assert(
      fc.property(fc.integer({ min: 0, max: delta.length - 1 }), fc.integer({ min: 0, max: 255 }), (at, val) => {
        const b = delta.slice();
        b[at] = val;
        try {
          decodeFrame(b, new Uint16Array(90));
        } catch (e) {
          if (!(e instanceof CodecError)) throw e;
        }
      }),
      { numRuns: 1500 },
    );
  });

  it('decodeFrameAsync loads snappy on demand', async () => {
    const bytes = new FrameEncoder({ ...trajBox, snappy: true }).encode(randomFrames(10, 1)[0]!, 0);
    const d = (await decodeFrameAsync(bytes)) as Frame2;
    expect(d.chain).toEqual(['quantize-u16', 'snappy']);
  });

  it.skipIf(!hasSharedData)('real MD data (adk, 3341 atoms × 98 frames): exact round trip of every chain, sizes per atom', () => {
    const { atomCount, frames } = loadAdk();
    expect(atomCount).toBe(3341);
    expect(frames.length).toBe(98);
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const f of frames) for (let i = 0; i < f.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3]!, f[i]!);
      hi[i % 3] = Math.max(hi[i % 3]!, f[i]!);
    }
    const sizes: Record<string, number> = {};
    const chains = {
      raw: { keyInterval: 1 },
      delta: { keyInterval: 10 },
      deltaSnappy: { keyInterval: 10, snappy: true },
      coarseRaw: { keyInterval: 1, errorBound: 0.01 },
      coarseDelta: { keyInterval: 10, errorBound: 0.01 },
    };
    for (const [name, o] of Object.entries(chains)) {
      const enc = new FrameEncoder({ bboxMin: lo, bboxMax: hi, ...o });
      const dec = new FrameDecoder();
      let total = 0;
      frames.forEach((f, i) => {
        const bytes = enc.encode(f, i);
        total += bytes.length;
        const d = dec.decode(bytes) as Frame2;
        if (!same(d.positions, quantizeInterleaved(f, d.bboxMin, d.bboxMax))) throw new Error(`${name}: frame ${i} differs`);
      });
      sizes[name] = total / frames.length / atomCount;
    }
    // adk_dims frames are far apart (a DIMS transition): at the full u16 step (~0.001 Å) the deltas
    // need 2-byte varints, so delta coding only pays off with a coarser error bound
    expect(sizes.raw).toBeCloseTo(6.03, 1);
    expect(sizes.delta!).toBeLessThan(sizes.raw!);
    expect(sizes.deltaSnappy!).toBeLessThan(sizes.raw!);
    expect(sizes.coarseRaw).toBeCloseTo(6.03, 1);
    expect(sizes.coarseDelta!).toBeLessThan(0.75 * sizes.raw!);
  });
});

describe('frame format 1 (thesis)', () => {
  const spheres = {
    positions: new Float32Array([0, 0, 0, 10, 5, 2, -3, 4, 8]),
    radii: new Float32Array([1.5, 1.7, 2]),
    colors: new Uint8Array([255, 0, 0, 0, 255, 0, 0, 0, 255]),
  };
  const mesh = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]),
    colors: new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]),
    normals: new Float32Array([0, 0, 1, 0.6, 0, 0.8, 0, 0.6, 0.8, 0.48, 0.6, 0.64]),
    indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
  };

  it('body is exactly Figure 5.2: 16 + 4 + 13S + 4 + 17V + 4 + 12T bytes', () => {
    const bytes = encodeFrame1({ ...spheres, mesh });
    const body = 16 + 4 + 13 * 3 + 4 + 17 * 4 + 4 + 12 * 2;
    expect(bytes.length).toBe(16 + body + ((4 - (body % 4)) % 4));
    const v = new DataView(bytes.buffer);
    expect(v.getFloat32(16, true)).toBeCloseTo(3.5); // center x of [-3, 10]
    expect(v.getFloat32(28, true)).toBe(13); // longest edge
    expect(v.getUint32(32, true)).toBe(3);
    expect(v.getFloat32(36 + 13 + 6, true)).toBeCloseTo(1.7);
    expect(bytes[36 + 13 + 11]).toBe(255); // green of sphere 1
    expect(v.getUint32(36 + 39, true)).toBe(4);
  });

  it('round-trips (with and without Snappy), z of normals reconstructed', () => {
    for (const snappy of [false, true]) {
      const d = decodeFrame(encodeFrame1({ ...spheres, mesh }, { snappy })) as Frame1;
      expect(d.format).toBe(1);
      expect(d.atomCount).toBe(3);
      expect(d.radii).toEqual(spheres.radii);
      expect(d.colors).toEqual(spheres.colors);
      expect(d.indices).toEqual(mesh.indices);
      expect(d.vertexColors).toEqual(mesh.colors);
      const p = dequantizePositions(d.positions, d.bboxMin, d.bboxMax);
      const step = 13 / 65535;
      for (let i = 0; i < 9; i++) expect(Math.abs(p[i]! - spheres.positions[i]!)).toBeLessThanOrEqual(step / 2 + 1e-5);
      for (let i = 0; i < 12; i++) expect(d.normals[i]).toBeCloseTo(mesh.normals[i]!, 6);
    }
    const empty = decodeFrame(encodeFrame1({ positions: new Float32Array(0), radii: new Float32Array(0), colors: new Uint8Array(0) })) as Frame1;
    expect(empty.atomCount).toBe(0);
    expect(empty.vertexCount).toBe(0);
  });

  it('hostile thesis bodies raise typed errors', () => {
    const bytes = encodeFrame1({ ...spheres, mesh });
    const b = bytes.slice();
    new DataView(b.buffer).setUint32(32, 0x10000000, true);
    expect(codeOf(() => decodeFrame(b))).toBe('out-of-bounds');
    const c = bytes.slice();
    new DataView(c.buffer).setUint32(bytes.length - 8, 99, true); // last index, triangle 2 (body is 4-aligned here? checked by code)
    expect(['out-of-bounds', 'invalid']).toContain(codeOf(() => decodeFrame(c)));
    const bodyEnd = 16 + 16 + 4 + 13 * 3 + 4 + 17 * 4 + 4 + 12 * 2;
    for (let cut = 16; cut < bodyEnd; cut++) {
      const t = bytes.slice(0, cut);
      new DataView(t.buffer).setUint32(12, cut, true);
      expect(['truncated', 'out-of-bounds']).toContain(codeOf(() => decodeFrame(t)));
    }
  });
});

describe('atom table', () => {
  it('round-trips with views', () => {
    const n = 5;
    const t = {
      name: 'adk',
      atomCount: n,
      frameCount: 98,
      keyInterval: 10,
      bboxMin: [-1, -2, -3] as [number, number, number],
      bboxMax: [1, 2, 3] as [number, number, number],
      radii: new Float32Array([1, 2, 3, 4, 5]),
      colors: new Uint8Array(20).map((_, i) => i * 10),
      element: new Uint8Array([1, 6, 7, 8, 16]),
      chainIndex: new Uint16Array([0, 0, 1, 1, 1]),
      chainIds: ['A', 'B'],
    };
    const bytes = encodeAtomTable(t);
    const d = decodeAtomTable(bytes);
    expect(d).toEqual(t);
    expect(d.radii.buffer).toBe(bytes.buffer);
    expect(codeOf(() => decodeAtomTable(bytes.subarray(0, bytes.length - 4)))).toBe('truncated');
    expect(codeOf(() => decodeFrame(bytes))).toBe('wrong-kind');
  });
});
