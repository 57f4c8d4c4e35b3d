/**
 * GROMACS XTC trajectories (XDR, big-endian). Frames are variable-length; the index is built at
 * open by hopping from header to header (small reads), and each frame is decoded on demand.
 *
 * Frame: int magic (1995; 2023 = the large-file variant with a 64-bit byte count), int natoms,
 * int step, float time (ps), 9 floats box (nm, one row per vector), int natoms again, then either
 * 3·natoms floats (natoms ≤ 9, uncompressed) or float precision, int minint[3], int maxint[3],
 * int smallidx, int byte count, the compressed bytes padded to a multiple of 4 (see xtc-bits.ts).
 */
import type { ByteSource } from './byte-source.ts';
import { HEADER_WINDOW, SCAN_WINDOW, SourceReader, dataView, i32be } from './binary-reader.ts';
import { OffsetIndexedReader } from './offset-indexed-reader.ts';
import { BitReader, XtcBitsError, decodeXtcInts } from './xtc-bits.ts';
import { NM_TO_ANGSTROM, TrajectoryError, type TrajectoryFrame, type TrajectoryReader } from './types.ts';

export const XTC_MAGIC = 1995;
export const XTC_MAGIC_LARGE = 2023;
/** Bytes of a compressed frame header up to the data (92; 96 with the 64-bit byte count). */
export const XTC_HEADER_BYTES = 92;

export interface XtcFrameHeader {
  magic: number;
  natoms: number;
  step: number;
  /** ps */
  time: number;
  /** 9 floats, nm, one row per box vector. */
  box: Float32Array;
  /** Present for compressed frames (natoms > 9). */
  compressed: {
    precision: number;
    minint: [number, number, number];
    maxint: [number, number, number];
    smallidx: number;
    byteCount: number;
  } | null;
  /** Offset of the coordinate data (compressed bytes or raw floats) from the frame start. */
  dataOffset: number;
  /** Total bytes of the frame. */
  frameBytes: number;
}

/** Bytes needed to parse a frame header (enough for either variant). */
export const XTC_HEADER_PEEK = 96;

/**
 * Parses a frame header from `b` (the frame's first bytes, ≥ 56, ≥ 96 for compressed frames).
 * Returns a string (with the offset inside the frame) when the bytes are not a valid header.
 */
export function parseXtcHeader(b: Uint8Array): XtcFrameHeader | { error: string; at: number } {
  if (b.byteLength < 56) return { error: `frame header expected (56 bytes), ${b.byteLength} left`, at: 0 };
  const magic = i32be(b, 0);
  if (magic !== XTC_MAGIC && magic !== XTC_MAGIC_LARGE) return { error: `XTC magic 1995 expected, found ${magic}`, at: 0 };
  const natoms = i32be(b, 4);
  if (natoms < 0) return { error: `negative atom count ${natoms}`, at: 4 };
  const dv = dataView(b);
  const step = i32be(b, 8);
  const time = dv.getFloat32(12, false);
  const box = new Float32Array(9);
  for (let k = 0; k < 9; k++) box[k] = dv.getFloat32(16 + 4 * k, false);
  const lsize = i32be(b, 52);
  if (lsize !== natoms) return { error: `coordinate count ${natoms} expected, found ${lsize}`, at: 52 };
  if (natoms <= 9) return { magic, natoms, step, time, box, compressed: null, dataOffset: 56, frameBytes: 56 + 12 * natoms };
  const large = magic === XTC_MAGIC_LARGE;
  const need = large ? 96 : 92;
  if (b.byteLength < need) return { error: `compressed frame header expected (${need} bytes), ${b.byteLength} left`, at: 0 };
  const precision = dv.getFloat32(56, false);
  if (!(precision > 0) || !Number.isFinite(precision)) return { error: `invalid precision ${precision}`, at: 56 };
  const minint: [number, number, number] = [i32be(b, 60), i32be(b, 64), i32be(b, 68)];
  const maxint: [number, number, number] = [i32be(b, 72), i32be(b, 76), i32be(b, 80)];
  const smallidx = i32be(b, 84);
  const byteCount = large ? dv.getUint32(88, false) * 2 ** 32 + dv.getUint32(92, false) : i32be(b, 88);
  if (byteCount < 0) return { error: `negative compressed size ${byteCount}`, at: 88 };
  const frameBytes = need + Math.ceil(byteCount / 4) * 4;
  return { magic, natoms, step, time, box, compressed: { precision, minint, maxint, smallidx, byteCount }, dataOffset: need, frameBytes };
}

