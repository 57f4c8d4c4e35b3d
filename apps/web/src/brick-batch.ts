/**
 * The worker's side of brick batches (docs/wire-format.md "Brick batch"): which queued bricks go
 * into the next request, its URL, and a splitter that cuts the streamed response into brick
 * messages as their bytes arrive (each message's common header says how long it is). Pure: no
 * fetch, no DOM, no worker globals.
 */
import type { BrickRef } from './volume-meta.ts';

/** The server takes at most 256 bricks per batch (apps/server/src/volumes/brick-list.ts); we ask for fewer. */
export const MAX_BATCH = 128;
/**
 * Voxels one batch aims at (before compression): 16 bricks of 64³, 128 of 32³, 2 of 128³, 1 of
 * 256³ or larger. Each request costs a round trip in which its connection carries nothing; 4 M
 * voxels (~1.4 MB of Snappy-coded 64³ bricks of the 512³ benchmark volume) make that a few per
 * cent on Wi-Fi. Measured there, 6 requests in flight: 2 M voxels per batch 1.12–1.18× bytes ÷
 * rate, 4 M 1.10× (three loads each).
 */
export const BATCH_VOXELS = 2 ** 22;

/**
 * A batch gives up its place in the window once this many of its `n` bricks are in, so the next
 * request's round trip overlaps the batch's last bytes. Without it the requests of a window start
 * together, share the link, end together, and the link stands idle for one round trip per window
 * (measured on emulated Wi-Fi, 20 ms: request → first byte 30–60 ms in every ~300 ms window).
 *
 * The window itself is the single-brick limit (6, the browser's connections per host on
 * HTTP/1.1), batches or not. Chromium's link emulation gives one request only part of the rate:
 * pulling 43 MB of 64³ batches over emulated Wi-Fi took 1.72× bytes ÷ rate one request at a time,
 * 1.10× with 3 at once and 1.02× with 6 (no decoding; apps/bench/scratch measurement, 2026-12-15).
 */
export function releaseAfter(n: number): number {
  return n > 1 ? Math.ceil(n * 0.75) : n;
}

/** Bricks per batch for a brick size: BATCH_VOXELS worth, at least 1, at most MAX_BATCH. */
export function batchSize(brickSize: number): number {
  return Math.max(1, Math.min(MAX_BATCH, Math.floor(BATCH_VOXELS / brickSize ** 3)));
}

/**
 * Takes the next batch off the front of `queue` (priority order kept): `size` bricks at most,
 * fewer when only `allowed` more may start (the hold test hook; null = no limit). With `spread`,
 * the end of the queue is shared out: at most ⌈queue / spread⌉ bricks, so the last bricks go
 * out as `spread` requests side by side instead of one or two long ones (the link emulation, and
 * a real link's per-request round trips, leave it half used by one request).
 */
export function takeBatch(queue: BrickRef[], size: number, allowed: number | null, spread = 1): BrickRef[] {
  const n = Math.min(queue.length, size, Math.ceil(queue.length / Math.max(1, spread)), allowed === null ? Infinity : Math.max(0, allowed));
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
