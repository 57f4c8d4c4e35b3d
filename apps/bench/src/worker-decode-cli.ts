/**
 * The worker decode measurement of the codecs suite (worker-decode.ts) on its own, without the
 * rest of the suite: launches the bench's Chromium, runs measureWorkerDecode once per round and
 * prints one line per row, then the JSON of every round (before/after comparisons in one
 * session: run it from two checkouts in turn).
 *
 *   pnpm tsx apps/bench/src/worker-decode-cli.ts [--rounds N] [--full] [--json FILE]
 *
 * --full: the full run's sample time (1.5 s per row instead of the quick 0.6 s).
 */
import { writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser } from './browser.ts';
import type { BenchConfig, BenchContext } from './suite.ts';
import { measureWorkerDecode, type WorkerDecodeRow } from './worker-decode.ts';

const argv = process.argv.slice(2);
const opt = (n: string): string | undefined => { const i = argv.indexOf(n); return i >= 0 ? argv[i + 1] : undefined; };
const rounds = Math.max(1, Number(opt('--rounds') ?? 1) | 0);
const repoRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '..', '..', '..');
const config: BenchConfig = { mode: argv.includes('--full') ? 'full' : 'quick', width: 480, height: 360, reps: 1, repsLarge: 1, minMs: 5000, minFrames: 3, capMs: 30_000, loadCapMs: 120_000, spinDps: 30, structures: [], peers: false };
const failures: string[] = [];
const browser = await launchBrowser();
const all: WorkerDecodeRow[][] = [];
try {
  const ctx: BenchContext = { config, browser, repoRoot, dataRoots: [], hasSharedData: true, log: (m) => console.log(`  ${m}`), fail: (m) => { failures.push(m); console.log(`BROKEN: ${m}`); } };
  for (let r = 0; r < rounds; r++) {
    const rows = await measureWorkerDecode(ctx);
    if (typeof rows === 'string') throw new Error(rows);
    all.push(rows);
  }
} finally {
  await browser.close();
}
const out = opt('--json');
if (out) writeFileSync(out, JSON.stringify({ repoRoot: join(repoRoot), rounds: all, failures }, null, 1) + '\n');
process.exit(failures.length ? 1 : 0);
