import { describe, expect, it } from 'vitest';
import { nextFrame, type PaceState } from '../src/trajectory-pacing.ts';

const base: PaceState = { shown: 4, frames: 10, loop: false, fps: 10, realtime: false, lastRequestAt: 1000, anchorTime: 1000, anchorFrame: 4, shownSeq: 4 };

describe('nextFrame', () => {
  it('asks for the following frame no earlier than the rate allows', () => {
    expect(nextFrame(base, 1020)).toEqual({ index: 5, seq: 5, at: 1100, skipped: 0 });
    expect(nextFrame({ ...base, fps: 0 }, 1020)).toEqual({ index: 5, seq: 5, at: 1000, skipped: 0 });
  });

  it('never skips without real-time pace, however late', () => {
    expect(nextFrame(base, 99_999)).toMatchObject({ index: 5, skipped: 0 });
  });

  it('with real-time pace waits for the next frame when early and skips when late', () => {
    const rt = { ...base, realtime: true };
    expect(nextFrame(rt, 1050)).toEqual({ index: 5, seq: 5, at: 1100, skipped: 0 });
    // 350 ms after frame 4 was due, frame 7 is due: 5 and 6 are passed over.
    expect(nextFrame(rt, 1350)).toEqual({ index: 7, seq: 7, at: 1350, skipped: 2 });
  });

  it('stops at the end, or wraps when looping', () => {
    expect(nextFrame({ ...base, shown: 9, shownSeq: 9 }, 2000)).toBeNull();
    expect(nextFrame({ ...base, shown: 9, shownSeq: 9, loop: true }, 2000)).toMatchObject({ index: 0, seq: 10 });
    // A second loop: sequence 23 is frame 3.
    expect(nextFrame({ ...base, shown: 2, shownSeq: 22, loop: true }, 2000)).toMatchObject({ index: 3, seq: 23 });
  });

  it('real-time skipping past the end shows the last frame instead of stopping early', () => {
    const rt = { ...base, realtime: true, shown: 7, shownSeq: 7, anchorFrame: 7 };
    expect(nextFrame(rt, 1000 + 1000)).toEqual({ index: 9, seq: 9, at: 2000, skipped: 1 });
  });
});
