/** Result types of the trajectory suite and their reduction to table rows (see suites/trajectories.ts). */
import type { SocketRate } from './trajectory-socket-rate.ts';
import type { PlaybackResult, WireSpeedResult } from './trajectory-measure.ts';
import type { ProbeResult } from './trajectory-page-script.ts';

export const CONFIGS = {
  f1: { format: 1 as const, delta: false, snappy: false, label: 'format 1 (thesis layout)' },
  f2raw: { format: 2 as const, delta: false, snappy: false, label: 'format 2, raw u16' },
  f2delta: { format: 2 as const, delta: true, snappy: false, label: 'format 2, delta + zigzag-varint' },
  f2deltaSnappy: { format: 2 as const, delta: true, snappy: true, label: 'format 2, delta + zigzag-varint + Snappy' },
};
export type ConfigId = keyof typeof CONFIGS;
/** The delta chains; the one with fewer bytes on loopback is "best". */
export const DELTA_CONFIGS: ConfigId[] = ['f2delta', 'f2deltaSnappy'];

export interface ProbeSummary {
  frames: number;
  /** Mean binary message bytes per frame (key frames included, one every keyInterval). */
  bytesMean: number;
  bytesPerAtom: number;
  msMedian: number;
  msMin: number;
  msMax: number;
  /** Effective payload rate: bytes / request→receipt time, MB/s (10⁶ B). */
  mbps: number;
  /** Chains seen, most frequent first. */
  chains: string[];
  error: string | null;
}

/** Canvas of the second wire-speed measurement (CSS pixels). */
export const WIRE_SMALL_CANVAS = { width: 160, height: 120 } as const;

export interface SizeResult {
  key: string;
  atoms: number;
  frames: number;
  dcdBytes: number;
  trajectoryId: string;
  bytes: Partial<Record<ConfigId, ProbeSummary>>;
  best: ConfigId | null;
  transfer: Record<string, Partial<Record<'f1' | 'f2raw' | 'f2best', ProbeSummary>>>;
  playback: Partial<Record<'f1' | 'f2raw' | 'f2best', PlaybackResult | { error: string }>>;
  coverage: number | null;
  wireSpeed: WireSpeedResult | null;
  /** The same wire-speed playback on a small canvas (WIRE_SMALL_CANVAS): the rasterizer's share shrinks with the pixels. */
  wireSpeedSmall: WireSpeedResult | null;
  /** The default canvas again with the frames as socket requests (transport 'websocket'), for the transport comparison. */
  wireSpeedSocket: WireSpeedResult | null;
  /**
   * Diagnostic: the default canvas with draws held (`holdDraws(true)`): receive + decode + upload
   * in the browser without the rasterizer, whose multi-second SwiftShader draws hold the GPU
   * process (and every upload) for their whole length. Not the target's row.
   */
  wireSpeedHeld?: WireSpeedResult | null;
  /** Server + loopback socket alone (a Node WebSocket client, no browser), the page's window of requests. */
  wireSocket: SocketRate | { error: string } | null;
  /** HTTP fetch of the app bundle per network (the emulation check), first size only. */
  http: Record<string, { bytes: number; msMedian: number }> | null;
}

export interface RealResult { name: string; atoms: number; frames: number; fileBytes: number; format: string; bytes: Partial<Record<ConfigId, ProbeSummary>> }

export function median(xs: number[]): number {
  const v = xs.filter(Number.isFinite).sort((a, b) => a - b);
  if (!v.length) return NaN;
  const m = v.length >> 1;
  return v.length % 2 ? v[m]! : (v[m - 1]! + v[m]!) / 2;
}

export function summarizeProbe(r: ProbeResult, atoms: number): ProbeSummary {
  const n = r.bytes.length;
  const total = r.bytes.reduce((a, b) => a + b, 0);
  const ms = r.ms.reduce((a, b) => a + b, 0);
  const counts = new Map<string, number>();
  for (const c of r.chains) counts.set(c, (counts.get(c) ?? 0) + 1);
  return {
    frames: n,
    bytesMean: n ? total / n : NaN,
    bytesPerAtom: n ? total / n / atoms : NaN,
    msMedian: median(r.ms),
    msMin: n ? Math.min(...r.ms) : NaN,
    msMax: n ? Math.max(...r.ms) : NaN,
    mbps: ms > 0 ? total / 1000 / ms : NaN,
    chains: [...counts.entries()].sort((a, b) => b[1] - a[1]).map(([c]) => c),
    error: r.error,
  };
}

/**
 * Repeated every-frame windows as one result: the run with the median fps (its figures), plus
 * every run's fps and request → draw ms and the longest task of all, so the table can show
 * median (min–max).
 */
export function mergePlaybackRuns(runs: PlaybackResult[]): PlaybackResult {
  if (runs.length === 0) throw new RangeError('mergePlaybackRuns: no runs');
  const order = [...runs].sort((a, b) => (Number.isFinite(a.fps) ? a.fps : -1) - (Number.isFinite(b.fps) ? b.fps : -1));
  const mid = order[(order.length - 1) >> 1]!;
  return {
    ...mid,
    longestTaskMs: Math.max(...runs.map((r) => r.longestTaskMs).filter(Number.isFinite), mid.longestTaskMs),
    framesSkipped: runs.reduce((a, r) => a + r.framesSkipped, 0),
    runs: runs.map((r) => ({ fps: r.fps, msPerFrame: r.msPerFrame, frames: r.frames })),
  };
}

export function isPlayback(p: PlaybackResult | { error: string } | undefined): p is PlaybackResult {
  return !!p && 'fps' in p;
}

export function isWireMeasured(w: WireSpeedResult | null): w is Exclude<WireSpeedResult, { skipped: string }> {
  return !!w && !('skipped' in w);
}
