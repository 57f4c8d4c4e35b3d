import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DcdReader, TrajectoryError, memoryByteSource, openDcd, openTrajectory } from '../../src/trajectory/index.ts';
import { writeDcd } from './writers.ts';
import { boxParameters, expectFrameError, rng } from './helpers.ts';

function randomFrames(natoms: number, nframes: number, seed: number): Float32Array[] {
  const r = rng(seed);
  return Array.from({ length: nframes }, () => Float32Array.from({ length: 3 * natoms }, () => (r() - 0.5) * 200));
}

async function open(bytes: Uint8Array, name = 'test.dcd'): Promise<DcdReader> {
  return openDcd(memoryByteSource(bytes), name);
}

describe('DCD', () => {
  for (const littleEndian of [true, false]) {
    for (const markerBytes of [4, 8] as const) {
      it(`reads ${littleEndian ? 'little' : 'big'}-endian files with ${markerBytes * 8}-bit record markers`, async () => {
        const frames = randomFrames(7, 5, littleEndian ? 1 : 2);
        const r = await open(writeDcd({ frames, littleEndian, markerBytes }));
        expect(r.info.littleEndian).toBe(littleEndian);
        expect(r.info.markerBytes).toBe(markerBytes);
        expect(r.info.variant).toBe('charmm');
        expect(r.atomCount).toBe(7);
        expect(r.frameCount).toBe(5);
        for (const i of [3, 0, 4, 1, 2]) {
          const f = await r.readFrame(i);
          expect(f.index).toBe(i);
          expect(Array.from(f.positions)).toEqual(Array.from(frames[i]!));
          expect(f.box).toBeNull();
        }
      });
    }
  }

  it('reads the same coordinates whether the frame bytes are 4-byte aligned (float view) or not (DataView)', async () => {
    const frames = randomFrames(9, 3, 3);
    const file = writeDcd({ frames, littleEndian: true });
    const shifted = new Uint8Array(file.byteLength + 1);
    shifted.set(file, 1);
    const aligned = await open(file);
    const odd = await open(shifted.subarray(1));
    for (let i = 0; i < 3; i++) {
      const a = await aligned.readFrame(i);
      const b = await odd.readFrame(i);
      expect(Array.from(a.positions)).toEqual(Array.from(frames[i]!));
      expect(Array.from(b.positions)).toEqual(Array.from(frames[i]!));
    }
  });

  it('gives the bounds of each frame it interleaves from aligned blocks (large frames through the WebAssembly kernel)', async () => {
    const bounds = (p: Float32Array): { min: number[]; max: number[] } => {
      const min = [0, 1, 2].map((a) => Math.min(...p.filter((_, j) => j % 3 === a && !Number.isNaN(p[j]!))));
      const max = [0, 1, 2].map((a) => Math.max(...p.filter((_, j) => j % 3 === a && !Number.isNaN(p[j]!))));
      return { min, max };
    };
    for (const natoms of [9, 5003]) {
      const frames = randomFrames(natoms, 3, 8);
      frames[1]![3] = NaN; // skipped in the bounds
      frames[2]![3 * (natoms - 1) + 2] = 1e4; // the maximum in the last atom
      const r = await open(writeDcd({ frames, littleEndian: true }));
      for (let i = 0; i < 3; i++) {
        const f = await r.readFrame(i);
        expect(Array.from(f.positions)).toEqual(Array.from(frames[i]!));
        expect(f.bounds).toEqual(bounds(frames[i]!));
      }
      // a DataView read (other byte order) has none: the caller computes them
      const be = await open(writeDcd({ frames, littleEndian: false }));
      expect((await be.readFrame(0)).bounds).toBeUndefined();
    }
    // with fixed atoms, later frames decode only the free ones: no bounds of the whole frame
    const fixed = await open(writeDcd({ frames: randomFrames(6, 3, 9), fixed: [2], littleEndian: true }));
    expect((await fixed.readFrame(0)).bounds).toBeDefined();
    expect((await fixed.readFrame(2)).bounds).toBeUndefined();
  });

  it('round-trips random files (property)', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.integer({ min: 1, max: 40 }),
        fc.integer({ min: 1, max: 6 }),
        fc.boolean(),
        fc.constantFrom(4 as const, 8 as const),
        fc.integer({ min: 1, max: 1e9 }),
        async (natoms, nframes, littleEndian, markerBytes, seed) => {
          const frames = randomFrames(natoms, nframes, seed);
          const r = await open(writeDcd({ frames, littleEndian, markerBytes }));
          expect(r.frameCount).toBe(nframes);
          const out = new Float32Array(3 * natoms);
          for (let i = nframes - 1; i >= 0; i--) {
            const f = await r.readFrame(i, out);
            expect(f.positions).toBe(out);
            expect(Array.from(out)).toEqual(Array.from(frames[i]!));
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('reads the CHARMM unit-cell block (angle cosines) as box vectors', async () => {
    const frames = randomFrames(4, 2, 3);
    const cosd = (d: number): number => Math.cos((d * Math.PI) / 180);
    const cells = [
      [30, 0, 40, 0, 0, 50],
      [31, cosd(60), 41, cosd(70), cosd(80), 51],
    ];
    const r = await open(writeDcd({ frames, cells }));
    expect(r.info.hasUnitCell).toBe(true);
    const f0 = await r.readFrame(0);
    expect(Array.from(f0.box!)).toEqual([30, 0, 0, 0, 40, 0, 0, 0, 50]);
    expect(Array.from(f0.positions)).toEqual(Array.from(frames[0]!));
    const p = boxParameters((await r.readFrame(1)).box!);
    const want = [31, 41, 51, 80, 70, 60];
    p.forEach((v, k) => expect(v).toBeCloseTo(want[k]!, 9));
  });

  it('reads NAMD-style files (version 24, cell angles in degrees)', async () => {
    const frames = randomFrames(5, 3, 4);
    const cells = [
      [20, 90, 21, 90, 90, 22],
      [20, 90, 21, 90, 90, 22],
      [25, 60, 26, 70, 80, 27],
    ];
    const r = await open(writeDcd({ frames, cells, variant: 'namd', firstStep: 500, stepsPerFrame: 500, delta: 2 / 48.88821 }));
    expect(r.info.variant).toBe('namd');
    expect(r.info.title).toMatch(/CREATED BY NAMD/);
    const f0 = await r.readFrame(0);
    expect(Array.from(f0.box!)).toEqual([20, 0, 0, 0, 21, 0, 0, 0, 22]);
    const p = boxParameters((await r.readFrame(2)).box!);
    [25, 26, 27, 80, 70, 60].forEach((v, k) => expect(p[k]).toBeCloseTo(v, 9));
    // 2 fs steps, a frame every 500 steps: 1 ps apart.
    expect(r.timestep).toBeCloseTo(1, 6);
    const f2 = await r.readFrame(2);
    expect(f2.step).toBe(1500);
    expect(f2.time).toBeCloseTo(3, 6);
  });

  it('merges fixed atoms from the first frame into later frames', async () => {
    const frames = randomFrames(6, 4, 5);
    const fixed = [1, 4];
    // The writer stores fixed atoms only in frame 0: make the expectation explicit.
    const expected = frames.map((f, i) => {
      const e = Float32Array.from(f);
      if (i > 0) for (const a of fixed) for (let k = 0; k < 3; k++) e[3 * a + k] = frames[0]![3 * a + k]!;
      return e;
    });
    for (const [littleEndian, markerBytes] of [[true, 4], [false, 8]] as const) {
      const bytes = writeDcd({ frames, fixed, littleEndian, markerBytes });
      const r = await open(bytes);
      expect(r.info.fixedAtomCount).toBe(2);
      expect(r.frameCount).toBe(4);
      // Later frames are smaller: only the 4 free atoms.
      expect(r.frameOffset(2) - r.frameOffset(1)).toBe(3 * (4 * 4 + 2 * markerBytes));
      // A later frame first (the reader fetches frame 0 for the fixed atoms itself).
      for (const i of [3, 0, 2, 1]) expect(Array.from((await r.readFrame(i)).positions)).toEqual(Array.from(expected[i]!));
    }
  });

  it('skips the 4th-dimension record', async () => {
    const frames = randomFrames(3, 3, 6);
    const r = await open(writeDcd({ frames, fourth: true, cells: frames.map(() => [10, 0, 10, 0, 0, 10]) }));
    expect(r.info.has4D).toBe(true);
    for (let i = 0; i < 3; i++) expect(Array.from((await r.readFrame(i)).positions)).toEqual(Array.from(frames[i]!));
  });

  it('reads X-PLOR files (version 0: float64 time step, no unit cell)', async () => {
    const frames = randomFrames(3, 2, 7);
    const r = await open(writeDcd({ frames, variant: 'xplor', delta: 0.5, stepsPerFrame: 10, firstStep: 10 }));
    expect(r.info.variant).toBe('xplor');
    expect(r.info.hasUnitCell).toBe(false);
    expect(r.info.deltaPs).toBeCloseTo(0.5 * 0.04888821, 12);
    expect(r.timestep).toBeCloseTo(5 * 0.04888821, 12);
    expect((await r.readFrame(1)).step).toBe(20);
  });

  it('counts frames from the file size, not the header', async () => {
    const frames = randomFrames(3, 4, 8);
    const r = await open(writeDcd({ frames, declaredFrames: 100 }));
    expect(r.info.declaredFrameCount).toBe(100);
    expect(r.frameCount).toBe(4);
  });

  it('reports a truncated frame with file, frame and byte offset; earlier frames stay readable', async () => {
    const frames = randomFrames(5, 4, 9);
    const full = writeDcd({ frames, cells: frames.map(() => [10, 0, 11, 0, 0, 12]) });
    const r0 = await open(full);
    const cut = full.subarray(0, r0.frameOffset(2) + 37);
    const r = await open(cut, 'cut.dcd');
    expect(r.frameCount).toBe(2);
    expect(Array.from((await r.readFrame(1)).positions)).toEqual(Array.from(frames[1]!));
    const err = await expectFrameError(r.readFrame(2), { file: 'cut.dcd', frame: 2, byteOffset: r0.frameOffset(2), match: /truncated frame/ });
    expect(err.message).toContain('37 left');
    expect(Array.from((await r.readFrame(0)).positions)).toEqual(Array.from(frames[0]!));
    await expect(r.readFrame(3)).rejects.toThrow(RangeError);
  });

  it('reports a corrupt record marker only on its frame', async () => {
    const frames = randomFrames(5, 3, 10);
    const bytes = writeDcd({ frames });
    const r0 = await open(bytes);
    const bad = bytes.slice();
    // The Y record's start marker of frame 1.
    const at = r0.frameOffset(1) + (4 * 5 + 8);
    new DataView(bad.buffer).setInt32(at, 12345, true);
    const r = await open(bad, 'bad.dcd');
    expect(r.frameCount).toBe(3);
    await expectFrameError(r.readFrame(1), { file: 'bad.dcd', frame: 1, byteOffset: at, match: /record marker 20 \(Y coordinates of 5 atoms\) expected, found 12345/ });
    expect(Array.from((await r.readFrame(2)).positions)).toEqual(Array.from(frames[2]!));
    expect(Array.from((await r.readFrame(0)).positions)).toEqual(Array.from(frames[0]!));
  });

  it('rejects bad headers', async () => {
    await expectFrameError(open(new Uint8Array(100), 'zero.dcd'), { file: 'zero.dcd', frame: -1, byteOffset: 0 });
    const bytes = writeDcd({ frames: randomFrames(3, 1, 11) });
    const bad = bytes.slice();
    // Atom count record: header (84 + 8), title (4 + 160 + 8), then marker.
    const natAt = 92 + 172 + 4;
    new DataView(bad.buffer).setInt32(natAt, 1 << 28, true);
    await expectFrameError(open(bad, 'n.dcd'), { file: 'n.dcd', frame: -1, match: /implausible atom count/ });
    await expect(open(bytes.subarray(0, 50), 'short.dcd')).rejects.toThrow(TrajectoryError);
  });

  it('is chosen by openTrajectory from the extension or the content', async () => {
    const bytes = writeDcd({ frames: randomFrames(3, 2, 12), littleEndian: false, markerBytes: 8 });
    expect((await openTrajectory(memoryByteSource(bytes), 'a.dcd')).format).toBe('dcd');
    expect((await openTrajectory(memoryByteSource(bytes), 'noext')).format).toBe('dcd');
    await expect(openTrajectory(memoryByteSource(bytes), 'a.dcd', { atomCount: 4 })).rejects.toThrow(/4 atoms expected/);
  });
});
