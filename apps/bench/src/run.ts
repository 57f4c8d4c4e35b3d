/**
 * `pnpm bench` (full) and `pnpm bench:quick` (CI): runs every suite in src/suites/ against the real
 * server in Playwright + Chromium and writes e2e/report/perf.json and e2e/report/index.html; the
 * full run also regenerates docs/benchmarks.md. Prints a one-screen summary. Exits non-zero only
 * when a measurement is broken (NaN, zero frames, blank canvas, harness error), never for slowness.
 *
 *   tsx apps/bench/src/run.ts [--quick] [--only SUITE[,SUITE]] [--structures KEY,...] [--reps N]
 *                             [--no-peers] [--out DIR] [--no-docs] [--merge-docs]
 *
 * A full run writes docs/benchmarks.md from scratch; with --only SUITE,... and --merge-docs it
 * replaces only those suites' sections (others keep the run that measured them).
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { cpus, freemem, release, totalmem, type, loadavg } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromiumPath } from '../../server/src/cli/chromium.ts';
import { benchArgs, launchBrowser, rendererInfo } from './browser.ts';
import { FULL_KEYS, QUICK_KEYS } from './datasets.ts';
import { peersInstalled } from './file-server.ts';
import { renderHtml } from './report/html.ts';
import type { Environment, Report } from './report/model.ts';
import { markdown, mergeMarkdown, summaryText } from './report/text.ts';
import type { BenchConfig, BenchContext, BenchSuite, Section } from './suite.ts';

const here = fileURLToPath(new URL('.', import.meta.url));
const repoRoot = resolve(here, '..', '..', '..');
const argv = process.argv.slice(2);
const flag = (n: string) => argv.includes(n);
const opt = (n: string) => { const i = argv.indexOf(n); return i >= 0 ? argv[i + 1] : undefined; };

const quick = flag('--quick');
const config: BenchConfig = quick
  ? { mode: 'quick', width: 480, height: 360, reps: 1, repsLarge: 1, minMs: 5000, minFrames: 3, capMs: 30_000, loadCapMs: 120_000, spinDps: 30, structures: QUICK_KEYS, peers: true }
  : { mode: 'full', width: 1280, height: 720, reps: 3, repsLarge: 3, minMs: 5000, minFrames: 3, capMs: 60_000, loadCapMs: 150_000, spinDps: 30, structures: FULL_KEYS, peers: true };
if (opt('--structures')) config.structures = opt('--structures')!.split(',');
if (opt('--reps')) config.reps = Math.max(1, Number(opt('--reps')) | 0);
if (opt('--reps-large')) config.repsLarge = Math.max(1, Number(opt('--reps-large')) | 0);
if (opt('--width')) config.width = Number(opt('--width'));
if (opt('--height')) config.height = Number(opt('--height'));
if (flag('--no-peers')) config.peers = false;
const outDir = resolve(opt('--out') ?? join(repoRoot, 'e2e', 'report'));
const only = opt('--only')?.split(',');
const mergeDocs = config.mode === 'full' && flag('--merge-docs');
const writeDocs = config.mode === 'full' && !flag('--no-docs') && !opt('--structures') && (!only || mergeDocs);

const t0 = performance.now();
const loadStart = loadavg() as [number, number, number];
const failures: string[] = [];
const log = (m: string) => console.log(`bench: ${m}`);

async function loadSuites(): Promise<BenchSuite[]> {
  const dir = join(here, 'suites');
  const suites: BenchSuite[] = [];
  for (const f of readdirSync(dir).filter((n) => n.endsWith('.ts')).sort()) {
    const mod = (await import(pathToFileURL(join(dir, f)).href)) as { default?: BenchSuite };
    if (!mod.default || typeof mod.default.run !== 'function') throw new Error(`${f}: default export is not a BenchSuite`);
    suites.push(mod.default);
  }
  return suites.sort((a, b) => a.order - b.order).filter((s) => !only || only.includes(s.id));
}

function ensureBuilt(): void {
  if (existsSync(join(repoRoot, 'apps', 'web', 'dist', 'index.html'))) return;
  log('apps/web/dist is missing: building the web app');
  const r = spawnSync(process.execPath, [join(repoRoot, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--config', 'apps/web/vite.config.ts'], { cwd: repoRoot, stdio: 'inherit' });
  if (r.status !== 0) throw new Error('web app build failed');
}

function gitCommit(): string | null {
  try { return execFileSync('git', ['rev-parse', 'HEAD'], { cwd: repoRoot, encoding: 'utf8' }).trim(); } catch { return null; }
}

async function main(): Promise<number> {
  ensureBuilt();
  const missing = peersInstalled();
  if (config.peers && missing.length) throw new Error(`peer bundles missing (${missing.join(', ')}): run pnpm install`);
  const suites = await loadSuites();
  const sharedData = join(repoRoot, '..', 'shared', 'data');
  const dataRoots = [join(repoRoot, 'fixtures', 'structures'), join(repoRoot, 'fixtures', 'generated')];
  const hasSharedData = existsSync(join(sharedData, 'structures'));
  if (hasSharedData) dataRoots.push(join(sharedData, 'structures'));
  else log(`${sharedData} is absent: only the shipped structure is measured`);
  mkdirSync(join(repoRoot, 'fixtures', 'generated'), { recursive: true });

  const browser = await launchBrowser();
  let environment: Environment;
  const sections: Section[] = [];
  try {
    const probe = await browser.newPage();
    const gl = await rendererInfo(probe);
    await probe.close();
    environment = {
      cpuModel: cpus()[0]?.model.trim() ?? 'unknown', cores: cpus().length, hardwareConcurrency: gl.hardwareConcurrency,
      memoryGiB: totalmem() / 2 ** 30, os: `${type()} ${release()}`, node: process.version,
      browser: `Chromium ${browser.version()}`, userAgent: gl.userAgent, webglRenderer: gl.webgl2, webgl1Renderer: gl.webgl1,
      chromiumPath, chromiumFlags: benchArgs, gitCommit: gitCommit(), loadAverage: loadStart,
    };
    log(`${environment.browser}, WebGL2: ${environment.webglRenderer}, ${environment.cores} cores, ${(freemem() / 2 ** 30).toFixed(1)} GiB free; ${config.mode} run at ${config.width}×${config.height}`);
    if (!environment.webglRenderer) failures.push('the browser offers no WebGL2 context');
    const ctx: BenchContext = { config, browser, repoRoot, dataRoots, hasSharedData, log, fail: (m) => { failures.push(m); console.log(`bench: BROKEN: ${m}`); } };
    for (const s of suites) {
      log(`suite ${s.id}`);
      try {
        sections.push(await s.run(ctx));
      } catch (e) {
        ctx.fail(`suite ${s.id}: ${(e as Error).stack ?? (e as Error).message}`);
      }
    }
  } finally {
    await browser.close();
  }
  const report: Report = { version: 1, date: new Date().toISOString(), mode: config.mode, durationS: (performance.now() - t0) / 1000, config, environment, sections, failures };
  mkdirSync(outDir, { recursive: true });
  writeFileSync(join(outDir, 'perf.json'), JSON.stringify(report, (_k, v: unknown) => (typeof v === 'number' && !Number.isFinite(v) ? null : v), 1) + '\n');
  writeFileSync(join(outDir, 'index.html'), renderHtml(report));
  const docs = join(repoRoot, 'docs', 'benchmarks.md');
  if (writeDocs) writeFileSync(docs, mergeDocs && existsSync(docs) ? mergeMarkdown(readFileSync(docs, 'utf8'), report) : markdown(report));
  console.log(`\n${summaryText(report)}\n`);
  log(`wrote ${join(outDir, 'perf.json')} and ${join(outDir, 'index.html')}${writeDocs ? ' and docs/benchmarks.md' : ''}`);
  return failures.length ? 1 : 0;
}

main().then((code) => process.exit(code), (e: unknown) => { console.error(`bench: ${(e as Error).stack ?? String(e)}`); process.exit(1); });
