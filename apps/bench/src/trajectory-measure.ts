/**
 * Trajectory measurements in the page (apps/bench/src/suites/trajectories.ts): a raw-socket probe
 * (bytes and request→receipt time per frame, no player), every-frame playback through
 * `window.vizstream` (thesis mode: frame k+1 is requested once frame k's draw call is issued), the
 * wire-speed contract (feature-detected), and network emulation through CDP.
 */
import type { BrowserContext, CDPSession, Page } from '@playwright/test';
import type {} from '../../web/src/vizstream-global.ts';
import { coverage, viewImage, within } from './browser.ts';
import { pinCss } from './ours.ts';
import { TRAJECTORY_PAGE_SCRIPT, type ProbeOptions, type ProbeResult } from './trajectory-page-script.ts';

export interface Network { id: string; label: string; latencyMs: number; bytesPerSecond: number }

/** Loopback = no emulation. CDP's `latency` is added once per request/round trip (RTT). */
export const NETWORKS: Network[] = [
  { id: 'loopback', label: 'loopback', latencyMs: 0, bytesPerSecond: -1 },
  { id: 'lan', label: 'gigabit LAN (1 Gbit/s, 0.5 ms RTT)', latencyMs: 0.5, bytesPerSecond: 1e9 / 8 },
  { id: 'wifi', label: 'Wi-Fi (72 Mbit/s, 20 ms RTT)', latencyMs: 20, bytesPerSecond: 72e6 / 8 },
];

export interface TrajectoryPage { page: Page; errors: string[]; cdp: CDPSession }

/** Opens `/?PARAMS` with the bench helpers injected; resolves once a trajectory frame is on screen. */
export async function openTrajectoryPage(context: BrowserContext, base: string, params: Record<string, string>, width: number, height: number, capMs: number): Promise<TrajectoryPage> {
  // The document is not rewritten through page.route (as ours.ts does for structures): a fulfilled
  // document has no address space, and Chromium's local-network-access checks then block the
  // page's own WebSocket to 127.0.0.1. The pin style goes in from an init script instead.
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.addInitScript({ content: `${TRAJECTORY_PAGE_SCRIPT}
(function () {
  var css = ${JSON.stringify(pinCss(width, height))};
  // The app's module scripts run once the document is parsed: the style is in before they start.
  function add() {
    if (document.getElementById('bench-pin') || !document.documentElement) return;
    var s = document.createElement('style'); s.id = 'bench-pin'; s.textContent = css;
    (document.head || document.documentElement).appendChild(s);
  }
  add();
  document.addEventListener('readystatechange', add);
})();` });
  // Plain Phong shading, as the static suite draws (and the thesis measured): the page's SSAO default
  // costs ~4× per frame at 1280×720 here and is measured apart (suites/deferred.ts).
  await page.goto(`${base}/?${new URLSearchParams({ lighting: 'phong', ...params }).toString()}`);
  await within(capMs, `trajectory page ${params.trajectory}`, page.waitForFunction(
    () => typeof window.vizstream !== 'undefined' && (window.vizstream.trajectoryStats().frame >= 0 || window.vizstream.lastError() !== null),
    undefined, { timeout: capMs, polling: 100 },
  ));
  const err = await page.evaluate(() => window.vizstream.lastError());
  if (err !== null) throw new Error(`trajectory page ${params.trajectory}: ${err}`);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  return { page, errors, cdp };
}

/** Network emulation for everything the page sends and receives (its WebSockets included). */
export async function setNetwork(p: TrajectoryPage, n: Network): Promise<void> {
  await p.cdp.send('Network.emulateNetworkConditions', {
    offline: false,
    latency: n.latencyMs,
    downloadThroughput: n.bytesPerSecond,
    uploadThroughput: n.bytesPerSecond,
  });
}

export interface HttpCheck { url: string; bytes: number; ms: number[] }

/**
 * The emulation itself, over HTTP: fetches the app's own module script (`cache: 'no-store'`)
 * `reps` times and times each, so a table can show what the emulated link gives a plain fetch.
 */
export async function httpCheck(p: TrajectoryPage, reps: number): Promise<HttpCheck> {
  return within(120_000, 'HTTP emulation check', p.page.evaluate(async (n) => {
    const src = (document.querySelector('script[type="module"][src]') as HTMLScriptElement | null)?.src;
    if (!src) throw new Error('the page has no module script to fetch');
    const ms: number[] = [];
    let bytes = 0;
    for (let i = 0; i < n; i++) {
      const t = performance.now();
      const buf = await (await fetch(src, { cache: 'no-store' })).arrayBuffer();
      ms.push(performance.now() - t);
      bytes = buf.byteLength;
    }
    return { url: src, bytes, ms };
  }, reps));
}

