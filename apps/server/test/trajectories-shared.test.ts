/**
 * Trajectory streaming of the shared data (../shared/data/trajectories: adk 3341 atoms × 98 frames,
 * md.xtc, ala3, an NMR ensemble) over a real server on 127.0.0.1. Skipped, with a message, when the
 * data is absent. Prints bytes/frame and ms/frame per format and codec (loopback, this machine).
 */
import { existsSync } from 'node:fs';
import path from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { FrameDecoder, decodeFrame, dequantizePositions, ensureSnappy, frameError, type Frame1, type Frame2 } from '@vizstream/codec';
import { openTrajectory, type TrajectoryReader } from '@vizstream/structure';
import { openFileByteSource, type FileByteSource } from '../src/trajectories/file-source.ts';
import { SHARED_DATA } from '../src/paths.ts';
import { json, tempDir } from './helpers.ts';
import { TestClient, startTrajectoryServer, waitFor, type RunningTrajectoryServer } from './trajectories-helpers.ts';

const DIR = path.join(SHARED_DATA, 'trajectories');
const HAS = existsSync(path.join(DIR, 'adk.psf')) && existsSync(path.join(DIR, 'adk_dims.dcd'));
if (!HAS) console.warn(`[apps/server trajectories] shared trajectories absent (${DIR}): adk streaming tests skipped`);

const ADK_ATOMS = 3341;
const ADK_FRAMES = 98;

