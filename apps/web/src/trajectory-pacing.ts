/**
 * Which frame to ask for next while playing, and when. Without real-time pace every frame is
 * shown in order (the rate is only an upper bound); with it, the frame due by the wall clock is
 * asked for, passing over frames the pipeline could not deliver in time.
 */

export interface PaceState {
  /** Frame on screen. */
  shown: number;
  frames: number;
  loop: boolean;
  /** Upper bound (fps); 0 = as fast as frames arrive. */
  fps: number;
  realtime: boolean;
  /** When the last request went out (performance.now). */
  lastRequestAt: number;
  /** Real-time clock: frame `anchorFrame` (unwrapped: may exceed `frames` when looping) was due at `anchorTime`. */
  anchorTime: number;
  anchorFrame: number;
  /** Unwrapped position of the frame on screen (counts loops). */
  shownSeq: number;
}

export interface NextFrame {
  /** Frame to request. */
  index: number;
  /** Unwrapped sequence number of that frame. */
  seq: number;
  /** When to send the request (performance.now); may be in the past. */
  at: number;
  /** Frames passed over for real-time pace. */
  skipped: number;
}

/** The next request, or null at the end of a non-looping trajectory. */
export function nextFrame(p: PaceState, now: number): NextFrame | null {
  if (p.frames <= 0) return null;
  const period = p.fps > 0 ? 1000 / p.fps : 0;
  let seq = p.shownSeq + 1;
  let at = p.lastRequestAt + period;
  let skipped = 0;
  if (p.realtime && period > 0) {
    const due = p.anchorFrame + Math.floor((now - p.anchorTime) / period);
    if (due > seq) {
      skipped = due - seq;
      seq = due;
      at = now;
    } else {
      at = p.anchorTime + (seq - p.anchorFrame) * period;
    }
  }
  const base = p.shownSeq - p.shown; // unwrapped sequence of frame 0 in the current loop
  let index = seq - base;
  if (index >= p.frames) {
    if (p.loop) {
      index %= p.frames;
    } else {
      if (p.shown >= p.frames - 1) return null;
      skipped -= index - (p.frames - 1);
      index = p.frames - 1;
      seq = base + index;
    }
  }
  return { index, seq, at, skipped: Math.max(0, skipped) };
}
