/**
 * gzip with bounded allocation. The trailer's ISIZE (uncompressed size mod 2³²) is checked against
 * the caller's limit — and, where the caller knows it, the exact expected size — before the output
 * is allocated; the result is then checked against ISIZE and the CRC-32, so a truncated or corrupt
 * stream is an error, never silently short data.
 */
import { gunzipSync } from 'fflate';
import { VolumeError } from './model.ts';

export function isGzip(bytes: Uint8Array): boolean {
  return bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b;
}

/** The ISIZE field of a gzip member (last 4 bytes, little-endian). */
export function gzipClaimedSize(file: string, bytes: Uint8Array): number {
  if (bytes.length < 18) throw new VolumeError(file, 'gzip stream truncated (shorter than its header and trailer)');
  const n = bytes.length;
  return (bytes[n - 4]! | (bytes[n - 3]! << 8) | (bytes[n - 2]! << 16) | (bytes[n - 1]! << 24)) >>> 0;
}

export interface GunzipLimits {
  /** Largest output accepted. */
  maxBytes: number;
  /** Exact output size expected (raw files), checked against ISIZE before inflating. */
  expectedBytes?: number;
}

export function gunzipChecked(file: string, bytes: Uint8Array, limits: GunzipLimits): Uint8Array {
  const claimed = gzipClaimedSize(file, bytes);
  if (limits.expectedBytes !== undefined) {
    if (limits.expectedBytes > limits.maxBytes) throw new VolumeError(file, `expected ${limits.expectedBytes} bytes exceed the limit of ${limits.maxBytes}`);
    if (claimed !== limits.expectedBytes % 2 ** 32) {
      throw new VolumeError(file, `gzip holds ${claimed} bytes but the dimensions and type need ${limits.expectedBytes}`);
    }
  } else if (claimed > limits.maxBytes) {
    throw new VolumeError(file, `gzip claims ${claimed} bytes, over the limit of ${limits.maxBytes}`);
  }
  // Deflate expands at most ~1032×; a larger claim is a corrupt trailer.
  if (claimed > bytes.length * 1032) throw new VolumeError(file, `gzip trailer claims ${claimed} bytes, impossible for ${bytes.length} compressed bytes`);
  const size = limits.expectedBytes ?? claimed;
  let out: Uint8Array;
  try {
    out = gunzipSync(bytes, { out: new Uint8Array(size) });
  } catch (err) {
    throw new VolumeError(file, `gzip stream is corrupt (${(err as Error).message})`);
  }
  if (out.length !== size) throw new VolumeError(file, `gzip stream truncated: inflated ${out.length} of ${size} bytes`);
  const n = bytes.length;
  const crc = (bytes[n - 8]! | (bytes[n - 7]! << 8) | (bytes[n - 6]! << 16) | (bytes[n - 5]! << 24)) >>> 0;
  if (crc32(out) !== crc) throw new VolumeError(file, 'gzip CRC-32 mismatch (corrupt or multi-member stream)');
  return out.length === out.buffer.byteLength ? out : out.slice();
}

let CRC_TABLE: Uint32Array | undefined;

export function crc32(b: Uint8Array): number {
  let t = CRC_TABLE;
  if (t === undefined) {
    t = new Uint32Array(256);
    for (let i = 0; i < 256; i++) {
      let c = i;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      t[i] = c >>> 0;
    }
    CRC_TABLE = t;
  }
  let c = 0xffffffff;
  for (let i = 0; i < b.length; i++) c = t[(c ^ b[i]!) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