describe.skipIf(!HAS)('shared trajectories (adk_dims.dcd + adk.psf)', () => {
  let srv: RunningTrajectoryServer;
  let tmp: ReturnType<typeof tempDir>;
  let source: FileByteSource;
  let reader: TrajectoryReader;
  const expected: Float32Array[] = [];

  beforeAll(async () => {
    tmp = tempDir('traj-shared');
    srv = await startTrajectoryServer([DIR], path.join(tmp.dir, 'uploads'));
    source = await openFileByteSource(path.join(DIR, 'adk_dims.dcd'));
    reader = await openTrajectory(source, 'adk_dims.dcd');
    for (let f = 0; f < reader.frameCount; f++) expected.push((await reader.readFrame(f)).positions.slice());
    await ensureSnappy();
  });

  afterEach(async () => {
    TestClient.terminateAll();
    await waitFor(() => srv.app.locals.trajectories.sessions.size === 0, 5000, 'sessions of the test to close');
  });

  afterAll(async () => {
    await srv?.close();
    await source?.close();
    tmp?.remove();
  });

  it('GET /api/trajectories lists the shared pairs', async () => {
    const list = (await json(await fetch(`${srv.base}/api/trajectories`))) as { id: string }[];
    const byId = new Map(list.map((e) => [e.id, e]));
    expect(byId.get('adk_dims.dcd')).toEqual({ id: 'adk_dims.dcd', topology: 'adk.psf', trajectory: 'adk_dims.dcd', atoms: ADK_ATOMS, frames: ADK_FRAMES, format: 'dcd', topologyFormat: 'psf' });
    expect(byId.get('ala3.dcd')).toMatchObject({ topology: 'ala3.psf', atoms: 42, frames: 256 });
    if (existsSync(path.join(DIR, 'md.xtc'))) expect(byId.get('md.xtc')).toMatchObject({ topology: 'md.gro', atoms: 17411, frames: 51, format: 'xtc' });
    if (existsSync(path.join(DIR, 'nmr_neopetrosiamide.pdb'))) {
      expect(byId.get('nmr_neopetrosiamide.pdb')).toMatchObject({ topology: 'nmr_neopetrosiamide.pdb', atoms: 392, frames: 24, format: 'pdb' });
    }
    // Single-model PDBs and the single-frame GRO are topologies only.
    expect(byId.has('adk_open.pdb')).toBe(false);
    expect(byId.has('md.gro')).toBe(false);
  });

  const variants: { name: string; format: 1 | 2; codec: Record<string, unknown> }[] = [
    { name: 'format 1 (thesis)', format: 1, codec: {} },
    { name: 'format 1 + snappy', format: 1, codec: { snappy: true } },
    { name: 'format 2 raw u16 (key frames only)', format: 2, codec: { delta: false } },
    { name: 'format 2 delta, key every 10', format: 2, codec: { delta: true, keyInterval: 10 } },
    { name: 'format 2 delta + snappy, key every 10', format: 2, codec: { delta: true, keyInterval: 10, snappy: true } },
    { name: 'format 2 delta + snappy, errorBound 0.01 Å', format: 2, codec: { delta: true, keyInterval: 10, snappy: true, errorBound: 0.01 } },
  ];
  const results: { name: string; extraKeys: number; bytesPerFrame: number; msPerFrame: number; maxErr: number }[] = [];

  for (const v of variants) {
    it(`streams all 98 frames, ${v.name}, within the quantization error of the reader`, async () => {
      const c = await TestClient.connect(srv.wsUrl);
      c.send({ op: 'open', trajectory: 'adk_dims.dcd', format: v.format, codec: v.codec });
      const opened = await c.json('opened');
      expect(opened).toMatchObject({ atoms: ADK_ATOMS, frames: ADK_FRAMES, topology: 'adk.psf' });
      await c.binary(); // atom table
      const dec = new FrameDecoder();
      let bytes = 0;
      let maxErr = 0;
      let extraKeys = 0;
      const t0 = performance.now();
      for (let f = 0; f < ADK_FRAMES; f++) {
        c.send({ op: 'next' });
        if (v.format === 1) expect((await c.json('frame')).index).toBe(f);
        const msg = await c.binary();
        bytes += msg.byteLength;
        const frame = v.format === 2 ? (dec.decode(msg) as Frame2) : (decodeFrame(msg) as Frame1);
        if (frame.format === 2) {
          expect(frame.frameIndex).toBe(f);
          // Key frames every 10; any other key frame means the quantization box grew (counted below).
          if (v.codec.delta && f % 10 === 0) expect(frame.referenceFrame).toBe(-1);
          else if (v.codec.delta && frame.referenceFrame === -1) extraKeys++;
          else if (v.codec.delta) expect(frame.referenceFrame).toBe(f - 1);
        }
        const xyz = dequantizePositions(frame.positions, frame.bboxMin, frame.bboxMax);
        const err = frameError(frame);
        const want = expected[f]!;
        for (let i = 0; i < xyz.length; i++) {
          const d = Math.abs(xyz[i]! - want[i]!);
          const tol = err[i % 3]! * 1.0001 + Math.abs(want[i]!) * 2 ** -22;
          if (d > tol) throw new Error(`${v.name}: frame ${f} value ${i} off by ${d} (tolerance ${tol})`);
          if (d > maxErr) maxErr = d;
        }
      }
      const ms = performance.now() - t0;
      c.send({ op: 'next' });
      expect(await c.json('end')).toEqual({ op: 'end', frames: ADK_FRAMES });
      c.close();
      expect(extraKeys).toBeLessThanOrEqual(2);
      if (v.codec.errorBound !== undefined) expect(maxErr).toBeLessThanOrEqual(0.01 + 1e-5);
      results.push({ name: v.name, extraKeys, bytesPerFrame: Math.round(bytes / ADK_FRAMES), msPerFrame: +(ms / ADK_FRAMES).toFixed(3), maxErr: +maxErr.toFixed(5) });
    });
  }

  it('reports bytes/frame and ms/frame per format (loopback)', () => {
    expect(results).toHaveLength(variants.length);
    console.log(`adk_dims.dcd (${ADK_ATOMS} atoms × ${ADK_FRAMES} frames) over 127.0.0.1, request → decoded frame:`);
    console.table(results);
    const raw = results.find((r) => r.name.startsWith('format 2 raw'))!;
    expect(raw.bytesPerFrame).toBe(104 + 6 * ADK_ATOMS + ((104 + 6 * ADK_ATOMS) % 4 ? 4 - ((104 + 6 * ADK_ATOMS) % 4) : 0));
    const thesis = results.find((r) => r.name === 'format 1 (thesis)')!;
    expect(thesis.bytesPerFrame).toBeGreaterThanOrEqual(16 + 16 + 4 + 13 * ADK_ATOMS + 8);
    const delta = results.find((r) => r.name === 'format 2 delta + snappy, key every 10')!;
    expect(delta.bytesPerFrame).toBeLessThan(raw.bytesPerFrame);
  });

  it('two clients keep their own pace on the same trajectory; seek gives a key frame', async () => {
    const slow = await TestClient.connect(srv.wsUrl);
    const fast = await TestClient.connect(srv.wsUrl);
    for (const c of [slow, fast]) {
      c.send({ op: 'open', trajectory: 'adk_dims.dcd', codec: { keyInterval: 10 } });
      await c.json('opened');
      await c.binary();
    }
    slow.send({ op: 'rate', fps: 25, realtime: false });
    const slowDec = new FrameDecoder();
    const fastDec = new FrameDecoder();
    const slowIdx: number[] = [];
    const slowRun = (async () => {
      for (let k = 0; k < 6; k++) {
        slow.send({ op: 'next' });
        slowIdx.push((slowDec.decode(await slow.binary()) as Frame2).frameIndex);
      }
      return performance.now();
    })();
    fast.send({ op: 'seek', index: 45 });
    const fastIdx: number[] = [];
    for (let k = 45; k < ADK_FRAMES; k++) {
      fast.send({ op: 'next' });
      const f = fastDec.decode(await fast.binary()) as Frame2;
      if (k === 45) expect(f.referenceFrame).toBe(-1);
      fastIdx.push(f.frameIndex);
      const xyz = dequantizePositions(f.positions, f.bboxMin, f.bboxMax);
      expect(Math.abs(xyz[0]! - expected[k]![0]!)).toBeLessThanOrEqual(frameError(f)[0]! * 1.001);
    }
    const fastDone = performance.now();
    const slowDone = await slowRun;
    expect(fastIdx).toEqual(Array.from({ length: ADK_FRAMES - 45 }, (_, i) => 45 + i));
    expect(slowIdx).toEqual([0, 1, 2, 3, 4, 5]);
    expect(fastDone).toBeLessThan(slowDone + 2000);
    const stats = await srv.app.locals.trajectories.stats();
    const adk = stats.trajectories.find((t) => t.id === 'adk_dims.dcd')!;
    expect(adk.refs).toBe(2);
    expect(adk.hits).toBeGreaterThan(0); // the read-ahead and the other session's frames were shared
    slow.close();
    fast.close();
  });
});
