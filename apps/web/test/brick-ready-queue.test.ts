/**
 * The brick worker's queue of received bricks: processed one at a time in arrival order, with a
 * task boundary after each (so response readers run while bricks wait), bytes accounted until a
 * brick is done, a failure stops it, `stop` drops what waits.
 */
import { describe, expect, it } from 'vitest';
import { BrickReadyQueue, nextTask } from '../src/brick-ready-queue.ts';

function settle(): Promise<void> {
  return new Promise((ok) => setTimeout(ok, 20));
}

describe('BrickReadyQueue', () => {
  it('processes in arrival order, one at a time, and reports idle once empty', async () => {
    const order: number[] = [];
    let active = 0;
    let maxActive = 0;
    let idle = 0;
    let processed = 0;
    const q = new BrickReadyQueue<number>(
      async (n) => {
        active++;
        maxActive = Math.max(maxActive, active);
        await Promise.resolve();
        order.push(n);
        active--;
      },
      { processed: () => processed++, idle: () => idle++, failed: (e) => { throw e; } },
    );
    for (let i = 0; i < 5; i++) q.push(i, 100);
    expect(q.busy).toBe(true);
    expect(q.bytes).toBe(500);
    await settle();
    expect(order).toEqual([0, 1, 2, 3, 4]);
    expect(maxActive).toBe(1);
    expect(processed).toBe(5);
    expect(idle).toBe(1);
    expect(q.bytes).toBe(0);
    expect(q.busy).toBe(false);
    // More later: processed again, idle again.
    q.push(5, 7);
    await settle();
    expect(order).toEqual([0, 1, 2, 3, 4, 5]);
    expect(idle).toBe(2);
  });

  it('yields a task between bricks: a task queued meanwhile runs before the next brick', async () => {
    const log: string[] = [];
    const q = new BrickReadyQueue<string>(
      async (s) => {
        log.push(s);
        // A "response reader" task arriving while this brick is processed.
        if (s === 'a') void nextTask().then(() => log.push('reader'));
      },
      { processed: () => undefined, idle: () => undefined, failed: (e) => { throw e; } },
    );
    q.push('a', 1);
    q.push('b', 1);
    await settle();
    expect(log).toEqual(['a', 'reader', 'b']);
  });

  it('counts a brick’s bytes until it is processed (the worker bounds what it buffers)', async () => {
    let release!: () => void;
    const gate = new Promise<void>((ok) => (release = ok));
    const q = new BrickReadyQueue<number>(() => gate, { processed: () => undefined, idle: () => undefined, failed: (e) => { throw e; } });
    q.push(1, 1000);
    q.push(2, 24);
    await settle();
    expect(q.bytes).toBe(1024);
    release();
    await settle();
    expect(q.bytes).toBe(0);
  });

  it('a failing brick stops the queue: the error is reported once, nothing after it is processed', async () => {
    const seen: number[] = [];
    const errors: string[] = [];
    let idle = 0;
    const q = new BrickReadyQueue<number>(
      async (n) => {
        seen.push(n);
        if (n === 2) throw new Error('brick 2 does not decode');
      },
      { processed: () => undefined, idle: () => idle++, failed: (e) => errors.push((e as Error).message) },
    );
    for (let i = 1; i <= 4; i++) q.push(i, 10);
    await settle();
    expect(seen).toEqual([1, 2]);
    expect(errors).toEqual(['brick 2 does not decode']);
    expect(idle).toBe(0);
    expect(q.busy).toBe(false);
    q.push(9, 10);
    await settle();
    expect(seen).toEqual([1, 2]);
  });

  it('stop drops what waits (a new request supersedes the stream)', async () => {
    const seen: number[] = [];
    const q = new BrickReadyQueue<number>(
      async (n) => {
        seen.push(n);
        if (n === 1) q.stop();
      },
      { processed: () => undefined, idle: () => undefined, failed: (e) => { throw e; } },
    );
    q.push(1, 10);
    q.push(2, 10);
    q.push(3, 10);
    await settle();
    expect(seen).toEqual([1]);
    expect(q.bytes).toBe(0);
  });
});
