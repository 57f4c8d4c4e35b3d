/**
 * DCD trajectories (CHARMM, NAMD and X-PLOR flavours). Fortran unformatted records with 32- or
 * 64-bit record markers, either endianness (detected from the first marker, which must be 84).
 *
 * Header: record 1 = 'CORD' + 20 int32 control words (ICNTRL), record 2 = titles (int32 count, 80
 * characters each), record 3 = atom count, record 4 (only with fixed atoms) = 1-based indices of the
 * free atoms. ICNTRL (0-based): [0] frames declared, [1] first step, [2] steps between frames,
 * [8] fixed atoms (NAMNF), [9] time step (float32 in AKMA units; X-PLOR: float64 in [9..10]),
 * [10] unit-cell block present, [11] 4th dimension present, [19] CHARMM version (0 = X-PLOR).
 *
 * Frame: [unit cell: 6 float64 = A, cos γ, B, cos β, cos α, C (degrees instead of cosines in NAMD
 * 2.5 files)], X, Y, Z records of float32 in Å, [4th-dimension record]. With fixed atoms the first
 * frame holds every atom and later frames only the free ones. Frames have a fixed size after the
 * first, so offsets are computed, never scanned.
 */
import { interleaveAxes } from '@vizstream/codec';
import type { ByteSource } from './byte-source.ts';
import { SourceReader, boxFromLengthsAngles, boxFromLengthsCosines, checkIndex, dataView, positionsOut } from './binary-reader.ts';
import { TrajectoryError, type TrajectoryFrame, type TrajectoryReader } from './types.ts';

/** The AKMA time unit in ps. */
export const AKMA_PS = 0.04888821;

export type DcdVariant = 'charmm' | 'namd' | 'xplor';

export interface DcdInfo {
  variant: DcdVariant;
  littleEndian: boolean;
  /** 4 or 8 (64-bit Fortran record markers). */
  markerBytes: 4 | 8;
  hasUnitCell: boolean;
  has4D: boolean;
  fixedAtomCount: number;
  /** Frame count written in the header (often wrong for appended or truncated files). */
  declaredFrameCount: number;
  firstStep: number;
  stepsPerFrame: number;
  /** Integration time step in ps. */
  deltaPs: number;
  title: string;
  headerBytes: number;
}

export class DcdReader implements TrajectoryReader {
  readonly format = 'dcd' as const;
  readonly file: string;
  readonly atomCount: number;
  readonly frameCount: number;
  readonly timestep?: number;
  readonly info: DcdInfo;
  private readonly r: SourceReader;
  private readonly free: Int32Array | null;
  private readonly firstFrameBytes: number;
  private readonly laterFrameBytes: number;
  private readonly tail: { offset: number; what: string } | null;
  private fixed: Float32Array | null = null;

  constructor(r: SourceReader, info: DcdInfo, atomCount: number, free: Int32Array | null) {
    this.r = r;
    this.file = r.file;
    this.info = info;
    this.atomCount = atomCount;
    this.free = free;
    const m = info.markerBytes;
    const cell = info.hasUnitCell ? 48 + 2 * m : 0;
    const records = info.has4D ? 4 : 3;
    this.firstFrameBytes = cell + records * (4 * atomCount + 2 * m);
    const moving = free ? free.length : atomCount;
    this.laterFrameBytes = cell + records * (4 * moving + 2 * m);
    const avail = r.size - info.headerBytes;
    let count = 0;
    let rest = avail;
    if (avail >= this.firstFrameBytes) {
      count = 1 + Math.floor((avail - this.firstFrameBytes) / this.laterFrameBytes);
      rest = avail - this.firstFrameBytes - (count - 1) * this.laterFrameBytes;
    }
    this.frameCount = count;
    const need = count === 0 ? this.firstFrameBytes : this.laterFrameBytes;
    this.tail = rest > 0 ? { offset: this.frameOffset(count), what: `truncated frame: needs ${need} bytes, the file has ${rest} left` } : null;
    const dt = info.deltaPs * info.stepsPerFrame;
    if (dt > 0 && Number.isFinite(dt)) this.timestep = dt;
  }

  /** Byte offset of frame `i` (computed, fixed-size frames). */
  frameOffset(i: number): number {
    if (i === 0) return this.info.headerBytes;
    return this.info.headerBytes + this.firstFrameBytes + (i - 1) * this.laterFrameBytes;
  }

  readFrame(index: number, out?: Float32Array): Promise<TrajectoryFrame> {
    return this.r.serialize(() => this.decode(index, out));
  }

  private async decode(index: number, out?: Float32Array): Promise<TrajectoryFrame> {
    checkIndex(this.file, index, this.frameCount, this.tail);
    const positions = positionsOut(this.file, this.atomCount, out);
    const n = this.atomCount;
    if (this.free && index > 0) {
      if (!this.fixed) {
        const first = new Float32Array(3 * n);
        await this.decodeInto(0, first, null);
        this.fixed = first;
      }
      positions.set(this.fixed.subarray(0, 3 * n));
    }
    const { box, bounds } = await this.decodeInto(index, positions, index > 0 ? this.free : null);
    const step = this.info.firstStep + index * this.info.stepsPerFrame;
    const frame: TrajectoryFrame = { index, positions, box, step };
    // with fixed atoms only the free ones were decoded: no bounds of the whole frame
    if (bounds && !(this.free && index > 0)) frame.bounds = bounds;
    if (this.info.deltaPs > 0) frame.time = step * this.info.deltaPs;
    return frame;
  }

