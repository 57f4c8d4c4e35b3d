/**
 * Trajectories: the thesis's Tables 5.2–5.4 over a size ladder (100 … 1.36 M atoms) of synthetic
 * trajectories (fixtures/generate-trajectory.ts, cached in a temp dir), served by the real server
 * (`vizstream serve --data DIR`, one fresh process per size, the size's directory as its only
 * data root) and measured in Chromium:
 *
 * * bytes per frame, format 1 (thesis layout) and format 2 (raw u16, delta + zigzag-varint, the
 *   same + Snappy), from a raw /ws/trajectory client in the page (no player, no decode);
 * * transfer ms per frame (request → binary message in) on loopback and under CDP
 *   `Network.emulateNetworkConditions` (gigabit LAN; Wi-Fi 72 Mbit/s, 20 ms RTT), which Chromium
 *   applies to the page's WebSockets too;
 * * playback fps in every-frame mode through `window.vizstream` (the player asks for frame k+1
 *   once frame k's draw call is issued), and a blank-canvas check;
 * * wire speed on the ~1 M-atom case through the `mode=wire-speed` contract, when the page has it;
 * * format 2 bytes/atom/frame of the real MD files (adk DCD, md XTC) beside XTC's own.
 */
import { existsSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { startServer, type Running } from '../../../../e2e/server-process.ts';
import { guardedContext, within } from '../browser.ts';
import type { BenchContext, BenchSuite, Section } from '../suite.ts';
import { ensureLadderSize, ladderSizes, ladderSource, trajectoryCache, WIRE_SPEED_KEY, type LadderSize } from '../trajectory-ladder.ts';
import { coveredShare, everyFrame, type PlaybackResult, hasWireSpeed, httpCheck, NETWORKS, openTrajectoryPage, probe, setNetwork, wireSpeed, wsUrl, type TrajectoryPage, type WireSpeedResult } from '../trajectory-measure.ts';
import { buildSection } from '../trajectory-report.ts';
import { offscreenCheck, type OffscreenRun } from '../offscreen-check.ts';
import { medianBy } from '../stats.ts';
import { socketRate, type SocketRate } from '../trajectory-socket-rate.ts';
import { CONFIGS, DELTA_CONFIGS, isPlayback, median, mergePlaybackRuns, summarizeProbe, type ConfigId, type ProbeSummary, type RealResult, type SizeResult, WIRE_SMALL_CANVAS } from '../trajectory-results.ts';

interface Listed { id: string; topology: string; trajectory: string; atoms: number; frames: number; format: string }

async function listing(base: string): Promise<Listed[]> {
  const res = await fetch(`${base}/api/trajectories`);
  if (res.status !== 200) throw new Error(`GET /api/trajectories: HTTP ${res.status}`);
  return (await res.json()) as Listed[];
}

function budgets(ctx: BenchContext) {
  const quick = ctx.config.mode === 'quick';
  return {
    loopFrames: quick ? 20 : 40, loopCapMs: quick ? 5_000 : 20_000,
    netFrames: quick ? 6 : 10, netMinFrames: 3, netCapMs: quick ? 3_000 : 20_000,
    play: { warmMs: 500, minMs: quick ? 2_000 : 5_000, minFrames: 5, capMs: quick ? 6_000 : 30_000 },
    wire: { warmMs: quick ? 1_000 : 3_000, minMs: quick ? 3_000 : 10_000, capMs: quick ? 10_000 : 30_000 },
    openCapMs: quick ? 60_000 : 120_000,
  };
}

async function probeConfig(ctx: BenchContext, p: TrajectoryPage, base: string, id: string, atoms: number, c: ConfigId, frames: number, minFrames: number, capMs: number, tag: string): Promise<ProbeSummary> {
  const cfg = CONFIGS[c];
  // Silence bound: a format 1 frame (13 B/atom) at 100 kB/s, at least 90 s (emulated links can be that slow).
  const r = await probe(p, { url: wsUrl(base), trajectory: id, format: cfg.format, delta: cfg.delta, snappy: cfg.snappy, keyInterval: 10, frames, minFrames, capMs, idleMs: Math.max(90_000, (atoms * 13) / 100) });
  const s = summarizeProbe(r, atoms);
  if (r.error) ctx.fail(`${tag} ${c}: ${r.error}`);
  else if (s.frames === 0 || !Number.isFinite(s.bytesMean) || !Number.isFinite(s.msMedian)) ctx.fail(`${tag} ${c}: no frames received`);
  if (r.opened && r.opened.atoms !== atoms) ctx.fail(`${tag} ${c}: the server opened ${r.opened.atoms} atoms, expected ${atoms}`);
  return s;
}

async function measureSize(ctx: BenchContext, size: LadderSize, source: { file: string; assembly: string }, wireKey: string, withHttpCheck: boolean): Promise<SizeResult | null> {
  const b = budgets(ctx);
  const gen = ensureLadderSize(size, source, ctx.log);
  const tag = `trajectory ${size.key}`;
  let server: Running | null = null;
  const pages = await guardedContext(ctx.browser, ctx.config.width, ctx.config.height);
  try {
    server = await startServer([gen.dir]);
    const base = server.url;
    const entry = (await listing(base)).find((e) => e.trajectory.endsWith(`synthetic-${size.atoms}.dcd`));
    if (!entry) throw new Error(`${tag}: the server does not list synthetic-${size.atoms}.dcd`);
    if (entry.atoms !== size.atoms || entry.frames !== size.frames) ctx.fail(`${tag}: listed ${entry.atoms} atoms × ${entry.frames} frames, expected ${size.atoms} × ${size.frames}`);
    const res: SizeResult = { key: size.key, atoms: size.atoms, frames: size.frames, dcdBytes: gen.dcdBytes, trajectoryId: entry.id, bytes: {}, best: null, transfer: {}, playback: {}, coverage: null, wireSpeed: null, wireSpeedSmall: null, wireSpeedSocket: null, wireSocket: null, http: null };
    const openCapMs = b.openCapMs + Math.round(size.atoms / 1e6 * 180_000);
    const p = await openTrajectoryPage(pages.context, base, { trajectory: entry.id, tformat: '2' }, ctx.config.width, ctx.config.height, openCapMs);
    try {
      const loopFrames = Math.min(size.frames, b.loopFrames);
      for (const c of Object.keys(CONFIGS) as ConfigId[]) {
        res.bytes[c] = await probeConfig(ctx, p, base, entry.id, size.atoms, c, loopFrames, Math.min(10, loopFrames), b.loopCapMs, tag);
      }
      res.best = DELTA_CONFIGS.reduce((x, y) => ((res.bytes[y]?.bytesMean ?? Infinity) < (res.bytes[x]?.bytesMean ?? Infinity) ? y : x));
      res.transfer.loopback = { f1: res.bytes.f1!, f2raw: res.bytes.f2raw!, f2best: res.bytes[res.best]! };
      for (const net of NETWORKS) {
        await setNetwork(p, net);
        try {
          if (withHttpCheck) {
            const h = await httpCheck(p, 3);
            (res.http ??= {})[net.id] = { bytes: h.bytes, msMedian: median(h.ms) };
          }
          if (net.id === 'loopback') continue;
          const t: SizeResult['transfer'][string] = {};
          for (const [k, c] of [['f1', 'f1'], ['f2raw', 'f2raw'], ['f2best', res.best]] as const) {
            t[k] = await probeConfig(ctx, p, base, entry.id, size.atoms, c, b.netFrames, size.atoms >= 500_000 ? 2 : b.netMinFrames, b.netCapMs, `${tag} ${net.id}`);
          }
          res.transfer[net.id] = t;
        } finally {
          await setNetwork(p, NETWORKS[0]!);
        }
      }
      ctx.log(`${tag}: B/frame f1 ${res.bytes.f1!.bytesMean.toFixed(0)}, f2 raw ${res.bytes.f2raw!.bytesMean.toFixed(0)}, ${res.best} ${res.bytes[res.best]!.bytesMean.toFixed(0)}; wifi f2best ${res.transfer.wifi?.f2best?.msMedian.toFixed(1)} ms/frame`);
      // Repeated windows (config.reps; repsLarge from 500 k atoms, where one open takes long): the table gives median (min–max).
      const reps = size.atoms >= 500_000 ? ctx.config.repsLarge : ctx.config.reps;
      for (const [k, c] of [['f1', 'f1'], ['f2raw', 'f2raw'], ['f2best', res.best]] as const) {
        const cfg = CONFIGS[c];
        try {
          const runs: PlaybackResult[] = [];
          for (let rep = 0; rep < reps; rep++) {
            const r = await everyFrame(p, { trajectory: entry.id, format: cfg.format, delta: cfg.delta, snappy: cfg.snappy, ...b.play, openCapMs });
            if (!Number.isFinite(r.fps) || r.frames === 0) ctx.fail(`${tag} playback ${c}: no frames drawn`);
            if (r.framesSkipped !== 0) ctx.fail(`${tag} playback ${c}: ${r.framesSkipped} frames skipped in every-frame mode`);
            runs.push(r);
            ctx.log(`${tag} playback ${c} (${rep + 1}/${reps}): ${r.fps.toFixed(1)} fps over ${r.frames} frames (${r.msPerFrame.toFixed(1)} ms request→draw, longest task ${r.longestTaskMs.toFixed(0)} ms; open ${(r.openMs / 1000).toFixed(1)} s)`);
          }
          res.playback[k] = mergePlaybackRuns(runs);
        } catch (e) {
          res.playback[k] = { error: (e as Error).message };
          ctx.fail(`${tag} playback ${c}: ${(e as Error).message}`);
        }
      }
      res.coverage = await coveredShare(p, ctx.config.width, ctx.config.height);
      if (res.coverage < 0.002) ctx.fail(`${tag}: blank canvas after playback (${(res.coverage * 100).toFixed(2)} % covered)`);
      const last = await within(30_000, `${tag}: lastError()`, p.page.evaluate(() => window.vizstream.lastError()));
      if (last !== null) ctx.fail(`${tag}: page error: ${last}`);
      if (p.errors.length) ctx.fail(`${tag}: uncaught page errors: ${p.errors.join('; ')}`);
    } finally {
      await p.page.close();
    }
    if (size.key === wireKey) {
      res.wireSpeed = await measureWireSpeed(ctx, pages.context, base, entry, tag, openCapMs, ctx.config.width, ctx.config.height);
      res.wireSpeedSocket = await measureWireSpeed(ctx, pages.context, base, entry, tag, openCapMs, ctx.config.width, ctx.config.height, 'websocket');
      res.wireSpeedSmall = await measureWireSpeed(ctx, pages.context, base, entry, tag, openCapMs, WIRE_SMALL_CANVAS.width, WIRE_SMALL_CANVAS.height);
      res.wireSpeedHeld = await measureWireSpeed(ctx, pages.context, base, entry, tag, openCapMs, ctx.config.width, ctx.config.height, undefined, true);
      const w = res.wireSpeed;
      const window = w && 'window' in w && w.window !== null ? w.window : 3;
      try {
        const runs: SocketRate[] = [];
        for (let rep = 0; rep < ctx.config.repsLarge; rep++) {
          const r = await socketRate(base, { trajectory: entry.id, window, openCapMs, ...b.wire });
          ctx.log(`${tag} server + socket alone (Node client, window ${window}${ctx.config.repsLarge > 1 ? `, run ${rep + 1} of ${ctx.config.repsLarge}` : ''}): ${r.fps.toFixed(1)} frames/s, ${r.mbs.toFixed(0)} MB/s`);
          runs.push(r);
        }
        res.wireSocket = { ...medianBy(runs, (r) => r.fps), samples: runs.map((r) => r.fps) };
      } catch (e) {
        res.wireSocket = { error: (e as Error).message };
        ctx.fail(`${tag} server + socket rate: ${(e as Error).message}`);
      }
    }
    return res;
  } finally {
    await pages.context.close();
    await server?.stop();
  }
}

async function measureWireSpeed(ctx: BenchContext, context: Parameters<typeof openTrajectoryPage>[0], base: string, entry: Listed, tag: string, openCapMs: number, width: number, height: number, transport?: 'websocket', holdDraws = false): Promise<SizeResult['wireSpeed']> {
  const b = budgets(ctx);
  tag = `${tag} ${width}×${height}${transport ? ` (${transport} transport)` : ''}${holdDraws ? ' (draws held)' : ''}`;
  const p = await openTrajectoryPage(context, base, { trajectory: entry.id, top: entry.topology, mode: 'wire-speed', tformat: '2' }, width, height, openCapMs);
  try {
    if (!(await hasWireSpeed(p))) {
      const why = 'the page has no window.vizstream.setMode()/trajectory() (the mode=wire-speed contract is on another branch): not measured';
      ctx.log(`${tag} wire speed: skipped, ${why}`);
      return { skipped: why };
    }
    // Repeated windows on the same page (repsLarge: this is the ~1 M-atom system); the row is the median window.
    const windows: Exclude<WireSpeedResult, { skipped: string }>[] = [];
    for (let rep = 0; rep < ctx.config.repsLarge; rep++) {
      const r = await wireSpeed(p, { ...b.wire, ...(transport ? { transport } : {}), holdDraws });
      if ('skipped' in r) return r;
      if (!Number.isFinite(r.receivedFps) || r.received === 0 || r.decoded === 0) ctx.fail(`${tag} wire speed: no frames received/decoded`);
      if (holdDraws && r.drawn !== 0) ctx.fail(`${tag} wire speed: ${r.drawn} frames drawn while draws were held`);
      ctx.log(`${tag} wire speed (${r.transport ?? '?'}${ctx.config.repsLarge > 1 ? `, window ${rep + 1} of ${ctx.config.repsLarge}` : ''}): ${r.receivedFps.toFixed(1)} received, ${r.decodedFps.toFixed(1)} decoded, ${r.drawnFps.toFixed(1)} drawn frames/s; longest task ${r.longestTaskMs.toFixed(0)} ms`);
      windows.push(r);
    }
    return { ...medianBy(windows, (w) => w.receivedFps), samples: windows.map((w) => w.receivedFps), longestTaskMs: Math.max(...windows.map((w) => w.longestTaskMs)) };
  } finally {
    await p.page.close();
  }
}

/** Format 2 over the real MD files (every frame, loopback). */
async function measureReal(ctx: BenchContext): Promise<RealResult[] | string> {
  const dir = join(ctx.repoRoot, '..', 'shared', 'data', 'trajectories');
  if (!existsSync(join(dir, 'adk_dims.dcd')) && !existsSync(join(dir, 'md.xtc'))) return `${dir} is absent: adk/md not measured`;
  const server = await startServer([dir]);
  const pages = await guardedContext(ctx.browser, ctx.config.width, ctx.config.height);
  try {
    const list = await listing(server.url);
    const out: RealResult[] = [];
    const first = list.find((e) => /adk_dims\.dcd$|md\.xtc$/.test(e.trajectory));
    if (!first) return 'neither adk_dims.dcd nor md.xtc is listed by the server';
    const p = await openTrajectoryPage(pages.context, server.url, { trajectory: first.id, tformat: '2' }, ctx.config.width, ctx.config.height, 60_000);
    try {
      for (const name of ['adk_dims.dcd', 'md.xtc']) {
        const e = list.find((x) => x.trajectory.endsWith(name));
        if (!e) continue;
        const r: RealResult = { name, atoms: e.atoms, frames: e.frames, fileBytes: statSync(join(dir, name)).size, format: e.format, bytes: {} };
        for (const c of ['f2raw', 'f2delta', 'f2deltaSnappy'] as ConfigId[]) r.bytes[c] = await probeConfig(ctx, p, server.url, e.id, e.atoms, c, e.frames, e.frames, 30_000, name);
        out.push(r);
      }
    } finally {
      await p.page.close();
    }
    return out;
  } finally {
    await pages.context.close();
    await server.stop();
  }
}

const suite: BenchSuite = {
  id: 'trajectories',
  title: 'Trajectories',
  order: 50,
  async run(ctx): Promise<Section> {
    const quick = ctx.config.mode === 'quick';
    const sizes = ladderSizes(quick);
    // The wire-speed target is for the ~1 M-atom case; a run without it measures its largest size.
    const wireKey = sizes.some((s) => s.key === WIRE_SPEED_KEY) ? WIRE_SPEED_KEY : sizes[sizes.length - 1]!.key;
    const source = ladderSource(ctx.repoRoot);
    ctx.log(`trajectories: ${sizes.map((s) => s.key).join(', ')} atoms from ${source.label}; cache ${trajectoryCache}`);
    const results: SizeResult[] = [];
    for (const s of sizes) {
      try {
        const r = await measureSize(ctx, s, source, wireKey, results.length === 0);
        if (r) results.push(r);
      } catch (e) {
        ctx.fail(`trajectory ${s.key}: ${(e as Error).stack ?? (e as Error).message}`);
      }
    }
    let real: RealResult[] | string;
    try {
      real = await measureReal(ctx);
    } catch (e) {
      real = `adk/md probe failed: ${(e as Error).message}`;
      ctx.fail(real);
    }
    for (const r of results) for (const k of ['f1', 'f2raw', 'f2best'] as const) if (!isPlayback(r.playback[k])) ctx.log(`trajectory ${r.key}: no ${k} playback figure`);
    const offAtoms = sizes.find((s) => s.key === wireKey)!.atoms;
    let offscreen: OffscreenRun[] | string;
    try {
      offscreen = await offscreenCheck(ctx.browser, { atoms: offAtoms, width: ctx.config.width, height: ctx.config.height, ms: quick ? 3000 : 6000, reps: quick ? 1 : ctx.config.reps });
      for (const r of offscreen) {
        if (!(r.frames > 0)) ctx.fail(`offscreen check (${r.where}): no frames`);
        ctx.log(`offscreen check ${offAtoms} points, ${r.where}: ${r.fps.toFixed(2)} frames/s, longest main-thread task ${r.longestTaskMs.toFixed(0)} ms`);
      }
    } catch (e) {
      offscreen = `failed: ${(e as Error).message}`;
      ctx.fail(`offscreen check ${offscreen}`);
    }
    return buildSection({ ctx, quick, source: source.label, results, real, wireKey, offscreen: { atoms: offAtoms, runs: offscreen } });
  },
};

export default suite;
