/**
 * Codec benchmark on real MD data (adk_dims.dcd: 3341 atoms × 98 frames, ../shared/data).
 *
 *   pnpm tsx packages/codec/bench/codec-bench.ts [out.json]
 *
 * For every chain: encode and decode throughput (median of repeated passes over all frames) and
 * bytes per atom. MB/s are given two ways: `in MB/s` counts the Float32 xyz input (12 bytes per
 * atom, the same for every chain, so chains compare directly), `out MB/s` counts the bytes the
 * decoder actually produces (u16 positions for vizstream chains: 6 bytes/atom; Float32 for the
 * baselines). Baselines: snappyjs alone and fflate (deflate) alone on the Float32 frames, and an
 * MMTF-style chain (fixed-point ×1000 Int32, delta along the atoms, recursive-index packing to
 * Int16, big-endian bytes: MMTF codec 10). "reused output" rows decode with FrameDecoder({ reuse:
 * true }) (two alternating output buffers, as the page's trajectory worker does) instead of a
 * fresh array per frame. This is a benchmark, never a unit test.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as snappyjs from 'snappyjs';
import { deflateSync, inflateSync } from 'fflate';
import { FrameDecoder, FrameEncoder, decodeFrame, encodeFrame1, float32ErrorBound, setSnappy } from '../src/index.ts';
import { readDcd } from '../test/helpers.ts';

setSnappy(snappyjs);
const dataPath = fileURLToPath(new URL('../../../../shared/data/trajectories/adk_dims.dcd', import.meta.url));
const { atomCount, frames } = readDcd(readFileSync(dataPath));
const F = frames.length;
const lo = [Infinity, Infinity, Infinity];
const hi = [-Infinity, -Infinity, -Infinity];
for (const f of frames) for (let i = 0; i < f.length; i++) {
  lo[i % 3] = Math.min(lo[i % 3]!, f[i]!);
  hi[i % 3] = Math.max(hi[i % 3]!, f[i]!);
}

interface Chain {
  name: string;
  encode(): Uint8Array[];
  decode(msgs: Uint8Array[]): number; // returns decoded output bytes
}

// ---- MMTF-style integer chain (codec 10: int32 fixed point ×1000, delta, recursive index int16)
function mmtfEncode(f: Float32Array): Uint8Array {
  const n = f.length / 3;
  const parts: number[] = [];
  for (let a = 0; a < 3; a++) {
    let prev = 0;
    for (let i = 0; i < n; i++) {
      const v = Math.round(f[3 * i + a]! * 1000);
      let d = v - prev;
      prev = v;
      while (d >= 32767) { parts.push(32767); d -= 32767; }
      while (d <= -32768) { parts.push(-32768); d += 32768; }
      parts.push(d);
    }
  }
  const out = new Uint8Array(12 + 2 * parts.length);
  const v = new DataView(out.buffer);
  v.setInt32(0, 10); v.setInt32(4, 3 * n); v.setInt32(8, 1000); // MMTF header: codec, length, param (big-endian)
  for (let i = 0; i < parts.length; i++) v.setInt16(12 + 2 * i, parts[i]!);
  return out;
}
function mmtfDecode(b: Uint8Array): Float32Array {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const len = v.getInt32(4);
  const div = v.getInt32(8);
  const n = len / 3;
  const out = new Float32Array(len);
  let o = 12;
  for (let a = 0; a < 3; a++) {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      let d = 0;
      let x: number;
      do { x = v.getInt16(o); o += 2; d += x; } while (x === 32767 || x === -32768);
      acc += d;
      out[3 * i + a] = acc / div;
    }
  }
  return out;
}

const asBytes = (f: Float32Array) => new Uint8Array(f.buffer, f.byteOffset, f.byteLength);
const radii = new Float32Array(atomCount).fill(1.7);
const colors = new Uint8Array(3 * atomCount).fill(200);

function frame2(name: string, o: ConstructorParameters<typeof FrameEncoder>[0], reuse = false): Chain {
  return {
    name,
    encode: () => { const e = new FrameEncoder(o); return frames.map((f, i) => e.encode(f, i)); },
    decode: (ms) => { const d = new FrameDecoder({ reuse }); let s = 0; for (const m of ms) s += (d.decode(m) as { positions: Uint16Array }).positions.byteLength; return s; },
  };
}

const traj = { bboxMin: lo, bboxMax: hi };
const chains: Chain[] = [
  frame2('f2 raw u16 [1]', { ...traj, keyInterval: 1 }),
  frame2('f2 u16+snappy [1,4]', { ...traj, keyInterval: 1, snappy: true }),
  frame2('f2 delta+varint [1,2,3] N=10', { ...traj, keyInterval: 10 }),
  frame2('f2 delta+varint+snappy [1,2,3,4] N=10', { ...traj, keyInterval: 10, snappy: true }),
  frame2('f2 delta+varint e=0.01Å N=10', { ...traj, keyInterval: 10, errorBound: 0.01 }),
  frame2('f2 delta+varint+snappy e=0.01Å N=10', { ...traj, keyInterval: 10, errorBound: 0.01, snappy: true }),
  frame2('f2 predict+bitpack [1,5,6] N=10', { ...traj, keyInterval: 10, pack: 'bitpack' }),
  frame2('f2 predict+bitpack+snappy [1,5,6,4] N=10', { ...traj, keyInterval: 10, pack: 'bitpack', snappy: true }),
  frame2('f2 delta+varint e=0.02Å (f32-safe) N=10', { ...traj, keyInterval: 10, errorBound: float32ErrorBound(0.02, lo, hi) }),
  frame2('f2 predict+bitpack e=0.02Å (f32-safe) N=10', { ...traj, keyInterval: 10, errorBound: float32ErrorBound(0.02, lo, hi), pack: 'bitpack' }),
  // FrameDecoder({ reuse: true }): the two output buffers the trajectory worker decodes into (no allocation per frame)
  frame2('f2 predict+bitpack e=0.02Å (f32-safe) N=10, reused output', { ...traj, keyInterval: 10, errorBound: float32ErrorBound(0.02, lo, hi), pack: 'bitpack' }, true),
  {
    name: 'f1 thesis (spheres, r+rgb each frame)',
    encode: () => frames.map((f) => encodeFrame1({ positions: f, radii, colors })),
    decode: (ms) => { let s = 0; for (const m of ms) { const d = decodeFrame(m) as { positions: Uint16Array; radii: Float32Array; colors: Uint8Array }; s += d.positions.byteLength + d.radii.byteLength + d.colors.byteLength; } return s; },
  },
  { name: 'snappyjs alone (Float32)', encode: () => frames.map((f) => snappyjs.compress(asBytes(f))), decode: (ms) => { let s = 0; for (const m of ms) s += snappyjs.uncompress(m).byteLength; return s; } },
  { name: 'fflate deflate-6 alone (Float32)', encode: () => frames.map((f) => deflateSync(asBytes(f), { level: 6 })), decode: (ms) => { let s = 0; for (const m of ms) s += inflateSync(m).byteLength; return s; } },
  { name: 'MMTF-style int-delta-pack (×1000)', encode: () => frames.map(mmtfEncode), decode: (ms) => { let s = 0; for (const m of ms) s += mmtfDecode(m).byteLength; return s; } },
];

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)]!;
}
function time(fn: () => unknown, minMs = 400, minRuns = 5): number[] {
  for (let i = 0; i < 2; i++) fn(); // warm-up
  const t: number[] = [];
  const start = performance.now();
  while (t.length < minRuns || performance.now() - start < minMs) {
    const a = performance.now();
    fn();
    t.push(performance.now() - a);
  }
  return t;
}

const inputBytes = F * atomCount * 12;
const rows = chains.map((c) => {
  const msgs = c.encode();
  const bytes = msgs.reduce((s, m) => s + m.length, 0);
  const outBytes = c.decode(msgs);
  const enc = median(time(() => c.encode()));
  const dec = median(time(() => c.decode(msgs)));
  return {
    chain: c.name,
    bytesPerAtom: bytes / F / atomCount,
    ratio: inputBytes / bytes,
    encodeMBs: inputBytes / 1e6 / (enc / 1e3),
    decodeMBs: inputBytes / 1e6 / (dec / 1e3),
    decodeOutMBs: outBytes / 1e6 / (dec / 1e3),
    encodeMsMedian: enc,
    decodeMsMedian: dec,
  };
});

const pad = (s: string, n: number) => s.padEnd(n);
const num = (x: number, n: number, d = 1) => x.toFixed(d).padStart(n);
console.log(`adk_dims.dcd: ${atomCount} atoms × ${F} frames, Float32 input ${(inputBytes / 1e6).toFixed(2)} MB, Node ${process.version}`);
console.log(`${pad('chain', 42)} ${'B/atom'.padStart(7)} ${'ratio'.padStart(6)} ${'enc in MB/s'.padStart(12)} ${'dec in MB/s'.padStart(12)} ${'dec out MB/s'.padStart(13)}`);
for (const r of rows) console.log(`${pad(r.chain, 42)} ${num(r.bytesPerAtom, 7, 3)} ${num(r.ratio, 6, 2)} ${num(r.encodeMBs, 12)} ${num(r.decodeMBs, 12)} ${num(r.decodeOutMBs, 13)}`);

const out = process.argv[2];
if (out) {
  writeFileSync(out, JSON.stringify({ benchmark: 'codec', data: 'adk_dims.dcd', atomCount, frames: F, inputBytes, node: process.version, date: new Date().toISOString(), mbDefinition: 'in MB/s = Float32 xyz input bytes (12/atom) per second; out MB/s = decoded output bytes per second; MB = 1e6 bytes; medians', rows }, null, 2) + '\n');
  console.log(`wrote ${out}`);
}