  /**
   * Decodes frame `index` into `positions` (only the free atoms when `free` is given); returns the
   * box, and the bounds of what was decoded when the three blocks took the fast path.
   */
  private async decodeInto(index: number, positions: Float32Array, free: Int32Array | null): Promise<{ box: Float64Array | null; bounds?: TrajectoryFrame['bounds'] }> {
    const info = this.info;
    const m = info.markerBytes;
    const le = info.littleEndian;
    const start = this.frameOffset(index);
    const size = index === 0 ? this.firstFrameBytes : this.laterFrameBytes;
    const bytes = await this.r.bytes(index, start, size, 'truncated frame');
    const dv = dataView(bytes);
    let pos = 0;
    const marker = (expect: number, what: string): void => {
      const got = m === 4 ? dv.getInt32(pos, le) : Number(dv.getBigInt64(pos, le));
      if (got !== expect) {
        throw new TrajectoryError(this.file, index, start + pos, `record marker ${expect} (${what}) expected, found ${got}`);
      }
      pos += m;
    };
    let box: Float64Array | null = null;
    if (info.hasUnitCell) {
      marker(48, 'unit cell');
      const u: number[] = [];
      for (let k = 0; k < 6; k++) u.push(dv.getFloat64(pos + 8 * k, le));
      pos += 48;
      marker(48, 'end of unit cell');
      box = dcdCellToBox(u);
    }
    const count = free ? free.length : this.atomCount;
    const axes = ['X', 'Y', 'Z'];
    // Blocks in host byte order and aligned are read as floats and interleaved together after the
    // three are checked, with the frame's bounds in the same pass (codec's interleaveAxes, SIMD
    // WebAssembly for large frames): measured at 959 k atoms, ~5 ms against ~9 for one JavaScript
    // pass per axis plus ~5–13 for the bounds, and ~14–27 for the DataView loop. The three blocks
    // are aligned alike: each starts 4·count + 2 markers (4 or 8 bytes each) after the last.
    const floats = !free && le === HOST_LITTLE_ENDIAN && (bytes.byteOffset + pos + m) % 4 === 0;
    const blocks: Float32Array[] = [];
    for (let k = 0; k < 3; k++) {
      marker(4 * count, `${axes[k]} coordinates of ${count} atoms`);
      if (floats) {
        blocks.push(new Float32Array(bytes.buffer, bytes.byteOffset + pos, count));
      } else if (free) {
        for (let j = 0; j < count; j++) positions[3 * free[j]! + k] = dv.getFloat32(pos + 4 * j, le);
      } else {
        for (let j = 0; j < count; j++) positions[3 * j + k] = dv.getFloat32(pos + 4 * j, le);
      }
      pos += 4 * count;
      marker(4 * count, `end of ${axes[k]} coordinates`);
    }
    let bounds: TrajectoryFrame['bounds'];
    if (floats) {
      const r = interleaveAxes(blocks[0]!, blocks[1]!, blocks[2]!, positions);
      bounds = { min: r.min, max: r.max };
    }
    if (info.has4D) {
      marker(4 * count, '4th-dimension coordinates');
      pos += 4 * count;
      marker(4 * count, 'end of 4th-dimension coordinates');
    }
    return bounds ? { box, bounds } : { box };
  }
}

/**
 * The DCD unit-cell block [A, cos γ, B, cos β, cos α, C] (angles in degrees when any of the three
 * lies outside [-1, 1], as NAMD 2.5 wrote them) to box vectors.
 */
export function dcdCellToBox(u: ArrayLike<number>): Float64Array | null {
  const a = u[0]!, g = u[1]!, b = u[2]!, be = u[3]!, al = u[4]!, c = u[5]!;
  if (!(a > 0 && b > 0 && c > 0)) return null;
  if (Math.abs(g) <= 1 && Math.abs(be) <= 1 && Math.abs(al) <= 1) return boxFromLengthsCosines(a, b, c, al, be, g);
  return boxFromLengthsAngles(a, b, c, al, be, g);
}

