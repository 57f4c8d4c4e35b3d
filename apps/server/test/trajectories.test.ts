/**
 * Trajectory streaming over a real server on 127.0.0.1 with real `ws` clients, on synthetic files
 * written here (PSF + DCD, multi-model PDB, multi-frame GRO): listing and pairing, both frame
 * formats, delta chains and key frames, seek, pacing, backpressure with a client that stops
 * reading, clean-up of vanished clients, and invalid messages.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { FrameDecoder, decodeAtomTable, decodeFrame, dequantizePositions, frameError, type Frame1, type Frame2 } from '@vizstream/codec';
import { memoryByteSource, openTrajectory, type TrajectoryReader } from '@vizstream/structure';
import { topologyCandidates } from '../src/trajectories/catalog.ts';
import { json, tempDir } from './helpers.ts';
import {
  SYNTHETIC_ELEMENTS,
  TestClient,
  startTrajectoryServer,
  syntheticFrames,
  waitFor,
  writeDcd,
  writeGroFrames,
  writeMultiModelPdb,
  writePsf,
  type RunningTrajectoryServer,
} from './trajectories-helpers.ts';

const TINY_ATOMS = 40;
const TINY_FRAMES = 25;
const BIG_ATOMS = 20_000;
const BIG_FRAMES = 12;
const HIGH_WATER = 256 * 1024;

let srv: RunningTrajectoryServer;
let tmp: ReturnType<typeof tempDir>;
let root: string;
const tinyFrames = syntheticFrames(TINY_ATOMS, TINY_FRAMES);
let tinyReader: TrajectoryReader;
let jumpFrames: Float32Array[];

beforeAll(async () => {
  tmp = tempDir('traj');
  root = path.join(tmp.dir, 'root');
  mkdirSync(path.join(root, 'sub'), { recursive: true });
  mkdirSync(path.join(root, 'other'), { recursive: true });
  writeFileSync(path.join(root, 'tiny.psf'), writePsf(TINY_ATOMS));
  const dcd = writeDcd(tinyFrames, TINY_ATOMS);
  writeFileSync(path.join(root, 'tiny_run.dcd'), dcd);
  writeFileSync(path.join(root, 'tiny.pdb'), writeMultiModelPdb(tinyFrames.slice(0, 1), TINY_ATOMS)); // one model: a topology, not a trajectory
  writeFileSync(path.join(root, 'models.pdb'), writeMultiModelPdb(tinyFrames.slice(0, 6), TINY_ATOMS));
  writeFileSync(path.join(root, 'sub', 'frames.gro'), writeGroFrames(tinyFrames.slice(0, 5), TINY_ATOMS));
  writeFileSync(path.join(root, 'other', 'wrong.psf'), writePsf(30));
  writeFileSync(path.join(root, 'other', 'wrong.dcd'), dcd); // 40 atoms: no topology with 40 atoms here
  writeFileSync(path.join(root, 'other', 'lonely.dcd'), dcd);
  writeFileSync(path.join(root, 'big.psf'), writePsf(BIG_ATOMS));
  writeFileSync(path.join(root, 'big_md.dcd'), writeDcd(syntheticFrames(BIG_ATOMS, BIG_FRAMES), BIG_ATOMS));
  writeFileSync(path.join(root, 'notes.txt'), 'not a trajectory');
  // Frame 3 (not one of the frames sampled for the quantization box: 0, 2, 4, 6, 8) has an atom 100 Å away.
  const jump = syntheticFrames(TINY_ATOMS, 9);
  jump[3]![3 * 7] += 100;
  jumpFrames = jump;
  writeFileSync(path.join(root, 'jump.psf'), writePsf(TINY_ATOMS));
  writeFileSync(path.join(root, 'jump-run.dcd'), writeDcd(jump, TINY_ATOMS));
  tinyReader = await openTrajectory(memoryByteSource(dcd), 'tiny_run.dcd');
  srv = await startTrajectoryServer([root], path.join(tmp.dir, 'uploads'), {
    highWaterBytes: HIGH_WATER,
    lowWaterBytes: 64 * 1024,
    maxQueuedRequests: 64,
  });
});

afterEach(async () => {
  TestClient.terminateAll();
  await waitFor(() => srv.app.locals.trajectories.sessions.size === 0, 5000, 'sessions of the test to close');
});

afterAll(async () => {
  await srv?.close();
  tmp?.remove();
});

/** Opens a trajectory and returns the `opened` reply and the decoded atom table. */
async function open(c: TestClient, m: Record<string, unknown>): Promise<{ opened: any; table: ReturnType<typeof decodeAtomTable> }> {
  c.send({ op: 'open', ...m });
  const opened = await c.json('opened');
  const table = decodeAtomTable(await c.binary());
  return { opened, table };
}

