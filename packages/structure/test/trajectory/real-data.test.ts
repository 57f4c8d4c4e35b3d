/** The reference trajectories in ../shared/data/trajectories (skipped, with a message, when absent). */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeXtcInts, memoryByteSource, openTrajectory, parseXtcHeader, type TrajectoryReader, type XtcFrameHeader } from '../../src/trajectory/index.ts';
import { encodeXtcFrame } from './xtc-encoder.ts';
import { fileByteSource, hasTrajectory, missingMessage, trajectoryPath } from './node-source.ts';
import { expectFrameError } from './helpers.ts';

function bytesOf(name: string): Uint8Array {
  const b = readFileSync(trajectoryPath(name));
  return new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
}

/** ATOM/HETATM coordinates per model, parsed independently with string operations. */
function pdbModelsByText(text: string): number[][] {
  const models: number[][] = [];
  let cur: number[] | null = null;
  for (const line of text.split(/\r?\n/)) {
    if (line.startsWith('MODEL')) cur = [];
    else if (line.startsWith('ENDMDL') && cur) {
      models.push(cur);
      cur = null;
    } else if (cur && (line.startsWith('ATOM') || line.startsWith('HETATM'))) {
      cur.push(Number(line.slice(30, 38)), Number(line.slice(38, 46)), Number(line.slice(46, 54)));
    }
  }
  return models;
}

/** A minimal DCD reader for the plain layout (LE, 32-bit markers, no cell, no fixed atoms), written separately. */
function plainDcdFrame(bytes: Uint8Array, frame: number): Float32Array {
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let off = 0;
  for (let rec = 0; rec < 3; rec++) off += dv.getInt32(off, true) + 8;
  const n = dv.getInt32(off - 8, true);
  off += frame * 3 * (4 * n + 8);
  const out = new Float32Array(3 * n);
  for (let k = 0; k < 3; k++) {
    expect(dv.getInt32(off, true)).toBe(4 * n);
    for (let i = 0; i < n; i++) out[3 * i + k] = dv.getFloat32(off + 4 + 4 * i, true);
    off += 4 * n + 8;
  }
  return out;
}

async function randomAccessIsStable(r: TrajectoryReader): Promise<void> {
  const a = Float32Array.from((await r.readFrame(37)).positions);
  const b = await r.readFrame(3);
  const c = await r.readFrame(37);
  expect(Array.from(c.positions)).toEqual(Array.from(a));
  expect(Array.from(b.positions)).not.toEqual(Array.from(a));
}

describe.skipIf(!hasTrajectory('adk_dims.dcd', 'ala3.dcd', 'ala3.pdb'))('real DCD files', () => {
  it('adk_dims.dcd: 3341 atoms, 98 frames, matching an independent reader, plausible bond lengths', async () => {
    const src = fileByteSource(trajectoryPath('adk_dims.dcd'));
    const r = await openTrajectory(src, 'adk_dims.dcd');
    expect(r.format).toBe('dcd');
    expect(r.atomCount).toBe(3341);
    expect(r.frameCount).toBe(98);
    expect(r.timestep).toBeCloseTo(1, 4);
    const bytes = bytesOf('adk_dims.dcd');
    const out = new Float32Array(3 * 3341);
    for (const i of [0, 37, 97]) {
      const f = await r.readFrame(i, out);
      expect(f.positions).toBe(out);
      expect(f.box).toBeNull();
      expect(Array.from(out)).toEqual(Array.from(plainDcdFrame(bytes, i)));
      const d: number[] = [];
      for (let a = 1; a < 3341; a++) d.push(Math.hypot(out[3 * a]! - out[3 * a - 3]!, out[3 * a + 1]! - out[3 * a - 2]!, out[3 * a + 2]! - out[3 * a - 1]!));
      d.sort((x, y) => x - y);
      // Consecutive atoms of a protein are mostly bonded or two bonds apart.
      expect(d[0]).toBeGreaterThan(0.85);
      expect(d[d.length >> 1]).toBeGreaterThan(1);
      expect(d[d.length >> 1]).toBeLessThan(2.2);
      expect(d.filter((x) => x < 2.6).length / d.length).toBeGreaterThan(0.85);
      expect(d[d.length - 1]).toBeLessThan(12);
    }
    await randomAccessIsStable(r);
    // One frame per read, never the file.
    expect(src.largestRead).toBeLessThanOrEqual(3 * (4 * 3341 + 8));
    src.close();
  });

  it('ala3.dcd: 42 atoms, 256 frames, frame 0 equals ala3.pdb; a cut copy keeps its earlier frames', async () => {
    const src = fileByteSource(trajectoryPath('ala3.dcd'), { readInto: false });
    const r = await openTrajectory(src, 'ala3.dcd', { atomCount: 42 });
    expect(r.frameCount).toBe(256);
    const pdb = readFileSync(trajectoryPath('ala3.pdb'), 'utf8').split('\n').filter((l) => l.startsWith('ATOM'));
    expect(pdb.length).toBe(42);
    const f0 = await r.readFrame(0);
    pdb.forEach((l, a) => {
      for (let k = 0; k < 3; k++) expect(Math.abs(Number(l.slice(30 + 8 * k, 38 + 8 * k)) - f0.positions[3 * a + k]!)).toBeLessThanOrEqual(0.0006);
    });
    await randomAccessIsStable(r);

    const full = bytesOf('ala3.dcd');
    const frameBytes = 3 * (4 * 42 + 8);
    const start100 = full.byteLength - 156 * frameBytes;
    const cut = await openTrajectory(memoryByteSource(full.subarray(0, start100 + 300)), 'ala3_cut.dcd');
    expect(cut.frameCount).toBe(100);
    expect(Array.from((await cut.readFrame(99)).positions)).toEqual(Array.from((await r.readFrame(99)).positions));
    await expectFrameError(cut.readFrame(100), { file: 'ala3_cut.dcd', frame: 100, byteOffset: start100, match: /truncated frame/ });
    src.close();
  });
});

