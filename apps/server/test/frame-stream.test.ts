/**
 * GET /api/trajectory-frames/<id>: frames in one chunked HTTP response (frame-stream.ts), on a
 * real server on 127.0.0.1 with Node's fetch: record layout, frame order and codec chains,
 * loop, the count, bad queries as JSON errors, a client that stops reading (paused, not
 * buffered without bound) and one that goes away (session and trajectory cleaned up, the
 * server serving on). The record parser here is written from the documented layout, apart
 * from the web app's.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { FrameDecoder, dequantizePositions, frameError, type Frame2 } from '@vizstream/codec';
import { json, tempDir } from './helpers.ts';
import { startTrajectoryServer, syntheticFrames, waitFor, writeDcd, writePsf, type RunningTrajectoryServer } from './trajectories-helpers.ts';

const ATOMS = 40;
const FRAMES = 25;
const BIG_ATOMS = 20_000;
const HIGH_WATER = 256 * 1024;

let srv: RunningTrajectoryServer;
let tmp: ReturnType<typeof tempDir>;
const frames = syntheticFrames(ATOMS, FRAMES);

beforeAll(async () => {
  tmp = tempDir('frame-stream');
  const root = path.join(tmp.dir, 'root');
  mkdirSync(root, { recursive: true });
  writeFileSync(path.join(root, 'tiny.psf'), writePsf(ATOMS));
  writeFileSync(path.join(root, 'tiny_run.dcd'), writeDcd(frames, ATOMS));
  writeFileSync(path.join(root, 'big.psf'), writePsf(BIG_ATOMS));
  writeFileSync(path.join(root, 'big_md.dcd'), writeDcd(syntheticFrames(BIG_ATOMS, 12), BIG_ATOMS));
  srv = await startTrajectoryServer([root], path.join(tmp.dir, 'uploads'), { highWaterBytes: HIGH_WATER, lowWaterBytes: 64 * 1024 });
});

afterEach(async () => {
  await waitFor(() => srv.app.locals.trajectories.sessions.size === 0, 5000, 'stream sessions of the test to close');
});

afterAll(async () => {
  await srv?.close();
  tmp?.remove();
});

type Rec = { kind: 0; bytes: Uint8Array } | { kind: 1; value: any };

/** Splits a whole body into records: u32 LE length, u8 kind, 3 zero bytes, payload. */
function records(body: Uint8Array): Rec[] {
  const out: Rec[] = [];
  const dv = new DataView(body.buffer, body.byteOffset, body.byteLength);
  let p = 0;
  while (p < body.byteLength) {
    expect(body.byteLength - p, `record header at byte ${p}`).toBeGreaterThanOrEqual(8);
    const n = dv.getUint32(p, true);
    const kind = body[p + 4]!;
    expect([body[p + 5], body[p + 6], body[p + 7]]).toEqual([0, 0, 0]);
    expect(p + 8 + n, `record at byte ${p} fits the body`).toBeLessThanOrEqual(body.byteLength);
    const payload = body.slice(p + 8, p + 8 + n);
    if (kind === 0) out.push({ kind: 0, bytes: payload });
    else if (kind === 1) out.push({ kind: 1, value: JSON.parse(new TextDecoder().decode(payload)) });
    else throw new Error(`record kind ${kind} at byte ${p}`);
    p += 8 + n;
  }
  return out;
}

async function stream(query: string, id = 'tiny_run.dcd'): Promise<Response> {
  return fetch(`${srv.base}/api/trajectory-frames/${id}?${query}`);
}

async function wholeStream(query: string, id?: string): Promise<{ res: Response; recs: Rec[] }> {
  const res = await stream(query, id);
  expect(res.status, await res.clone().text().then((t) => t.slice(0, 200))).toBe(200);
  expect(res.headers.get('content-type')).toBe('application/vnd.vizstream.frames');
  return { res, recs: records(new Uint8Array(await res.arrayBuffer())) };
}

function expectWithin(decoded: Float32Array, expected: Float32Array, err: readonly number[]): void {
  for (let i = 0; i < decoded.length; i++) {
    const tol = err[i % 3]! * 1.0001 + Math.abs(expected[i]!) * 2 ** -22;
    if (Math.abs(decoded[i]! - expected[i]!) > tol) throw new Error(`value ${i} off by ${Math.abs(decoded[i]! - expected[i]!)} (tolerance ${tol})`);
  }
}