function expectWithin(decoded: Float32Array, expected: Float32Array, err: readonly number[], what: string): void {
  expect(decoded.length).toBe(expected.length);
  let worst = 0;
  for (let i = 0; i < decoded.length; i++) {
    const tol = err[i % 3]! * 1.0001 + Math.abs(expected[i]!) * 2 ** -22;
    const d = Math.abs(decoded[i]! - expected[i]!);
    if (d > tol) throw new Error(`${what}: value ${i} off by ${d} (tolerance ${tol})`);
    worst = Math.max(worst, d);
  }
  expect(worst).toBeGreaterThanOrEqual(0);
}

async function nextFrameFrom(c: TestClient, dec: FrameDecoder): Promise<Frame2> {
  const f = dec.decode(await c.binary()) as Frame2;
  expect(f.format).toBe(2);
  return f;
}

function maxDiff(a: Float32Array, b: Float32Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

async function nextFrame2(c: TestClient, dec: FrameDecoder, op: Record<string, unknown> = { op: 'next' }): Promise<Frame2> {
  c.send(op);
  const f = dec.decode(await c.binary()) as Frame2;
  expect(f.format).toBe(2);
  return f;
}

describe('GET /api/trajectories', () => {
  it('pairs topologies and trajectories by the documented rule', async () => {
    const res = await fetch(`${srv.base}/api/trajectories`);
    expect(res.status).toBe(200);
    const list = (await json(res)) as { id: string }[];
    list.sort((a, b) => (a.id < b.id ? -1 : 1));
    expect(list).toEqual([
      { id: 'big_md.dcd', topology: 'big.psf', trajectory: 'big_md.dcd', atoms: BIG_ATOMS, frames: BIG_FRAMES, format: 'dcd', topologyFormat: 'psf' },
      { id: 'jump-run.dcd', topology: 'jump.psf', trajectory: 'jump-run.dcd', atoms: TINY_ATOMS, frames: 9, format: 'dcd', topologyFormat: 'psf' },
      { id: 'models.pdb', topology: 'models.pdb', trajectory: 'models.pdb', atoms: TINY_ATOMS, frames: 6, format: 'pdb', topologyFormat: 'pdb' },
      { id: 'sub/frames.gro', topology: 'sub/frames.gro', trajectory: 'sub/frames.gro', atoms: TINY_ATOMS, frames: 5, format: 'gro', topologyFormat: 'gro' },
      { id: 'tiny_run.dcd', topology: 'tiny.psf', trajectory: 'tiny_run.dcd', atoms: TINY_ATOMS, frames: TINY_FRAMES, format: 'dcd', topologyFormat: 'psf' },
    ]);
  });

  it('gives one entry by id, 404 for unknown ones, 400 for bad ids', async () => {
    const one = await json(await fetch(`${srv.base}/api/trajectories/${encodeURIComponent('sub/frames.gro')}`));
    expect(one).toMatchObject({ id: 'sub/frames.gro', frames: 5 });
    const unknown = await fetch(`${srv.base}/api/trajectories/other%2Fwrong.dcd`);
    expect(unknown.status).toBe(404);
    expect((await json(unknown)).error).toMatch(/unknown trajectory "other\/wrong.dcd"/);
    const bad = await fetch(`${srv.base}/api/trajectories/a%2F..%2Fb.dcd`);
    expect(bad.status).toBe(400);
  });

  it('orders topology candidates: exact stem, longest prefix, then format preference', () => {
    const names = ['adk.psf', 'adk.pdb', 'adk_dims.pdb', 'adk_open.pdb', 'adkx.psf', 'md.gro', 'md.pdb'];
    expect(topologyCandidates('adk_dims.dcd', names)).toEqual(['adk_dims.pdb', 'adk.psf', 'adk.pdb']);
    expect(topologyCandidates('md.xtc', names)).toEqual(['md.gro', 'md.pdb']);
    expect(topologyCandidates('md_run-2.trr', ['md.psf', 'md.gro', 'md_run.pdb'])).toEqual(['md_run.pdb', 'md.gro', 'md.psf']);
    expect(topologyCandidates('adkx.dcd', ['adk.psf'])).toEqual([]);
  });
});

describe('format 2 over /ws/trajectory', () => {
  it('opens, sends the atom table, streams every frame with delta chains and key frames', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    const { opened, table } = await open(c, { trajectory: 'tiny_run.dcd', format: 2, codec: { delta: true, keyInterval: 5 }, color: 'chain' });
    expect(opened).toMatchObject({ op: 'opened', trajectory: 'tiny_run.dcd', topology: 'tiny.psf', atoms: TINY_ATOMS, frames: TINY_FRAMES, format: 2, box: null });
    expect(opened.codec).toEqual({ delta: true, snappy: false, keyInterval: 5, errorBound: null, pack: 'varint' });
    expect(opened.timestep).toBeCloseTo(0.5 * 0.04888821, 6);
    expect(table.atomCount).toBe(TINY_ATOMS);
    expect(table.frameCount).toBe(TINY_FRAMES);
    expect(table.keyInterval).toBe(5);
    expect(table.chainIds).toEqual(['PROA', 'PROB']);
    expect(Array.from(table.chainIndex.slice(0, 21))).toEqual([...Array(20).fill(0), 1]);
    expect(Array.from(table.element.slice(0, 10))).toEqual(SYNTHETIC_ELEMENTS);
    expect(table.radii[0]).toBeCloseTo(1.55, 5); // N
    expect(Array.from(table.colors.slice(0, 4))).not.toEqual(Array.from(table.colors.slice(80, 84))); // chain colours differ

    const dec = new FrameDecoder();
    for (let f = 0; f < TINY_FRAMES; f++) {
      const frame = await nextFrame2(c, dec);
      expect(frame.frameIndex).toBe(f);
      expect(frame.referenceFrame).toBe(f % 5 === 0 ? -1 : f - 1);
      expect(frame.chain).toEqual(f % 5 === 0 ? ['quantize-u16'] : ['quantize-u16', 'delta', 'zigzag-varint']);
      expect(frame.time).toBeCloseTo(f * 0.5 * 0.04888821, 6);
      const xyz = dequantizePositions(frame.positions, frame.bboxMin, frame.bboxMax);
      expectWithin(xyz, tinyFrames[f]!, frameError(frame), `frame ${f} vs generated`);
      expectWithin(xyz, (await tinyReader.readFrame(f)).positions, frameError(frame), `frame ${f} vs reader`);
    }
    c.send({ op: 'next' });
    expect(await c.json('end')).toEqual({ op: 'end', frames: TINY_FRAMES });
    c.close();
  });

  it('seek and frame N give a fresh key frame, then deltas continue from there', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    await open(c, { trajectory: 'tiny_run.dcd', codec: { keyInterval: 10 } });
    const dec = new FrameDecoder();
    expect((await nextFrame2(c, dec)).referenceFrame).toBe(-1);
    expect((await nextFrame2(c, dec)).referenceFrame).toBe(0);
    c.send({ op: 'seek', index: 17 }); // not a key frame (17 % 10 != 0)
    let f = await nextFrame2(c, dec);
    expect([f.frameIndex, f.referenceFrame]).toEqual([17, -1]);
    f = await nextFrame2(c, dec);
    expect([f.frameIndex, f.referenceFrame]).toEqual([18, 17]);
    expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[18]!, frameError(f), 'frame 18 after seek');
    f = await nextFrame2(c, dec, { op: 'frame', index: 3 });
    expect([f.frameIndex, f.referenceFrame]).toEqual([3, -1]);
    f = await nextFrame2(c, dec);
    expect([f.frameIndex, f.referenceFrame]).toEqual([4, 3]);
    expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[4]!, frameError(f), 'frame 4 after frame 3');
    // Asking for the frame just sent again: a key frame (the encoder never codes a frame against itself).
    f = await nextFrame2(c, dec, { op: 'frame', index: 4 });
    expect([f.frameIndex, f.referenceFrame]).toEqual([4, -1]);
    c.close();
  });

  it('grows the quantization box for a frame outside it, with a key frame in every session', async () => {
    const a = await TestClient.connect(srv.wsUrl);
    const b = await TestClient.connect(srv.wsUrl);
    const { opened } = await open(a, { trajectory: 'jump-run.dcd', codec: { keyInterval: 100 } });
    await open(b, { trajectory: 'jump-run.dcd', codec: { keyInterval: 100 } });
    expect(opened.bboxMax[0]).toBeLessThan(50);
    const da = new FrameDecoder();
    const db = new FrameDecoder();
    const refs: number[] = [];
    expect((await nextFrame2(b, db)).referenceFrame).toBe(-1); // b reads frames 0 and 1 in the first box
    expect((await nextFrame2(b, db)).referenceFrame).toBe(0);
    for (let f = 0; f < 5; f++) {
      const fr = await nextFrame2(a, da);
      refs.push(fr.referenceFrame);
      expectWithin(dequantizePositions(fr.positions, fr.bboxMin, fr.bboxMax), jumpFrames[f]!, frameError(fr), `jump frame ${f}`);
      if (f >= 3) expect(fr.bboxMax[0]).toBeGreaterThan(100);
    }
    expect(refs).toEqual([-1, 0, 1, -1, 3]);
    // b was at frame 1 when the box grew: its next frame is a key frame in the new box.
    const b2 = await nextFrame2(b, db);
    expect([b2.frameIndex, b2.referenceFrame]).toEqual([2, -1]);
    expect(b2.bboxMax[0]).toBeGreaterThan(100);
    expectWithin(dequantizePositions(b2.positions, b2.bboxMin, b2.bboxMax), jumpFrames[2]!, frameError(b2), 'b frame 2');
    expect((await nextFrame2(b, db)).referenceFrame).toBe(2);
    a.close();
    b.close();
  });

  it('honours delta: false, snappy and errorBound', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    const { opened, table } = await open(c, { trajectory: 'tiny_run.dcd', codec: { delta: false, snappy: true, errorBound: 0.01 } });
    expect(opened.codec).toEqual({ delta: false, snappy: true, keyInterval: 0, errorBound: 0.01, pack: 'varint' });
    expect(table.keyInterval).toBe(0);
    const dec = new FrameDecoder();
    for (let k = 0; k < 3; k++) {
      const f = await nextFrame2(c, dec);
      expect(f.referenceFrame).toBe(-1);
      expect(f.chain).toEqual(['quantize-u16', 'snappy']);
      // the step is 2e less the float32 rounding of decoded positions: Float32 output within 0.01 Å
      const err = frameError(f);
      expect(err[0]).toBeLessThan(0.01);
      expect(err[0]).toBeGreaterThan(0.0099);
      expect(maxDiff(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[k]!)).toBeLessThanOrEqual(0.01);
    }
    c.close();
    const d = await TestClient.connect(srv.wsUrl);
    await open(d, { trajectory: 'tiny_run.dcd', codec: { snappy: true, keyInterval: 4 } });
    const dec2 = new FrameDecoder();
    for (let k = 0; k < 6; k++) {
      const f = await nextFrame2(d, dec2);
      expect(f.chain).toEqual(k % 4 === 0 ? ['quantize-u16', 'snappy'] : ['quantize-u16', 'delta', 'zigzag-varint', 'snappy']);
      expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[k]!, frameError(f), `snappy delta frame ${k}`);
    }
    d.close();
  });

  it('codec.pack bitpack: chain [1,5,6] for key and delta frames (+ snappy), Float32 error within errorBound', async () => {
    for (const snappy of [false, true]) {
      const c = await TestClient.connect(srv.wsUrl);
      const { opened } = await open(c, { trajectory: 'tiny_run.dcd', codec: { pack: 'bitpack', keyInterval: 4, errorBound: 0.02, snappy } });
      expect(opened.codec).toEqual({ delta: true, snappy, keyInterval: 4, errorBound: 0.02, pack: 'bitpack' });
      const dec = new FrameDecoder();
      for (let k = 0; k < 9; k++) {
        const f = await nextFrame2(c, dec);
        expect(f.chain).toEqual(['quantize-u16', 'predict', 'bitpack', ...(snappy ? ['snappy'] : [])]);
        if (k % 4 === 0) expect([f.referenceFrame, f.predictor]).toEqual([-1, 'spatial']);
        if (f.referenceFrame >= 0) expect(['temporal', 'hybrid']).toContain(f.predictor);
        expect(maxDiff(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[k]!), `frame ${k}`).toBeLessThanOrEqual(0.02);
      }
      // a jump: a fresh (spatial) key frame, then deltas again
      let f = await nextFrame2(c, dec, { op: 'frame', index: 20 });
      expect([f.frameIndex, f.referenceFrame, f.predictor]).toEqual([20, -1, 'spatial']);
      f = await nextFrame2(c, dec);
      expect(f.frameIndex).toBe(21);
      expect(maxDiff(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[21]!)).toBeLessThanOrEqual(0.02);
      c.close();
    }
  });

  it('streams multi-model PDB and multi-frame GRO files, loop wraps to frame 0', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    const { opened } = await open(c, { trajectory: 'models.pdb', loop: true });
    expect(opened).toMatchObject({ atoms: TINY_ATOMS, frames: 6, topology: 'models.pdb' });
    const pdbReader = await openTrajectory(memoryByteSource(readFileSync(path.join(root, 'models.pdb'))), 'models.pdb');
    const dec = new FrameDecoder();
    const seen: number[] = [];
    for (let k = 0; k < 8; k++) {
      const f = await nextFrame2(c, dec);
      seen.push(f.frameIndex);
      expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), (await pdbReader.readFrame(f.frameIndex)).positions, frameError(f), `model ${f.frameIndex}`);
    }
    expect(seen).toEqual([0, 1, 2, 3, 4, 5, 0, 1]);
    const { opened: gro } = await open(c, { trajectory: 'sub/frames.gro' }); // a second open replaces the session
    expect(gro).toMatchObject({ trajectory: 'sub/frames.gro', frames: 5 });
    expect(gro.box).toHaveLength(9);
    expect(gro.box[0]).toBeCloseTo(50, 6);
    const dec2 = new FrameDecoder();
    const f = await nextFrame2(c, dec2);
    expect(f.frameIndex).toBe(0);
    expect(f.time).toBeCloseTo(0, 6);
    const f1 = await nextFrame2(c, dec2);
    expect(f1.time).toBeCloseTo(2, 6);
    // GRO has 3 decimals in nm: positions agree with the generator to 0.005 Å plus quantization.
    const xyz = dequantizePositions(f1.positions, f1.bboxMin, f1.bboxMax);
    const err = frameError(f1).map((e) => e + 0.0051);
    expectWithin(xyz, tinyFrames[1]!, err, 'gro frame 1');
    await waitFor(async () => (await srv.app.locals.trajectories.stats()).sessions.length === 1, 2000, 'one session after re-open');
    c.close();
  });
});

