/**
 * Received brick messages waiting for the brick worker's CPU work (decode, convert, residency),
 * processed one at a time in arrival order with a task boundary after each one.
 *
 * Why: reading a response and processing its bricks used to be one chain, so while the worker
 * decoded, no response was read; on a throttled link (and with any real socket buffer) the link
 * then stood idle, and the load took transfer time + CPU time instead of the larger of the two
 * (Wi-Fi 12.4 s ≈ 5.8 s of bytes + 7.5 s of work for a 512³ volume). Now the readers only append
 * here — a request leaves the in-flight window once its bytes are in — and the yield between
 * bricks lets the readers run while bricks wait. `bytes` bounds what is buffered (the caller stops
 * starting requests above its limit). Pure: no fetch, no DOM, no worker globals.
 */

/** Received bytes the worker holds unprocessed at most before it starts no more requests. */
export const READY_BYTES_MAX = 16 * 2 ** 20;

export interface ReadyBrick<T> {
  item: T;
  bytes: number;
}

export class BrickReadyQueue<T> {
  private readonly items: ReadyBrick<T>[] = [];
  private bytes_ = 0;
  private running = false;
  private stopped = false;

  constructor(
    /** The CPU work for one brick; a rejection stops the queue and goes to `failed`. */
    private readonly process: (item: T) => Promise<void>,
    private readonly hooks: {
      /** After each processed brick (room for more requests). */
      processed(): void;
      /** Nothing left to process. */
      idle(): void;
      failed(e: unknown): void;
    },
    /** Resolves on a later task (the readers' data tasks run in between). */
    private readonly yieldTask: () => Promise<void> = nextTask,
  ) {}

  /** Bytes of the messages waiting. */
  get bytes(): number {
    return this.bytes_;
  }

  /** Messages waiting or being processed. */
  get busy(): boolean {
    return this.running || this.items.length > 0;
  }

  push(item: T, bytes: number): void {
    if (this.stopped) return;
    this.items.push({ item, bytes });
    this.bytes_ += bytes;
    if (!this.running) void this.drain();
  }

  /** Drop what waits and process nothing more (a new request, a failure). */
  stop(): void {
    this.stopped = true;
    this.items.length = 0;
    this.bytes_ = 0;
  }

  private async drain(): Promise<void> {
    this.running = true;
    try {
      while (this.items.length > 0 && !this.stopped) {
        const next = this.items.shift()!;
        try {
          await this.process(next.item);
        } catch (e) {
          this.stop();
          this.hooks.failed(e);
          return;
        }
        if (this.stopped) return;
        this.bytes_ -= next.bytes;
        this.hooks.processed();
        await this.yieldTask();
      }
    } finally {
      this.running = false;
    }
    if (!this.stopped && this.items.length === 0) this.hooks.idle();
  }
}

const channel = typeof MessageChannel === 'function' ? new MessageChannel() : null;
const waiting: (() => void)[] = [];
if (channel) {
  channel.port1.onmessage = () => waiting.shift()?.();
  // Node's MessagePort would keep the process alive: let it exit (no-op in browsers).
  (channel.port1 as { unref?: () => void }).unref?.();
}

/** A new task (MessageChannel: no timer clamping after nested timeouts). */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    if (!channel) {
      setTimeout(resolve, 0);
      return;
    }
    waiting.push(resolve);
    channel.port2.postMessage(0);
  });
}
