/**
 * The part every trajectory reader with a frame-offset index shares (XTC, TRR, multi-frame GRO):
 * `frameCount + 1` byte offsets (frame starts, then the end of the last complete frame), the
 * description of a bad tail (frames from there on error with its byte offset), calls serialized
 * per reader, index and output-buffer checks. Subclasses decode one frame from its start offset.
 */
import { SourceReader, checkIndex, positionsOut } from './binary-reader.ts';
import type { TrajectoryFrame, TrajectoryReader } from './types.ts';

export interface BadTail { offset: number; what: string }

export abstract class OffsetIndexedReader implements Omit<TrajectoryReader, 'format'> {
  readonly file: string;
  readonly atomCount: number;
  readonly frameCount: number;
  readonly timestep?: number;
  protected readonly r: SourceReader;
  /** frameCount + 1 offsets: frame starts, then the end of the last complete frame. */
  protected readonly offsets: Float64Array;
  protected readonly tail: BadTail | null;

  constructor(r: SourceReader, atomCount: number, offsets: Float64Array, frameCount: number, tail: BadTail | null, timestep?: number) {
    this.r = r;
    this.file = r.file;
    this.atomCount = atomCount;
    this.offsets = offsets;
    this.frameCount = frameCount;
    this.tail = tail;
    if (timestep !== undefined) this.timestep = timestep;
  }

  /** Byte offset of frame `i` (0 ≤ i ≤ frameCount). */
  frameOffset(i: number): number {
    return this.offsets[i]!;
  }

  readFrame(index: number, out?: Float32Array): Promise<TrajectoryFrame> {
    return this.r.serialize(() => {
      checkIndex(this.file, index, this.frameCount, this.tail);
      return this.decodeFrame(index, this.offsets[index]!, positionsOut(this.file, this.atomCount, out));
    });
  }

  /** Decodes frame `index`, which starts at byte `start`, into `positions` (xyz, Å). */
  protected abstract decodeFrame(index: number, start: number, positions: Float32Array): Promise<TrajectoryFrame>;
}
