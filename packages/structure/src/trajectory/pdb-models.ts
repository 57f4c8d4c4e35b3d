/**
 * Multi-model PDB as a trajectory: each MODEL … ENDMDL block is a frame (a file without MODEL
 * records is one frame). One pass over the lines, in chunks, records where each model starts and
 * ends and how many ATOM/HETATM records it has; a frame read parses only its own bytes.
 * Coordinates: columns 31-38, 39-46, 47-54 (Å). Box from CRYST1 (the 1 Å placeholder is ignored).
 */
import type { ByteSource } from './byte-source.ts';
import { SourceReader, boxFromLengthsAngles, checkIndex, positionsOut } from './binary-reader.ts';
import { OffsetList, asciiString, forEachLine, parseFloatBytes, scanLines, startsWith } from './text-lines.ts';
import { TrajectoryError, type TrajectoryFrame, type TrajectoryReader } from './types.ts';

function isAtomRecord(buf: Uint8Array, s: number, e: number): boolean {
  return startsWith(buf, s, e, 'ATOM  ') || startsWith(buf, s, e, 'HETATM');
}

export class PdbModelsReader implements TrajectoryReader {
  readonly format = 'pdb' as const;
  readonly file: string;
  readonly atomCount: number;
  readonly frameCount: number;
  private readonly r: SourceReader;
  private readonly starts: Float64Array;
  private readonly ends: Float64Array;
  private readonly counts: Float64Array;
  private readonly box: Float64Array | null;
  private readonly tail: { offset: number; what: string } | null;

  constructor(
    r: SourceReader,
    models: { starts: Float64Array; ends: Float64Array; counts: Float64Array; complete: number },
    box: Float64Array | null,
    tail: { offset: number; what: string } | null,
  ) {
    this.r = r;
    this.file = r.file;
    this.starts = models.starts;
    this.ends = models.ends;
    this.counts = models.counts;
    this.frameCount = models.complete;
    this.atomCount = models.counts.length ? models.counts[0]! : 0;
    this.box = box;
    this.tail = tail;
  }

  /** Byte offset where model `i` starts (its MODEL record, or 0 for a file without MODEL records). */
  frameOffset(i: number): number {
    return this.starts[i]!;
  }

  readFrame(index: number, out?: Float32Array): Promise<TrajectoryFrame> {
    return this.r.serialize(() => this.decode(index, out));
  }

  private async decode(index: number, out?: Float32Array): Promise<TrajectoryFrame> {
    checkIndex(this.file, index, this.frameCount, this.tail);
    const start = this.starts[index]!;
    if (this.counts[index] !== this.atomCount) {
      throw new TrajectoryError(this.file, index, start, `model with ${this.atomCount} atoms (as the first) expected, found ${this.counts[index]}`);
    }
    const positions = positionsOut(this.file, this.atomCount, out);
    const bytes = await this.r.bytes(index, start, this.ends[index]! - start, 'truncated model');
    let atom = 0;
    let problem: TrajectoryError | null = null;
    forEachLine(bytes, (s, e) => {
      if (!isAtomRecord(bytes, s, e)) return true;
      if (atom >= this.atomCount) {
        problem = new TrajectoryError(this.file, index, start + s, `at most ${this.atomCount} atoms expected in the model`);
        return false;
      }
      for (let k = 0; k < 3; k++) {
        const a = s + 30 + 8 * k;
        const v = e >= a + 8 ? parseFloatBytes(bytes, a, a + 8) : NaN;
        if (Number.isNaN(v)) {
          const col = 31 + 8 * k;
          problem = new TrajectoryError(this.file, index, start + s, `${'xyz'[k]} coordinate in columns ${col}-${col + 7} expected, found "${asciiString(bytes, Math.min(a, e), Math.min(a + 8, e))}"`);
          return false;
        }
        positions[3 * atom + k] = v;
      }
      atom++;
      return true;
    });
    if (problem) throw problem;
    if (atom !== this.atomCount) throw new TrajectoryError(this.file, index, start, `${this.atomCount} atoms expected, found ${atom}`);
    return { index, positions, box: this.box ? this.box.slice() : null };
  }
}

