import { describe, expect, it } from 'vitest';
import { memoryByteSource, openTrajectory, openTrr } from '../../src/trajectory/index.ts';
import { writeTrr, type TrrFrameIn } from './writers.ts';
import { expectFrameError, rng } from './helpers.ts';

function frames(natoms: number, n: number, seed: number): TrrFrameIn[] {
  const r = rng(seed);
  const vec = (): number[] => Array.from({ length: 3 * natoms }, () => (r() - 0.5) * 10);
  return Array.from({ length: n }, (_, i) => ({
    step: 50 * i,
    time: 0.1 * i,
    lambda: 0.25,
    box: [3 + i, 0, 0, 0.5, 3, 0, 0.25, 0.5, 3],
    x: vec(),
    v: vec(),
    f: i % 2 ? vec() : undefined,
  }));
}

describe('TRR', () => {
  for (const real of [4, 8] as const) {
    it(`reads ${real === 4 ? 'single' : 'double'} precision frames with box, x, v and f blocks`, async () => {
      const fr = frames(11, 6, real);
      const r = await openTrr(memoryByteSource(writeTrr(11, fr, real)), 't.trr');
      expect(r.precision).toBe(real);
      expect(r.atomCount).toBe(11);
      expect(r.frameCount).toBe(6);
      expect(r.timestep).toBeCloseTo(0.1, real === 4 ? 6 : 12);
      const out = new Float32Array(33);
      for (const i of [5, 0, 3]) {
        const f = await r.readFrame(i, out);
        expect(f.positions).toBe(out);
        const want = fr[i]!.x!;
        for (let j = 0; j < 33; j++) {
          const nm = real === 4 ? Math.fround(want[j]!) : want[j]!;
          expect(out[j]).toBe(Math.fround(nm * 10));
        }
        expect(f.step).toBe(50 * i);
        expect(f.time).toBeCloseTo(0.1 * i, real === 4 ? 6 : 12);
        expect(f.box![0]).toBeCloseTo(10 * (3 + i), 5);
        expect(f.box![3]).toBeCloseTo(5, 5);
        expect(f.box![7]).toBeCloseTo(5, 5);
      }
    });
  }

  it('indexes only frames that carry coordinates', async () => {
    const fr = frames(4, 5, 9);
    fr[1] = { ...fr[1]!, x: undefined };
    fr[3] = { ...fr[3]!, x: undefined, box: undefined };
    const r = await openTrajectory(memoryByteSource(writeTrr(4, fr, 4)), 'vel.trr');
    expect(r.format).toBe('trr');
    expect(r.frameCount).toBe(3);
    expect((await r.readFrame(1)).step).toBe(100);
    expect((await r.readFrame(2)).step).toBe(200);
  });

  it('reports truncation and corrupt headers with frame and byte offset', async () => {
    const fr = frames(6, 4, 10);
    const full = writeTrr(6, fr, 8);
    const one = writeTrr(6, fr.slice(0, 1), 8).byteLength;
    const two = writeTrr(6, fr.slice(0, 2), 8).byteLength;
    const three = writeTrr(6, fr.slice(0, 3), 8).byteLength;
    const r = await openTrr(memoryByteSource(full.subarray(0, three + 120)), 'cut.trr');
    expect(r.frameCount).toBe(3);
    await r.readFrame(2);
    await expectFrameError(r.readFrame(3), { file: 'cut.trr', frame: 3, byteOffset: three, match: /truncated frame/ });

    const bad = full.slice();
    // The x block size field of frame 2: magic, 13, 12, "GMX_trn_file", then 7 ints.
    new DataView(bad.buffer).setInt32(two + 24 + 4 * 7, 999, false);
    const rb = await openTrr(memoryByteSource(bad), 'bad.trr');
    expect(rb.frameCount).toBe(2);
    await expectFrameError(rb.readFrame(2), { file: 'bad.trr', frame: 2, byteOffset: two + 24 + 28, match: /x block of 144 bytes expected, found 999/ });
    expect((await rb.readFrame(1)).step).toBe(50);
    expect(one).toBeGreaterThan(0);

    const noVersion = full.slice();
    noVersion[12] = 'X'.charCodeAt(0);
    await expectFrameError(openTrr(memoryByteSource(noVersion), 'v.trr'), { file: 'v.trr', frame: -1, byteOffset: 12, match: /GMX_trn_file/ });
  });
});
