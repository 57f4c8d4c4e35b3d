/// <reference path="./snappyjs.d.ts" />
/**
 * Snappy is the only runtime dependency, and it is loaded lazily: nothing imports `snappyjs`
 * until a caller asks for it.
 *
 *   await ensureSnappy();            // dynamic import('snappyjs'), once; works in Node, Vite, workers
 *   setSnappy({ compress, uncompress });   // or register a codec you loaded yourself (sync API)
 *
 * Every encoder/decoder of this package is synchronous; when it meets a Snappy-coded message
 * (or is asked to write one) before a codec is registered it raises
 * `CodecError('codec-unavailable')`. `decodeFrameAsync` & co. call ensureSnappy for you.
 */
import { CodecError } from './errors.ts';

export interface SnappyCodec {
  compress(data: Uint8Array): Uint8Array;
  /** `maxLength`: refuse (throw) when the stream announces more bytes than this. */
  uncompress(data: Uint8Array, maxLength?: number): Uint8Array;
}

let current: SnappyCodec | undefined;
let loading: Promise<SnappyCodec> | undefined;

/** Register a Snappy implementation (e.g. `import * as snappy from 'snappyjs'`). */
export function setSnappy(codec: SnappyCodec | undefined): void {
  current = codec;
}

/** The registered Snappy codec, if any. */
export function getSnappy(): SnappyCodec | undefined {
  return current;
}

/** Load snappyjs with a dynamic import (once) and register it. */
export function ensureSnappy(): Promise<SnappyCodec> {
  if (current) return Promise.resolve(current);
  loading ??= import('snappyjs').then(
    (mod: unknown) => {
      const m = mod as { default?: SnappyCodec } & Partial<SnappyCodec>;
      const codec = typeof m.compress === 'function' && typeof m.uncompress === 'function' ? (m as SnappyCodec) : m.default;
      if (!codec || typeof codec.uncompress !== 'function') throw new Error('snappyjs did not load');
      current ??= { compress: (d) => codec.compress(d), uncompress: (d, max) => codec.uncompress(d, max) };
      return current;
    },
    (e: unknown) => {
      loading = undefined;
      throw e;
    },
  );
  return loading;
}

export function requireSnappy(offset: number): SnappyCodec {
  if (!current) throw new CodecError('codec-unavailable', offset, 'Snappy-coded data: call `await ensureSnappy()` or `setSnappy(codec)` first');
  return current;
}

/** Reads the varint uncompressed-length preamble of a raw Snappy block (-1 when malformed). */
export function snappyLength(data: Uint8Array): number {
  let v = 0;
  for (let i = 0, shift = 0; i < 5 && i < data.length; i++, shift += 7) {
    const b = data[i]!;
    v += (b & 0x7f) * 2 ** shift;
    if (b < 0x80) return v <= 0xffffffff ? v : -1;
  }
  return -1;
}

/** Snappy's best case is a 3-byte copy tag per 64 output bytes: no valid stream expands more than ~21.4×. */
export const SNAPPY_MAX_RATIO = 22;

/**
 * Uncompress exactly `expected` bytes, checking the stream's own preamble first so that a hostile
 * length can never drive an allocation.
 */
export function snappyUncompress(data: Uint8Array, expected: number, offset: number): Uint8Array {
  const codec = requireSnappy(offset);
  const announced = snappyLength(data);
  if (announced !== expected) throw new CodecError('invalid', offset, `Snappy stream announces ${announced} bytes, header says ${expected}`);
  if (expected > SNAPPY_MAX_RATIO * data.length + 16) throw new CodecError('out-of-bounds', offset, `Snappy length ${expected} impossible for ${data.length} compressed bytes`);
  let out: Uint8Array;
  try {
    out = codec.uncompress(data, expected);
  } catch (e) {
    throw new CodecError('invalid', offset, `Snappy stream is corrupt (${(e as Error).message})`);
  }
  if (out.length !== expected) throw new CodecError('invalid', offset, `Snappy produced ${out.length} bytes, expected ${expected}`);
  return out;
}

export function snappyCompress(data: Uint8Array): Uint8Array {
  return requireSnappy(-1).compress(data);
}