/** CRYST1 → box vectors in Å; null for the 1 Å cubic placeholder or an unreadable record. */
export function pdbCrystBox(buf: Uint8Array, s: number, e: number): Float64Array | null {
  const f = (a: number, b: number): number => (e >= b ? parseFloatBytes(buf, s + a, s + b) : e > s + a ? parseFloatBytes(buf, s + a, e) : NaN);
  const a = f(6, 15), b = f(15, 24), c = f(24, 33);
  const al = f(33, 40), be = f(40, 47), ga = f(47, 54);
  if (![a, b, c, al, be, ga].every(Number.isFinite) || !(a > 0 && b > 0 && c > 0)) return null;
  if (a === 1 && b === 1 && c === 1) return null;
  return boxFromLengthsAngles(a, b, c, al, be, ga);
}

/** Indexes the models of a PDB file in one chunked pass over its lines. */
export async function openPdbModels(source: ByteSource, file: string): Promise<PdbModelsReader> {
  const r = new SourceReader(source, file);
  const bound = Math.floor(r.size / 6) + 2;
  const starts = new OffsetList(bound);
  const ends = new OffsetList(bound);
  const counts = new OffsetList(bound);
  let box: Float64Array | null = null;
  let sawModel = false;
  let open = false; // inside MODEL … ENDMDL
  let openStart = 0;
  let count = 0;
  let sawEnd = false;
  let looseAtoms = 0; // atoms outside MODEL blocks, for files without MODEL records
  let looseEnd = 0;
  await scanLines(source, (buf, s, e, off) => {
    if (e - s < 3) return true;
    if (isAtomRecord(buf, s, e)) {
      if (open) count++;
      else if (!sawModel) {
        looseAtoms++;
        looseEnd = off + (e - s);
      }
    } else if (startsWith(buf, s, e, 'MODEL')) {
      if (open) {
        // MODEL without ENDMDL before it: close the previous model here.
        starts.push(openStart);
        ends.push(off);
        counts.push(count);
      }
      sawModel = true;
      open = true;
      openStart = off;
      count = 0;
    } else if (startsWith(buf, s, e, 'ENDMDL')) {
      if (open) {
        starts.push(openStart);
        ends.push(off + (e - s));
        counts.push(count);
        open = false;
      }
    } else if (startsWith(buf, s, e, 'CRYST1') && !box && !sawModel) {
      box = pdbCrystBox(buf, s, e);
    } else if (e - s >= 3 && startsWith(buf, s, e, 'END') && (e - s === 3 || buf[s + 3] === 32)) {
      sawEnd = true;
      if (!open) return false;
    }
    return true;
  });
  let tail: { offset: number; what: string } | null = null;
  if (!sawModel) {
    if (looseAtoms === 0) throw new TrajectoryError(file, -1, 0, 'no ATOM or HETATM records');
    starts.push(0);
    ends.push(looseEnd);
    counts.push(looseAtoms);
  } else if (open) {
    if (sawEnd) {
      starts.push(openStart);
      ends.push(r.size);
      counts.push(count);
    } else {
      tail = { offset: openStart, what: 'truncated model: ENDMDL expected before the end of the file' };
    }
  }
  const n = starts.length;
  // The unfinished model's offset is kept after the complete ones for frameOffset(frameCount).
  const startArr = new Float64Array(n + 1);
  startArr.set(starts.data.subarray(0, n));
  startArr[n] = tail ? tail.offset : r.size;
  if (n === 0 && !tail) throw new TrajectoryError(file, -1, 0, 'no complete MODEL … ENDMDL block');
  const firstCount = n ? counts.data[0]! : 0;
  return new PdbModelsReader(
    r,
    { starts: startArr, ends: ends.data.slice(0, n), counts: n ? counts.data.slice(0, n) : new Float64Array([firstCount]), complete: n },
    box,
    tail,
  );
}
