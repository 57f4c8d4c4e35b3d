/**
 * Playback numbers of the trajectory player: frames delivered (drawn) over the last second,
 * bytes and latency per frame over the recent frames, counts since the trajectory was opened.
 */

export interface TrajectoryStats {
  /** Frame on screen (-1 before the first one). */
  frame: number;
  frames: number;
  playing: boolean;
  /** Trajectory frames drawn over the last second. */
  deliveredFps: number;
  /** Mean size of the recent frame messages (bytes). */
  bytesPerFrame: number;
  /** Mean time from a frame's request to its draw call over the recent frames (ms): network, server, decode, transfer, upload. */
  msPerFrame: number;
  /** Mean worker decode time of the recent frames (ms). */
  decodeMs: number;
  framesReceived: number;
  /** Frames passed over to keep real-time pace (never counts seeks or steps). */
  framesSkipped: number;
  /** Codec chain of the last frame, e.g. "quantize-u16" or "quantize-u16 > delta > zigzag-varint". */
  chain: string;
  /** True when the last frame's positions were a view into the received message. */
  zeroCopy: boolean;
}

const RECENT = 30;

interface Sample {
  bytes: number;
  latencyMs: number;
  decodeMs: number;
}

export class PlaybackCounters {
  framesReceived = 0;
  framesSkipped = 0;
  chain = '';
  zeroCopy = false;
  private readonly drawnAt: number[] = [];
  private readonly recent: Sample[] = [];

  reset(): void {
    this.framesReceived = 0;
    this.framesSkipped = 0;
    this.chain = '';
    this.zeroCopy = false;
    this.drawnAt.length = 0;
    this.recent.length = 0;
  }

  received(chain: string[], view: boolean): void {
    this.framesReceived++;
    this.chain = chain.join(' > ');
    this.zeroCopy = view;
  }

  /** A frame's draw call was issued at `now`; it was requested at `requestedAt`. */
  drawn(now: number, requestedAt: number, bytes: number, decodeMs: number): void {
    this.drawnAt.push(now);
    this.prune(now);
    this.recent.push({ bytes, latencyMs: now - requestedAt, decodeMs });
    if (this.recent.length > RECENT) this.recent.shift();
  }

  deliveredFps(now = performance.now()): number {
    this.prune(now);
    const n = this.drawnAt.length;
    if (n < 2) return n;
    const span = now - this.drawnAt[0]!;
    // Less than a second of history: the rate over the span covered.
    return span < 1000 ? ((n - 1) * 1000) / Math.max(1, this.drawnAt[n - 1]! - this.drawnAt[0]!) : n;
  }

  mean(key: keyof Sample): number {
    if (this.recent.length === 0) return 0;
    let s = 0;
    for (const r of this.recent) s += r[key];
    return s / this.recent.length;
  }

  private prune(now: number): void {
    while (this.drawnAt.length && now - this.drawnAt[0]! > 1000) this.drawnAt.shift();
  }
}
