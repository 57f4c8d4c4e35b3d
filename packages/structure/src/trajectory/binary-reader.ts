/**
 * Byte access shared by the binary trajectory readers: exact reads that raise TrajectoryError on a
 * short file, one reusable scratch buffer for frame payloads, a small read-ahead window for header
 * scans, and a queue that serializes a reader's calls.
 */
import type { ByteSource } from './byte-source.ts';
import { TrajectoryError } from './types.ts';

/** Default read-ahead for headers. */
export const HEADER_WINDOW = 4096;
/** Read-ahead when scanning the headers of many small frames. */
export const SCAN_WINDOW = 64 * 1024;

export class SourceReader {
  readonly source: ByteSource;
  readonly file: string;
  readonly size: number;
  private scratch: Uint8Array = new Uint8Array(0);
  private win: Uint8Array = new Uint8Array(0);
  private winStart = 0;
  private queue: Promise<unknown> = Promise.resolve();

  constructor(source: ByteSource, file: string) {
    this.source = source;
    this.file = file;
    this.size = source.size;
  }

  /** Throws TrajectoryError unless [offset, offset + length) lies inside the file. */
  require(frame: number, offset: number, length: number, what: string): void {
    if (!Number.isFinite(length) || length < 0 || offset + length > this.size) {
      const left = Math.max(0, this.size - offset);
      throw new TrajectoryError(this.file, frame, offset, `${what}: needs ${length} bytes, the file has ${left} left`);
    }
  }

  /**
   * Exactly `length` bytes at `offset`. The result may be a view of the scratch buffer, valid until
   * the next `bytes` call on this reader.
   */
  async bytes(frame: number, offset: number, length: number, what: string): Promise<Uint8Array> {
    this.require(frame, offset, length, what);
    let got: Uint8Array;
    if (this.source.readInto) {
      if (this.scratch.byteLength < length) this.scratch = new Uint8Array(length);
      const target = this.scratch.subarray(0, length);
      const n = await this.source.readInto(offset, target);
      got = target.subarray(0, n);
    } else {
      got = await this.source.read(offset, length);
    }
    if (got.byteLength < length) {
      throw new TrajectoryError(this.file, frame, offset + got.byteLength, `${what}: read ended early (${got.byteLength} of ${length} bytes)`);
    }
    return got.byteLength === length ? got : got.subarray(0, length);
  }

  /**
   * Up to `length` bytes at `offset` through a read-ahead window of `window` bytes (for scanning
   * many small headers); fewer at the end of the file. Valid until the next `peek`.
   */
  async peek(offset: number, length: number, window: number = HEADER_WINDOW): Promise<Uint8Array> {
    const end = Math.min(offset + length, this.size);
    if (offset >= this.winStart && end <= this.winStart + this.win.byteLength) {
      return this.win.subarray(offset - this.winStart, end - this.winStart);
    }
    const want = Math.min(Math.max(length, window), this.size - offset);
    const got = await this.source.read(offset, Math.max(0, want));
    // Copy: a source may return a view that the next read overwrites.
    this.win = got.slice();
    this.winStart = offset;
    return this.win.subarray(0, Math.min(length, this.win.byteLength));
  }

  /** Runs `fn` after every previously queued call has finished. */
  serialize<T>(fn: () => Promise<T>): Promise<T> {
    const run = this.queue.then(fn, fn);
    this.queue = run.catch(() => undefined);
    return run;
  }
}

export function dataView(bytes: Uint8Array): DataView {
  return new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}

/** Big-endian (XDR) int32 at `offset`. */
export function i32be(bytes: Uint8Array, offset: number): number {
  return ((bytes[offset]! << 24) | (bytes[offset + 1]! << 16) | (bytes[offset + 2]! << 8) | bytes[offset + 3]!) | 0;
}

/** Checks that `out` can take 3 × atomCount floats, or allocates. */
export function positionsOut(file: string, atomCount: number, out?: Float32Array): Float32Array {
  if (!out) return new Float32Array(atomCount * 3);
  if (out.length < atomCount * 3) {
    throw new RangeError(`${file}: output array holds ${out.length} floats, ${atomCount * 3} needed`);
  }
  return out;
}

/** Validates a frame index against the count, naming the tail problem when the index is the first bad frame. */
export function checkIndex(
  file: string,
  index: number,
  frameCount: number,
  tail: { offset: number; what: string } | null,
): void {
  if (!Number.isInteger(index) || index < 0 || index > frameCount || (index === frameCount && !tail)) {
    throw new RangeError(`${file}: frame index ${index} out of range (the file has ${frameCount} frames)`);
  }
  if (index === frameCount && tail) throw new TrajectoryError(file, index, tail.offset, tail.what);
}

/** Box vectors (rows a, b, c) from lengths and angles in degrees; a along x, b in the xy plane. */
export function boxFromLengthsAngles(a: number, b: number, c: number, alpha: number, beta: number, gamma: number): Float64Array {
  return boxFromLengthsCosines(a, b, c, cosDeg(alpha), cosDeg(beta), cosDeg(gamma));
}

export function boxFromLengthsCosines(a: number, b: number, c: number, cosAlpha: number, cosBeta: number, cosGamma: number): Float64Array {
  const sinGamma = Math.sqrt(Math.max(0, 1 - cosGamma * cosGamma));
  const box = new Float64Array(9);
  box[0] = a;
  box[3] = b * cosGamma;
  box[4] = b * sinGamma;
  box[6] = c * cosBeta;
  const cy = sinGamma > 0 ? (c * (cosAlpha - cosBeta * cosGamma)) / sinGamma : 0;
  box[7] = cy;
  box[8] = Math.sqrt(Math.max(0, c * c - box[6] * box[6] - cy * cy));
  return box;
}

/** cos of an angle in degrees, exact 0 at 90°. */
function cosDeg(deg: number): number {
  if (Math.abs(deg - 90) < 1e-9) return 0;
  return Math.cos((deg * Math.PI) / 180);
}
