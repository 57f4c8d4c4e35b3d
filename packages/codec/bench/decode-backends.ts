/**
 * Chain [1,5,6] decode throughput, JavaScript vs WebAssembly (frame2-wasm.ts), in Node, on real
 * MD data (../shared/data/trajectories: adk_dims.dcd, and md.xtc when present), encoded as the
 * server sends it at 0.02 Å (f32-safe bound, trajectory box, key frame every 10, pack bitpack).
 *
 *   pnpm tsx packages/codec/bench/decode-backends.ts [passes]
 *
 * Decodes every frame with FrameDecoder({ reuse: true, backend }) pass after pass, JS and WASM
 * passes interleaved (so load from other processes hits both alike); out MB/s = decoded u16
 * bytes (6 per atom per frame) per second; median, min and max over the passes. Also checks
 * that both backends give the same positions. A benchmark, never a unit test.
 */
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { FrameDecoder, FrameEncoder, float32ErrorBound, type DecodeBackend, type Frame2 } from '../src/index.ts';
import { readDcd } from '../test/helpers.ts';
// bench only (not part of the package): the XTC reader of the structure package
import { memoryByteSource, openTrajectory } from '../../structure/src/trajectory/index.ts';

const dir = fileURLToPath(new URL('../../../../shared/data/trajectories/', import.meta.url));
const passes = Number(process.argv[2] ?? 40);

async function load(name: string): Promise<{ atoms: number; frames: Float32Array[] } | null> {
  if (!existsSync(dir + name)) return null;
  if (name.endsWith('.dcd')) {
    const t = readDcd(readFileSync(dir + name));
    return { atoms: t.atomCount, frames: t.frames };
  }
  const r = await openTrajectory(memoryByteSource(new Uint8Array(readFileSync(dir + name))), name);
  const frames: Float32Array[] = [];
  for (let i = 0; i < r.frameCount; i++) frames.push(new Float32Array((await r.readFrame(i)).positions));
  return { atoms: r.atomCount, frames };
}

for (const name of ['adk_dims.dcd', 'md.xtc']) {
  const t = await load(name);
  if (!t) {
    console.log(`${name}: absent, skipped`);
    continue;
  }
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const f of t.frames) for (let i = 0; i < f.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3]!, f[i]!);
    hi[i % 3] = Math.max(hi[i % 3]!, f[i]!);
  }
  const enc = new FrameEncoder({ bboxMin: lo, bboxMax: hi, keyInterval: 10, errorBound: float32ErrorBound(0.02, lo, hi), pack: 'bitpack' });
  const msgs = t.frames.map((f, i) => enc.encode(f, i));
  const outBytes = 6 * t.atoms * msgs.length;
  const decodeAll = (backend: DecodeBackend, keep?: Uint16Array[]): number => {
    const d = new FrameDecoder({ reuse: true, backend });
    const t0 = performance.now();
    for (const m of msgs) {
      const f = d.decode(m) as Frame2;
      if (keep) keep.push(f.positions.slice());
    }
    return performance.now() - t0;
  };
  const a: Uint16Array[] = [];
  const b: Uint16Array[] = [];
  decodeAll('js', a);
  decodeAll('wasm', b);
  const same = a.every((x, i) => x.length === b[i]!.length && x.every((v, j) => v === b[i]![j]));
  const ms: Record<'js' | 'wasm', number[]> = { js: [], wasm: [] };
  for (let i = 0; i < 3; i++) decodeAll('js'), decodeAll('wasm');
  for (let i = 0; i < passes; i++) for (const k of ['js', 'wasm'] as const) ms[k].push(decodeAll(k));
  const stat = (xs: number[]) => {
    const r = xs.map((x) => outBytes / 1e6 / (x / 1e3)).sort((p, q) => p - q);
    return { median: r[Math.floor(r.length / 2)]!, min: r[0]!, max: r[r.length - 1]! };
  };
  const sj = stat(ms.js);
  const sw = stat(ms.wasm);
  const bpf = msgs.reduce((s, m) => s + m.byteLength, 0) / msgs.length;
  console.log(`${name}: ${t.atoms} atoms × ${msgs.length} frames, ${(bpf / t.atoms).toFixed(3)} B/atom/frame, outputs identical: ${same}`);
  for (const [k, s] of [['js', sj], ['wasm', sw]] as const) console.log(`  ${k.padEnd(5)} out MB/s median ${s.median.toFixed(0)}  min ${s.min.toFixed(0)}  max ${s.max.toFixed(0)}  (${passes} passes)`);
  console.log(`  wasm / js (medians): ${(sw.median / sj.median).toFixed(2)}×`);
}