describe('open with a topology', () => {
  it('pairs the named topology file; bad names get an error naming them and the socket stays usable', async () => {
    const other = await TestClient.connect(srv.wsUrl);
    await open(other, { trajectory: 'tiny_run.dcd' });
    const otherDec = new FrameDecoder();
    let otherIndex = 0;
    const otherNext = async (): Promise<void> => {
      expect((await nextFrame2(other, otherDec)).frameIndex).toBe(otherIndex++);
    };
    const c = await TestClient.connect(srv.wsUrl);
    const { opened, table } = await open(c, { trajectory: 'tiny_run.dcd', topology: 'tiny.pdb' });
    expect(opened).toMatchObject({ trajectory: 'tiny_run.dcd', topology: 'tiny.pdb', atoms: TINY_ATOMS });
    expect(table.atomCount).toBe(TINY_ATOMS);
    const f = await nextFrame2(c, new FrameDecoder());
    expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), tinyFrames[0]!, frameError(f), 'frame 0 with tiny.pdb');
    await otherNext();
    const cases: [unknown, RegExp][] = [
      ['nope.psf', /unknown topology "nope\.psf"/],
      ['../tiny.psf', /invalid path segment/],
      ['notes.txt', /topology "notes\.txt" is not a topology file/],
      ['other/wrong.psf', /topology "other\/wrong\.psf" has 30 atoms, trajectory "tiny_run\.dcd" has 40/],
      ['', /topology must be a topology file name/],
      [7, /topology must be a topology file name/],
    ];
    for (const [topology, re] of cases) {
      c.send({ op: 'open', trajectory: 'tiny_run.dcd', topology });
      const e = await c.json('error');
      expect(e.request).toBe('open');
      expect(e.message).toMatch(re);
      await otherNext();
    }
    // The same socket opens again; null means the catalog's pairing.
    const again = await open(c, { trajectory: 'tiny_run.dcd', topology: null });
    expect(again.opened.topology).toBe('tiny.psf');
    expect((await nextFrame2(c, new FrameDecoder())).frameIndex).toBe(0);
    await otherNext();
    c.close();
    other.close();
  });
});