export function wsUrl(base: string): string {
  return `${base.replace(/^http/, 'ws')}/ws/trajectory`;
}

export async function probe(p: TrajectoryPage, o: ProbeOptions): Promise<ProbeResult> {
  return within(o.capMs + (o.minFrames + 2) * o.idleMs, `probe of ${o.trajectory}`, p.page.evaluate((opts) => window.__vzTrajBench.probe(opts), o));
}

export interface PlaybackOptions {
  trajectory: string; format: 1 | 2; delta: boolean; snappy: boolean; warmMs: number; minMs: number; minFrames: number; capMs: number;
  /** Bound on openTrajectory (frame 0 drawn) in the page; the size's open budget. */
  openCapMs: number;
}

export interface PlaybackResult {
  fps: number;
  frames: number;
  ms: number;
  /** Mean request → draw call over the recent frames (the player's own figure). */
  msPerFrame: number;
  bytesPerFrame: number;
  decodeMs: number;
  chain: string;
  framesSkipped: number;
  distinctFrames: number;
  longestTaskMs: number;
  /** ms from openTrajectory to frame 0 drawn */
  openMs: number;
  /** Every repeated window (mergePlaybackRuns), when there were several. */
  runs?: { fps: number; msPerFrame: number; frames: number }[];
}

/**
 * Every-frame playback (no rate limit, no skipping), frames counted by the player's receive counter.
 * Bounded on both sides: the page gives up on the open after `openCapMs` and on warm-up and
 * measurement after `capMs` each (rejecting with what it waited for), and always pauses; when
 * the Node-side bound fires first, the page is paused from here before the error propagates, so
 * a late page-side loop never runs into the next measurement.
 */
export async function everyFrame(p: TrajectoryPage, o: PlaybackOptions): Promise<PlaybackResult> {
  const bound = o.openCapMs + 2 * o.capMs + o.warmMs + 30_000;
  try {
    return await within(bound, `playback of ${o.trajectory}`, p.page.evaluate(async (opts) => {
      const v = window.vizstream;
      const tOpen = performance.now();
      let timer = 0;
      try {
        await Promise.race([
          v.openTrajectory({ trajectory: opts.trajectory, format: opts.format, delta: opts.delta, snappy: opts.snappy }),
          new Promise((_, fail) => { timer = window.setTimeout(() => fail(new Error(`openTrajectory: frame 0 not drawn within ${Math.round(opts.openCapMs / 1000)} s`)), opts.openCapMs); }),
        ]);
      } finally {
        window.clearTimeout(timer);
      }
      const openMs = performance.now() - tOpen;
      v.setLoop(true);
      v.setPlaybackRate(0, false);
      v.play();
      try {
        // Warm-up: at least warmMs and two frames played, so the window holds playback, not the open.
        const w0 = v.trajectoryStats().framesReceived;
        const tw = performance.now();
        while ((performance.now() - tw < opts.warmMs || v.trajectoryStats().framesReceived - w0 < 2) && performance.now() - tw < opts.capMs) {
          await new Promise((r) => setTimeout(r, 25));
        }
        const s0 = v.trajectoryStats();
        const t0 = performance.now();
        const seen = new Set<number>();
        let s1 = s0;
        for (;;) {
          await new Promise((r) => setTimeout(r, 50));
          s1 = v.trajectoryStats();
          seen.add(s1.frame);
          const el = performance.now() - t0;
          if ((el >= opts.minMs && s1.framesReceived - s0.framesReceived >= opts.minFrames) || el >= opts.capMs) break;
        }
        const ms = performance.now() - t0;
        const frames = s1.framesReceived - s0.framesReceived;
        return {
          fps: (frames * 1000) / ms, frames, ms, msPerFrame: s1.msPerFrame, bytesPerFrame: s1.bytesPerFrame, decodeMs: s1.decodeMs,
          chain: s1.chain, framesSkipped: s1.framesSkipped - s0.framesSkipped, distinctFrames: seen.size, longestTaskMs: window.__vzTrajBench.longestSince(t0), openMs,
        };
      } finally {
        v.pause();
      }
    }, o));
  } catch (e) {
    await stopPlayback(p);
    throw e;
  }
}

/** Pauses the page's player (bounded; a page too busy to answer is left as it is). */
export async function stopPlayback(p: TrajectoryPage): Promise<void> {
  try {
    await within(30_000, 'pause after a bounded wait', p.page.evaluate(async () => {
      try {
        window.vizstream.pause();
        await window.vizstream.setMode('every-frame');
      } catch {
        /* no trajectory open */
      }
    }));
  } catch {
    /* reported by the caller's error */
  }
}

