/**
 * Trajectory reader contract: random access by frame index, one frame decoded at a time from a
 * ByteSource (never the whole file in memory).
 */

export type TrajectoryFormat = 'dcd' | 'xtc' | 'trr' | 'pdb' | 'gro';

export interface TrajectoryFrame {
  /** 0-based frame index. */
  index: number;
  /** xyz interleaved, ångström (nm of XTC/TRR/GRO converted). Length 3 × atomCount. */
  positions: Float32Array;
  /** 3×3 box vectors in ångström, one row per vector (a, b, c); null when the file has none. */
  box: Float64Array | null;
  /** Simulation time in ps, when the file records it. */
  time?: number;
  /** Integration step, when the file records it. */
  step?: number;
  /**
   * Per-axis min and max of `positions` (NaN skipped; 0..0 for an axis with no number), when the
   * reader got them for free while decoding (DCD's planar blocks); absent otherwise.
   */
  bounds?: { min: [number, number, number]; max: [number, number, number] };
}

export interface TrajectoryReader {
  /** File name, used in error messages. */
  readonly file: string;
  readonly format: TrajectoryFormat;
  readonly atomCount: number;
  /** Number of complete frames (a truncated or unreadable tail is not counted). */
  readonly frameCount: number;
  /** Time between consecutive frames in ps, when known. */
  readonly timestep?: number;
  /**
   * Decodes one frame. With `out` (length ≥ 3 × atomCount) the positions are written there and
   * `frame.positions` is `out`; otherwise a new array is allocated. Calls are serialized per reader.
   */
  readFrame(index: number, out?: Float32Array): Promise<TrajectoryFrame>;
  close?(): void;
}

/**
 * A truncated or corrupt frame (or header). `frame` is the 0-based frame index, -1 for the file
 * header; `byteOffset` is where in the file the problem was found.
 */
export class TrajectoryError extends Error {
  readonly file: string;
  readonly frame: number;
  readonly byteOffset: number;
  constructor(file: string, frame: number, byteOffset: number, what: string) {
    const where = frame < 0 ? 'header' : `frame ${frame}`;
    super(`${file}: ${where} at byte ${byteOffset}: ${what}`);
    this.name = 'TrajectoryError';
    this.file = file;
    this.frame = frame;
    this.byteOffset = byteOffset;
  }
}

/** Å per nm. */
export const NM_TO_ANGSTROM = 10;
