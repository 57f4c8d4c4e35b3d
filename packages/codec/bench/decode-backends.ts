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
import { FrameDecoder, type DecodeBackend, type Frame2 } from '../src/index.ts';
import { REAL_MD_FILES, encodeBitpack002, loadRealMd } from './real-md-frames.ts';

const passes = Number(process.argv[2] ?? 40);

for (const name of REAL_MD_FILES) {
  const t = await loadRealMd(name);
  if (!t) {
    console.log(`${name}: absent, skipped`);
    continue;
  }
  const msgs = encodeBitpack002(t.frames);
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
