/**
 * Brick-fetch worker (thesis §6.2.3): reads head.bin of a variant (meta.json + the single coarsest
 * brick in one response; without one, meta.json and then that brick — it is always first in
 * importance order, so it needs no importance list) and
 * posts it as a `preview` before any residency work, then reads importance.json and
 * fetches the remaining bricks in importance order in batches (one request for several bricks,
 * `bricks?list=…`, brick-batch.ts; each brick is decoded as soon as its bytes are in) with a
 * bounded number of requests in flight — one request per brick where the server has no batches
 * (a static pack: 404 on the batch URL). Responses are read as their bytes arrive and the bricks
 * queued (brick-ready-queue.ts): a request leaves the window once read, not once processed, so
 * the link keeps moving while the worker works on earlier bricks; a batch leaves it once three
 * quarters of its bricks are in, so the next request's round trip overlaps its tail. Each queued brick
 * is decoded (`decodeBrickAsync`: Snappy when flagged), converted to u8, runs the level map
 * (coarse never overwrites fine) and — for the thesis scheme — the upsampling, and posts each
 * UploadPlan with its buffers as transferables. Any failure (HTTP status, a brick that does not
 * decode or does not match the layout) ends the request with one error reply.
 */
/// <reference lib="webworker" />
import { decodeBrickAsync, decodeVolumeHead, type VolumeHead } from '@vizstream/codec';
import { BrickResidency, brickBox, occupancyCellSize, totalBricks, type UploadPlan, type VolumeLayout } from '@vizstream/render/volume-core';
import { MessageSplitter, batchSize, batchUrl, releaseAfter, takeBatch } from './brick-batch.ts';
import { BrickReadyQueue, READY_BYTES_MAX } from './brick-ready-queue.ts';
import { brickToU16, brickToU8 } from './volume-convert.ts';
import { brickOrder, brickUrl, parseMeta, type BrickRef, type VolumeMetaDoc } from './volume-meta.ts';
import type { VolumeOpenRequest, VolumeWorkerReply, VolumeWorkerRequest } from './volume-protocol.ts';

declare const self: DedicatedWorkerGlobalScope;

interface Session {
  req: VolumeOpenRequest;
  abort: AbortController;
  meta: VolumeMetaDoc;
  layout: VolumeLayout;
  residency: BrickResidency;
  /** importance.json as parsed (every measure), for re-sorting. */
  importance: unknown;
  queue: BrickRef[];
  /** importance.json has been read and the queue filled. */
  ordered: boolean;
  /** Requests in flight (a batch or a single brick). */
  inFlight: number;
  /** Requests that count against the window: in flight and not yet in their last quarter (brick-batch.ts releaseAfter). */
  windowed: number;
  /** The server answers brick batches (false after a 404 on one: fetch brick by brick). */
  batches: boolean;
  started: number;
  delivered: number;
  t0: number;
  failed: boolean;
  /** 'done' was posted. */
  finished: boolean;
  /** Received bricks waiting for decode, conversion and residency (in arrival order). */
  ready: BrickReadyQueue<ReceivedBrick>;
}

interface ReceivedBrick {
  ref: BrickRef;
  bytes: Uint8Array;
  fetchMs: number;
}

let current: Session | null = null;
const key = (r: BrickRef) => `${r.level}/${r.brick.join('_')}`;
let currentSeq = -1;