describe('format 1 (thesis layout)', () => {
  it('sends a frame header and the Figure 5.2 body, radii and colours from the topology', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    const { opened, table } = await open(c, { trajectory: 'tiny_run.dcd', format: 1 });
    expect(opened.codec).toEqual({ delta: false, snappy: false, keyInterval: 0, errorBound: null, pack: 'varint' });
    for (const index of [0, 1, 9]) {
      c.send(index === 9 ? { op: 'frame', index } : { op: 'next' });
      const meta = await c.json('frame');
      expect(meta.index).toBe(index);
      expect(meta.time).toBeCloseTo(index * 0.5 * 0.04888821, 6);
      const bytes = await c.binary();
      expect(meta.bytes).toBe(bytes.byteLength);
      const f = decodeFrame(bytes) as Frame1;
      expect(f.format).toBe(1);
      expect(f.atomCount).toBe(TINY_ATOMS);
      expect(f.vertexCount).toBe(0);
      const xyz = dequantizePositions(f.positions, f.bboxMin, f.bboxMax);
      expectWithin(xyz, tinyFrames[index]!, frameError(f), `thesis frame ${index}`);
      expect(Array.from(f.radii)).toEqual(Array.from(table.radii));
      for (let i = 0; i < TINY_ATOMS; i++) {
        expect([f.colors[3 * i], f.colors[3 * i + 1], f.colors[3 * i + 2]]).toEqual([table.colors[4 * i], table.colors[4 * i + 1], table.colors[4 * i + 2]]);
      }
    }
    c.send({ op: 'close' });
    expect(await c.json('closed')).toEqual({ op: 'closed' });
    c.send({ op: 'next' });
    expect((await c.json('error')).message).toMatch(/no trajectory is open/);
    c.close();
  });
});