describe('GET /api/trajectory-frames/<id>', () => {
  it('sends opened, then count frames from `from` in order: a key frame first, deltas after, positions within the error bound', async () => {
    const { recs } = await wholeStream('from=3&count=8&delta=1&keyInterval=5');
    expect(recs[0]).toMatchObject({ kind: 1, value: { op: 'opened', frames: FRAMES, atoms: ATOMS, format: 2 } });
    const bin = recs.filter((r): r is Extract<Rec, { kind: 0 }> => r.kind === 0);
    expect(bin.length).toBe(8);
    expect(recs.length).toBe(9); // no atom table: the socket session has it
    const dec = new FrameDecoder();
    const seen: Frame2[] = bin.map((r) => dec.decode(r.bytes) as Frame2);
    expect(seen.map((f) => f.frameIndex)).toEqual([3, 4, 5, 6, 7, 8, 9, 10]);
    expect(seen[0]!.referenceFrame).toBe(-1);
    expect(seen[1]!.referenceFrame).toBe(3);
    expect(seen[2]!.referenceFrame, 'a key frame every keyInterval frames').toBe(-1); // frame 5
    for (const f of seen) expectWithin(dequantizePositions(f.positions, f.bboxMin, f.bboxMax), frames[f.frameIndex]!, frameError(f));
  });

  it('without count goes to the last frame and ends; with loop it wraps to frame 0 for count frames', async () => {
    const a = await wholeStream('from=21&delta=0');
    const idx = (recs: Rec[]) => recs.filter((r) => r.kind === 0).map((r) => (new FrameDecoder().decode((r as { bytes: Uint8Array }).bytes) as Frame2).frameIndex);
    expect(idx(a.recs)).toEqual([21, 22, 23, 24]);
    const b = await wholeStream('from=22&count=6&loop=1&delta=0');
    expect(idx(b.recs)).toEqual([22, 23, 24, 0, 1, 2]);
  });

  it('format 1 frames come after their JSON frame announcement', async () => {
    const { recs } = await wholeStream('from=0&count=2&format=1');
    expect(recs.map((r) => (r.kind === 1 ? r.value.op : 'binary'))).toEqual(['opened', 'frame', 'binary', 'frame', 'binary']);
    expect(recs[1]).toMatchObject({ kind: 1, value: { op: 'frame', index: 0 } });
  });

  it('rejects bad queries with a JSON error and a proper status, before any frame', async () => {
    const cases: [string, number, RegExp, string?][] = [
      ['count=3', 400, /from \(the first frame index\) is required/],
      ['from=1&bogus=2', 400, /unknown query parameter "bogus"/],
      ['from=-1', 400, /from must be an integer in \[0, /],
      ['from=1.5', 400, /from must be an integer/],
      ['from=0&count=0', 400, /count must be an integer in \[1, 1000000\]/],
      ['from=0&count=2000000', 400, /count must be an integer in \[1, 1000000\]/],
      ['from=0&fps=5000', 400, /fps must be in \[0, 1000\]/],
      ['from=0&delta=maybe', 400, /delta must be 0 or 1/],
      ['from=0&format=3', 400, /format must be 1 or 2, got 3/],
      ['from=0&pack=zip', 400, /codec.pack must be one of varint, bitpack/],
      ['from=0&color=plaid', 400, /color must be one of/],
      ['from=0&from=1', 400, /from must be given once/],
      ['from=25', 416, /frame 25 is out of range \(the trajectory has 25 frames, 0\.\.24\)/],
      ['from=0', 404, /unknown trajectory|not found|no trajectory/i, 'nope.dcd'],
    ];
    for (const [q, status, re, id] of cases) {
      const res = await stream(q, id);
      expect(res.status, q).toBe(status);
      expect((await json(res)).error, q).toMatch(re);
    }
    const post = await fetch(`${srv.base}/api/trajectory-frames/tiny_run.dcd?from=0`, { method: 'POST' });
    expect(post.status).toBe(405);
    expect(post.headers.get('allow')).toBe('GET');
  });

  it('a client that stops reading pauses its session (bounded, not buffered); one that goes away is cleaned up and the server serves on', async () => {
    const ctrl = new AbortController();
    const res = await fetch(`${srv.base}/api/trajectory-frames/big_md.dcd?from=0&loop=1&delta=0`, { signal: ctrl.signal });
    expect(res.status).toBe(200);
    const reader = res.body!.getReader();
    await reader.read(); // a first chunk, then no more reading
    const sessions = srv.app.locals.trajectories.sessions;
    await waitFor(() => [...sessions].some((s) => s.stats().paused), 10_000, 'the unread stream to pause at the high-water mark');
    const st = [...sessions][0]!.stats();
    // each frame is 6 B/atom: the session stopped after a few, not after the loop's million
    expect(st.sent).toBeLessThan(100);
    ctrl.abort();
    await waitFor(() => sessions.size === 0, 5000, 'the aborted stream session to close');
    const again = await wholeStream('from=0&count=2&delta=0');
    expect(again.recs.filter((r) => r.kind === 0).length).toBe(2);
  });
});
