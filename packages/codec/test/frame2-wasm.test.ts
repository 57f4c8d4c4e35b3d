/**
 * The WebAssembly decoder of chain [1,5,6] (src/frame2-wasm.ts, wasm/frame2-decode.wat) against
 * the JavaScript one: the same positions for every predictor, block size 2^5..2^8, residual
 * width 0..17, exceptions, short last blocks and coordinates at the edges of 0..65535; on real
 * MD frames (adk DCD, md XTC; skipped with a message when ../shared/data is absent); and the same
 * error (code, offset, message) for corrupt and truncated streams. Plus: the committed kernel is
 * what scripts/gen-wasm.ts compiles, and the backend option forces either path.
 */
import { describe, expect, it } from 'vitest';
import { CodecError, FrameDecoder, decodeFrame, encodeFrame2, resolveDecodeBackend, setDecodeBackend, type DecodeBackend, type Frame2 } from '../src/index.ts';
import { wasmKernel } from '../src/frame2-wasm.ts';
import { encodeBitpack002, fs, hasSharedData, loadAdk, sharedData } from './helpers.ts';

function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

type Outcome = { positions: number[] } | { code: string; offset: number; message: string };

/** Decode with one backend: the positions, or the CodecError's code, offset and message. */
function outcome(msg: Uint8Array, ref: Uint16Array | undefined, backend: DecodeBackend): Outcome {
  try {
    const f = decodeFrame(msg, ref, { backend }) as Frame2;
    return { positions: Array.from(f.positions) };
  } catch (e) {
    if (!(e instanceof CodecError)) throw e;
    return { code: e.code, offset: e.offset, message: e.message };
  }
}

function sameBothWays(msg: Uint8Array, ref: Uint16Array | undefined): Outcome {
  const js = outcome(msg, ref, 'js');
  const wasm = outcome(msg, ref, 'wasm');
  expect(wasm).toEqual(js);
  return js;
}

/** q = ref + residuals of width `bits` (zigzag < 2^bits), a share of outliers (exceptions), clamped to u16. */
function frameOf(n: number, bits: number, outliers: number, seed: number, edge: boolean): { ref: Uint16Array; q: Uint16Array } {
  const r = rng(seed);
  const ref = Uint16Array.from({ length: 3 * n }, () => (edge ? (r() < 0.5 ? Math.floor(r() * 8) : 65535 - Math.floor(r() * 8)) : 20000 + Math.floor(r() * 20000)));
  const half = bits === 0 ? 0 : 2 ** (bits - 1);
  const q = Uint16Array.from(ref, (v) => {
    const d = r() < outliers ? Math.floor((r() - 0.5) * 120000) : Math.floor(r() * 2 * half) - half;
    return Math.max(0, Math.min(65535, v + d));
  });
  return { ref, q };
}