describe('pacing', () => {
  it('realtime skips frames to keep pace with a slow client; the jumps are key frames', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    await open(c, { trajectory: 'tiny_run.dcd', codec: { keyInterval: 100 } });
    c.send({ op: 'rate', fps: 20, realtime: true });
    const dec = new FrameDecoder();
    const got: Frame2[] = [];
    for (let k = 0; k < 4; k++) {
      got.push(await nextFrame2(c, dec));
      await new Promise((r) => setTimeout(r, 160)); // ~3 frame periods
    }
    const idx = got.map((f) => f.frameIndex);
    expect(idx[0]).toBe(0);
    for (let k = 1; k < idx.length; k++) {
      expect(idx[k]! - idx[k - 1]!).toBeGreaterThanOrEqual(2);
      expect(got[k]!.referenceFrame).toBe(-1);
    }
    const stats = (await srv.app.locals.trajectories.stats()).sessions.find((s) => s.trajectory === 'tiny_run.dcd')!;
    expect(stats.skipped).toBeGreaterThan(0);
    c.close();
  });

  it('fps without realtime paces consecutive frames and skips none', async () => {
    const c = await TestClient.connect(srv.wsUrl);
    await open(c, { trajectory: 'tiny_run.dcd' });
    c.send({ op: 'rate', fps: 40, realtime: false });
    const dec = new FrameDecoder();
    for (let k = 0; k < 5; k++) c.send({ op: 'next' });
    const t0 = performance.now();
    const idx: number[] = [];
    for (let k = 0; k < 5; k++) idx.push((dec.decode(await c.binary()) as Frame2).frameIndex);
    const ms = performance.now() - t0;
    expect(idx).toEqual([0, 1, 2, 3, 4]);
    expect(ms).toBeGreaterThanOrEqual(4 * 25 * 0.8); // 4 periods of 25 ms after the first frame
    c.send({ op: 'rate', fps: 0, realtime: false });
    const f = await nextFrame2(c, dec);
    expect([f.frameIndex, f.referenceFrame]).toEqual([5, 4]);
    c.close();
  });
});

