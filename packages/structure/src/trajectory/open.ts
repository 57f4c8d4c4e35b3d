/** Picks the trajectory reader for a file by format option, extension or content. */
import type { ByteSource } from './byte-source.ts';
import { openDcd } from './dcd.ts';
import { openGroFrames } from './gro-frames.ts';
import { openPdbModels } from './pdb-models.ts';
import { openTrr } from './trr.ts';
import { TrajectoryError, type TrajectoryFormat, type TrajectoryReader } from './types.ts';
import { openXtc } from './xtc.ts';

export interface OpenTrajectoryOptions {
  /** Expected atom count (of the topology); a trajectory with another count is rejected. */
  atomCount?: number;
  format?: TrajectoryFormat;
}

const EXTENSIONS: Record<string, TrajectoryFormat> = {
  dcd: 'dcd',
  xtc: 'xtc',
  trr: 'trr',
  pdb: 'pdb',
  ent: 'pdb',
  gro: 'gro',
};

/** Format from the file name's extension, or null. */
export function trajectoryFormatFromName(fileName: string): TrajectoryFormat | null {
  const m = /\.([A-Za-z0-9]+)$/.exec(fileName);
  return m ? (EXTENSIONS[m[1]!.toLowerCase()] ?? null) : null;
}

/** Format from the first bytes of the file, or null. */
export function trajectoryFormatFromContent(head: Uint8Array): TrajectoryFormat | null {
  if (head.byteLength >= 8) {
    const dv = new DataView(head.buffer, head.byteOffset, head.byteLength);
    const tag = (at: number): string => (head.byteLength >= at + 4 ? String.fromCharCode(head[at]!, head[at + 1]!, head[at + 2]!, head[at + 3]!) : '');
    const cord = (at: number): boolean => tag(at) === 'CORD' || tag(at) === 'VELD';
    if ((dv.getInt32(0, true) === 84 || dv.getInt32(0, false) === 84) && (cord(4) || cord(8))) return 'dcd';
    if (dv.getInt32(0, false) === 0 && dv.getInt32(4, false) === 84 && cord(8)) return 'dcd';
    const magic = dv.getInt32(0, false);
    if (magic === 1995 || magic === 2023) return 'xtc';
    if (magic === 1993) return 'trr';
  }
  const text = String.fromCharCode(...head.subarray(0, Math.min(head.byteLength, 4096)));
  if (/^(ATOM  |HETATM|MODEL |HEADER|REMARK|CRYST1|TITLE )/m.test(text)) return 'pdb';
  const lines = text.split('\n');
  if (lines.length > 2 && /^\s*\d+\s*$/.test(lines[1]!)) return 'gro';
  return null;
}

/**
 * Opens a trajectory for random access by frame index. Only headers (and, for text formats, one
 * pass over the lines) are read here; frames are read and decoded by `readFrame`.
 */
export async function openTrajectory(source: ByteSource, fileName: string, opts: OpenTrajectoryOptions = {}): Promise<TrajectoryReader> {
  const head = await source.read(0, Math.min(source.size, 4096));
  if (head.byteLength >= 2 && head[0] === 0x1f && head[1] === 0x8b) {
    throw new TrajectoryError(fileName, -1, 0, 'gzip-compressed trajectories cannot be read frame by frame; decompress the file first');
  }
  const format = opts.format ?? trajectoryFormatFromName(fileName) ?? trajectoryFormatFromContent(head.slice());
  if (!format) throw new TrajectoryError(fileName, -1, 0, 'unknown trajectory format (DCD, XTC, TRR, multi-model PDB or GRO expected)');
  let reader: TrajectoryReader;
  switch (format) {
    case 'dcd':
      reader = await openDcd(source, fileName);
      break;
    case 'xtc':
      reader = await openXtc(source, fileName);
      break;
    case 'trr':
      reader = await openTrr(source, fileName);
      break;
    case 'pdb':
      reader = await openPdbModels(source, fileName);
      break;
    case 'gro':
      reader = await openGroFrames(source, fileName);
      break;
  }
  if (opts.atomCount !== undefined && reader.atomCount !== opts.atomCount) {
    throw new TrajectoryError(fileName, -1, 0, `${opts.atomCount} atoms expected (the structure's), the trajectory has ${reader.atomCount}`);
  }
  return reader;
}
