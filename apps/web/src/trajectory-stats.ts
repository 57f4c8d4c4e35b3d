/**
 * Playback numbers of the trajectory player: frames delivered (uploaded to the GPU) and drawn
 * over the last second, bytes and latency per frame over the recent frames, counts since the
 * trajectory was opened (received and decoded as the worker counts them).
 */
import type { WorkerTotals } from './trajectory-protocol.ts';

/** every-frame: frame k+1 is asked for once frame k's draw call is issued; wire-speed: a window of requests in flight, the newest uploaded frame is drawn. */
export type PlaybackMode = 'every-frame' | 'wire-speed';

export const PLAYBACK_MODES: readonly PlaybackMode[] = ['every-frame', 'wire-speed'];

export function isPlaybackMode(v: unknown): v is PlaybackMode {
  return typeof v === 'string' && (PLAYBACK_MODES as readonly string[]).includes(v);
}

export interface TrajectoryStats {
  /** Frame on screen (-1 before the first one). */
  frame: number;
  frames: number;
  playing: boolean;
  mode: PlaybackMode;
  /** Frame requests in flight at most (every-frame: 1). */
  window: number;
  /** How frames travel: every-frame: 'websocket'; wire-speed: the stream transport ('http' or 'websocket'). */
  transport: 'http' | 'websocket';
  /** Trajectory frames received, decoded and uploaded to the GPU over the last second (every-frame: each is drawn too). */
  deliveredFps: number;
  /** Trajectory frames that reached the screen over the last second. */
  drawnFps: number;
  /** Mean size of the recent frame messages (bytes). */
  bytesPerFrame: number;
  /** Mean time from a frame's request to its draw call over the recent frames (ms): network, server, decode, transfer, upload. */
  msPerFrame: number;
  /** Mean worker decode time of the recent frames (ms). */
  decodeMs: number;
  /** Frame messages the worker received from the socket since the trajectory was opened. */
  framesReceived: number;
  /** Frames the worker decoded. */
  framesDecoded: number;
  /** Frames uploaded to the GPU. */
  framesUploaded: number;
  /** Frames drawn at least once (wire-speed: frames overtaken by a newer one before a draw are not). */
  framesDrawn: number;
  /** Bytes of binary messages received (atom table included). */
  bytesReceived: number;
  /** Longest main-thread task while playing since the last play() (ms; longtask entries or own timing). */
  longestTaskMs: number;
  /** Longest frame handler of the player itself (upload included) since the last play() (ms): its share of longestTaskMs. */
  longestFrameWorkMs: number;
  /** Frames passed over to keep real-time pace (never counts seeks or steps). */
  framesSkipped: number;
  /** Codec chain of the last frame, e.g. "quantize-u16" or "quantize-u16 > delta > zigzag-varint". */
  chain: string;
  /** True when the last frame's positions were a view into the received message. */
  zeroCopy: boolean;
  /** holdDraws(true) in effect: wire-speed frames arrive and go up, none is drawn. */
  drawsHeld: boolean;
}

const RECENT = 30;

interface Sample {
  bytes: number;
  latencyMs: number;
  decodeMs: number;
}

/** Event times over the last second, and the rate they make. */
export class RateWindow {
  private readonly at: number[] = [];

  clear(): void {
    this.at.length = 0;
  }

  push(now: number): void {
    this.at.push(now);
    this.prune(now);
  }

  rate(now: number): number {
    this.prune(now);
    const n = this.at.length;
    if (n < 2) return n;
    const span = now - this.at[0]!;
    // Less than a second of history: the rate over the span covered.
    return span < 1000 ? ((n - 1) * 1000) / Math.max(1, this.at[n - 1]! - this.at[0]!) : n;
  }

  private prune(now: number): void {
    while (this.at.length && now - this.at[0]! > 1000) this.at.shift();
  }
}

export class PlaybackCounters {
  /** Frames that reached the player. */
  framesArrived = 0;
  framesSkipped = 0;
  framesUploaded = 0;
  framesDrawn = 0;
  worker: WorkerTotals = { framesReceived: 0, framesDecoded: 0, bytesReceived: 0 };
  chain = '';
  zeroCopy = false;
  private readonly uploadedAt = new RateWindow();
  private readonly drawnAt = new RateWindow();
  private readonly recent: Sample[] = [];

  reset(): void {
    this.framesArrived = 0;
    this.framesSkipped = 0;
    this.framesUploaded = 0;
    this.framesDrawn = 0;
    this.worker = { framesReceived: 0, framesDecoded: 0, bytesReceived: 0 };
    this.chain = '';
    this.zeroCopy = false;
    this.uploadedAt.clear();
    this.drawnAt.clear();
    this.recent.length = 0;
  }

  received(chain: string[], view: boolean, totals?: WorkerTotals): void {
    this.framesArrived++;
    this.chain = chain.join(' > ');
    this.zeroCopy = view;
    if (totals) this.worker = { ...totals };
  }

  /** A frame went to the GPU at `now`, `latencyMs` after its request. */
  uploaded(now: number, latencyMs: number, bytes: number, decodeMs: number): void {
    this.framesUploaded++;
    this.uploadedAt.push(now);
    this.recent.push({ bytes, latencyMs, decodeMs });
    if (this.recent.length > RECENT) this.recent.shift();
  }

  /** A draw call showed a frame not drawn before. */
  drawnOnce(now: number): void {
    this.framesDrawn++;
    this.drawnAt.push(now);
  }

  /** Every-frame playback: a frame's draw call was issued at `now`; it was requested at `requestedAt`. */
  drawn(now: number, requestedAt: number, bytes: number, decodeMs: number): void {
    this.uploaded(now, now - requestedAt, bytes, decodeMs);
    this.drawnOnce(now);
  }

  deliveredFps(now = performance.now()): number {
    return this.uploadedAt.rate(now);
  }

  drawnFps(now = performance.now()): number {
    return this.drawnAt.rate(now);
  }

  mean(key: keyof Sample): number {
    if (this.recent.length === 0) return 0;
    let s = 0;
    for (const r of this.recent) s += r[key];
    return s / this.recent.length;
  }
}
