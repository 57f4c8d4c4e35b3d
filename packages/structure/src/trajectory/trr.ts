/**
 * GROMACS TRR trajectories (XDR, big-endian), single or double precision.
 *
 * Frame header: int magic 1993, int 13 (string length + 1), XDR string "GMX_trn_file" (int length,
 * bytes padded to 4), 13 ints ir_size, e_size, box_size, vir_size, pres_size, top_size, sym_size,
 * x_size, v_size, f_size, natoms, step, nre, then real t and real λ. The real size (4 or 8) follows
 * from the block sizes (box_size / 9 or x_size / (3 · natoms), ...). Then the blocks box, vir, pres,
 * x, v, f, each present when its size is non-zero. Lengths in nm.
 *
 * Frames that carry no coordinates (velocity- or force-only frames) are not indexed: frame i of the
 * reader is the i-th frame with positions.
 */
import type { ByteSource } from './byte-source.ts';
import { HEADER_WINDOW, SCAN_WINDOW, SourceReader, dataView, i32be } from './binary-reader.ts';
import { OffsetIndexedReader, type BadTail } from './offset-indexed-reader.ts';
import { NM_TO_ANGSTROM, TrajectoryError, type TrajectoryFrame, type TrajectoryReader } from './types.ts';

export const TRR_MAGIC = 1993;
/** Enough bytes for any header with the standard version string. */
const HEADER_PEEK = 128;

export interface TrrFrameHeader {
  real: 4 | 8;
  natoms: number;
  step: number;
  time: number;
  lambda: number;
  boxSize: number;
  virSize: number;
  presSize: number;
  xSize: number;
  vSize: number;
  fSize: number;
  headerBytes: number;
  frameBytes: number;
}

/** Parses a frame header from the frame's first bytes. */
export function parseTrrHeader(b: Uint8Array): TrrFrameHeader | { error: string; at: number } {
  if (b.byteLength < 12) return { error: `frame header expected, ${b.byteLength} bytes left`, at: 0 };
  const magic = i32be(b, 0);
  if (magic !== TRR_MAGIC) return { error: `TRR magic 1993 expected, found ${magic}`, at: 0 };
  const slen = i32be(b, 8);
  if (slen < 0 || slen > 64) return { error: `implausible version string length ${slen}`, at: 8 };
  const strEnd = 12 + Math.ceil(slen / 4) * 4;
  const version = String.fromCharCode(...b.subarray(12, Math.min(12 + slen, b.byteLength)));
  if (version !== 'GMX_trn_file') return { error: `version string "GMX_trn_file" expected, found "${version}"`, at: 12 };
  if (b.byteLength < strEnd + 52) return { error: `frame header expected, ${b.byteLength} bytes left`, at: 0 };
  const ints: number[] = [];
  for (let k = 0; k < 13; k++) ints.push(i32be(b, strEnd + 4 * k));
  const [ir, e, boxSize, virSize, presSize, top, sym, xSize, vSize, fSize, natoms, step] = ints as [number, number, number, number, number, number, number, number, number, number, number, number];
  for (let k = 0; k < 11; k++) if (ints[k]! < 0) return { error: `negative size field ${ints[k]}`, at: strEnd + 4 * k };
  if (ir || e || top || sym) return { error: 'legacy input-record/energy/topology blocks are not supported', at: strEnd };
  let real = 0;
  if (boxSize) real = boxSize / 9;
  else if (natoms > 0 && xSize) real = xSize / (3 * natoms);
  else if (natoms > 0 && vSize) real = vSize / (3 * natoms);
  else if (natoms > 0 && fSize) real = fSize / (3 * natoms);
  if (real !== 4 && real !== 8) return { error: `cannot tell single from double precision (block sizes box ${boxSize}, x ${xSize}, natoms ${natoms})`, at: strEnd };
  for (const [size, what, at] of [
    [boxSize, 'box', 2],
    [virSize, 'virial', 3],
    [presSize, 'pressure', 4],
  ] as const) {
    if (size !== 0 && size !== 9 * real) return { error: `${what} block of ${9 * real} bytes expected, found ${size}`, at: strEnd + 4 * at };
  }
  for (const [size, what, at] of [
    [xSize, 'x', 7],
    [vSize, 'v', 8],
    [fSize, 'f', 9],
  ] as const) {
    if (size !== 0 && size !== 3 * natoms * real) return { error: `${what} block of ${3 * natoms * real} bytes expected, found ${size}`, at: strEnd + 4 * at };
  }
  const headerBytes = strEnd + 52 + 2 * real;
  if (b.byteLength < headerBytes) return { error: `frame header expected (${headerBytes} bytes), ${b.byteLength} left`, at: 0 };
  const dv = dataView(b);
  const rd = (at: number): number => (real === 4 ? dv.getFloat32(at, false) : dv.getFloat64(at, false));
  return {
    real,
    natoms,
    step,
    time: rd(strEnd + 52),
    lambda: rd(strEnd + 52 + real),
    boxSize,
    virSize,
    presSize,
    xSize,
    vSize,
    fSize,
    headerBytes,
    frameBytes: headerBytes + boxSize + virSize + presSize + xSize + vSize + fSize,
  };
}

