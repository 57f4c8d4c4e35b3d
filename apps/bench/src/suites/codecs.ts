/**
 * Codecs: runs the codec package's own benchmark (packages/codec/bench/codec-bench.ts) as a child
 * process and turns its JSON into a section: bytes per atom per wire format and throughput.
 */
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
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
      }],
      plots: [
        { kind: 'bar', id: 'codec-bytes', title: 'Bytes per atom per frame format', yLabel: 'bytes / atom', groups: rows.map((r) => ({ label: r.chain, bars: [{ name: 'B/atom', value: r.bytesPerAtom }] })) },
        { kind: 'bar', id: 'codec-decode', title: 'Decode throughput (input-equivalent MB/s)', yLabel: 'MB/s', yLog: true, groups: rows.map((r) => ({ label: r.chain, bars: [{ name: 'decode', value: r.decodeMBs.median, min: r.decodeMBs.min, max: r.decodeMBs.max }, { name: 'encode', value: r.encodeMBs.median, min: r.encodeMBs.min, max: r.encodeMBs.max }] })) },
      ],
      summary: { columns: ['chain', 'B/atom', 'ratio', 'dec MB/s'], rows: rows.map((r) => [r.chain, r.bytesPerAtom.toFixed(3), r.ratio.toFixed(2), r.decodeMBs.median.toFixed(0)]) },
      data: { runs },
    };
  },
};

export default suite;