function post(msg: VolumeWorkerReply, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

async function getJson(url: string, signal: AbortSignal, what: string): Promise<unknown> {
  const res = await fetch(url, { signal, headers: { accept: 'application/json' } });
  const text = await res.text();
  if (!res.ok) {
    let msg = text.trim().slice(0, 300);
    try {
      const j = JSON.parse(text) as { error?: unknown };
      if (typeof j.error === 'string') msg = j.error;
    } catch {
      /* not JSON */
    }
    throw new Error(`${what}: ${msg || res.statusText} (HTTP ${res.status})`);
  }
  try {
    return JSON.parse(text) as unknown;
  } catch {
    throw new Error(`${what} is not JSON`);
  }
}

function parseJsonText(text: string, what: string): unknown {
  try {
    return JSON.parse(text) as unknown;
  } catch {
    throw new Error(`${what} is not JSON`);
  }
}

/** The variant's head.bin (meta.json + the coarsest brick), or null where there is none (404: an older server or pack). */
async function getHead(url: string, signal: AbortSignal): Promise<VolumeHead | null> {
  const res = await fetch(url, { signal });
  if (res.status === 404) {
    await res.body?.cancel();
    return null;
  }
  if (!res.ok) {
    let msg = '';
    try {
      msg = ((await res.json()) as { error?: string }).error ?? '';
    } catch {
      /* not JSON */
    }
    throw new Error(`head.bin: ${msg || res.statusText} (HTTP ${res.status})`);
  }
  const bytes = new Uint8Array(await res.arrayBuffer());
  try {
    return decodeVolumeHead(bytes);
  } catch (e) {
    throw new Error(`head.bin does not decode: ${(e as Error).message}`);
  }
}

function fail(s: Session, message: string): void {
  if (s.failed || currentSeq !== s.req.seq) return;
  s.failed = true;
  s.abort.abort();
  s.ready.stop();
  post({ type: 'error', seq: s.req.seq, message });
}

function transferables(plan: UploadPlan): Transferable[] {
  const set = new Set<ArrayBufferLike>();
  for (const f of plan.full) set.add(f.data.buffer);
  if (plan.mip) set.add(plan.mip.data.buffer);
  if (plan.residency) set.add(plan.residency.data.buffer);
  if (plan.occupancy) set.add(plan.occupancy.data.buffer);
  return [...set].filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
}

async function fetchBrick(s: Session, ref: BrickRef, preview = false): Promise<void> {
  const label = `brick ${ref.level}/${ref.brick.join('_')}`;
  const t0 = performance.now();
  const res = await fetch(brickUrl(s.meta, s.req.base, ref.level, ref.brick), { signal: s.abort.signal });
  if (!res.ok) {
    let msg = '';
    try {
      msg = ((await res.json()) as { error?: string }).error ?? '';
    } catch {
      /* not JSON */
    }
    throw new Error(`${label}: ${msg || res.statusText} (HTTP ${res.status})`);
  }
  const bytes = new Uint8Array(await res.arrayBuffer());
  if (preview) await ingestBrick(s, ref, bytes, performance.now() - t0, true);
  else if (currentSeq === s.req.seq && !s.failed) s.ready.push({ ref, bytes, fetchMs: performance.now() - t0 }, bytes.byteLength);
}

/** A brick message as received: checked against the layout, converted, previewed, planned and posted. */
async function ingestBrick(s: Session, ref: BrickRef, bytes: Uint8Array, fetchMs: number, preview: boolean): Promise<void> {
  const label = `brick ${ref.level}/${ref.brick.join('_')}`;
  const t1 = performance.now();
  let data: Uint8Array | Uint16Array;
  try {
    const b = await decodeBrickAsync(bytes);
    if (b.level !== ref.level || b.brick.some((v, a) => v !== ref.brick[a])) throw new Error(`it says it is brick ${b.level}/${b.brick.join('_')}`);
    const box = brickBox(s.layout, ref.level, ref.brick)!;
    if (b.format === 2 && b.dims.some((d, a) => d !== box.size[a])) throw new Error(`it is ${b.dims.join('x')} voxels, the layout says ${box.size.join('x')}`);
    if (b.data.length !== box.size[0] * box.size[1] * box.size[2]) throw new Error(`it has ${b.data.length} voxels, the layout says ${box.size.join('x')}`);
    data = s.req.bits === 16 ? brickToU16(b, s.meta) : brickToU8(b, s.meta);
  } catch (e) {
    throw new Error(`${label} does not decode: ${(e as Error).message}`);
  }
  if (currentSeq !== s.req.seq || s.failed) return;
  if (preview) {
    // The first image is drawn from this brick alone (a small texture), before the thesis
    // scheme's upsampling or any full-size texture: a copy, the plan below takes the original.
    const copy = data.slice();
    post({ type: 'preview', seq: s.req.seq, level: ref.level, brick: ref.brick, data: copy, bytes: bytes.byteLength, fetchMs, decodeMs: performance.now() - t1 }, [copy.buffer as ArrayBuffer]);
  }
  const t2 = performance.now();
  const plan = s.residency.ingest(ref.level, ref.brick, data);
  s.delivered++;
  post({ type: 'brick', seq: s.req.seq, plan, bytes: bytes.byteLength, fetchMs, decodeMs: t2 - t1, planMs: performance.now() - t2, delivered: s.delivered }, transferables(plan));
}

/** Largest brick message of the layout (f32 voxels, Snappy's worst case, headers): the splitter's bound. */
function maxBrickBytes(layout: VolumeLayout): number {
  return Math.ceil(layout.brickSize ** 3 * 4 * 1.2) + 1024;
}

/**
 * One batch: the listed bricks' messages in one response, each decoded and posted as soon as its
 * bytes are in (in list order). A server without batches (404, 405, 501, or not a binary body)
 * puts the bricks back at the front of the queue and switches the session to single fetches.
 */
async function fetchBatch(s: Session, refs: BrickRef[], release: () => void): Promise<'handed back' | void> {
  const t0 = performance.now();
  const res = await fetch(batchUrl(s.meta.brickUrl, s.req.base, refs), { signal: s.abort.signal });
  const type = res.headers.get('content-type') ?? '';
  if (res.status === 404 || res.status === 405 || res.status === 501 || (res.ok && !type.startsWith('application/octet-stream'))) {
    let msg = '';
    try {
      msg = ((await res.json()) as { error?: string }).error ?? '';
    } catch {
      /* not JSON */
    }
    // A vizstream server that has batches but says this volume changed: that is the error.
    if (res.status === 404 && /has changed/.test(msg)) throw new Error(`brick batch: ${msg} (HTTP 404)`);
    s.batches = false;
    s.queue.unshift(...refs);
    return 'handed back';
  }
  if (!res.ok || !res.body) {
    let msg = '';
    try {
      msg = ((await res.json()) as { error?: string }).error ?? '';
    } catch {
      /* not JSON */
    }
    throw new Error(`brick batch of ${refs.length} from ${refs[0]!.level}/${refs[0]!.brick.join('_')}: ${msg || res.statusText} (HTTP ${res.status})`);
  }
  const split = new MessageSplitter(maxBrickBytes(s.layout));
  const reader = res.body.getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    let msgs: Uint8Array[];
    try {
      msgs = split.push(value);
    } catch (e) {
      const ref = refs[split.count];
      throw new Error(`brick ${ref ? `${ref.level}/${ref.brick.join('_')}` : `batch (beyond its ${refs.length} bricks)`} does not decode: ${(e as Error).message}`);
    }
    for (let i = 0; i < msgs.length; i++) {
      const m = msgs[i]!;
      const ref = refs[split.count - msgs.length + i];
      if (!ref) throw new Error(`brick batch: more than the ${refs.length} bricks asked for`);
      s.ready.push({ ref, bytes: m, fetchMs: performance.now() - t0 }, m.byteLength);
    }
    if (split.count >= releaseAfter(refs.length)) release();
    if (currentSeq !== s.req.seq || s.failed) {
      await reader.cancel();
      return;
    }
  }
  if (split.count < refs.length) throw new Error(`brick batch: the response ended after ${split.count} of ${refs.length} bricks${split.pending ? ` (${split.pending} bytes of the next)` : ''}`);
}

