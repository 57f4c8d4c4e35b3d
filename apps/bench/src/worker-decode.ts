/**
 * Format 2 decode throughput in the browser, in the page's own trajectory worker (issue #3:
 * "decoding format 2 in a worker at 1 GB/s of output or more"). Real MD frames (adk DCD, md XTC)
 * are encoded by the real server (`vizstream serve` on ../shared/data/trajectories) and received
 * by a raw /ws/trajectory client in the page (trajectory-page-script.ts, `keep`), every frame in
 * stream order; the page then hands them to `window.vizstream.decodeInWorker`, which runs the
 * worker's FrameDecoder (the player's decoder, same @vizstream/codec build) over all of them,
 * pass after pass. out MB/s = decoded u16 position bytes (6 per atom per frame) per second of
 * decoding, median over samples of passes (each sample ≥ ~40 ms of work, ≥ ~1.5 s in all), taken
 * after a warm-up of ≥ 1 s (quick) / 2 s of decoding that lasts until the pass rate stops rising
 * (V8's optimizing tier arrives in the background, tens of passes in on this machine).
 */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { startServer } from '../../../e2e/server-process.ts';
import { guardedContext, within } from './browser.ts';
import type { BenchContext } from './suite.ts';
import { openTrajectoryPage, probe, wsUrl } from './trajectory-measure.ts';

export interface WorkerDecodeRow {
  data: string;
  chain: string;
  reuse: boolean;
  /** chain [1,5,6] decoder forced in the worker ('js' or 'wasm'; the player uses 'wasm' where available) */
  backend: 'js' | 'wasm';
  atoms: number;
  frames: number;
  bytesPerAtomPerFrame: number;
  outMBs: number;
  outMBsMin: number;
  outMBsMax: number;
  /**
   * median over the single passes of all samples (MB/s): the decoder's own speed, robust to the
   * worker being descheduled for tens of ms by other processes (a loaded machine), which the
   * ≥ 40 ms samples include; each pass spans ≥ ~1 ms against the worker clock's ~0.1 ms
   */
  passMBs: number;
  passes: number;
  /** decoding time spent warming up before the samples (ms) */
  warmMs: number;
  chains: string;
}

const CHAINS = [
  { chain: 'predict+bitpack [1,5,6] e=0.02Å', pack: 'bitpack' as const },
  { chain: 'delta+varint [1,2,3] e=0.02Å', pack: 'varint' as const },
];

