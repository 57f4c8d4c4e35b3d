/**
 * Render on demand: a frame is drawn only when something asked for one (camera change, new
 * scene, colours, resize) or while spinning. While spinning, each frame is followed by a
 * 1-pixel readPixels (`finish`) so a frame counts only once the GPU has finished it, which makes
 * the fps figure honest on a CPU rasterizer too.
 */

export interface FrameInfo {
  frameMs: number;
  atomsDrawn: number;
}

export interface FrameHooks {
  /** Advance animation by dt seconds (spin). */
  advance(dtSeconds: number, degreesPerSecond: number): void;
  /** Draw one frame (with `sync`, wait for the GPU: 1-pixel readPixels); null when there is nothing to draw. */
  draw(sync: boolean): FrameInfo | null;
  /** After each drawn frame. */
  drawn(info: FrameInfo): void;
  /**
   * Optional: false to put an unsynced, unspun frame off to a later animation frame (e.g. while
   * the GPU still runs the previous draw); frames someone waits for are drawn regardless.
   */
  ready?(): boolean;
}

export class RenderLoop {
  private raf = 0;
  private dirty = false;
  private spinDps = 0;
  private lastTime = 0;
  /** Completion times (performance.now) of recent frames, for fps over the last second. */
  private readonly stamps: number[] = [];
  frames = 0;
  lastFrameMs = 0;
  /** Waiters for the next finished frame. */
  private readonly waiters: Array<{ resolve: (info: FrameInfo) => void; reject: (e: Error) => void }> = [];

  constructor(private readonly hooks: FrameHooks, private readonly onError: (e: Error) => void) {}

  /** Ask for one frame. */
  request(): void {
    this.dirty = true;
    this.schedule();
  }

  /** A promise for the next drawn (and finished) frame; requests one. */
  nextFrame(): Promise<FrameInfo> {
    return new Promise((resolve, reject) => {
      this.waiters.push({ resolve, reject });
      this.request();
    });
  }

  get spinning(): number {
    return this.spinDps;
  }

  setSpin(dps: number): void {
    this.spinDps = Number.isFinite(dps) ? dps : 0;
    this.lastTime = 0;
    if (this.spinDps !== 0) this.schedule();
  }

  resetCounters(): void {
    this.frames = 0;
    this.stamps.length = 0;
  }

  /** Finished frames over the last second (fewer when fewer were drawn). */
  fps(now = performance.now()): number {
    this.prune(now);
    if (this.stamps.length < 2) return this.stamps.length;
    const span = now - this.stamps[0]!;
    // Less than a full second of history: rate over the span actually covered.
    if (span < 1000) return ((this.stamps.length - 1) * 1000) / Math.max(1, this.stamps[this.stamps.length - 1]! - this.stamps[0]!);
    return this.stamps.length;
  }

  private prune(now: number): void {
    while (this.stamps.length && now - this.stamps[0]! > 1000) this.stamps.shift();
  }

  private schedule(): void {
    if (this.raf === 0) this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  private tick(time: number): void {
    this.raf = 0;
    const spinning = this.spinDps !== 0;
    if (!spinning && !this.dirty) return;
    if (!spinning && this.waiters.length === 0 && this.hooks.ready && !this.hooks.ready()) {
      this.schedule();
      return;
    }
    this.dirty = false;
    try {
      if (spinning) {
        const dt = this.lastTime ? Math.min(0.25, (time - this.lastTime) / 1000) : 0;
        this.lastTime = time;
        if (dt > 0) this.hooks.advance(dt, this.spinDps);
      }
      // Sync when spinning (fps) or when someone waits for a finished frame.
      const info = this.hooks.draw(spinning || this.waiters.length > 0);
      if (info) {
        const t1 = performance.now();
        const measured: FrameInfo = { frameMs: info.frameMs, atomsDrawn: info.atomsDrawn };
        this.frames++;
        this.lastFrameMs = measured.frameMs;
        this.stamps.push(t1);
        this.prune(t1);
        this.hooks.drawn(measured);
        for (const w of this.waiters.splice(0)) w.resolve(measured);
      } else {
        for (const w of this.waiters.splice(0)) w.reject(new Error('nothing to draw: no molecule loaded'));
      }
    } catch (e) {
      const err = e instanceof Error ? e : new Error(String(e));
      for (const w of this.waiters.splice(0)) w.reject(err);
      this.spinDps = 0;
      this.onError(err);
      return;
    }
    if (this.spinDps !== 0 || this.dirty) this.schedule();
  }
}
