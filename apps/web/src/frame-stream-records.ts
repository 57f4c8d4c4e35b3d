/**
 * Records of a frame stream body (`GET /api/trajectory-frames/<id>`, layout in
 * apps/server/src/trajectories/frame-stream.ts and docs/wire-format.md):
 *
 *   offset size  field
 *        0    4  u32 LE  payload length P
 *        4    1  u8      kind: 0 = binary message, 1 = JSON text (UTF-8)
 *        5    3  zero
 *        8    P  payload
 *
 * The body arrives in chunks of any size; `push` them in order and take whole records with
 * `next`. Each payload is copied once into its own ArrayBuffer (so it can be transferred to
 * the main thread); nothing else is copied. Pure: no DOM, no network.
 */

export const RECORD_HEADER = 8;
/** Largest payload accepted (a 1.36 M-atom format 1 frame is ~18 MB). */
export const MAX_RECORD_PAYLOAD = 256 * 1024 * 1024;

export type StreamRecord = { kind: 'binary'; payload: ArrayBuffer } | { kind: 'json'; text: string };

export class FrameStreamError extends Error {
  constructor(
    readonly offset: number,
    message: string,
  ) {
    super(`frame stream, byte ${offset}: ${message}`);
    this.name = 'FrameStreamError';
  }
}

export class RecordParser {
  private chunks: Uint8Array[] = [];
  /** Bytes buffered (from the first unread byte of chunks[0]). */
  private buffered = 0;
  /** Read position inside chunks[0]. */
  private head = 0;
  /** Body offset of the first buffered byte (for errors). */
  private offset = 0;
  private readonly decoder = new TextDecoder('utf-8', { fatal: true });

  push(chunk: Uint8Array): void {
    if (chunk.byteLength === 0) return;
    this.chunks.push(chunk);
    this.buffered += chunk.byteLength;
  }

  /** Bytes received and not yet part of a whole record. */
  get pending(): number {
    return this.buffered;
  }

  /** The next whole record, or null until more bytes arrive. */
  next(): StreamRecord | null {
    if (this.buffered < RECORD_HEADER) return null;
    const h = this.peek(RECORD_HEADER);
    const length = (h[0]! | (h[1]! << 8) | (h[2]! << 16) | (h[3]! << 24)) >>> 0;
    const kind = h[4]!;
    if (kind !== 0 && kind !== 1) throw new FrameStreamError(this.offset + 4, `record kind ${kind} is neither 0 (binary) nor 1 (JSON)`);
    if (h[5] !== 0 || h[6] !== 0 || h[7] !== 0) throw new FrameStreamError(this.offset + 5, 'reserved record header bytes are not zero');
    if (length > MAX_RECORD_PAYLOAD) throw new FrameStreamError(this.offset, `record of ${length} bytes exceeds the ${MAX_RECORD_PAYLOAD}-byte limit`);
    if (this.buffered < RECORD_HEADER + length) return null;
    const at = this.offset;
    this.skip(RECORD_HEADER);
    const payload = new Uint8Array(length);
    this.take(payload);
    if (kind === 0) return { kind: 'binary', payload: payload.buffer };
    try {
      return { kind: 'json', text: this.decoder.decode(payload) };
    } catch {
      throw new FrameStreamError(at + RECORD_HEADER, 'JSON record is not valid UTF-8');
    }
  }

  /** Throws when the body ended inside a record. */
  end(): void {
    if (this.buffered > 0) throw new FrameStreamError(this.offset, `the stream ended inside a record (${this.buffered} bytes left over)`);
  }

  /** The first n buffered bytes (a copy only when they span chunks). */
  private peek(n: number): Uint8Array {
    const c = this.chunks[0]!;
    if (c.byteLength - this.head >= n) return c.subarray(this.head, this.head + n);
    const out = new Uint8Array(n);
    let got = 0;
    let head = this.head;
    for (const ch of this.chunks) {
      const part = ch.subarray(head, Math.min(ch.byteLength, head + n - got));
      out.set(part, got);
      got += part.byteLength;
      head = 0;
      if (got === n) break;
    }
    return out;
  }

  private skip(n: number): void {
    this.consume(n, null);
  }

  private take(out: Uint8Array): void {
    this.consume(out.byteLength, out);
  }

  private consume(n: number, out: Uint8Array | null): void {
    let done = 0;
    while (done < n) {
      const c = this.chunks[0]!;
      const k = Math.min(c.byteLength - this.head, n - done);
      if (out) out.set(c.subarray(this.head, this.head + k), done);
      done += k;
      this.head += k;
      if (this.head === c.byteLength) {
        this.chunks.shift();
        this.head = 0;
      }
    }
    this.buffered -= n;
    this.offset += n;
  }
}