function isError(h: TrrFrameHeader | { error: string; at: number }): h is { error: string; at: number } {
  return 'error' in h;
}

export class TrrReader extends OffsetIndexedReader implements TrajectoryReader {
  readonly format = 'trr' as const;
  readonly precision: 4 | 8;
  constructor(r: SourceReader, atomCount: number, precision: 4 | 8, offsets: Float64Array, frameCount: number, tail: BadTail | null, timestep?: number) {
    super(r, atomCount, offsets, frameCount, tail, timestep);
    this.precision = precision;
  }

  protected async decodeFrame(index: number, start: number, positions: Float32Array): Promise<TrajectoryFrame> {
    const head = await this.r.bytes(index, start, Math.min(HEADER_PEEK, this.r.size - start), 'truncated frame header');
    const h0 = parseTrrHeader(head);
    if (isError(h0)) throw new TrajectoryError(this.file, index, start + h0.at, h0.error);
    // Only the header, box and x blocks are read.
    const len = h0.headerBytes + h0.boxSize + h0.virSize + h0.presSize + h0.xSize;
    const bytes = await this.r.bytes(index, start, len, 'truncated frame');
    const h = parseTrrHeader(bytes);
    if (isError(h)) throw new TrajectoryError(this.file, index, start + h.at, h.error);
    if (h.natoms !== this.atomCount) throw new TrajectoryError(this.file, index, start, `${this.atomCount} atoms expected, found ${h.natoms}`);
    const dv = dataView(bytes);
    const real = h.real;
    let box: Float64Array | null = null;
    if (h.boxSize) {
      box = new Float64Array(9);
      for (let k = 0; k < 9; k++) {
        const at = h.headerBytes + real * k;
        box[k] = (real === 4 ? dv.getFloat32(at, false) : dv.getFloat64(at, false)) * NM_TO_ANGSTROM;
      }
      if (box.every((v) => v === 0)) box = null;
    }
    const x0 = h.headerBytes + h.boxSize + h.virSize + h.presSize;
    const m = 3 * h.natoms;
    if (real === 4) for (let j = 0; j < m; j++) positions[j] = dv.getFloat32(x0 + 4 * j, false) * NM_TO_ANGSTROM;
    else for (let j = 0; j < m; j++) positions[j] = dv.getFloat64(x0 + 8 * j, false) * NM_TO_ANGSTROM;
    return { index, positions, box, time: h.time, step: h.step };
  }
}

/** Opens a TRR file: scans the frame headers (a few bytes per frame) to index the frames with positions. */
export async function openTrr(source: ByteSource, file: string): Promise<TrrReader> {
  const r = new SourceReader(source, file);
  const h0 = parseTrrHeader(await r.peek(0, HEADER_PEEK));
  if (isError(h0)) throw new TrajectoryError(file, -1, h0.at, h0.error);
  const natoms = h0.natoms;
  const maxFrames = Math.floor(r.size / 84) + 1;
  let offsets = new Float64Array(Math.min(1024, maxFrames + 1));
  let count = 0;
  let off = 0;
  let tail: { offset: number; what: string } | null = null;
  const times: number[] = [];
  let window = HEADER_WINDOW;
  while (off < r.size) {
    const h = parseTrrHeader(await r.peek(off, HEADER_PEEK, window));
    if (isError(h)) {
      tail = { offset: off + h.at, what: h.error };
      break;
    }
    if (h.natoms !== natoms) {
      tail = { offset: off, what: `${natoms} atoms expected, found ${h.natoms}` };
      break;
    }
    if (off + h.frameBytes > r.size) {
      tail = { offset: off, what: `truncated frame: needs ${h.frameBytes} bytes, the file has ${r.size - off} left` };
      break;
    }
    if (h.xSize > 0) {
      if (count + 1 >= offsets.length) {
        const grown = new Float64Array(Math.min(offsets.length * 2, maxFrames + 1));
        grown.set(offsets);
        offsets = grown;
      }
      offsets[count++] = off;
      if (times.length < 2) times.push(h.time);
    }
    off += h.frameBytes;
    window = h.frameBytes < 8192 ? SCAN_WINDOW : HEADER_PEEK;
  }
  offsets[count] = off;
  const dt = times.length === 2 ? times[1]! - times[0]! : undefined;
  return new TrrReader(r, natoms, h0.real, offsets, count, tail, dt !== undefined && dt > 0 ? dt : undefined);
}