describe.skipIf(!wasmKernel())('chain [1,5,6]: WebAssembly decode = JavaScript decode', () => {
  it('every predictor, block size, residual width 0..17, exceptions, short last blocks, edge coordinates', () => {
    let frames = 0;
    for (const n of [1, 2, 3, 11, 85, 86, 171, 400]) {
      for (let bits = 0; bits <= 17; bits++) {
        for (const L of [5, 6, 7, 8]) {
          const seed = 1000 * n + 10 * bits + L;
          const { ref, q } = frameOf(n, bits, bits >= 15 ? 0 : 0.04, seed, bits >= 16 || seed % 5 === 0);
          for (const predictor of ['temporal', 'hybrid', 'spatial'] as const) {
            const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor, log2Block: L } });
            const key = predictor === 'spatial';
            const got = sameBothWays(msg, key ? undefined : ref);
            expect(got).toEqual({ positions: Array.from(q) });
            frames++;
          }
        }
      }
    }
    expect(frames).toBe(8 * 18 * 4 * 3);
  });

  it('hybrid with mixed classes: every threshold, atom counts around the 8-atom groups, a reference other than the encoder\'s', () => {
    // a chain of "molecules": each atom 0..3 steps of noise or a jump away from the previous
    // one, so that d1 and d2 fall on both sides of the thresholds tried
    const chain = (n: number, seed: number): Uint16Array => {
      const r = rng(seed);
      const q = new Uint16Array(3 * n);
      for (let i = 0; i < n; i++) {
        for (let a = 0; a < 3; a++) {
          const prev = i === 0 ? 30000 : q[3 * (i - 1) + a]!;
          const step = r() < 0.3 ? Math.floor((r() - 0.5) * 4000) : Math.floor((r() - 0.5) * 8);
          q[3 * i + a] = Math.max(0, Math.min(65535, prev + step));
        }
      }
      return q;
    };
    const classesSeen = new Set<string>();
    let errors = 0;
    for (const n of [1, 2, 3, 7, 8, 9, 15, 16, 17, 63, 64, 65, 1000]) {
      const ref = chain(n, n);
      const q = Uint16Array.from(ref, (v, i) => Math.max(0, Math.min(65535, v + ((i * 7919) % 9) - 4)));
      for (const near of [0, 1, 3, 40, 2000, 65535]) {
        const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor: 'hybrid', near: [near] } });
        expect(sameBothWays(msg, ref)).toEqual({ positions: Array.from(q) });
        // stream A's value count: 3 × the class-0 atoms (108 = 104 + predictor header)
        const mA = new DataView(msg.buffer, msg.byteOffset).getUint32(108 + 4, true);
        classesSeen.add(mA === 3 * n ? 'all far' : mA === 3 ? 'only atom 0 far' : 'mixed');
        // decoded against another reference: other classes (a stream runs out) or other values
        for (const seed of [1, 2]) {
          const other = chain(n, 1000 + seed * n);
          if ('code' in sameBothWays(msg, other)) errors++;
        }
      }
    }
    expect([...classesSeen].sort()).toEqual(['all far', 'mixed', 'only atom 0 far']);
    expect(errors).toBeGreaterThan(20);
  });

  it('decodes into the caller\'s out array and through FrameDecoder({ reuse: true, backend })', () => {
    const { ref, q } = frameOf(500, 9, 0.02, 7, false);
    const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor: 'temporal' } });
    const out = new Uint16Array(q.length);
    const f = decodeFrame(msg, ref, { out, backend: 'wasm' }) as Frame2;
    expect(f.positions).toBe(out);
    expect(Array.from(out)).toEqual(Array.from(q));
    // a larger frame after a smaller one grows the memory
    const big = frameOf(60000, 12, 0.01, 8, false);
    const bigMsg = encodeFrame2(big.q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: big.ref }, packOptions: { predictor: 'hybrid' } });
    expect(sameBothWays(bigMsg, big.ref)).toEqual({ positions: Array.from(big.q) });
  });

  it('the backend option and setDecodeBackend pick the path', () => {
    expect(resolveDecodeBackend('js')).toBe('js');
    expect(resolveDecodeBackend('wasm')).toBe('wasm');
    expect(resolveDecodeBackend('auto')).toBe('wasm');
    const prev = setDecodeBackend('js');
    try {
      expect(resolveDecodeBackend()).toBe('js');
    } finally {
      setDecodeBackend(prev);
    }
    expect(resolveDecodeBackend()).toBe('wasm');
  });

  it('corrupt streams (bit flips, byte stores, truncations) give the same error and offset, or the same positions', () => {
    const r = rng(42);
    let errors = 0;
    for (const predictor of ['temporal', 'hybrid', 'spatial'] as const) {
      for (const L of [5, 8]) {
        const { ref, q } = frameOf(97, 7, 0.05, 31 * L + predictor.length, false);
        const msg = encodeFrame2(q, { frameIndex: 1, bboxMin: [0, 0, 0], bboxMax: [1, 1, 1], pack: 'bitpack', reference: { frameIndex: 0, positions: ref }, packOptions: { predictor, log2Block: L } });
        const refArg = predictor === 'spatial' ? undefined : ref;
        for (let t = 0; t < 400; t++) {
          const bad = msg.slice();
          const kind = t % 4;
          const at = 104 + Math.floor(r() * (bad.length - 104));
          if (kind === 0) bad[at]! ^= 1 << Math.floor(r() * 8);
          else if (kind === 1) bad[at] = Math.floor(r() * 256);
          else if (kind === 2) for (let k = 0; k < 4; k++) bad[104 + Math.floor(r() * (bad.length - 104))]! ^= 1 << Math.floor(r() * 8);
          else {
            // a stream word count or value count changed (truncated / trailing / count errors)
            const dv = new DataView(bad.buffer);
            const field = 104 + 4 + (predictor === 'spatial' ? 4 * Math.ceil(97 / 16) : 0) + (r() < 0.5 ? 4 : 8);
            dv.setUint32(field, dv.getUint32(field, true) + Math.floor((r() - 0.5) * 6), true);
          }
          const o = sameBothWays(bad, refArg);
          if ('code' in o) errors++;
        }
        // a reference near the top of the range: the residuals leave 0..65535
        if (refArg) expect(sameBothWays(msg, new Uint16Array(ref.length).fill(65530))).toMatchObject({ code: 'invalid' });
      }
    }
    expect(errors).toBeGreaterThan(500);
  });

  it.skipIf(!hasSharedData)('real MD frames at 0.02 Å (adk_dims.dcd; md.xtc when present): WASM = JS, frame by frame', async () => {
    const sets: Array<{ name: string; frames: Float32Array[] }> = [{ name: 'adk_dims.dcd', frames: loadAdk().frames }];
    const xtc = sharedData + '/trajectories/md.xtc';
    if (fs.existsSync(xtc)) {
      // test only: the XTC reader of the structure package (the codec itself depends on nothing)
      const { memoryByteSource, openTrajectory } = await import('../../structure/src/trajectory/index.ts');
      const rd = await openTrajectory(memoryByteSource(fs.readFileSync(xtc)), 'md.xtc');
      const frames: Float32Array[] = [];
      for (let i = 0; i < rd.frameCount; i++) frames.push(new Float32Array((await rd.readFrame(i)).positions));
      sets.push({ name: 'md.xtc', frames });
    } else console.log(`${xtc} is absent: md.xtc not compared`);
    for (const { frames } of sets) {
      const js = new FrameDecoder({ reuse: true, backend: 'js' });
      const wasm = new FrameDecoder({ reuse: true, backend: 'wasm' });
      encodeBitpack002(frames).forEach((m) => {
        const a = js.decode(m) as Frame2;
        const b = wasm.decode(m) as Frame2;
        expect(b.positions.length).toBe(a.positions.length);
        let diff = -1;
        for (let k = 0; k < a.positions.length && diff < 0; k++) if (a.positions[k] !== b.positions[k]) diff = k;
        expect(diff).toBe(-1);
      });
    }
  });
});

describe('generated WebAssembly kernel', () => {
  it('src/frame2-wasm-bytes.ts is what scripts/gen-wasm.ts writes', async () => {
    const { generateWasmModule } = await import('../scripts/gen-wasm.ts');
    const { packageDir } = await import('./helpers.ts');
    const { decodeUtf8 } = await import('../src/bytes.ts');
    expect(decodeUtf8(fs.readFileSync(packageDir + '/src/frame2-wasm-bytes.ts'))).toBe(await generateWasmModule());
  });
});
