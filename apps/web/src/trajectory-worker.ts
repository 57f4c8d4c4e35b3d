/// <reference lib="webworker" />
/**
 * Module worker that owns the trajectory WebSocket (thesis §5.2: the data fetching runs in a
 * worker, the main thread only renders). It opens the session, forwards the main thread's frame
 * requests, decodes the atom table and every frame with @vizstream/codec and posts the positions
 * as transferables.
 *
 * No per-atom JavaScript on the raw path: a format 2 frame with the raw chain decodes to a
 * Uint16Array view into the received message, whose buffer is transferred as it is. Only when
 * the session is delta-coded does the worker copy, because its FrameDecoder keeps the decoded
 * frame as the reference of the next one (a transferred buffer would be detached). Format 1 (the
 * thesis layout) is unaligned and always decodes into fresh arrays, and so does chain [1,5,6]
 * (codec.pack 'bitpack': FrameDecoder decodes it like any other format 2 frame).
 *
 * Wire-speed playback (`stream`): the worker itself keeps a bounded window of frame requests in
 * flight (trajectory-window.ts), each one leaving the window when the main thread reports its
 * frame uploaded, so network, server and decode never wait on the rasterizer and never flood it.
 */
import { CodecError, FrameDecoder, MessageKind, decodeAtomTable, ensureSnappy, peekHeader, resolveDecodeBackend } from '@vizstream/codec';
import type {
  DecodeBenchRequest,
  FrameRequest,
  OpenRequest,
  StreamRequest,
  TrajectoryWorkerReply,
  TrajectoryWorkerRequest,
  WorkerTotals,
} from './trajectory-protocol.ts';
import { RequestWindow } from './trajectory-window.ts';
import { HttpFrameStream } from './frame-stream-fetch.ts';

declare const self: DedicatedWorkerGlobalScope;

interface Session {
  id: number;
  ws: WebSocket;
  open: OpenRequest;
  decoder: FrameDecoder;
  /** Frame requests not answered yet, oldest first (`stream`: sent by the wire-speed window). */
  expected: { index: number; stream: boolean; at: number }[];
  /** Wire-speed window (null when not streaming) and its requests not yet uploaded by the main thread. */
  window: RequestWindow | null;
  /** Wire-speed frames over HTTP instead (transport 'http'; null when not streaming that way). */
  http: HttpFrameStream | null;
  /** Decodes the HTTP stream's frames: its delta chain is not the socket session's. */
  httpDecoder: FrameDecoder;
  streamInFlight: number;
  pumpTimer: ReturnType<typeof setTimeout> | null;
  totals: WorkerTotals;
  /** Format 1 frames carry no index: the server announces each one in a JSON `frame` message. */
  announced: { index: number; time: number } | null;
  /** Requests made before the socket opened. */
  queued: string[];
  /** Binary messages are decoded in arrival order, after Snappy is loaded when needed. */
  chain: Promise<void>;
  closed: boolean;
}

let current: Session | null = null;

