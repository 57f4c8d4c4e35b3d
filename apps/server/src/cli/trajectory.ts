/**
 * Shared by `inspect TRAJ --top`, `dump` and `encode`: opens a topology + trajectory pair the way
 * the server does (parseTopology, openFileByteSource, openTrajectory with the topology's atom
 * count), the format 2 quantization box the server would use (sampled frames plus a margin,
 * grown when a frame leaves it), and box vectors as lengths and angles.
 */
import type { Structure } from '@vizstream/structure';
import type { Vec3 } from '@vizstream/codec';
import { UsageError, type ParsedArgs } from './args.ts';
import { openFileByteSource, type FileByteSource } from '../trajectories/file-source.ts';
import { boxMargin } from '../trajectories/handle.ts';
import { openTrajectory, type TrajectoryReader } from '../trajectories/readers.ts';
import { parseTopology } from '../trajectories/topology.ts';

export interface OpenPair {
  file: string;
  topologyFile: string;
  topology: Structure;
  reader: TrajectoryReader;
  close(): Promise<void>;
}

/** The --top flag, required by every trajectory command. */
export function topologyFlag(args: ParsedArgs, command: string): string {
  const top = args.strings.get('top');
  if (top === undefined) throw new UsageError(`${command} TRAJ needs --top TOPOLOGY (a PSF, PDB or GRO file with the trajectory's atoms)`);
  return top;
}

/** Parses the topology, then opens the trajectory against its atom count. Errors name the file. */
export async function openPair(file: string, topologyFile: string): Promise<OpenPair> {
  let topology: Structure;
  try {
    topology = await parseTopology(topologyFile, topologyFile);
  } catch (err) {
    throw named(topologyFile, err);
  }
  let source: FileByteSource;
  try {
    source = await openFileByteSource(file);
  } catch (err) {
    throw named(file, err);
  }
  try {
    const reader = await openTrajectory(source, file, { atomCount: topology.atomCount });
    return {
      file,
      topologyFile,
      topology,
      reader,
      close: async () => {
        reader.close?.();
        await source.close();
      },
    };
  } catch (err) {
    await source.close().catch(() => undefined);
    throw named(file, err);
  }
}

/** An error whose one-line message names `file` (read errors as load.ts words them). */
function named(file: string, err: unknown): Error {
  const code = (err as NodeJS.ErrnoException).code;
  if (typeof code === 'string' && code.startsWith('E')) {
    return new Error(`${file}: cannot read (${code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'is a directory' : code})`);
  }
  const message = err instanceof Error ? err.message : String(err);
  if (message.includes(file)) return err instanceof Error ? err : new Error(message);
  return new Error(`${file}: ${message}`);
}

/** Data bounding box of the finite atoms of a frame (xyz interleaved); [0,0,0] twice when none is finite. */
export function dataBox(xyz: Float32Array): { min: Vec3; max: Vec3 } {
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < xyz.length; i += 3) {
    const x = xyz[i]!;
    const y = xyz[i + 1]!;
    const z = xyz[i + 2]!;
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) continue;
    if (x < min[0]) min[0] = x;
    if (y < min[1]) min[1] = y;
    if (z < min[2]) min[2] = z;
    if (x > max[0]) max[0] = x;
    if (y > max[1]) max[1] = y;
    if (z > max[2]) max[2] = z;
  }
  if (!(min[0] <= max[0])) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}

/**
 * The format 2 quantization box, as TrajectoryHandle keeps it: frames sampled across the
 * trajectory (first, quartiles, last) plus a margin; `fit` grows it (with a new margin) when a
 * frame leaves it and says so, so that the caller restarts its encoder (a new key frame).
 */
export class QuantBox {
  min: Vec3 = [0, 0, 0];
  max: Vec3 = [0, 0, 0];

