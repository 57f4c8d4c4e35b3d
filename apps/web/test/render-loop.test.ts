/**
 * RenderLoop's `ready` gate (wire-speed playback draws only once the GPU has finished the
 * previous draw): an unsynced frame is put off to a later animation frame while `ready()` is
 * false, frames someone waits for (nextFrame) are drawn regardless.
 */
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { RenderLoop, type FrameInfo } from '../src/render-loop.ts';

let callbacks: Array<(t: number) => void> = [];
const g = globalThis as unknown as { requestAnimationFrame?: (cb: (t: number) => void) => number };
let saved: typeof g.requestAnimationFrame;

beforeEach(() => {
  saved = g.requestAnimationFrame;
  callbacks = [];
  g.requestAnimationFrame = (cb) => {
    callbacks.push(cb);
    return callbacks.length;
  };
});
afterEach(() => {
  g.requestAnimationFrame = saved;
});

/** Runs the animation frames scheduled so far (not those they schedule). */
function animationFrame(t: number): void {
  const now = callbacks.splice(0);
  for (const cb of now) cb(t);
}

describe('RenderLoop ready gate', () => {
  it('puts a requested frame off while ready() is false, draws it once ready', () => {
    let ready = false;
    const drawn: boolean[] = [];
    const loop = new RenderLoop({
      advance: () => undefined,
      draw: (sync): FrameInfo => {
        drawn.push(sync);
        return { frameMs: 1, atomsDrawn: 1 };
      },
      drawn: () => undefined,
      ready: () => ready,
    }, (e) => {
      throw e;
    });
    loop.request();
    animationFrame(16);
    animationFrame(32);
    expect(drawn).toEqual([]);
    expect(callbacks.length).toBe(1); // still scheduled: polls the gate every animation frame
    ready = true;
    animationFrame(48);
    expect(drawn).toEqual([false]);
    expect(callbacks.length).toBe(0); // nothing more asked for
  });

  it('a frame someone waits for is drawn (synced) even while ready() is false', async () => {
    const drawn: boolean[] = [];
    const loop = new RenderLoop({
      advance: () => undefined,
      draw: (sync): FrameInfo => {
        drawn.push(sync);
        return { frameMs: 1, atomsDrawn: 1 };
      },
      drawn: () => undefined,
      ready: () => false,
    }, (e) => {
      throw e;
    });
    const p = loop.nextFrame();
    animationFrame(16);
    await expect(p).resolves.toMatchObject({ atomsDrawn: 1 });
    expect(drawn).toEqual([true]);
  });
});