/** Parses the DCD header; frames are decoded on demand. */
export async function openDcd(source: ByteSource, file: string): Promise<DcdReader> {
  const r = new SourceReader(source, file);
  const head = await r.peek(0, 16);
  if (head.byteLength < 16) throw new TrajectoryError(file, -1, 0, `DCD header expected, the file has ${head.byteLength} bytes`);
  const dv0 = dataView(head);
  const isMagic = (at: number): boolean => {
    const s = String.fromCharCode(head[at]!, head[at + 1]!, head[at + 2]!, head[at + 3]!);
    return s === 'CORD' || s === 'VELD';
  };
  let le: boolean;
  let m: 4 | 8;
  if (dv0.getInt32(0, true) === 84 && isMagic(4)) [le, m] = [true, 4];
  else if (dv0.getInt32(0, false) === 84 && isMagic(4)) [le, m] = [false, 4];
  else if (dv0.getInt32(0, true) === 84 && dv0.getInt32(4, true) === 0 && isMagic(8)) [le, m] = [true, 8];
  else if (dv0.getInt32(0, false) === 0 && dv0.getInt32(4, false) === 84 && isMagic(8)) [le, m] = [false, 8];
  else throw new TrajectoryError(file, -1, 0, "DCD header expected (record of 84 bytes starting with 'CORD')");

  const readMarker = (bytes: Uint8Array, at: number): number => {
    const dv = dataView(bytes);
    return m === 4 ? dv.getInt32(at, le) : Number(dv.getBigInt64(at, le));
  };
  /** One Fortran record at `offset`: content bytes (copied) and the offset after it. */
  const record = async (offset: number, what: string, maxLength: number): Promise<{ data: Uint8Array; next: number }> => {
    const mk = await r.bytes(-1, offset, m, `${what} record marker`);
    const len = readMarker(mk, 0);
    if (len < 0 || len > maxLength) throw new TrajectoryError(file, -1, offset, `${what} record: implausible length ${len}`);
    const all = await r.bytes(-1, offset, len + 2 * m, `${what} record`);
    const end = readMarker(all, m + len);
    if (end !== len) throw new TrajectoryError(file, -1, offset + m + len, `${what} record: end marker ${len} expected, found ${end}`);
    return { data: all.slice(m, m + len), next: offset + len + 2 * m };
  };

  const h1 = await record(0, 'control', 84);
  if (h1.data.byteLength !== 84) throw new TrajectoryError(file, -1, 0, `control record of 84 bytes expected, found ${h1.data.byteLength}`);
  const hv = dataView(h1.data);
  const icntrl = new Int32Array(20);
  for (let k = 0; k < 20; k++) icntrl[k] = hv.getInt32(4 + 4 * k, le);
  const version = icntrl[19]!;
  const charmm = version !== 0;
  const deltaAkma = charmm ? hv.getFloat32(4 + 36, le) : hv.getFloat64(4 + 36, le);

  const h2 = await record(h1.next, 'title', r.size);
  let title = '';
  if (h2.data.byteLength >= 4) {
    const ntitle = dataView(h2.data).getInt32(0, le);
    const text = h2.data.subarray(4, 4 + Math.max(0, Math.min(ntitle * 80, h2.data.byteLength - 4)));
    const lines: string[] = [];
    for (let t = 0; t < text.byteLength; t += 80) {
      lines.push(String.fromCharCode(...text.subarray(t, Math.min(t + 80, text.byteLength))).trimEnd());
    }
    title = lines.join('\n');
  }

  const h3 = await record(h2.next, 'atom count', 4);
  if (h3.data.byteLength !== 4) throw new TrajectoryError(file, -1, h2.next, `atom count record of 4 bytes expected, found ${h3.data.byteLength}`);
  const natoms = dataView(h3.data).getInt32(0, le);
  if (natoms <= 0 || 12 * natoms > r.size) throw new TrajectoryError(file, -1, h2.next + m, `implausible atom count ${natoms} for a file of ${r.size} bytes`);
  let headerBytes = h3.next;

  const nfixed = icntrl[8]!;
  let free: Int32Array | null = null;
  if (nfixed !== 0) {
    if (nfixed < 0 || nfixed >= natoms) throw new TrajectoryError(file, -1, 4 + 4 * 8 + m, `fixed atom count ${nfixed} out of range for ${natoms} atoms`);
    const nfree = natoms - nfixed;
    const h4 = await record(headerBytes, 'free atom', 4 * nfree);
    if (h4.data.byteLength !== 4 * nfree) throw new TrajectoryError(file, -1, headerBytes, `free atom index record of ${4 * nfree} bytes expected, found ${h4.data.byteLength}`);
    const fv = dataView(h4.data);
    free = new Int32Array(nfree);
    for (let j = 0; j < nfree; j++) {
      const idx = fv.getInt32(4 * j, le);
      if (idx < 1 || idx > natoms) throw new TrajectoryError(file, -1, headerBytes + m + 4 * j, `free atom index ${idx} out of range 1..${natoms}`);
      free[j] = idx - 1;
    }
    headerBytes = h4.next;
  }

  const variant: DcdVariant = !charmm ? 'xplor' : /NAMD/i.test(title) ? 'namd' : 'charmm';
  const info: DcdInfo = {
    variant,
    littleEndian: le,
    markerBytes: m,
    hasUnitCell: charmm && icntrl[10] !== 0,
    has4D: charmm && icntrl[11] !== 0,
    fixedAtomCount: nfixed,
    declaredFrameCount: icntrl[0]!,
    firstStep: icntrl[1]!,
    stepsPerFrame: icntrl[2]!,
    deltaPs: Number.isFinite(deltaAkma) ? deltaAkma * AKMA_PS : 0,
    title,
    headerBytes,
  };
  return new DcdReader(r, info, natoms, free);
}

const HOST_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