describe.skipIf(!hasTrajectory('md.xtc', 'md.gro'))('real XTC file', () => {
  it('md.xtc: 17411 atoms, 51 frames 20 ps apart; frame 0 is md.gro shifted by a constant, within 0.001 nm', async () => {
    const src = fileByteSource(trajectoryPath('md.xtc'));
    const r = await openTrajectory(src, 'md.xtc');
    expect(r.format).toBe('xtc');
    expect(r.atomCount).toBe(17411);
    expect(r.frameCount).toBe(51);
    expect(r.timestep).toBe(20);
    // The index costs about one small read per frame.
    expect(src.reads).toBeLessThanOrEqual(52);
    expect(src.bytesRead).toBeLessThan(16384);
    const gro = await openTrajectory(fileByteSource(trajectoryPath('md.gro')), 'md.gro');
    expect(gro.atomCount).toBe(17411);
    const g = (await gro.readFrame(0)).positions;
    const f0 = await r.readFrame(0);
    expect(f0.time).toBe(0);
    const L = f0.box![0]!;
    expect(Array.from(f0.box!)).toEqual([L, 0, 0, 0, L, 0, 0, 0, L]);
    expect(L).toBeCloseTo(56.064, 4);
    // md.gro is the same configuration translated (and wrapped into the box): find the shift, then
    // every atom must agree to the 0.001 nm precision of both files.
    const shift = [0, 1, 2].map((k) => {
      const counts = new Map<number, number>();
      for (let a = 0; a < 17411; a++) {
        const d = Math.round((f0.positions[3 * a + k]! - g[3 * a + k]!) * 100);
        counts.set(d, (counts.get(d) ?? 0) + 1);
      }
      return [...counts.entries()].sort((p, q) => q[1] - p[1])[0]![0] / 100;
    });
    expect(shift).toEqual([0.25, 0.32, 1.17]);
    let worst = 0;
    let worstWrapped = 0;
    let wrapped = 0;
    for (let a = 0; a < 17411; a++) {
      for (let k = 0; k < 3; k++) {
        let d = f0.positions[3 * a + k]! - g[3 * a + k]! - shift[k]!;
        const images = Math.round(d / L);
        d -= images * L;
        if (images === 0) worst = Math.max(worst, Math.abs(d));
        else {
          wrapped++;
          worstWrapped = Math.max(worstWrapped, Math.abs(d));
        }
      }
    }
    // Both files round to 0.001 nm (0.01 Å); a wrapped coordinate was rounded once more after the
    // shift by a box length that is no multiple of 0.001 nm (5.6064 nm), adding up to 0.0005 nm.
    expect(worst).toBeLessThanOrEqual(0.0101);
    expect(worstWrapped).toBeLessThanOrEqual(0.0151);
    expect(wrapped).toBeLessThan(17411 * 0.1);
    const last = await r.readFrame(50);
    expect(last.time).toBe(1000);
    await randomAccessIsStable(r);
    expect(src.largestRead).toBeLessThanOrEqual(65536);
    src.close();
  });

  it('re-encodes md.xtc frames bit for bit from the decoded coordinates', async () => {
    const bytes = bytesOf('md.xtc');
    let off = 0;
    const frames: number[] = [];
    while (off < bytes.byteLength) {
      frames.push(off);
      off += (parseXtcHeader(bytes.subarray(off, off + 96)) as XtcFrameHeader).frameBytes;
    }
    expect(frames.length).toBe(51);
    for (const i of [0, 1, 25, 50]) {
      const h = parseXtcHeader(bytes.subarray(frames[i]!, frames[i]! + 96)) as XtcFrameHeader;
      const frame = bytes.subarray(frames[i]!, frames[i]! + h.frameBytes);
      const ints = new Int32Array(3 * h.natoms);
      decodeXtcInts(frame.subarray(h.dataOffset), h.compressed!.byteCount, h.natoms, h.compressed!, ints);
      const inv = Math.fround(1 / h.compressed!.precision);
      const x = Float32Array.from(ints, (v) => Math.fround(v * inv));
      const again = encodeXtcFrame({ step: h.step, time: h.time, box: h.box, x, precision: h.compressed!.precision });
      expect(again.byteLength).toBe(frame.byteLength);
      expect(Buffer.compare(Buffer.from(again), Buffer.from(frame))).toBe(0);
    }
  });

  it('decodes a 17k-atom frame in a few ms without allocating positions', async () => {
    const src = fileByteSource(trajectoryPath('md.xtc'));
    const r = await openTrajectory(src, 'md.xtc');
    const out = new Float32Array(3 * r.atomCount);
    for (let i = 0; i < 5; i++) await r.readFrame(i, out); // warm-up
    const t0 = performance.now();
    let rounds = 0;
    for (; rounds < 3; rounds++) for (let i = 0; i < r.frameCount; i++) expect((await r.readFrame(i, out)).positions).toBe(out);
    const ms = (performance.now() - t0) / (rounds * r.frameCount);
    console.log(`md.xtc: ${ms.toFixed(2)} ms per frame (17411 atoms, read + decode)`);
    // Generous bound for a shared, loaded CI machine; typical is 1-2 ms.
    expect(ms).toBeLessThan(50);
    src.close();
  });

  it('a cut copy of md.xtc keeps the frames before the cut', async () => {
    const full = bytesOf('md.xtc');
    const whole = await openTrajectory(memoryByteSource(full), 'md.xtc');
    const offsets: number[] = [];
    let off = 0;
    while (off < full.byteLength) {
      offsets.push(off);
      off += (parseXtcHeader(full.subarray(off, off + 96)) as XtcFrameHeader).frameBytes;
    }
    const cut = await openTrajectory(memoryByteSource(full.subarray(0, offsets[30]! + 1000)), 'md_cut.xtc');
    expect(cut.frameCount).toBe(30);
    expect(Array.from((await cut.readFrame(29)).positions)).toEqual(Array.from((await whole.readFrame(29)).positions));
    await expectFrameError(cut.readFrame(30), { file: 'md_cut.xtc', frame: 30, byteOffset: offsets[30]!, match: /truncated frame/ });
  });
});