/** Starts one request's slot: the returned release frees its place in the window (once). */
function takeSlot(s: Session): () => void {
  s.inFlight++;
  s.windowed++;
  let held = true;
  return () => {
    if (!held) return;
    held = false;
    s.windowed--;
    pump(s);
  };
}

/** One request in flight settled: free its slot, report the end of the stream or the failure, go on. */
function settleBrick(s: Session, brick: Promise<unknown>, release: () => void): void {
  brick.then(
    () => {
      s.inFlight--;
      release();
      maybeDone(s);
      pump(s);
    },
    (e: unknown) => {
      s.inFlight--;
      release();
      if ((e as Error).name === 'AbortError') return;
      fail(s, (e as Error).message);
    },
  );
}

/** Every brick fetched and processed: the stream is over. */
function maybeDone(s: Session): void {
  if (s.finished || !s.ordered || s.queue.length > 0 || s.inFlight > 0 || s.ready.busy || s.failed || currentSeq !== s.req.seq) return;
  s.finished = true;
  post({ type: 'done', seq: s.req.seq, ms: performance.now() - s.t0 });
}

function pump(s: Session): void {
  if (s.failed || currentSeq !== s.req.seq) return;
  while (s.ordered && s.queue.length > 0 && s.windowed < s.req.maxInFlight && s.ready.bytes < READY_BYTES_MAX && (s.req.holdAfter === null || s.started < s.req.holdAfter)) {
    const allowed = s.req.holdAfter === null ? null : s.req.holdAfter - s.started;
    const refs = takeBatch(s.queue, s.batches ? batchSize(s.layout.brickSize) : 1, allowed, s.req.maxInFlight);
    const release = takeSlot(s);
    s.started += refs.length;
    if (s.batches) {
      // Bricks a server without batches handed back are started again (as singles).
      settleBrick(s, fetchBatch(s, refs, release).then((r) => {
        if (r === 'handed back') s.started -= refs.length;
      }), release);
    } else settleBrick(s, fetchBrick(s, refs[0]!), release);
  }
}

