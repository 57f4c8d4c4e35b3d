/**
 * `GET /api/trajectory-frames/<id>?from=K&count=N&...`: consecutive frames of one trajectory in
 * one chunked HTTP response, for wire-speed playback. The frames are the same binary messages as
 * on `/ws/trajectory` (format 1 or 2, same codec chains), made by the same Session (per-client
 * encoder, delta chain from a key frame at `from`, server read-ahead, the high/low-water pause),
 * only carried by HTTP: Chromium delivers a streamed fetch body about 10× faster than WebSocket
 * messages on this machine's loopback (150–480 MB/s against 12–30 MB/s, 6 MB messages), and
 * a 1 M-atom frame is 5.75 MB.
 *
 * Body: a sequence of records, each
 *
 *   offset size  field
 *        0    4  u32 LE  payload length P in bytes
 *        4    1  u8      kind: 0 = binary message (docs/wire-format.md), 1 = JSON text (UTF-8)
 *        5    3  zero
 *        8    P  payload
 *
 * The JSON records are the socket's replies: `opened` first (no atom table: the client has it
 * from its socket session), `frame` announcements before format 1 frames, `end` when a
 * non-looping stream passes the last frame, `error` (then the body ends). The body ends after
 * `count` frames. Flow control is TCP's: a client that stops reading stops the session at the
 * high-water mark; closing the request stops it at once.
 *
 * Query (all but `from` optional): from (frame index), count (1..1e6, default: to the end, or
 * 1e6 when looping), loop (0|1), fps (0..1000, 0 = unpaced), format (1|2), delta, snappy (0|1),
 * keyInterval, errorBound (Å), pack (varint|bitpack), color, topology: the fields of the
 * socket's `open` (protocol.ts), validated the same way; anything else is a 400.
 */
import type { Request, Response } from 'express';
import { HttpError } from '../http-error.ts';
import { MAX_FPS, ProtocolError, parseClientMessage, type OpenRequest } from './protocol.ts';
import { Session, type FrameSink } from './session.ts';
import type { TrajectoryService } from './service.ts';

export const FRAME_STREAM_PATH = '/api/trajectory-frames';
export const FRAME_RECORD_HEADER = 8;
export const FrameRecordKind = { binary: 0, json: 1 } as const;
export const MAX_STREAM_FRAMES = 1_000_000;

const QUERY_KEYS = ['from', 'count', 'loop', 'fps', 'format', 'delta', 'snappy', 'keyInterval', 'errorBound', 'pack', 'color', 'topology'] as const;

export interface StreamQuery {
  open: OpenRequest;
  from: number;
  count: number | null;
  fps: number;
}

function one(q: Request['query'], key: string): string | undefined {
  const v = q[key];
  if (v === undefined) return undefined;
  if (typeof v !== 'string') throw new HttpError(400, `query parameter ${key} must be given once`);
  return v;
}

function integer(text: string, key: string, min: number, max: number): number {
  const v = Number(text);
  if (!/^\d+$/.test(text) || !Number.isSafeInteger(v) || v < min || v > max) throw new HttpError(400, `${key} must be an integer in [${min}, ${max}], got ${JSON.stringify(text.slice(0, 40))}`);
  return v;
}

function flag(text: string | undefined, key: string): boolean | undefined {
  if (text === undefined) return undefined;
  if (text === '1' || text === 'true') return true;
  if (text === '0' || text === 'false') return false;
  throw new HttpError(400, `${key} must be 0 or 1, got ${JSON.stringify(text.slice(0, 40))}`);
}

function number(text: string | undefined, key: string): number | undefined {
  if (text === undefined) return undefined;
  const v = Number(text);
  if (text.trim() === '' || !Number.isFinite(v)) throw new HttpError(400, `${key} must be a number, got ${JSON.stringify(text.slice(0, 40))}`);
  return v;
}