  static async sample(reader: TrajectoryReader): Promise<QuantBox> {
    const n = reader.frameCount;
    const box = new QuantBox();
    const min: Vec3 = [Infinity, Infinity, Infinity];
    const max: Vec3 = [-Infinity, -Infinity, -Infinity];
    const out = new Float32Array(3 * reader.atomCount);
    for (const i of [...new Set([0, Math.floor(n / 4), Math.floor(n / 2), Math.floor((3 * n) / 4), n - 1])]) {
      const b = dataBox((await reader.readFrame(i, out)).positions);
      for (let a = 0; a < 3; a++) {
        min[a] = Math.min(min[a]!, b.min[a]!);
        max[a] = Math.max(max[a]!, b.max[a]!);
      }
    }
    box.set(min, max);
    return box;
  }

  private set(min: Vec3, max: Vec3): void {
    const m = boxMargin(min, max);
    this.min = [min[0] - m, min[1] - m, min[2] - m];
    this.max = [max[0] + m, max[1] + m, max[2] + m];
  }

  /** Grows the box so that it holds `b`; true when it grew. */
  fit(b: { min: Vec3; max: Vec3 }): boolean {
    const lo = this.min;
    const hi = this.max;
    if (b.min[0] >= lo[0] && b.min[1] >= lo[1] && b.min[2] >= lo[2] && b.max[0] <= hi[0] && b.max[1] <= hi[1] && b.max[2] <= hi[2]) return false;
    this.set(
      [Math.min(lo[0], b.min[0]), Math.min(lo[1], b.min[1]), Math.min(lo[2], b.min[2])],
      [Math.max(hi[0], b.max[0]), Math.max(hi[1], b.max[1]), Math.max(hi[2], b.max[2])],
    );
    return true;
  }
}

/** 3×3 box vectors (rows a, b, c) → [a, b, c, alpha, beta, gamma] in Å and degrees (4 decimals). */
export function boxLengthsAngles(box: ArrayLike<number>): number[] {
  const v = (r: number): [number, number, number] => [box[3 * r]!, box[3 * r + 1]!, box[3 * r + 2]!];
  const dot = (p: number[], q: number[]) => p[0]! * q[0]! + p[1]! * q[1]! + p[2]! * q[2]!;
  const A = v(0);
  const B = v(1);
  const C = v(2);
  const a = Math.sqrt(dot(A, A));
  const b = Math.sqrt(dot(B, B));
  const c = Math.sqrt(dot(C, C));
  const angle = (p: number[], q: number[], lp: number, lq: number) =>
    lp > 0 && lq > 0 ? (Math.acos(Math.max(-1, Math.min(1, dot(p, q) / (lp * lq)))) * 180) / Math.PI : 90;
  const r4 = (x: number) => Math.round(x * 1e4) / 1e4;
  return [a, b, c, angle(B, C, b, c), angle(A, C, a, c), angle(A, B, a, b)].map(r4);
}

/** `inspect TRAJ --top TOPOLOGY`: {format, atoms, frames, timeStep, box}. */
export const TRAJECTORY_INSPECT_KEYS = ['format', 'atoms', 'frames', 'timeStep', 'box'] as const;

export async function inspectTrajectory(file: string, topologyFile: string, json: boolean, write: (s: string) => void): Promise<void> {
  const pair = await openPair(file, topologyFile);
  try {
    const r = pair.reader;
    let box: number[] | null = null;
    if (r.frameCount > 0) {
      const f0 = await r.readFrame(0);
      box = f0.box === null ? null : boxLengthsAngles(f0.box);
    }
    const out = { format: r.format, atoms: r.atomCount, frames: r.frameCount, timeStep: r.timestep ?? null, box };
    if (json) {
      write(JSON.stringify(out) + '\n');
      return;
    }
    write(
      [
        `${file} (topology ${topologyFile})`,
        `  format     ${out.format}`,
        `  atoms      ${out.atoms}`,
        `  frames     ${out.frames}`,
        `  time step  ${out.timeStep === null ? 'unknown' : `${out.timeStep} ps`}`,
        `  box        ${box === null ? 'none' : `a b c ${box.slice(0, 3).join(' ')} Å, alpha beta gamma ${box.slice(3).join(' ')}°`}`,
      ].join('\n') + '\n',
    );
  } finally {
    await pair.close();
  }
}
