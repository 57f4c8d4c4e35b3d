/**
 * Codecs: runs the codec package's own benchmark (packages/codec/bench/codec-bench.ts) as a child
 * process and turns its JSON into a section: bytes per atom per wire format and throughput; plus
 * the format 2 chains on adk and md at 0.02 Å through `vizstream encode` (md-chains.ts).
 */
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runMdChains } from '../md-chains.ts';
import { measureWorkerDecode, type WorkerDecodeRow } from '../worker-decode.ts';
import { figure } from '../stats.ts';
import type { BenchSuite, Section } from '../suite.ts';

interface CodecRow { chain: string; bytesPerAtom: number; ratio: number; encodeMBs: number; decodeMBs: number; decodeOutMBs: number; encodeMsMedian: number; decodeMsMedian: number }
interface CodecJson { atomCount: number; frames: number; inputBytes: number; node: string; date: string; mbDefinition: string; rows: CodecRow[] }

function runOnce(repoRoot: string, out: string, timeoutMs: number): Promise<void> {
  return new Promise((ok, fail) => {
    const child = spawn(process.execPath, ['--import', 'tsx', join(repoRoot, 'packages/codec/bench/codec-bench.ts'), out], { cwd: repoRoot, stdio: ['ignore', 'pipe', 'pipe'] });
    let log = '';
    child.stdout.on('data', (b: Buffer) => { log += b.toString(); });
    child.stderr.on('data', (b: Buffer) => { log += b.toString(); });
    const timer = setTimeout(() => { child.kill('SIGKILL'); fail(new Error(`codec bench did not finish in ${timeoutMs / 1000} s`)); }, timeoutMs);
    child.once('exit', (code) => { clearTimeout(timer); if (code === 0) ok(); else fail(new Error(`codec bench exited with ${code}:\n${log.slice(-2000)}`)); });
  });
}