function isError(h: XtcFrameHeader | { error: string; at: number }): h is { error: string; at: number } {
  return 'error' in h;
}

export class XtcReader extends OffsetIndexedReader implements TrajectoryReader {
  readonly format = 'xtc' as const;
  private ints: Int32Array | null = null;
  private readonly bits = new BitReader(new Uint8Array(0), 0);

  protected async decodeFrame(index: number, start: number, positions: Float32Array): Promise<TrajectoryFrame> {
    const bytes = await this.r.bytes(index, start, this.offsets[index + 1]! - start, 'truncated frame');
    const h = parseXtcHeader(bytes);
    if (isError(h)) throw new TrajectoryError(this.file, index, start + h.at, h.error);
    if (h.natoms !== this.atomCount) throw new TrajectoryError(this.file, index, start + 4, `${this.atomCount} atoms expected, found ${h.natoms}`);
    const n = h.natoms;
    if (!h.compressed) {
      const dv = dataView(bytes);
      for (let j = 0; j < 3 * n; j++) positions[j] = dv.getFloat32(h.dataOffset + 4 * j, false) * NM_TO_ANGSTROM;
    } else {
      const c = h.compressed;
      // Every atom costs at least 2 bits, which bounds the allocation below by the file size.
      if (n > 4 * c.byteCount + 1) {
        throw new TrajectoryError(this.file, index, start + 88, `compressed size ${c.byteCount} bytes is too small for ${n} atoms`);
      }
      if (!this.ints) this.ints = new Int32Array(3 * n);
      const ints = this.ints;
      const data = bytes.subarray(h.dataOffset);
      try {
        decodeXtcInts(data, c.byteCount, n, c, ints, this.bits);
      } catch (e) {
        if (e instanceof XtcBitsError) {
          throw new TrajectoryError(this.file, index, start + h.dataOffset + Math.floor(e.bitOffset / 8), `corrupt compressed coordinates: ${e.message}`);
        }
        throw e;
      }
      const inv = Math.fround(1 / c.precision);
      for (let j = 0; j < 3 * n; j++) positions[j] = Math.fround(Math.fround(ints[j]!) * inv) * NM_TO_ANGSTROM;
    }
    const box = new Float64Array(9);
    for (let k = 0; k < 9; k++) box[k] = h.box[k]! * NM_TO_ANGSTROM;
    return { index, positions, box: box.some((v) => v !== 0) ? box : null, time: h.time, step: h.step };
  }
}

/** Opens an XTC file: scans the frame headers (a few bytes per frame) to build the frame index. */
export async function openXtc(source: ByteSource, file: string): Promise<XtcReader> {
  const r = new SourceReader(source, file);
  const first = await r.peek(0, XTC_HEADER_PEEK);
  const h0 = parseXtcHeader(first);
  if (isError(h0)) throw new TrajectoryError(file, -1, h0.at, h0.error);
  const natoms = h0.natoms;
  const maxFrames = Math.floor(r.size / 56) + 1;
  let offsets = new Float64Array(Math.min(1024, maxFrames + 1));
  let count = 0;
  let off = 0;
  let tail: { offset: number; what: string } | null = null;
  const times: number[] = [];
  // Read ahead generously for small frames, header-sized for large ones.
  let window = HEADER_WINDOW;
  while (off < r.size) {
    const b = await r.peek(off, XTC_HEADER_PEEK, window);
    const h = parseXtcHeader(b);
    if (isError(h)) {
      tail = { offset: off + h.at, what: h.error };
      break;
    }
    if (h.natoms !== natoms) {
      tail = { offset: off + 4, what: `${natoms} atoms expected, found ${h.natoms}` };
      break;
    }
    if (off + h.frameBytes > r.size) {
      tail = { offset: off, what: `truncated frame: needs ${h.frameBytes} bytes, the file has ${r.size - off} left` };
      break;
    }
    if (count + 1 >= offsets.length) {
      const grown = new Float64Array(Math.min(offsets.length * 2, maxFrames + 1));
      grown.set(offsets);
      offsets = grown;
    }
    offsets[count++] = off;
    if (times.length < 2) times.push(h.time);
    off += h.frameBytes;
    window = h.frameBytes < 8192 ? SCAN_WINDOW : XTC_HEADER_PEEK;
  }
  offsets[count] = off;
  const dt = times.length === 2 ? Math.fround(times[1]! - times[0]!) : undefined;
  return new XtcReader(r, natoms, offsets, count, tail, dt !== undefined && dt > 0 ? dt : undefined);
}
