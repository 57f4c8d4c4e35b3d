import { describe, expect, it } from 'vitest';
import { checkWindowConfig, MAX_WINDOW, RequestWindow } from '../src/trajectory-window.ts';
import { RateWindow } from '../src/trajectory-stats.ts';

describe('RequestWindow (wire-speed flow control)', () => {
  it('fills the window and no more, then one request per acknowledged frame', () => {
    const w = new RequestWindow({ frames: 10, loop: false, window: 3, fps: 0 }, 2);
    expect(w.take(0, 0)).toEqual({ indices: [2, 3, 4], wakeAt: null });
    expect(w.take(1, 3).indices).toEqual([]); // full: nothing more until an upload
    expect(w.take(2, 2).indices).toEqual([5]);
    expect(w.take(3, 0).indices).toEqual([6, 7, 8]);
  });

  it('counts requests of an earlier window as in flight', () => {
    const w = new RequestWindow({ frames: 10, loop: true, window: 4, fps: 0 }, 0);
    expect(w.take(0, 3).indices).toEqual([0]);
  });

  it('stops after the last frame without looping and wraps to 0 with it', () => {
    const end = new RequestWindow({ frames: 5, loop: false, window: 4, fps: 0 }, 3);
    expect(end.take(0, 0).indices).toEqual([3, 4]);
    expect(end.done).toBe(true);
    expect(end.take(1, 0).indices).toEqual([]);
    const loop = new RequestWindow({ frames: 5, loop: true, window: 4, fps: 0 }, 3);
    expect(loop.take(0, 0).indices).toEqual([3, 4, 0, 1]);
    expect(loop.done).toBe(false);
    expect(loop.nextIndex).toBe(2);
  });

  it('spaces requests by the fps bound and never bursts to catch up', () => {
    const w = new RequestWindow({ frames: 100, loop: false, window: 4, fps: 10 }, 0);
    expect(w.take(1000, 0)).toEqual({ indices: [0], wakeAt: 1100 });
    expect(w.take(1050, 1)).toEqual({ indices: [], wakeAt: 1100 });
    expect(w.take(1100, 1)).toEqual({ indices: [1], wakeAt: 1200 });
    // 1 s late: one request, the spacing restarts from now.
    expect(w.take(2100, 0)).toEqual({ indices: [2], wakeAt: 2200 });
  });

  it('rejects bad configurations with a reason', () => {
    expect(checkWindowConfig({ frames: 0, loop: false, window: 2, fps: 0 })).toMatch(/at least one frame/);
    expect(checkWindowConfig({ frames: 5, loop: false, window: 0, fps: 0 })).toMatch(/window must be an integer in \[1, 8\]/);
    expect(checkWindowConfig({ frames: 5, loop: false, window: MAX_WINDOW + 1, fps: 0 })).toMatch(/window/);
    expect(checkWindowConfig({ frames: 5, loop: false, window: 2, fps: -1 })).toMatch(/fps must be a number >= 0/);
    expect(checkWindowConfig({ frames: 5, loop: false, window: 2, fps: Number.NaN })).toMatch(/fps/);
    expect(() => new RequestWindow({ frames: 5, loop: false, window: 2, fps: 0 }, -1)).toThrow(/start frame/);
    expect(checkWindowConfig({ frames: 5, loop: false, window: 2, fps: 30 })).toBeNull();
  });
});

describe('RateWindow', () => {
  it('is the event rate over the last second', () => {
    const r = new RateWindow();
    expect(r.rate(0)).toBe(0);
    for (let t = 0; t <= 500; t += 50) r.push(t);
    expect(r.rate(500)).toBeCloseTo(20, 5); // 11 events over 500 ms
    for (let t = 550; t <= 3000; t += 100) r.push(t);
    expect(r.rate(3000)).toBe(10);
    expect(r.rate(10_000)).toBe(0);
  });
});