/** Share of the canvas covered by the molecule (after a synced frame). */
export async function coveredShare(p: TrajectoryPage, width: number, height: number): Promise<number> {
  // one synced frame: at ~1 M atoms on a CPU rasterizer that is seconds, never minutes
  await within(120_000, 'a synced frame before the coverage screenshot', p.page.evaluate(() => window.vizstream.frame()));
  return coverage((await viewImage(p.page, width, height)).image).share;
}

/** The other branch's contract: `/?trajectory=&top=&mode=`, `setMode`, `setRate`, `trajectory()`. */
interface WireSpeedApi {
  setMode(mode: 'every-frame' | 'wire-speed', opts?: { transport?: string }): unknown;
  setRate?(r: number): unknown;
  trajectory(): { frame: number; frames: number; framesReceived: number; framesDecoded: number; framesDrawn: number; bytesReceived: number; mode: string; longestTaskMs?: number; window?: number; transport?: string };
  /** Diagnostic: hold drawing while wire-speed playback goes on (absent on older pages). */
  holdDraws?(on: boolean): void;
  play(): void;
  pause(): void;
}

export type WireSpeedResult =
  | { skipped: string }
  | {
    ms: number; received: number; decoded: number; drawn: number; bytes: number; receivedFps: number; decodedFps: number; drawnFps: number;
    /** Longest main-thread task that started in the window (the bench's PerformanceObserver). */
    longestTaskMs: number;
    /** The page's own `trajectory().longestTaskMs`, when it reports one (its own window). */
    pageLongestTaskMs: number | null;
    mode: string;
    /** The player's window of frame requests in flight (trajectory().window), when it reports one. */
    window: number | null;
    /** How the frames travelled (trajectory().transport: http or websocket), when reported. */
    transport: string | null;
    /** Received frames/s of every window when several were measured (this result is their median window). */
    samples?: number[];
  };

/** Whether the page offers the wire-speed contract. */
export async function hasWireSpeed(p: TrajectoryPage): Promise<boolean> {
  return p.page.evaluate(() => {
    const v = window.vizstream as unknown as Partial<WireSpeedApi>;
    return typeof v.setMode === 'function' && typeof v.trajectory === 'function';
  });
}

/** Wire speed: frames received, decoded and uploaded as fast as they come, over ≥ minMs. */
export interface WireSpeedOptions {
  warmMs: number;
  minMs: number;
  capMs: number;
  transport?: string;
  /** Hold the page's draws for the window (diagnostic: the pipeline without the rasterizer). */
  holdDraws?: boolean;
}

export async function wireSpeed(p: TrajectoryPage, o: WireSpeedOptions): Promise<WireSpeedResult> {
  try {
    return await wireSpeedIn(p, o);
  } catch (e) {
    await stopPlayback(p);
    throw e;
  }
}

function wireSpeedIn(p: TrajectoryPage, o: WireSpeedOptions): Promise<WireSpeedResult> {
  return within(o.capMs + o.warmMs + 60_000, 'wire-speed playback', p.page.evaluate(async (opts) => {
    const v = window.vizstream as unknown as WireSpeedApi;
    await v.setMode('wire-speed', opts.transport !== undefined ? { transport: opts.transport } : undefined);
    v.setRate?.(0); // no fps bound: as fast as the socket delivers (the player's default bound is 30)
    if (opts.holdDraws) {
      if (typeof v.holdDraws !== 'function') throw new Error('the page has no window.vizstream.holdDraws()');
      v.holdDraws(true);
    }
    v.play();
    try {
      await new Promise((r) => setTimeout(r, opts.warmMs));
      const s0 = v.trajectory();
      const t0 = performance.now();
      let s1 = s0;
      for (;;) {
        await new Promise((r) => setTimeout(r, 100));
        s1 = v.trajectory();
        if (performance.now() - t0 >= opts.minMs) break;
      }
      const ms = performance.now() - t0;
      const received = s1.framesReceived - s0.framesReceived, decoded = s1.framesDecoded - s0.framesDecoded, drawn = s1.framesDrawn - s0.framesDrawn;
      return {
        ms, received, decoded, drawn, bytes: s1.bytesReceived - s0.bytesReceived,
        receivedFps: (received * 1000) / ms, decodedFps: (decoded * 1000) / ms, drawnFps: (drawn * 1000) / ms,
        longestTaskMs: window.__vzTrajBench.longestSince(t0), pageLongestTaskMs: typeof s1.longestTaskMs === 'number' ? s1.longestTaskMs : null, mode: s1.mode,
        window: typeof s1.window === 'number' ? s1.window : null,
        transport: typeof s1.transport === 'string' ? s1.transport : null,
      };
    } finally {
      v.pause();
      if (opts.holdDraws) v.holdDraws?.(false);
      await v.setMode('every-frame');
    }
  }, o));
}