const suite: BenchSuite = {
  id: 'codecs',
  title: 'Codecs',
  order: 90,
  async run(ctx): Promise<Section> {
    const data = join(ctx.repoRoot, '..', 'shared', 'data', 'trajectories', 'adk_dims.dcd');
    const base: Section = { id: 'codecs', title: 'Codecs (trajectory frames, adk_dims.dcd)', description: '', tables: [], plots: [], images: [], summary: { columns: ['chain', 'B/atom', 'ratio', 'dec MB/s'], rows: [] }, data: null };
    if (!existsSync(data)) return { ...base, skipped: `${data} is absent: codec benchmark skipped` };
    const reps = ctx.config.mode === 'quick' ? 1 : ctx.config.reps;
    const dir = mkdtempSync(join(tmpdir(), 'vz-codec-'));
    const runs: CodecJson[] = [];
    try {
      for (let i = 0; i < reps; i++) {
        const out = join(dir, `codec-${i}.json`);
        await runOnce(ctx.repoRoot, out, 300_000);
        runs.push(JSON.parse(readFileSync(out, 'utf8')) as CodecJson);
        ctx.log(`codec bench run ${i + 1}/${reps} done`);
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    const md = await runMdChains(ctx.repoRoot, ctx.log);
    for (const r of md?.rows ?? []) if (![r.bytesPerAtomPerFrame, r.maxErrorAngstrom].every(Number.isFinite) || r.bytesPerAtomPerFrame <= 0) ctx.fail(`codec ${r.data} ${r.chain}: non-finite figure`);
    let worker: WorkerDecodeRow[] | string;
    try {
      worker = await measureWorkerDecode(ctx);
    } catch (e) {
      worker = `worker decode failed: ${(e as Error).message}`;
      ctx.fail(worker);
    }
    const workerRows = typeof worker === 'string' ? [] : worker;
    const first = runs[0]!;
    const rows = first.rows.map((r) => {
      const all = runs.map((j) => j.rows.find((x) => x.chain === r.chain)!).filter(Boolean);
      for (const x of all) if (![x.bytesPerAtom, x.encodeMBs, x.decodeMBs].every(Number.isFinite) || x.bytesPerAtom <= 0) ctx.fail(`codec ${r.chain}: non-finite figure`);
      return {
        chain: r.chain, bytesPerAtom: r.bytesPerAtom, ratio: r.ratio,
        encodeMBs: figure(all.map((x) => x.encodeMBs), 'MB/s'), decodeMBs: figure(all.map((x) => x.decodeMBs), 'MB/s'), decodeOutMBs: figure(all.map((x) => x.decodeOutMBs), 'MB/s'),
      };
    });
    return {
      ...base,
      description: `${first.atomCount} atoms × ${first.frames} frames, Float32 input ${(first.inputBytes / 1e6).toFixed(2)} MB, Node ${first.node}; ${runs.length} run(s) of packages/codec/bench/codec-bench.ts, each figure itself a median of repeated passes. ${first.mbDefinition}.`,
      tables: [{
        id: 'codecs', title: 'Trajectory frame codecs',
        columns: [{ key: 'chain', label: 'chain' }, { key: 'bytesPerAtom', label: 'B/atom', digits: 3 }, { key: 'ratio', label: 'ratio', digits: 2 }, { key: 'encodeMBs', label: 'enc in MB/s', digits: 1 }, { key: 'decodeMBs', label: 'dec in MB/s', digits: 1 }, { key: 'decodeOutMBs', label: 'dec out MB/s', digits: 1 }],
        rows,
      }, ...(md ? [{
        id: 'codecs-md', title: 'Format 2 chains on real MD at 0.02 Å (vizstream encode --delta, key frame every 10)',
        note: `MB/s of Float32 input (12 bytes/atom); decode includes dequantization to Float32. md.xtc itself: ${md.xtcBytesPerAtomPerFrame.toFixed(3)} bytes/atom/frame.`,
        columns: [{ key: 'data', label: 'data' }, { key: 'chain', label: 'chain' }, { key: 'bytesPerAtomPerFrame', label: 'B/atom/frame', digits: 3 }, { key: 'maxErrorAngstrom', label: 'max error Å', digits: 4 }, { key: 'encodeMBs', label: 'enc MB/s', digits: 1 }, { key: 'decodeMBs', label: 'dec MB/s', digits: 1 }],
        rows: md.rows.map((r) => ({ ...r })),
      }] : []), {
        id: 'codecs-worker', title: 'Decode in the browser: the page\'s trajectory worker (Chromium), real MD frames from the server at 0.02 Å',
        note: typeof worker === 'string' ? `Not measured: ${worker}` : 'Frames encoded by `vizstream serve` (key frame every 10) and received over /ws/trajectory in the page, then decoded in stream order by the trajectory worker\'s own FrameDecoder (`window.vizstream.decodeInWorker`), pass after pass. out MB/s = decoded u16 positions (6 bytes/atom) per second, median (min–max) over samples of ≥ 40 ms, taken after a warm-up of ≥ 1 s (quick) / 2 s of decoding that lasts until the pass rate stops rising (V8 moves the WebAssembly kernel to its optimizing tier in the background; before that md.xtc decodes ~1.5× slower). per-pass median: the median over the single passes (one pass = every frame once, ≥ ~1 ms against a worker clock of ~0.1 ms), the speed of the decoder itself when the worker is not descheduled; on a loaded machine (other processes taking the CPU for tens of ms) the sample figures fall below it. "reused" = FrameDecoder({ reuse: true }), as the player decodes (two alternating buffers); otherwise a fresh array per frame. decoder: chain [1,5,6] in WebAssembly (packages/codec/src/frame2-wasm.ts, what the player uses where available) or the JavaScript decoder, same frames, same run; the other chains are JavaScript only.',
        columns: [{ key: 'data', label: 'data' }, { key: 'chain', label: 'chain' }, { key: 'decoder', label: 'decoder' }, { key: 'buffers', label: 'output buffers' }, { key: 'bytesPerAtomPerFrame', label: 'B/atom/frame', digits: 3 }, { key: 'outMBs', label: 'out MB/s', digits: 0 }, { key: 'range', label: 'min–max' }, { key: 'passMBs', label: 'per-pass median MB/s', digits: 0 }, { key: 'passes', label: 'passes' }],
        rows: workerRows.map((r) => ({ data: r.data, chain: r.chain, decoder: r.backend === 'wasm' ? 'WebAssembly' : 'JavaScript', buffers: r.reuse ? 'reused' : 'fresh', bytesPerAtomPerFrame: r.bytesPerAtomPerFrame, outMBs: r.outMBs, range: `${r.outMBsMin.toFixed(0)}–${r.outMBsMax.toFixed(0)}`, passMBs: r.passMBs, passes: r.passes })),
      }],
      targets: [...(md ? mdTargets(md.rows) : []), ...workerTargets(workerRows)],
      plots: [
        { kind: 'bar', id: 'codec-bytes', title: 'Bytes per atom per frame format', yLabel: 'bytes / atom', groups: rows.map((r) => ({ label: r.chain, bars: [{ name: 'B/atom', value: r.bytesPerAtom }] })) },
        { kind: 'bar', id: 'codec-decode', title: 'Decode throughput (input-equivalent MB/s)', yLabel: 'MB/s', yLog: true, groups: rows.map((r) => ({ label: r.chain, bars: [{ name: 'decode', value: r.decodeMBs.median, min: r.decodeMBs.min, max: r.decodeMBs.max }, { name: 'encode', value: r.encodeMBs.median, min: r.encodeMBs.min, max: r.encodeMBs.max }] })) },
      ],
      summary: {
        columns: ['chain', 'B/atom', 'ratio', 'dec MB/s'],
        rows: [
          ...rows.map((r) => [r.chain, r.bytesPerAtom.toFixed(3), r.ratio.toFixed(2), r.decodeMBs.median.toFixed(0)]),
          ...(md?.rows ?? []).map((r) => [`${r.data} 0.02 Å ${r.chain}`, r.bytesPerAtomPerFrame.toFixed(3), (12 / r.bytesPerAtomPerFrame).toFixed(2), r.decodeMBs.toFixed(0)]),
        ],
      },
      data: { runs, md, worker },
    };
  },
};

/** Issue #3: decoding format 2 in a worker at >= 1 GB/s of output, for a chain within 3 B/atom/frame, by the player's decoder (reported, not gated). */
function workerTargets(rows: WorkerDecodeRow[]): { name: string; value: string; met: boolean | null }[] {
  // Judged on the decoder the player runs: WebAssembly where the page has it (the JavaScript rows
  // stay in the table as the comparison), else JavaScript.
  const bitpack = rows.filter((r) => r.reuse && r.chain.includes('[1,5,6]'));
  const played = bitpack.some((r) => r.backend === 'wasm') ? bitpack.filter((r) => r.backend === 'wasm') : bitpack;
  return played.map((r) => ({ name: `${r.data} ${r.chain} decoded in the page's trajectory worker (${r.backend === 'wasm' ? 'WebAssembly' : 'JavaScript'}) >= 1000 MB/s of output`, value: `${r.outMBs.toFixed(0)} MB/s (per-pass median ${r.passMBs.toFixed(0)}; ${r.bytesPerAtomPerFrame.toFixed(3)} B/atom/frame)`, met: r.outMBs >= 1000 && r.bytesPerAtomPerFrame <= 3 }));
}

/** Issue #3: at most 3 bytes per atom per frame at 0.02 Å with the [1,5,6] chain (reported, not gated). */
function mdTargets(rows: { data: string; chain: string; bytesPerAtomPerFrame: number; maxErrorAngstrom: number }[]): { name: string; value: string; met: boolean | null }[] {
  return rows.filter((r) => r.chain.includes('[1,5,6]')).map((r) => ({ name: `${r.data} ${r.chain} <= 3 B/atom/frame at 0.02 Å`, value: `${r.bytesPerAtomPerFrame.toFixed(3)} B, max error ${r.maxErrorAngstrom.toFixed(4)} Å`, met: r.bytesPerAtomPerFrame <= 3 && r.maxErrorAngstrom <= 0.02 }));
}

export default suite;
