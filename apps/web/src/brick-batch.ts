/**
 * The worker's side of brick batches (docs/wire-format.md "Brick batch"): which queued bricks go
 * into the next request, its URL, and a splitter that cuts the streamed response into brick
 * messages as their bytes arrive (each message's common header says how long it is). Pure: no
 * fetch, no DOM, no worker globals.
 */
import type { BrickRef } from './volume-meta.ts';

/** The server takes at most 256 bricks per batch (apps/server/src/volumes/brick-list.ts); we ask for fewer. */
export const MAX_BATCH = 128;
/** Voxels one batch aims at (before compression): 8 bricks of 64³, 64 of 32³, 1 of 128³ or larger. */
export const BATCH_VOXELS = 2 ** 21;

/** Batch requests in flight at most while each carries several bricks (fewer keep the order sharper). */
export const BATCHES_IN_FLIGHT = 3;

/**
 * Requests in flight for batches of `size` bricks: BATCHES_IN_FLIGHT, or the single-brick limit
 * when a batch is one brick (128³ and up: a long decode in the worker must not leave the link
 * idle for want of responses being buffered).
 */
export function requestsInFlight(size: number, maxInFlight: number): number {
  return size > 1 ? Math.min(BATCHES_IN_FLIGHT, maxInFlight) : maxInFlight;
}

/** Bricks per batch for a brick size: BATCH_VOXELS worth, at least 1, at most MAX_BATCH. */
export function batchSize(brickSize: number): number {
  return Math.max(1, Math.min(MAX_BATCH, Math.floor(BATCH_VOXELS / brickSize ** 3)));
}

/**
 * Takes the next batch off the front of `queue` (priority order kept): `size` bricks at most,
 * fewer when only `allowed` more may start (the hold test hook; null = no limit).
 */
export function takeBatch(queue: BrickRef[], size: number, allowed: number | null): BrickRef[] {
  const n = Math.min(queue.length, size, allowed === null ? Infinity : Math.max(0, allowed));
  return queue.splice(0, n);
}

/**
 * The batch URL for `refs`, from meta.json's brickUrl template (`bricks/{level}/{x}_{y}_{z}.bin?v=…`):
 * the folder of the bricks, `?list=L/X_Y_Z,…`, then the template's query (the version).
 */
export function batchUrl(brickUrl: string, base: string, refs: readonly BrickRef[]): string {
  const q = brickUrl.indexOf('?');
  const path = q < 0 ? brickUrl : brickUrl.slice(0, q);
  const at = path.indexOf('{level}');
  if (at < 0) throw new Error('meta.json: brickUrl template has no {level}');
  const folder = path.slice(0, at).replace(/\/+$/, '');
  const list = refs.map((r) => `${r.level}/${r.brick.join('_')}`).join(',');
  return new URL(`${folder}?list=${list}${q < 0 ? '' : `&${brickUrl.slice(q + 1)}`}`, base).href;
}

/**
 * Cuts a stream of concatenated messages into whole messages. Each starts with the 16-byte
 * common header; its u32 byteLength at offset 12 (a multiple of 4, ≥ 16, ≤ maxBytes) delimits
 * it. Every message comes back in its own ArrayBuffer (offset 0: zero-copy views downstream).
 */
export class MessageSplitter {
  private buf = new Uint8Array(0);
  private fill = 0;
  private need = 0;
  /** Messages completed so far. */
  count = 0;

  constructor(private readonly maxBytes: number) {}

  /** Adds received bytes; returns the messages they complete (in order). */
  push(chunk: Uint8Array): Uint8Array[] {
    const out: Uint8Array[] = [];
    let off = 0;
    while (off < chunk.length) {
      if (this.need === 0) {
        // Reading a header: gather 16 bytes.
        if (this.buf.length < 16) this.buf = new Uint8Array(16);
        const take = Math.min(16 - this.fill, chunk.length - off);
        this.buf.set(chunk.subarray(off, off + take), this.fill);
        this.fill += take;
        off += take;
        if (this.fill < 16) break;
        const len = new DataView(this.buf.buffer, this.buf.byteOffset, 16).getUint32(12, true);
        if (len < 16 || len % 4 !== 0 || len > this.maxBytes) throw new Error(`message ${this.count + 1} of the batch says it is ${len} bytes long (expected a multiple of 4, 16 … ${this.maxBytes})`);
        const msg = new Uint8Array(len);
        msg.set(this.buf.subarray(0, 16));
        this.buf = msg;
        this.need = len;
      }
      const take = Math.min(this.need - this.fill, chunk.length - off);
      this.buf.set(chunk.subarray(off, off + take), this.fill);
      this.fill += take;
      off += take;
      if (this.fill === this.need) {
        out.push(this.buf);
        this.count++;
        this.buf = new Uint8Array(0);
        this.fill = 0;
        this.need = 0;
      }
    }
    return out;
  }

  /** Bytes of an incomplete message held (0 between messages). */
  get pending(): number {
    return this.fill;
  }
}
