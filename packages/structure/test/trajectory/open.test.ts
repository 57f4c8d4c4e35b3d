import { describe, expect, it } from 'vitest';
import { TrajectoryError, memoryByteSource, openTrajectory, trajectoryFormatFromContent, trajectoryFormatFromName, type ByteSource } from '../../src/trajectory/index.ts';
import { encodeXtcFrame } from './xtc-encoder.ts';
import { writeDcd, writeTrr } from './writers.ts';
import { rng } from './helpers.ts';

const enc = (s: string): Uint8Array => new TextEncoder().encode(s);

/** A source whose reads finish in random order, with readInto, to check that calls are serialized. */
function slowSource(bytes: Uint8Array, seed: number): ByteSource {
  const r = rng(seed);
  const later = <T>(v: () => T): Promise<T> => new Promise((res) => setTimeout(() => res(v()), Math.floor(r() * 4)));
  return {
    size: bytes.byteLength,
    read: (offset, length) => later(() => bytes.slice(offset, Math.min(bytes.byteLength, offset + length))),
    // Fills the target at once but resolves later, as an OS read may: overlapping calls would
    // overwrite each other's data before it is decoded.
    readInto: (offset, target) => {
      const part = bytes.subarray(offset, Math.min(bytes.byteLength, offset + target.byteLength));
      target.set(part);
      return later(() => part.byteLength);
    },
  };
}

describe('openTrajectory', () => {
  it('maps extensions', () => {
    expect(trajectoryFormatFromName('run/traj.XTC')).toBe('xtc');
    expect(trajectoryFormatFromName('a.dcd')).toBe('dcd');
    expect(trajectoryFormatFromName('a.trr')).toBe('trr');
    expect(trajectoryFormatFromName('a.ent')).toBe('pdb');
    expect(trajectoryFormatFromName('a.gro')).toBe('gro');
    expect(trajectoryFormatFromName('a.nc')).toBeNull();
  });

  it('recognizes content without an extension', () => {
    const x = Float32Array.from({ length: 30 }, (_, i) => i / 10);
    expect(trajectoryFormatFromContent(encodeXtcFrame({ step: 0, time: 0, box: [1, 0, 0, 0, 1, 0, 0, 0, 1], x }))).toBe('xtc');
    expect(trajectoryFormatFromContent(writeTrr(2, [{ step: 0, time: 0, x: [0, 0, 0, 1, 1, 1] }], 4))).toBe('trr');
    expect(trajectoryFormatFromContent(writeDcd({ frames: [new Float32Array(6)], littleEndian: false }))).toBe('dcd');
    expect(trajectoryFormatFromContent(enc('MODEL        1\nATOM      1  N   ALA A   1       1.000   2.000   3.000\n'))).toBe('pdb');
    expect(trajectoryFormatFromContent(enc('title\n    2\n    1SOL     OW    1   0.100   0.200   0.300\n'))).toBe('gro');
    expect(trajectoryFormatFromContent(enc('hello'))).toBeNull();
  });

  it('rejects gzip, unknown content and a wrong atom count with TrajectoryError', async () => {
    await expect(openTrajectory(memoryByteSource(new Uint8Array([0x1f, 0x8b, 8, 0, 0, 0])), 'a.xtc.gz')).rejects.toThrow(/gzip/);
    await expect(openTrajectory(memoryByteSource(enc('hello world')), 'x.bin')).rejects.toThrow(TrajectoryError);
    const dcd = writeDcd({ frames: [new Float32Array(9)] });
    await expect(openTrajectory(memoryByteSource(dcd), 'a.dcd', { atomCount: 3 })).resolves.toBeDefined();
    await expect(openTrajectory(memoryByteSource(dcd), 'a.dcd', { atomCount: 4 })).rejects.toThrow('a.dcd: header at byte 0: 4 atoms expected');
  });

  it('a format option overrides the extension', async () => {
    const text = 'MODEL 1\nATOM      1  N   ALA A   1       1.000   2.000   3.000\nENDMDL\n';
    const r = await openTrajectory(memoryByteSource(enc(text)), 'weird.gro', { format: 'pdb' });
    expect(r.format).toBe('pdb');
    expect(Array.from((await r.readFrame(0)).positions)).toEqual([1, 2, 3]);
  });

  it('serializes concurrent frame reads (shared scratch buffers stay consistent)', async () => {
    const r0 = rng(77);
    const frames = Array.from({ length: 12 }, () => Float32Array.from({ length: 60 }, () => r0() * 50));
    const files: [string, Uint8Array][] = [
      ['c.dcd', writeDcd({ frames })],
      ['c.xtc', Uint8Array.from(frames.flatMap((f, i) => Array.from(encodeXtcFrame({ step: i, time: i, box: [5, 0, 0, 0, 5, 0, 0, 0, 5], x: f.map((v) => v / 10) }))))],
      ['c.trr', writeTrr(20, frames.map((f, i) => ({ step: i, time: i, x: Array.from(f, (v) => v / 10) })), 4)],
    ];
    for (const [name, bytes] of files) {
      const r = await openTrajectory(slowSource(bytes, 5), name);
      const order = [5, 1, 11, 0, 7, 3, 3, 9, 2, 10, 4, 6, 8];
      const got = await Promise.all(order.map((i) => r.readFrame(i)));
      got.forEach((f, k) => {
        expect(f.index).toBe(order[k]);
        const want = frames[order[k]!]!;
        for (let j = 0; j < 60; j++) expect(Math.abs(f.positions[j]! - want[j]!)).toBeLessThan(name.endsWith('xtc') ? 0.006 : 1e-4);
      });
    }
  });
});
