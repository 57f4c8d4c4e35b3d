// The trajectory suite's pure parts: probe reduction and the size selection.
import { afterEach, describe, expect, it } from 'vitest';
import { ladderSizes, LADDER, QUICK_LADDER, WIRE_SPEED_KEY } from '../src/trajectory-ladder.ts';
import { mergePlaybackRuns, summarizeProbe } from '../src/trajectory-results.ts';

describe('summarizeProbe', () => {
  it('means bytes, takes the median time and orders chains by frequency', () => {
    const s = summarizeProbe({ opened: null, atomTableBytes: 0, bytes: [700, 500, 500, 500], headerBytes: [0, 0, 0, 0], ms: [4, 1, 2, 3], chains: ['quantize-u16', 'quantize-u16 > delta > zigzag-varint', 'quantize-u16 > delta > zigzag-varint', 'quantize-u16 > delta > zigzag-varint'], ended: false, error: null }, 100);
    expect(s.frames).toBe(4);
    expect(s.bytesMean).toBe(550);
    expect(s.bytesPerAtom).toBe(5.5);
    expect(s.msMedian).toBe(2.5);
    expect([s.msMin, s.msMax]).toEqual([1, 4]);
    expect(s.mbps).toBeCloseTo(2200 / 1000 / 10);
    expect(s.chains).toEqual(['quantize-u16 > delta > zigzag-varint', 'quantize-u16']);
  });

  it('gives NaN, never 0, without frames', () => {
    const s = summarizeProbe({ opened: null, atomTableBytes: 0, bytes: [], headerBytes: [], ms: [], chains: [], ended: false, error: 'socket error' }, 10);
    expect(s.frames).toBe(0);
    expect(s.bytesMean).toBeNaN();
    expect(s.msMedian).toBeNaN();
    expect(s.error).toBe('socket error');
  });
});

describe('ladderSizes', () => {
  afterEach(() => { delete process.env.VIZSTREAM_BENCH_TRAJECTORY_SIZES; });
  it('quick = the small sizes, full = the whole ladder up to 1.36 M atoms', () => {
    expect(ladderSizes(true).map((s) => s.key)).toEqual(QUICK_LADDER);
    expect(ladderSizes(false)).toEqual(LADDER);
    expect(Math.max(...LADDER.map((s) => s.atoms))).toBe(1_360_000);
    expect(LADDER.some((s) => s.key === WIRE_SPEED_KEY)).toBe(true);
  });
  it('takes VIZSTREAM_BENCH_TRAJECTORY_SIZES and rejects unknown keys', () => {
    process.env.VIZSTREAM_BENCH_TRAJECTORY_SIZES = '214k, 959k';
    expect(ladderSizes(true).map((s) => s.atoms)).toEqual([214_000, 959_000]);
    process.env.VIZSTREAM_BENCH_TRAJECTORY_SIZES = '2M';
    expect(() => ladderSizes(false)).toThrow(/unknown size 2M/);
  });
});

describe('mergePlaybackRuns', () => {
  const run = (fps: number, longestTaskMs = 0, framesSkipped = 0) => ({ fps, frames: 10, ms: 1000, msPerFrame: 1000 / fps, bytesPerFrame: 1, decodeMs: 0, chain: 'c', framesSkipped, distinctFrames: 10, longestTaskMs, openMs: 5 });

  it('keeps the median run, every run\'s fps, the longest task and all skipped frames', () => {
    const m = mergePlaybackRuns([run(3, 10), run(1, 40, 1), run(2, 5)]);
    expect(m.fps).toBe(2);
    expect(m.runs!.map((r) => r.fps)).toEqual([3, 1, 2]);
    expect(m.longestTaskMs).toBe(40);
    expect(m.framesSkipped).toBe(1);
  });

  it('takes one run as it is and refuses none', () => {
    expect(mergePlaybackRuns([run(4)]).fps).toBe(4);
    expect(() => mergePlaybackRuns([])).toThrow(RangeError);
  });

  it('ranks a NaN frame rate lowest', () => {
    expect(mergePlaybackRuns([run(NaN), run(5), run(6)]).fps).toBe(5);
  });
});