export async function measureWorkerDecode(ctx: BenchContext): Promise<WorkerDecodeRow[] | string> {
  const dir = join(ctx.repoRoot, '..', 'shared', 'data', 'trajectories');
  if (!existsSync(join(dir, 'adk_dims.dcd'))) return `${dir} is absent: worker decode not measured`;
  const quick = ctx.config.mode === 'quick';
  const server = await startServer([dir]);
  const pages = await guardedContext(ctx.browser, ctx.config.width, ctx.config.height);
  try {
    const res = await fetch(`${server.url}/api/trajectories`);
    const list = (await res.json()) as { id: string; trajectory: string; atoms: number; frames: number }[];
    const first = list.find((e) => e.trajectory.endsWith('adk_dims.dcd'));
    if (!first) return 'adk_dims.dcd is not listed by the server';
    const p = await openTrajectoryPage(pages.context, server.url, { trajectory: first.id, tformat: '2' }, ctx.config.width, ctx.config.height, 60_000);
    const rows: WorkerDecodeRow[] = [];
    try {
      for (const name of ['adk_dims.dcd', 'md.xtc']) {
        const e = list.find((x) => x.trajectory.endsWith(name));
        if (!e) continue;
        for (const c of CHAINS) {
          const r = await probe(p, { url: wsUrl(server.url), trajectory: e.id, format: 2, delta: true, snappy: false, keyInterval: 10, frames: e.frames, minFrames: e.frames, capMs: 60_000, idleMs: 30_000, pack: c.pack, errorBound: 0.02, keep: true });
          if (r.error || r.bytes.length !== e.frames) {
            ctx.fail(`worker decode ${name} ${c.chain}: ${r.error ?? `${r.bytes.length} of ${e.frames} frames`}`);
            continue;
          }
          const bytes = r.bytes.reduce((s, b) => s + b, 0);
          // [1,5,6]: JS and WebAssembly side by side, reused buffers (the player's way) first
          const variants: Array<{ reuse: boolean; backend: 'js' | 'wasm' }> = c.pack === 'bitpack'
            ? [{ reuse: true, backend: 'wasm' }, { reuse: true, backend: 'js' }, { reuse: false, backend: 'wasm' }, { reuse: false, backend: 'js' }]
            : [{ reuse: true, backend: 'js' }, { reuse: false, backend: 'js' }]; // varint: JavaScript only
          for (const { reuse, backend } of variants) {
            const target = quick ? 600 : 1500;
            const m = await within(180_000, `worker decode ${name}`, p.page.evaluate(async (o) => {
              const v = window.vizstream;
              const kept = window.__vzTrajBench.kept;
              const one = await v.decodeInWorker(kept, 3, { reuse: o.reuse, backend: o.backend });
              // Warm-up to the steady state: V8 moves the WebAssembly kernel (and the JavaScript
              // around it) to its optimizing tier in the background once it has run a while, and
              // until then the same frames decode slower (md.xtc: ~700-850 MB/s per pass for tens
              // of passes, then ~1200-1300). Decode in chunks of ~100 ms for at least warmMs, until
              // a chunk is no longer >5 % faster than the one before (at most 4 × warmMs).
              // (no named helpers in here: the page cannot see tsx's __name wrapper)
              const chunk = Math.max(1, Math.ceil(100 / Math.max(0.05, Math.min(...one.passMs))));
              let warmMs = one.passMs.reduce((a, x) => a + x, 0);
              let prev = Infinity;
              let last = one;
              for (;;) {
                last = await v.decodeInWorker(kept, chunk, { reuse: o.reuse, backend: o.backend });
                const ms = last.passMs.reduce((a, x) => a + x, 0);
                warmMs += ms;
                if ((warmMs >= o.warmMs && ms > 0.95 * prev) || warmMs >= 4 * o.warmMs) break;
                prev = ms;
              }
              const per = Math.max(0.05, Math.min(...last.passMs));
              const inner = Math.max(1, Math.ceil(40 / per));
              const outer = Math.max(5, Math.ceil(o.target / (inner * per)));
              // each sample: `inner` passes, so a sample spans >= ~40 ms (the worker's clock is coarse)
              const samples: number[] = [];
              const passes: number[] = [];
              let chains: string[] = [];
              for (let i = 0; i < outer; i++) {
                const t = await v.decodeInWorker(kept, inner, { reuse: o.reuse, backend: o.backend });
                samples.push(t.passMs.reduce((s, x) => s + x, 0) / inner);
                for (const x of t.passMs) passes.push(x);
                chains = t.chains;
              }
              return { samples, passMs: passes, outBytesPerPass: one.outBytesPerPass, frames: one.frames, chains, passes: inner * outer, backend: one.backend, warmMs };
            }, { reuse, target, backend, warmMs: quick ? 1000 : 2000 }));
            if (m.backend !== backend) ctx.fail(`worker decode ${name} ${c.chain}: asked for the ${backend} decoder, ${m.backend} ran`);
            const mbs = m.samples.map((ms) => m.outBytesPerPass / 1e6 / (ms / 1e3)).sort((a, b) => a - b);
            const pmbs = m.passMs.map((ms) => m.outBytesPerPass / 1e6 / (Math.max(ms, 0.001) / 1e3)).sort((a, b) => a - b);
            const row: WorkerDecodeRow = {
              data: name, chain: c.chain, reuse, backend, atoms: e.atoms, frames: m.frames,
              bytesPerAtomPerFrame: bytes / e.frames / e.atoms, warmMs: m.warmMs,
              outMBs: mbs[Math.floor(mbs.length / 2)]!, outMBsMin: mbs[0]!, outMBsMax: mbs[mbs.length - 1]!, passMBs: pmbs[Math.floor(pmbs.length / 2)]!,
              passes: m.passes, chains: m.chains.join(', '),
            };
            if (!Number.isFinite(row.outMBs) || row.outMBs <= 0) ctx.fail(`worker decode ${name} ${c.chain}: non-finite figure`);
            if (m.outBytesPerPass !== 6 * e.atoms * e.frames) ctx.fail(`worker decode ${name} ${c.chain}: ${m.outBytesPerPass} bytes decoded per pass, expected ${6 * e.atoms * e.frames}`);
            ctx.log(`worker decode ${name} ${c.chain}${c.pack === 'bitpack' ? ` ${backend}` : ''}${reuse ? ' (reused buffers)' : ''}: ${row.outMBs.toFixed(0)} MB/s of output (${row.outMBsMin.toFixed(0)}–${row.outMBsMax.toFixed(0)}; per-pass median ${row.passMBs.toFixed(0)}), ${row.bytesPerAtomPerFrame.toFixed(3)} B/atom/frame`);
            rows.push(row);
          }
        }
      }
      if (p.errors.length) ctx.fail(`worker decode: uncaught page errors: ${p.errors.join('; ')}`);
    } finally {
      await p.page.close();
    }
    return rows;
  } finally {
    await pages.context.close();
    await server.stop();
  }
}