describe('several clients, backpressure, clean-up', () => {
  it('a client that stops reading is paused without blocking another one', async () => {
    const service = srv.app.locals.trajectories;
    const slow = await TestClient.connect(srv.wsUrl);
    await open(slow, { trajectory: 'big_md.dcd', format: 1, loop: true });
    slow.ws.pause(); // stop reading the socket: the kernel buffers fill, then the server's
    const slowStats = async () => (await service.stats()).sessions.find((s) => s.format === 1 && s.trajectory === 'big_md.dcd');
    let requested = 0;
    const deadline = Date.now() + 20_000;
    while (!(await slowStats())?.paused) {
      if (Date.now() > deadline || requested > 3000) throw new Error(`the slow session never paused (${requested} requests)`);
      const s = await slowStats();
      if (s !== undefined && s.queued < 32) {
        for (let k = 0; k < 16; k++) slow.send({ op: 'next' });
        requested += 16;
      }
      await new Promise((r) => setTimeout(r, 20));
    }
    const paused = (await slowStats())!;
    const frameBytes = 24 + 13 * BIG_ATOMS + 12;
    expect(paused.bufferedAmount).toBeGreaterThan(HIGH_WATER);
    expect(paused.bufferedAmount).toBeLessThanOrEqual(HIGH_WATER + frameBytes + 1024);

    // Meanwhile another client gets every frame, quickly.
    const fast = await TestClient.connect(srv.wsUrl);
    const t0 = performance.now();
    await open(fast, { trajectory: 'big_md.dcd', format: 2 });
    const dec = new FrameDecoder();
    const big = syntheticFrames(BIG_ATOMS, BIG_FRAMES);
    for (let f = 0; f < BIG_FRAMES; f++) {
      const fr = await nextFrame2(fast, dec);
      expect(fr.frameIndex).toBe(f);
      expectWithin(dequantizePositions(fr.positions, fr.bboxMin, fr.bboxMax), big[f]!, frameError(fr), `fast frame ${f}`);
    }
    const fastMs = performance.now() - t0;
    expect(fastMs).toBeLessThan(10_000);
    const still = (await slowStats())!;
    expect(still.paused).toBe(true);
    expect(still.bufferedAmount).toBeLessThanOrEqual(HIGH_WATER + frameBytes + 1024);
    fast.close();

    // The slow client reads again: the session resumes and answers every request, in order.
    slow.ws.resume();
    await waitFor(async () => {
      const s = await slowStats();
      return s !== undefined && s.queued === 0 && !s.paused && slow.messages.filter((m) => m.kind === 'binary').length === s.sent;
    }, 20_000, 'the slow client to catch up');
    const s = (await slowStats())!;
    expect(s.sent).toBe(requested);
    const metas = slow.messages.filter((m) => m.kind === 'json').map((m) => (m as { value: any }).value);
    expect(metas.every((m) => m.op === 'frame')).toBe(true);
    expect(metas.map((m) => m.index).slice(0, 14)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 1]);
    const lastBinary = slow.messages.filter((m) => m.kind === 'binary').at(-1) as { bytes: Uint8Array };
    const last = decodeFrame(lastBinary.bytes) as Frame1;
    const lastIndex = metas.at(-1)!.index as number;
    expectWithin(dequantizePositions(last.positions, last.bboxMin, last.bboxMax), big[lastIndex]!, frameError(last), 'slow client last frame');
    slow.close();
    await waitFor(() => service.sessions.size === 0, 5000, 'sessions to close');
  });

  it('a client that vanishes mid-stream is cleaned up (session, trajectory, connection)', async () => {
    const service = srv.app.locals.trajectories;
    const c = await TestClient.connect(srv.wsUrl);
    await open(c, { trajectory: 'big_md.dcd' });
    for (let k = 0; k < 8; k++) c.send({ op: 'next' });
    await c.binary();
    expect(service.sessions.size).toBe(1);
    c.ws.terminate(); // no close handshake
    await waitFor(() => service.sessions.size === 0 && srv.sockets.connections.size === 0, 5000, 'the session to go');
    await waitFor(async () => (await service.stats()).trajectories.length === 0, 5000, 'the trajectory to close (idleCloseMs 0)');
  });
});