/** The query -> an `open` request (checked by the socket protocol's own parser) + the range. */
export function parseStreamQuery(id: string, q: Request['query']): StreamQuery {
  for (const k of Object.keys(q)) if (!(QUERY_KEYS as readonly string[]).includes(k)) throw new HttpError(400, `unknown query parameter ${JSON.stringify(k.slice(0, 40))} (known: ${QUERY_KEYS.join(', ')})`);
  const fromText = one(q, 'from');
  if (fromText === undefined) throw new HttpError(400, 'from (the first frame index) is required');
  const from = integer(fromText, 'from', 0, Number.MAX_SAFE_INTEGER);
  const countText = one(q, 'count');
  const count = countText === undefined ? null : integer(countText, 'count', 1, MAX_STREAM_FRAMES);
  const fpsText = one(q, 'fps');
  const fps = fpsText === undefined ? 0 : number(fpsText, 'fps')!;
  if (!(fps >= 0 && fps <= MAX_FPS)) throw new HttpError(400, `fps must be in [0, ${MAX_FPS}] (0 = unpaced), got ${fps}`);
  const codec: Record<string, unknown> = {};
  const delta = flag(one(q, 'delta'), 'delta');
  if (delta !== undefined) codec.delta = delta;
  const snappy = flag(one(q, 'snappy'), 'snappy');
  if (snappy !== undefined) codec.snappy = snappy;
  const keyInterval = number(one(q, 'keyInterval'), 'keyInterval');
  if (keyInterval !== undefined) codec.keyInterval = keyInterval;
  const errorBound = number(one(q, 'errorBound'), 'errorBound');
  if (errorBound !== undefined) codec.errorBound = errorBound;
  const pack = one(q, 'pack');
  if (pack !== undefined) codec.pack = pack;
  const msg: Record<string, unknown> = { op: 'open', trajectory: id, codec };
  const format = number(one(q, 'format'), 'format');
  if (format !== undefined) msg.format = format;
  const loop = flag(one(q, 'loop'), 'loop');
  if (loop !== undefined) msg.loop = loop;
  const color = one(q, 'color');
  if (color !== undefined) msg.color = color;
  const topology = one(q, 'topology');
  if (topology !== undefined) msg.topology = topology;
  let open: OpenRequest;
  try {
    open = parseClientMessage(JSON.stringify(msg)) as OpenRequest;
  } catch (e) {
    if (e instanceof ProtocolError) throw new HttpError(400, e.message.replace(/^open: /, ''));
    throw e;
  }
  return { open, from, count, fps };
}

/** One record's 8-byte header. */
function recordHeader(kind: number, length: number): Buffer {
  const h = Buffer.alloc(FRAME_RECORD_HEADER);
  h.writeUInt32LE(length, 0);
  h[4] = kind;
  return h;
}

/** A Session's messages as records of the response body (layout above). */
class ResponseSink implements FrameSink {
  onBinary: (() => void) | null = null;
  onJson: ((op: string) => void) | null = null;
  constructor(private readonly res: Response) {}
  get readyState(): number {
    return this.res.destroyed || this.res.writableEnded ? 3 : 1;
  }
  get bufferedAmount(): number {
    return this.res.writableLength;
  }
  send(data: string): void;
  send(data: Uint8Array, opts: { binary: boolean }): void;
  send(data: string | Uint8Array): void {
    if (this.readyState !== 1) return;
    const binary = typeof data !== 'string';
    const payload = binary ? Buffer.from(data.buffer, data.byteOffset, data.byteLength) : Buffer.from(data, 'utf8');
    this.res.cork();
    this.res.write(recordHeader(binary ? FrameRecordKind.binary : FrameRecordKind.json, payload.byteLength));
    this.res.write(payload);
    process.nextTick(() => this.res.uncork());
    if (binary) this.onBinary?.();
    else this.onJson?.((JSON.parse(data) as { op: string }).op);
  }
}

/** Serves one frame stream (the route handler of FRAME_STREAM_PATH). */
export async function serveFrameStream(service: TrajectoryService, id: string, req: Request, res: Response): Promise<void> {
  const q = parseStreamQuery(id, req.query);
  const handle = await service.acquire(q.open.trajectory, q.open.topology);
  const sink = new ResponseSink(res);
  let session: Session;
  try {
    if (q.from >= handle.frameCount) throw new HttpError(416, `from: frame ${q.from} is out of range (the trajectory has ${handle.frameCount} frames, 0..${handle.frameCount - 1})`);
    session = new Session(sink, handle, q.open, service, { atomTable: false });
  } catch (e) {
    service.release(handle);
    throw e;
  }
  let remaining = q.count ?? (q.open.loop ? MAX_STREAM_FRAMES : handle.frameCount - q.from);
  const finish = (): void => {
    session.close();
    if (!res.writableEnded) res.end();
  };
  res.on('close', () => session.close());
  res.status(200).set({ 'Content-Type': 'application/vnd.vizstream.frames', 'Cache-Control': 'no-store', 'X-Content-Type-Options': 'nosniff' });
  res.flushHeaders();
  sink.onBinary = () => {
    remaining--;
    if (remaining > 0) session.enqueue({ op: 'next' });
    else finish();
  };
  sink.onJson = (op) => {
    if (op === 'end' || op === 'error') finish();
  };
  try {
    await session.start();
  } catch (e) {
    sink.send(JSON.stringify({ op: 'error', message: (e as Error).message }));
    finish();
    return;
  }
  session.setRate(q.fps, false);
  session.enqueue({ op: 'seek', index: q.from });
  session.enqueue({ op: 'next' });
}