describe.skipIf(!hasTrajectory('nmr_neopetrosiamide.pdb'))('real multi-model PDB', () => {
  it('nmr_neopetrosiamide.pdb: 392 atoms, 24 models, as parsed independently', async () => {
    const src = fileByteSource(trajectoryPath('nmr_neopetrosiamide.pdb'));
    const r = await openTrajectory(src, 'nmr_neopetrosiamide.pdb');
    expect(r.format).toBe('pdb');
    expect(r.atomCount).toBe(392);
    expect(r.frameCount).toBe(24);
    const models = pdbModelsByText(readFileSync(trajectoryPath('nmr_neopetrosiamide.pdb'), 'utf8'));
    expect(models.length).toBe(24);
    for (const i of [0, 11, 23]) expect(Array.from((await r.readFrame(i)).positions)).toEqual(models[i]!.map((v) => Math.fround(v)));
    expect(src.largestRead).toBeLessThanOrEqual(1 << 20);
    src.close();
  });
});

if (!hasTrajectory('adk_dims.dcd', 'ala3.dcd', 'ala3.pdb', 'md.xtc', 'md.gro', 'nmr_neopetrosiamide.pdb')) {
  console.warn(missingMessage('adk_dims.dcd', 'ala3.dcd', 'ala3.pdb', 'md.xtc', 'md.gro', 'nmr_neopetrosiamide.pdb'));
}
