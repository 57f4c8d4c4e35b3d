/**
 * Wire-speed playback's flow control (pure; the trajectory worker drives it): a bounded window of
 * frame requests in flight. A request counts as in flight from when it is sent until the main
 * thread has uploaded its frame to the GPU (or the server answered it with an error), so the
 * network, the server and the decoder always have the next frames to work on while the
 * rasterizer draws, and nothing piles up anywhere: at most `window` frames exist between the
 * server's socket and the GPU buffer. An fps upper bound spaces the requests out.
 */

/** Requests in flight at most, the default and the bounds accepted. */
export const DEFAULT_WINDOW = 3;
export const MAX_WINDOW = 8;

export interface WindowConfig {
  frames: number;
  loop: boolean;
  /** Requests in flight at most (1..MAX_WINDOW). */
  window: number;
  /** Upper bound on requests per second; 0 = none. */
  fps: number;
}

export interface WindowTake {
  /** Frame indices to request now, in order. */
  indices: number[];
  /** When the next request becomes due by the rate (performance.now), or null when none waits on the clock. */
  wakeAt: number | null;
}

/** Checks a window configuration; a clear message for each bad value. */
export function checkWindowConfig(c: WindowConfig): string | null {
  if (!Number.isInteger(c.frames) || c.frames <= 0) return `the trajectory needs at least one frame, got ${String(c.frames)}`;
  if (!Number.isInteger(c.window) || c.window < 1 || c.window > MAX_WINDOW) return `window must be an integer in [1, ${MAX_WINDOW}], got ${String(c.window)}`;
  if (!(c.fps >= 0) || !Number.isFinite(c.fps)) return `fps must be a number >= 0 (0 = no bound), got ${String(c.fps)}`;
  return null;
}

export class RequestWindow {
  private next: number;
  private lastAt = -Infinity;
  private finished = false;

  constructor(
    readonly config: WindowConfig,
    from: number,
  ) {
    const bad = checkWindowConfig(config);
    if (bad) throw new Error(bad);
    if (!Number.isInteger(from) || from < 0) throw new Error(`start frame must be an integer >= 0, got ${String(from)}`);
    this.next = from % config.frames;
    if (!config.loop && from >= config.frames) this.finished = true;
  }

  /** True once the last frame of a non-looping trajectory was requested. */
  get done(): boolean {
    return this.finished;
  }

  /** Frame the next request asks for. */
  get nextIndex(): number {
    return this.next;
  }

  /** Requests to send at `now` with `inFlight` requests already out (they may predate this window). */
  take(now: number, inFlight: number): WindowTake {
    const indices: number[] = [];
    const period = this.config.fps > 0 ? 1000 / this.config.fps : 0;
    let out = inFlight;
    while (!this.finished && out < this.config.window) {
      if (period > 0 && now < this.lastAt + period) return { indices, wakeAt: this.lastAt + period };
      indices.push(this.next);
      out++;
      // Keep the spacing when a request goes out late, but never catch up in a burst.
      this.lastAt = period > 0 && now - (this.lastAt + period) < period ? this.lastAt + period : now;
      this.next++;
      if (this.next >= this.config.frames) {
        if (this.config.loop) this.next = 0;
        else this.finished = true;
      }
    }
    return { indices, wakeAt: null };
  }
}
