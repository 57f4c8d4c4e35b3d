/**
 * Where chain [1,5,6] decode time goes, per frame, on real MD (diagnosis of issue #3: md.xtc
 * decodes 3–6× slower per output byte than adk_dims.dcd). Encodes each file as the server does
 * (0.02 Å, trajectory box, key frame every 10, pack bitpack), then prints per-frame structure
 * (predictor, stream value counts, block sizes, widths, exceptions) and times each frame decoded
 * on its own many times (the reference decoded beforehand), by predictor, JS and WASM.
 *
 *   pnpm tsx packages/codec/bench/decode-profile.ts [reps]
 *
 * A benchmark, never a unit test.
 */
import { FrameDecoder, decodeFrame, type Frame2 } from '../src/index.ts';
import { REAL_MD_FILES, encodeBitpack002, loadRealMd } from './real-md-frames.ts';

const reps = Number(process.argv[2] ?? 30);

/** Block headers of one stream: [b, x, e] per block. */
function blocks(u8: Uint8Array, off: number, m: number, L: number): number[][] {
  const dv = new DataView(u8.buffer, u8.byteOffset);
  const bit = (p: number, n: number): number => {
    let v = 0;
    for (let i = 0; i < n; i++) v |= ((dv.getUint8(off + ((p + i) >>> 3)) >>> ((p + i) & 7)) & 1) << i;
    return v;
  };
  const out: number[][] = [];
  let p = 0;
  for (let s = 0; s < m; s += 1 << L) {
    const len = Math.min(1 << L, m - s);
    const b = bit(p, 5), x = bit(p + 5, 5), e = bit(p + 10, L + 1);
    out.push([b, x, e]);
    p += 11 + L + len * b + e * (L + x);
  }
  return out;
}

for (const name of REAL_MD_FILES) {
  const t = await loadRealMd(name);
  if (!t) continue;
  const msgs = encodeBitpack002(t.frames);
  const d = new FrameDecoder();
  const pos = msgs.map((m) => (d.decode(m) as Frame2).positions.slice());
  console.log(`\n${name}: ${t.atoms} atoms × ${msgs.length} frames`);
  const byPred: Record<string, { n: number; js: number; wasm: number }> = {};
  for (let k = 0; k < msgs.length; k++) {
    const m = msgs[k]!;
    const u8 = new Uint8Array(m.buffer, m.byteOffset, m.byteLength);
    const pl = 104;
    const p = u8[pl]!;
    let off = pl + 4 + (p === 1 ? 4 * Math.ceil(t.atoms / 16) : 0);
    const dv = new DataView(u8.buffer, u8.byteOffset);
    const info: string[] = [];
    for (const s of ['A', 'B']) {
      const L = u8[off]!;
      const cnt = dv.getUint32(off + 4, true);
      const w = dv.getUint32(off + 8, true);
      const bl = blocks(u8, off + 12, cnt, L);
      const mb = bl.reduce((a, q) => a + q[0]!, 0) / Math.max(1, bl.length);
      const ex = bl.reduce((a, q) => a + q[2]!, 0);
      info.push(`${s}: m=${cnt} L=${L} b̄=${mb.toFixed(1)} exc=${ex} (${(100 * ex / Math.max(1, cnt)).toFixed(1)}%)`);
      off += 12 + 4 * w;
    }
    const ref = k > 0 ? pos[k - 1] : undefined;
    const out = new Uint16Array(3 * t.atoms);
    const time = (backend: 'js' | 'wasm'): number => {
      const xs: number[] = [];
      for (let r = 0; r < reps; r++) {
        const t0 = performance.now();
        for (let i = 0; i < 10; i++) decodeFrame(m, ref, { out, backend });
        xs.push((performance.now() - t0) / 10);
      }
      xs.sort((a, b) => a - b);
      return xs[Math.floor(xs.length / 2)]!;
    };
    const js = time('js');
    const wasm = time('wasm');
    if (!out.every((v, i) => v === pos[k]![i])) throw new Error(`frame ${k} differs`);
    const pn = ['temporal', 'spatial', 'hybrid'][p]!;
    const e = (byPred[pn] ??= { n: 0, js: 0, wasm: 0 });
    e.n++; e.js += js; e.wasm += wasm;
    const mbs = (ms: number): string => (6 * t.atoms / 1e6 / (ms / 1e3)).toFixed(0);
    console.log(`  f${String(k).padStart(3)} ${pn.padEnd(8)} ${(m.byteLength / t.atoms).toFixed(2)} B/atom  ${info.join('  ')}  js ${js.toFixed(3)} ms (${mbs(js)} MB/s)  wasm ${wasm.toFixed(3)} ms (${mbs(wasm)} MB/s)`);
  }
  for (const [pn, e] of Object.entries(byPred)) console.log(`  ${pn}: ${e.n} frames, mean js ${(e.js / e.n).toFixed(3)} ms, wasm ${(e.wasm / e.n).toFixed(3)} ms per frame (${(6 * t.atoms * e.n / 1e6 / (e.wasm / 1e3)).toFixed(0)} MB/s wasm)`);
}