function post(msg: TrajectoryWorkerReply, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function fail(s: Session, message: string): void {
  if (s.closed) return;
  post({ type: 'error', session: s.id, message });
}

function send(s: Session, msg: Record<string, unknown>): void {
  const text = JSON.stringify(msg);
  if (s.ws.readyState === WebSocket.OPEN) s.ws.send(text);
  else if (s.ws.readyState === WebSocket.CONNECTING) s.queued.push(text);
}

function vec3(v: unknown): [number, number, number] {
  const a = v as ArrayLike<number>;
  return [Number(a[0]), Number(a[1]), Number(a[2])];
}

function onText(s: Session, text: string): void {
  let m: Record<string, unknown>;
  try {
    m = JSON.parse(text) as Record<string, unknown>;
  } catch {
    fail(s, `The trajectory server sent invalid JSON: ${text.slice(0, 80)}`);
    return;
  }
  switch (m.op) {
    case 'opened': {
      const box = Array.isArray(m.box) ? (m.box as unknown[]).flat(2).map(Number) : null;
      post({
        type: 'opened',
        session: s.id,
        atoms: Number(m.atoms),
        frames: Number(m.frames),
        timestep: typeof m.timestep === 'number' ? m.timestep : null,
        box,
      });
      break;
    }
    case 'frame':
      // Announces the next (format 1) binary frame.
      s.announced = { index: Number(m.index), time: typeof m.time === 'number' ? m.time : NaN };
      break;
    case 'error': {
      // An error answering a frame request takes that request's place in the queue.
      const req = typeof m.request === 'string' ? m.request : '';
      if (req === 'frame' || req === 'next') {
        const e = s.expected.shift();
        if (e?.stream) {
          // A failed stream request stops the stream: the main thread is told by the error.
          s.streamInFlight = Math.max(0, s.streamInFlight - 1);
          stopStream(s);
        }
      }
      fail(s, `Trajectory server: ${String(m.message ?? 'unknown error')}`);
      break;
    }
    default:
      // Other control replies (e.g. acknowledgements) carry nothing the player needs.
      break;
  }
}

async function onBinary(s: Session, data: ArrayBuffer): Promise<void> {
  const bytes = new Uint8Array(data);
  const h = peekHeader(bytes);
  if (h.kind === MessageKind.atoms) {
    const t = decodeAtomTable(data);
    // radii and colors are views into `data`: one buffer, transferred once.
    post(
      {
        type: 'atoms',
        session: s.id,
        name: t.name,
        atomCount: t.atomCount,
        frameCount: t.frameCount,
        bboxMin: vec3(t.bboxMin),
        bboxMax: vec3(t.bboxMax),
        radii: t.radii,
        colors: t.colors,
        bytes: data.byteLength,
      },
      [data],
    );
    return;
  }
  if (h.kind !== MessageKind.frame) throw new CodecError('wrong-kind', 4, `expected a frame or atom table, got message kind ${h.kind}`);
  const entry = s.expected.shift();
  try {
    await decodeFrameMessage(s, data, entry);
  } catch (e) {
    if (entry?.stream) {
      // Nothing will acknowledge this request: it leaves the window, and the stream stops.
      s.streamInFlight = Math.max(0, s.streamInFlight - 1);
      stopStream(s);
    }
    throw e;
  }
}

async function decodeFrameMessage(s: Session, data: ArrayBuffer, entry: Session['expected'][number] | undefined, decoder: FrameDecoder = s.decoder): Promise<void> {
  const asked = entry?.index;
  const t0 = performance.now();
  // Snappy is loaded once, on the first message that needs it.
  if (s.open.codec.snappy) await ensureSnappy();
  const f = decoder.decode(data);
  const decodeMs = performance.now() - t0;
  s.totals.framesDecoded++;
  let index: number;
  let chain: string[];
  let time = NaN;
  if (f.format === 2) {
    index = f.frameIndex;
    time = f.time;
    chain = f.chain;
    if (asked !== undefined && asked !== index) throw new Error(`asked for frame ${asked}, the server sent frame ${index}`);
  } else {
    const a = s.announced;
    s.announced = null;
    if (a === null && asked === undefined) throw new Error('the server sent a frame nobody asked for');
    index = a?.index ?? asked!;
    time = a?.time ?? NaN;
    chain = ['thesis'];
  }
  const view = f.positions.buffer === data;
  // A delta-coded session decodes the next frame against this one, and chain [1,5,6] frames live
  // in the decoder's two reused buffers: hand over a copy.
  const positions = f.format === 2 && (s.open.codec.delta || f.chain.includes('bitpack')) ? f.positions.slice() : f.positions;
  post(
    {
      type: 'frame',
      session: s.id,
      index,
      positions,
      bboxMin: vec3(f.bboxMin),
      bboxMax: vec3(f.bboxMax),
      time,
      bytes: data.byteLength,
      decodeMs,
      chain,
      view: view && positions === f.positions,
      stream: entry?.stream ?? false,
      requestMs: entry ? performance.now() - entry.at : 0,
      totals: { ...s.totals },
    },
    [positions.buffer as ArrayBuffer],
  );
}

function open(req: OpenRequest): void {
  closeCurrent('replaced by a new trajectory');
  let ws: WebSocket;
  try {
    ws = new WebSocket(req.url);
  } catch (e) {
    post({ type: 'error', session: req.session, message: `Cannot open ${req.url}: ${(e as Error).message}` });
    return;
  }
  ws.binaryType = 'arraybuffer';
  const s: Session = {
    id: req.session,
    ws,
    open: req,
    // reuse: chain [1,5,6] frames decode into two alternating buffers; every frame is posted as a copy (below).
    // backend 'auto': chain [1,5,6] decodes with WebAssembly (packages/codec/src/frame2-wasm.ts), JavaScript where unavailable
    decoder: new FrameDecoder({ reuse: true, backend: 'auto' }),
    expected: [],
    window: null,
    http: null,
    httpDecoder: new FrameDecoder({ reuse: true }),
    streamInFlight: 0,
    pumpTimer: null,
    totals: { framesReceived: 0, framesDecoded: 0, bytesReceived: 0 },
    announced: null,
    queued: [],
    chain: Promise.resolve(),
    closed: false,
  };
  current = s;
  if (req.codec.snappy) void ensureSnappy().catch((e: unknown) => fail(s, `Cannot load the Snappy decoder: ${(e as Error).message}`));
  ws.onopen = () => {
    const codec: Record<string, unknown> = { delta: req.codec.delta, snappy: req.codec.snappy };
    if (req.codec.keyInterval !== undefined) codec.keyInterval = req.codec.keyInterval;
    if (req.codec.errorBound !== undefined) codec.errorBound = req.codec.errorBound;
    if (req.codec.pack !== undefined) codec.pack = req.codec.pack;
    const open: Record<string, unknown> = { op: 'open', trajectory: req.trajectory, format: req.format, codec, color: req.color };
    if (req.topology !== undefined) open.topology = req.topology;
    ws.send(JSON.stringify(open));
    for (const q of s.queued.splice(0)) ws.send(q);
  };
  ws.onmessage = (ev: MessageEvent<ArrayBuffer | string>) => {
    if (s.closed) return;
    const data = ev.data;
    if (typeof data === 'string') {
      // Keep the order with binary messages still being decoded.
      s.chain = s.chain.then(() => onText(s, data));
      return;
    }
    s.totals.bytesReceived += data.byteLength;
    if (peekKind(data) === MessageKind.frame) s.totals.framesReceived++;
    s.chain = s.chain.then(() => onBinary(s, data)).catch((e: unknown) => {
      const what = e instanceof CodecError ? `${e.code} at byte ${e.offset}: ${e.message}` : (e as Error).message;
      fail(s, `Could not decode a trajectory message (${data.byteLength} bytes): ${what}`);
    });
  };
  ws.onerror = () => fail(s, `The trajectory socket ${req.url} failed`);
  ws.onclose = (ev: CloseEvent) => {
    if (s.closed) return;
    s.closed = true;
    stopStream(s);
    if (current === s) current = null;
    post({ type: 'closed', session: s.id, reason: ev.reason || `socket closed (code ${ev.code})` });
  };
}

/** Message kind of a binary message (byte 4 of the common header), -1 when too short. */
function peekKind(data: ArrayBuffer): number {
  try {
    return peekHeader(new Uint8Array(data)).kind;
  } catch {
    return -1;
  }
}

function request(req: FrameRequest): void {
  const s = current;
  if (!s || s.id !== req.session || s.closed) return;
  // No decoder reset on a jump: the server answers a jump with a key frame, which replaces the reference.
  s.expected.push({ index: req.index, stream: false, at: performance.now() });
  send(s, { op: 'frame', index: req.index });
}

function startStream(req: StreamRequest): void {
  const s = current;
  if (!s || s.id !== req.session || s.closed) return;
  // from -1: the same stream with another rate or loop, going on from where its window is.
  const running = s.window ?? s.http;
  if (req.from < 0 && !running) return; // nothing running to go on with
  const from = req.from < 0 && running ? running.nextIndex : req.from;
  const wasDone = req.from < 0 && running?.done === true && !req.loop;
  stopStream(s);
  if (wasDone || from >= req.frames) return;
  if (req.transport === 'http') {
    startHttpStream(s, req, from);
    return;
  }
  try {
    s.window = new RequestWindow({ frames: req.frames, loop: req.loop, window: req.window, fps: req.fps }, from);
  } catch (e) {
    fail(s, `Cannot play at wire speed: ${(e as Error).message}`);
    return;
  }
  pump(s);
}

/** Wire-speed frames from one streamed fetch (frame-stream-fetch.ts), decoded like socket frames. */
function startHttpStream(s: Session, req: StreamRequest, from: number): void {
  const stream: HttpFrameStream = new HttpFrameStream(
    { open: s.open, from, frames: req.frames, loop: req.loop, fps: req.fps, window: req.window },
    {
      json: (text) => {
        if (s.http !== stream) return;
        // opened / frame / end / error: the socket's replies, same handling (errors stop the stream)
        const m = JSON.parse(text) as { op?: string; message?: string; index?: number; time?: number };
        if (m.op === 'frame') s.announced = { index: Number(m.index), time: typeof m.time === 'number' ? m.time : NaN };
        else if (m.op === 'error') fail(s, `Trajectory server (frame stream): ${String(m.message ?? 'unknown error')}`);
      },
      frame: async (data, index, waitedMs) => {
        if (s.http !== stream || s.closed) return;
        s.totals.bytesReceived += data.byteLength;
        s.totals.framesReceived++;
        await decodeFrameMessage(s, data, { index, stream: true, at: performance.now() - waitedMs }, s.httpDecoder);
      },
      done: (error) => {
        if (s.http !== stream) return;
        s.http = null;
        if (error !== null) fail(s, `Could not stream frames: ${error}`);
      },
    },
  );
  s.http = stream;
}

function stopStream(s: Session): void {
  s.http?.stop();
  s.http = null;
  s.window = null;
  if (s.pumpTimer !== null) clearTimeout(s.pumpTimer);
  s.pumpTimer = null;
}

/** Sends what the window allows now; wakes itself when the rate lets the next request out. */
function pump(s: Session): void {
  if (s.pumpTimer !== null) clearTimeout(s.pumpTimer);
  s.pumpTimer = null;
  const w = s.window;
  if (!w || s.closed) return;
  const now = performance.now();
  const take = w.take(now, s.streamInFlight);
  for (const index of take.indices) {
    s.streamInFlight++;
    s.expected.push({ index, stream: true, at: now });
    send(s, { op: 'frame', index });
  }
  if (take.wakeAt !== null) s.pumpTimer = setTimeout(() => pump(s), Math.max(0, take.wakeAt - now));
}

function uploaded(session: number): void {
  const s = current;
  if (!s || s.id !== session || s.closed) return;
  if (s.http) {
    s.http.uploaded();
    return;
  }
  s.streamInFlight = Math.max(0, s.streamInFlight - 1);
  pump(s);
}

function closeCurrent(reason: string): void {
  const s = current;
  if (!s) return;
  current = null;
  s.closed = true;
  stopStream(s);
  try {
    if (s.ws.readyState === WebSocket.OPEN) s.ws.send(JSON.stringify({ op: 'close' }));
    s.ws.close(1000, reason.slice(0, 100));
  } catch {
    /* already closing */
  }
}

/** Benchmark: the worker's decoder over the given frames, `passes` times (see DecodeBenchRequest). */
function decodeBench(req: DecodeBenchRequest): void {
  const passMs: number[] = [];
  let outBytes = 0;
  const chains = new Set<string>();
  let backend = '';
  try {
    backend = resolveDecodeBackend(req.backend);
    const passes = Math.max(1, Math.min(10_000, Math.floor(req.passes)));
    for (let k = 0; k < passes; k++) {
      const d = new FrameDecoder({ reuse: req.reuse, backend: req.backend });
      let bytes = 0;
      const t0 = performance.now();
      for (const m of req.messages) {
        const f = d.decode(m);
        bytes += f.positions.byteLength;
        if (k === 0 && f.format === 2) chains.add(f.chain.join(' > '));
      }
      passMs.push(performance.now() - t0);
      outBytes = bytes;
    }
    post({ type: 'decode-bench', session: req.session, id: req.id, passMs, outBytesPerPass: outBytes, frames: req.messages.length, chains: [...chains], backend, error: null });
  } catch (e) {
    post({ type: 'decode-bench', session: req.session, id: req.id, passMs, outBytesPerPass: outBytes, frames: req.messages.length, chains: [...chains], backend, error: (e as Error).message });
  }
}

self.onmessage = (ev: MessageEvent<TrajectoryWorkerRequest>) => {
  const req = ev.data;
  switch (req.type) {
    case 'decode-bench':
      decodeBench(req);
      break;
    case 'open':
      open(req);
      break;
    case 'frame':
      request(req);
      break;
    case 'stream':
      startStream(req);
      break;
    case 'stop':
      if (current && current.id === req.session) stopStream(current);
      break;
    case 'uploaded':
      uploaded(req.session);
      break;
    case 'rate':
      if (current && current.id === req.session) send(current, { op: 'rate', fps: req.fps, realtime: req.realtime });
      break;
    case 'close':
      if (current && current.id === req.session) {
        const id = current.id;
        closeCurrent('closed by the client');
        post({ type: 'closed', session: id, reason: 'closed by the client' });
      }
      break;
  }
};
