/**
 * Multi-frame GRO as a trajectory. A frame is a fixed number of lines: title, atom count, one line
 * per atom, box. One chunked pass over the lines records where each frame starts; a frame read
 * parses only its own bytes. Coordinates start at column 21, fields as wide as the distance
 * between the first two decimal points (8 for the usual %8.3f); nm are converted to Å. The title
 * may carry "t= <ps>" and "step= <n>". Box line: v1x v2y v3z [v1y v1z v2x v2z v3x v3y] in nm.
 */
import type { ByteSource } from './byte-source.ts';
import { SourceReader } from './binary-reader.ts';
import { OffsetIndexedReader } from './offset-indexed-reader.ts';
import { OffsetList, asciiString, forEachLine, parseFloatBytes, parseIntBytes, scanLines } from './text-lines.ts';
import { NM_TO_ANGSTROM, TrajectoryError, type TrajectoryFrame, type TrajectoryReader } from './types.ts';

export class GroFramesReader extends OffsetIndexedReader implements TrajectoryReader {
  readonly format = 'gro' as const;


  protected async decodeFrame(index: number, start: number, positions: Float32Array): Promise<TrajectoryFrame> {
    const bytes = await this.r.bytes(index, start, this.offsets[index + 1]! - start, 'truncated frame');
    const n = this.atomCount;
    let line = 0;
    let width = 8;
    let problem: TrajectoryError | null = null;
    let box: Float64Array | null = null;
    let time: number | undefined;
    let step: number | undefined;
    const fail = (s: number, what: string): false => {
      problem = new TrajectoryError(this.file, index, start + s, what);
      return false;
    };
    forEachLine(bytes, (s, e) => {
      if (line === 0) {
        const t = groTitleTimes(asciiString(bytes, s, e));
        time = t.time;
        step = t.step;
      } else if (line === 1) {
        const count = parseIntBytes(bytes, s, e);
        if (count !== n) return fail(s, `atom count ${n} expected, found "${asciiString(bytes, s, e).trim()}"`);
      } else if (line <= n + 1) {
        const atom = line - 2;
        if (atom === 0) width = groFieldWidth(bytes, s, e);
        for (let k = 0; k < 3; k++) {
          const a = s + 20 + width * k;
          const v = a + width <= e ? parseFloatBytes(bytes, a, a + width) : NaN;
          if (Number.isNaN(v)) return fail(s, `${'xyz'[k]} coordinate of atom ${atom + 1} (columns ${a - s + 1}-${a - s + width}) expected`);
          positions[3 * atom + k] = v * NM_TO_ANGSTROM;
        }
      } else if (line === n + 2) {
        box = parseGroBox(bytes, s, e);
        if (!box) return fail(s, 'box line (3 or 9 numbers) expected');
        return false;
      }
      line++;
      return true;
    });
    if (problem) throw problem;
    if (!box) throw new TrajectoryError(this.file, index, start, `frame of ${n + 3} lines expected`);
    const frame: TrajectoryFrame = { index, positions, box: (box as Float64Array).some((v) => v !== 0) ? box : null };
    if (time !== undefined) frame.time = time;
    if (step !== undefined) frame.step = step;
    return frame;
  }
}

/** "t= 10.000 step= 5000" in a GRO title. */
export function groTitleTimes(title: string): { time?: number; step?: number } {
  const out: { time?: number; step?: number } = {};
  const t = /\bt=\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)/.exec(title);
  if (t) out.time = Number(t[1]);
  const st = /\bstep=\s*([-+]?[0-9]+)/.exec(title);
  if (st) out.step = Number(st[1]);
  return out;
}

/** Width of a coordinate field: the distance between the first two decimal points after column 20. */
function groFieldWidth(buf: Uint8Array, s: number, e: number): number {
  const p1 = buf.subarray(s, e).indexOf(46, 20);
  if (p1 < 0) return 8;
  const p2 = buf.subarray(s, e).indexOf(46, p1 + 1);
  const w = p2 - p1;
  return p2 > 0 && w >= 4 && w <= 20 ? w : 8;
}

/** The box line (nm) → box vectors in Å, or null when unreadable. */
export function parseGroBox(buf: Uint8Array, s: number, e: number): Float64Array | null {
  const v: number[] = [];
  let i = s;
  while (i < e) {
    while (i < e && (buf[i] === 32 || buf[i] === 9)) i++;
    if (i >= e) break;
    let j = i;
    while (j < e && buf[j] !== 32 && buf[j] !== 9) j++;
    const x = parseFloatBytes(buf, i, j);
    if (Number.isNaN(x)) return null;
    v.push(x * NM_TO_ANGSTROM);
    i = j;
  }
  if (v.length !== 3 && v.length !== 9) return null;
  const [v1x, v2y, v3z, v1y = 0, v1z = 0, v2x = 0, v2z = 0, v3x = 0, v3y = 0] = v as [number, number, number, ...number[]];
  return new Float64Array([v1x, v1y, v1z, v2x, v2y, v2z, v3x, v3y, v3z]);
}

/** Indexes the frames of a GRO file in one chunked pass over its lines. */
export async function openGroFrames(source: ByteSource, file: string): Promise<GroFramesReader> {
  const r = new SourceReader(source, file);
  const offsets = new OffsetList(Math.floor(r.size / 3) + 2);
  let natoms = -1;
  let line = 0; // line within the current frame
  let frameStart = 0;
  let lastEnd = 0; // end of the last complete frame
  let tail: { offset: number; what: string } | null = null;
  let blankTail = true;
  const times: number[] = [];
  let title = '';
  await scanLines(source, (buf, s, e, off) => {
    if (line === 0) {
      frameStart = off;
      blankTail = true;
      for (let i = s; i < e; i++) if (buf[i] !== 32 && buf[i] !== 9) blankTail = false;
      title = times.length < 2 ? asciiString(buf, s, e) : '';
    } else if (line === 1) {
      const count = parseIntBytes(buf, s, e);
      if (natoms < 0) {
        if (!(count >= 0) || count * 20 > r.size) {
          tail = { offset: off, what: `atom count expected, found "${asciiString(buf, s, e).trim()}"` };
          return false;
        }
        natoms = count;
      } else if (count !== natoms) {
        tail = { offset: off, what: `atom count ${natoms} expected, found "${asciiString(buf, s, e).trim()}"` };
        return false;
      }
    }
    line++;
    if (line === natoms + 3) {
      offsets.push(frameStart);
      const t = groTitleTimes(title).time;
      if (times.length < 2 && t !== undefined) times.push(t);
      lastEnd = off + (e - s) + (buf[e] === 13 ? 2 : 1);
      line = 0;
    }
    return true;
  });
  if (!tail && line > 0 && !(line === 1 && blankTail)) {
    tail = { offset: frameStart, what: `truncated frame: ${natoms + 3} lines expected, found ${line}` };
  }
  if (natoms < 0) throw new TrajectoryError(file, -1, 0, tail ? (tail as { what: string }).what : 'GRO frame expected');
  const n = offsets.length;
  const offs = new Float64Array(n + 1);
  offs.set(offsets.data.subarray(0, n));
  offs[n] = Math.min(lastEnd, r.size);
  const dt = times.length === 2 ? times[1]! - times[0]! : undefined;
  return new GroFramesReader(r, natoms, offs, n, tail, dt !== undefined && dt > 0 ? dt : undefined);
}