describe('heartbeat', () => {
  it('drops a client that stops answering pings and cleans its session up', async () => {
    const hb = await startTrajectoryServer([root], path.join(tmp.dir, 'uploads-hb'), { pingIntervalMs: 300 }); // generous: on a loaded 2-core machine a live client must still answer within one interval
    try {
      const service = hb.app.locals.trajectories;
      const mute = await TestClient.connect(hb.wsUrl, { autoPong: false });
      const alive = await TestClient.connect(hb.wsUrl);
      await open(mute, { trajectory: 'tiny_run.dcd' });
      await open(alive, { trajectory: 'tiny_run.dcd' });
      expect(service.sessions.size).toBe(2);
      expect((await mute.closed).code).toBe(1006); // terminated after a missed pong
      await waitFor(() => service.sessions.size === 1 && hb.sockets.connections.size === 1, 5000, 'the mute session to go');
      await new Promise((r) => setTimeout(r, 1000)); // several ping rounds: the answering client stays
      alive.send({ op: 'next' });
      expect(decodeFrame(await alive.binary()).format).toBe(2);
      alive.close();
      await waitFor(() => service.sessions.size === 0, 5000, 'sessions to close');
    } finally {
      await hb.close();
    }
  });
});

describe('invalid messages', () => {
  it('get error replies; the socket, the server and other sessions carry on', async () => {
    const good = await TestClient.connect(srv.wsUrl);
    await open(good, { trajectory: 'tiny_run.dcd' });
    const bad = await TestClient.connect(srv.wsUrl);
    const cases: [unknown, RegExp][] = [
      ['{not json', /invalid JSON/],
      ['[1,2]', /JSON object/],
      [{ nop: 1 }, /missing "op"/],
      [{ op: 'fly' }, /unknown op "fly"/],
      [{ op: 'next' }, /no trajectory is open/],
      [{ op: 'open', trajectory: 'nope.dcd' }, /unknown trajectory "nope.dcd"/],
      [{ op: 'open', trajectory: '../secret.dcd' }, /invalid path segment/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', format: 3 }, /format must be 1 or 2/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', codec: { keyInterval: 0 } }, /keyInterval/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', codec: { errorBound: -1 } }, /errorBound/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', codec: { pack: 'zip' } }, /codec\.pack must be one of varint, bitpack, got "zip"/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', color: 'rainbow' }, /color must be one of/],
      [{ op: 'open', trajectory: 'tiny_run.dcd', extra: 1 }, /unknown field "extra"/],
      [{ op: 'frame', index: -1 }, /index must be an integer >= 0/],
      [{ op: 'frame', index: 1.5 }, /index must be an integer >= 0/],
      [{ op: 'rate', fps: 'fast' }, /fps must be a number/],
    ];
    const goodDec = new FrameDecoder();
    let goodIndex = 0;
    const goodNext = async (): Promise<void> => {
      good.send({ op: 'next' }); // the other session keeps streaming in between
      expect((await nextFrameFrom(good, goodDec)).frameIndex).toBe(goodIndex++);
    };
    for (const [m, re] of cases) {
      bad.send(m);
      const e = await bad.json('error');
      expect(e.message).toMatch(re);
      await goodNext();
    }
    bad.ws.send(new Uint8Array([1, 2, 3]));
    expect((await bad.json('error')).message).toMatch(/binary messages are not accepted/);
    // Out-of-range indices once a trajectory is open.
    await open(bad, { trajectory: 'tiny_run.dcd', loop: true });
    bad.send({ op: 'frame', index: TINY_FRAMES });
    expect((await bad.json('error')).message).toMatch(/index 25 out of range \(the trajectory has 25 frames/);
    bad.send({ op: 'seek', index: 1000 });
    expect(await bad.json('error')).toMatchObject({ request: 'seek' });
    bad.send({ op: 'next' });
    expect((decodeFrame(await bad.binary()) as Frame2).frameIndex).toBe(0);
    // Too many queued requests: at 1 fps the second `next` waits a second, the queue fills up.
    bad.send({ op: 'rate', fps: 1 });
    for (let k = 0; k < 70; k++) bad.send({ op: 'next' });
    let frames = 0;
    let errors = 0;
    while (errors < 70 - 64 - 2) {
      const m = await bad.recv();
      if (m.kind === 'binary') frames++;
      else {
        expect(m.value.message).toMatch(/64 requests already queued \(limit 64\)/);
        errors++;
      }
    }
    expect(frames).toBeLessThanOrEqual(1);
    bad.send({ op: 'rate', fps: 0 }); // unpaced again: the queue drains at once
    while (frames + errors < 70) {
      const m = await bad.recv();
      if (m.kind === 'binary') frames++;
      else {
        expect(m.value.message).toMatch(/requests already queued/);
        errors++;
      }
    }
    expect(frames).toBe(70 - errors);
    expect(frames).toBeGreaterThanOrEqual(64);
    // An oversized message closes that socket (1009) and nothing else.
    bad.send(JSON.stringify({ op: 'next', pad: 'x'.repeat(70_000) }));
    expect((await bad.closed).code).toBe(1009);
    await goodNext();
    const again = await TestClient.connect(srv.wsUrl);
    await open(again, { trajectory: 'tiny_run.dcd' });
    again.close();
    good.close();
  });

  it('other upgrade paths are refused with 404', async () => {
    const c = TestClient.connect(srv.wsUrl.replace('/ws/trajectory', '/ws/other'));
    await expect(c).rejects.toThrow(/404/);
  });
});