async function open(req: VolumeOpenRequest): Promise<void> {
  current?.abort.abort();
  current?.ready.stop();
  current = null;
  currentSeq = req.seq;
  const abort = new AbortController();
  const t0 = performance.now();
  try {
    // head.bin: meta.json and the coarsest brick in one response (one round trip to the first
    // image); a server or pack without it: meta.json, then the brick.
    const th = performance.now();
    const head = await getHead(new URL('head.bin', req.base).href, abort.signal);
    const headMs = performance.now() - th;
    const { meta, layout } = parseMeta(head ? parseJsonText(head.metaJson, 'meta.json in head.bin') : await getJson(new URL('meta.json', req.base).href, abort.signal, 'meta.json'));
    if (currentSeq !== req.seq) return;
    const cell = occupancyCellSize(layout);
    const top = layout.levels.length - 1;
    const first: BrickRef = { level: top, brick: [0, 0, 0], importance: Infinity };
    const s: Session = { req, abort, meta, layout, residency: new BrickResidency(layout, req.scheme, cell), importance: null, queue: [], ordered: false, inFlight: 0, windowed: 0, batches: true, started: 0, delivered: 0, t0, failed: false, finished: false, ready: null! };
    s.ready = new BrickReadyQueue<ReceivedBrick>((b) => ingestBrick(s, b.ref, b.bytes, b.fetchMs, false), {
      processed: () => pump(s),
      idle: () => maybeDone(s),
      failed: (e) => fail(s, (e as Error).message),
    });
    current = s;
    post({ type: 'meta', seq: req.seq, meta, bricksTotal: totalBricks(layout), occupancyCell: cell, order: [first] });
    // The coarsest brick now (no round trip for the importance list on the way to the first
    // image); importance.json once its bytes are in, so the two do not share the link.
    const firstRelease = takeSlot(s);
    s.started++;
    const firstBrick = head ? ingestBrick(s, first, head.brick, headMs, true).catch((e: unknown) => {
      throw new Error(`head.bin: ${(e as Error).message}`);
    }) : fetchBrick(s, first, true);
    settleBrick(s, firstBrick, firstRelease);
    const importance = await getJson(new URL('importance.json', req.base).href, abort.signal, 'importance.json');
    if (currentSeq !== req.seq || s.failed) return;
    const order = brickOrder(importance, layout, s.req.measure);
    s.importance = importance;
    s.queue = order.filter((r) => !(r.level === top && r.brick[0] === 0 && r.brick[1] === 0 && r.brick[2] === 0));
    s.ordered = true;
    maybeDone(s);
    pump(s);
  } catch (e) {
    if ((e as Error).name === 'AbortError' || currentSeq !== req.seq) return;
    if (current?.req.seq === req.seq) fail(current, (e as Error).message);
    else post({ type: 'error', seq: req.seq, message: (e as Error).message });
  }
}

self.onmessage = (ev: MessageEvent<VolumeWorkerRequest>) => {
  const m = ev.data;
  switch (m.type) {
    case 'open':
      void open(m);
      break;
    case 'measure': {
      const s = current;
      if (!s || s.req.seq !== m.seq) return;
      s.req = { ...s.req, measure: m.measure };
      if (!s.ordered) break;
      // Re-sort what has not been requested yet (the coarsest brick first if it is still queued).
      const queued = new Set(s.queue.map(key));
      s.queue = brickOrder(s.importance, s.layout, m.measure).filter((r) => queued.has(key(r)));
      break;
    }
    case 'hold': {
      const s = current;
      if (!s || s.req.seq !== m.seq) return;
      s.req = { ...s.req, holdAfter: m.holdAfter };
      pump(s);
      break;
    }
    case 'close':
      current?.abort.abort();
      current?.ready.stop();
      current = null;
      currentSeq = -1;
      break;
  }
};
