/**
 * Test helpers: access to the real data in ../shared/data without Node types in the pure
 * packages' type-check (Node built-ins are reached through process.getBuiltinModule at run time).
 */
import { FrameEncoder, float32ErrorBound } from '../src/index.ts';

interface FsLike {
  readFileSync(path: string): Uint8Array;
  existsSync(path: string): boolean;
  mkdtempSync(prefix: string): string;
  rmSync(path: string, opts: { recursive: boolean; force: boolean }): void;
  writeFileSync(path: string, data: string | Uint8Array): void;
  readdirSync(path: string): string[];
}
interface NodeProcess {
  getBuiltinModule(name: string): unknown;
  cwd(): string;
  env: Record<string, string | undefined>;
}

export const nodeProcess = (globalThis as unknown as { process: NodeProcess }).process;
export const fs = nodeProcess.getBuiltinModule('node:fs') as FsLike;

/** Directory of this file (tests run as ESM under vitest, file: URLs). */
export const testDir = decodeURIComponent(new URL('.', (import.meta as unknown as { url: string }).url).pathname).replace(/\/$/, '');
export const packageDir = testDir.replace(/\/test$/, '');
/** ../shared/data relative to the repository root */
export const sharedData = packageDir.replace(/\/packages\/codec$/, '') + '/../shared/data';
export const hasSharedData = fs.existsSync(sharedData + '/trajectories/adk_dims.dcd');

declare const URL: { new (url: string, base?: string): { pathname: string } };

export interface Trajectory {
  atomCount: number;
  frames: Float32Array[]; // interleaved xyz per frame
}

/** Minimal CHARMM/NAMD DCD reader (Fortran unformatted records, little-endian, 32-bit markers). */
export function readDcd(bytes: Uint8Array): Trajectory {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let o = 0;
  const record = (): { start: number; length: number } => {
    const length = v.getInt32(o, true);
    const start = o + 4;
    if (v.getInt32(start + length, true) !== length) throw new Error(`bad DCD record at ${o}`);
    o = start + length + 4;
    return { start, length };
  };
  const head = record();
  if (String.fromCharCode(...bytes.subarray(head.start, head.start + 4)) !== 'CORD') throw new Error('not a DCD file');
  const hasUnitCell = v.getInt32(head.start + 4 + 10 * 4, true) !== 0;
  record(); // title
  const natomRec = record();
  const atomCount = v.getInt32(natomRec.start, true);
  const frames: Float32Array[] = [];
  while (o < bytes.length) {
    if (hasUnitCell) record();
    const axes = [record(), record(), record()];
    const f = new Float32Array(3 * atomCount);
    for (let a = 0; a < 3; a++) {
      const r = axes[a]!;
      if (r.length !== 4 * atomCount) throw new Error('bad DCD coordinate record');
      for (let i = 0; i < atomCount; i++) f[3 * i + a] = v.getFloat32(r.start + 4 * i, true);
    }
    frames.push(f);
  }
  return { atomCount, frames };
}

export function loadAdk(): Trajectory {
  return readDcd(fs.readFileSync(sharedData + '/trajectories/adk_dims.dcd'));
}

/** x, y, z, element-ish data from the ATOM/HETATM records of a PDB file (first model). */
export function readPdbCoordinates(text: string): { x: Float32Array; y: Float32Array; z: Float32Array; bFactor: Float32Array; chains: string[] } {
  const x: number[] = [];
  const y: number[] = [];
  const z: number[] = [];
  const b: number[] = [];
  const chains: string[] = [];
  for (const line of text.split('\n')) {
    if (line.startsWith('ENDMDL')) break;
    if (!line.startsWith('ATOM') && !line.startsWith('HETATM')) continue;
    x.push(Number(line.slice(30, 38)));
    y.push(Number(line.slice(38, 46)));
    z.push(Number(line.slice(46, 54)));
    b.push(Number(line.slice(60, 66)) || 0);
    chains.push(line[21] ?? ' ');
  }
  return { x: new Float32Array(x), y: new Float32Array(y), z: new Float32Array(z), bFactor: new Float32Array(b), chains };
}

export function readText(path: string): string {
  const b = fs.readFileSync(path);
  let s = '';
  for (let i = 0; i < b.length; i += 65536) s += String.fromCharCode(...b.subarray(i, i + 65536));
  return s;
}

interface ChildProcessLike {
  execFileSync(file: string, args: string[], opts: { cwd?: string; encoding: 'utf8'; timeout?: number; env?: Record<string, string | undefined>; stdio?: unknown }): string;
}
export const childProcess = nodeProcess.getBuiltinModule('node:child_process') as ChildProcessLike;
export const os = nodeProcess.getBuiltinModule('node:os') as { tmpdir(): string };

/** The frames as chain [1,5,6] messages at 0.02 Å in the box of the whole trajectory. */
export function encodeBitpack002(frames: Float32Array[]): Uint8Array[] {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const f of frames) for (let i = 0; i < f.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3]!, f[i]!);
    hi[i % 3] = Math.max(hi[i % 3]!, f[i]!);
  }
  const enc = new FrameEncoder({ bboxMin: lo, bboxMax: hi, keyInterval: 10, errorBound: float32ErrorBound(0.02, lo, hi), pack: 'bitpack' });
  return frames.map((f, i) => enc.encode(f, i));
}
