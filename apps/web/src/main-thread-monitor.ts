/**
 * The main thread's longest task since the last reset: `longtask` entries of a PerformanceObserver
 * where the browser has them (tasks over 50 ms, with their real duration), else the longest gap
 * between animation frames while measuring (an upper bound: a gap also holds idle time). Work the
 * page times itself (`note`) counts too, so tasks under 50 ms are seen as well.
 */

export class MainThreadMonitor {
  private longest = 0;
  private ownLongest = 0;
  private observer: PerformanceObserver | null = null;
  private raf = 0;
  private lastRaf = 0;
  private measuring = false;
  private startedAt = Infinity;
  readonly source: 'longtask' | 'raf-gap';

  constructor() {
    const supported = typeof PerformanceObserver !== 'undefined' && (PerformanceObserver.supportedEntryTypes ?? []).includes('longtask');
    this.source = supported ? 'longtask' : 'raf-gap';
    if (supported) {
      this.observer = new PerformanceObserver((list) => {
        if (!this.measuring) return;
        // Entries arrive after their task: one that started before `start` is not this measurement's.
        for (const e of list.getEntries()) if (e.startTime >= this.startedAt) this.longest = Math.max(this.longest, e.duration);
      });
      this.observer.observe({ type: 'longtask', buffered: false });
    }
  }

  /** Longest piece of work the page timed itself (`note`) since `start` (ms): the page's own share. */
  get longestOwnMs(): number {
    return this.ownLongest;
  }

  /** Longest task seen since `start` (ms). */
  get longestTaskMs(): number {
    return this.longest;
  }

  /** Starts a measurement (playing started): forgets what was seen before. */
  start(): void {
    this.longest = 0;
    this.ownLongest = 0;
    this.measuring = true;
    this.startedAt = performance.now();
    if (this.source === 'raf-gap' && this.raf === 0) {
      this.lastRaf = performance.now();
      const tick = (t: number): void => {
        if (!this.measuring) {
          this.raf = 0;
          return;
        }
        this.longest = Math.max(this.longest, t - this.lastRaf);
        this.lastRaf = t;
        this.raf = requestAnimationFrame(tick);
      };
      this.raf = requestAnimationFrame(tick);
    }
  }

  /** Stops measuring (paused); the figure stays readable. */
  stop(): void {
    this.measuring = false;
    if (this.raf !== 0) cancelAnimationFrame(this.raf);
    this.raf = 0;
  }

  /** A piece of main-thread work the page timed itself (ms). */
  note(ms: number): void {
    if (!this.measuring) return;
    if (ms > this.longest) this.longest = ms;
    if (ms > this.ownLongest) this.ownLongest = ms;
  }

  dispose(): void {
    this.stop();
    this.observer?.disconnect();
    this.observer = null;
  }
}
