/**
 * `vizstream inspect TRAJ --top`, `dump` and `encode`, spawned as real processes: on a tiny DCD
 * written here (always runs) and on the shared trajectories (skipped when absent).
 */
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { AKMA_PS, memoryByteSource, openTrajectory } from '@vizstream/structure';
import { writeDcd } from '../../../packages/structure/test/trajectory/writers.ts';
import { FIXTURE_ATOMS, REPO, fixturePdb } from './fixtures.ts';
import { tempDir } from './helpers.ts';

const CLI = path.join(REPO, 'apps/server/src/cli.ts');
const SHARED_TRAJ = path.resolve(REPO, '../shared/data/trajectories');
const ADK_PSF = path.join(SHARED_TRAJ, 'adk.psf');
const ADK_DCD = path.join(SHARED_TRAJ, 'adk_dims.dcd');
const MD_GRO = path.join(SHARED_TRAJ, 'md.gro');
const MD_XTC = path.join(SHARED_TRAJ, 'md.xtc');
const HAS_TRAJ = [ADK_PSF, ADK_DCD, MD_GRO, MD_XTC].every((f) => existsSync(f));
const TRAJ_SKIP = HAS_TRAJ ? '' : ` (shared trajectories absent at ${SHARED_TRAJ}: skipped)`;
if (!HAS_TRAJ) console.warn(`[trajectory-cli] shared trajectories absent (${SHARED_TRAJ}): real-file tests skipped`);

const N = FIXTURE_ATOMS.length;
const FRAMES = 4;
let tmp: ReturnType<typeof tempDir>;
let top: string;
let dcd: string;
let frames: Float32Array[];

/** Frame f: the fixture atoms shifted by (0.37 f, −0.21 f, 0.13 f) plus a little per-atom jitter. */
function syntheticFrames(): Float32Array[] {
  const out: Float32Array[] = [];
  for (let f = 0; f < FRAMES; f++) {
    const xyz = new Float32Array(3 * N);
    FIXTURE_ATOMS.forEach((a, i) => {
      xyz[3 * i] = a.x + 0.37 * f + 0.0131 * i;
      xyz[3 * i + 1] = a.y - 0.21 * f + 0.0077 * i * f;
      xyz[3 * i + 2] = a.z + 0.13 * f - 0.0053 * i;
    });
    out.push(xyz);
  }
  return out;
}

beforeAll(() => {
  tmp = tempDir('trajectory-cli');
  top = path.join(tmp.dir, 'tiny.pdb');
  dcd = path.join(tmp.dir, 'tiny.dcd');
  writeFileSync(top, fixturePdb());
  frames = syntheticFrames();
  // unit cell [A, cos γ, B, cos β, cos α, C]: 30 × 40 × 50 Å, right angles; 1 ps per frame
  writeFileSync(dcd, writeDcd({ frames, cells: frames.map(() => [30, 0, 40, 0, 0, 50]), delta: 1 / AKMA_PS }));
});

afterAll(() => tmp?.remove());

interface Result {
  code: number | null;
  stdout: string;
  stderr: string;
}

function run(args: string[], viaPnpm = false): Result {
  const r = viaPnpm
    ? spawnSync('pnpm', ['-s', 'vizstream', ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 })
    : spawnSync(process.execPath, ['--import', 'tsx', CLI, ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function json(r: Result): Record<string, unknown> {
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  const lines = r.stdout.trim().split('\n');
  expect(lines).toHaveLength(1);
  return JSON.parse(lines[0]!) as Record<string, unknown>;
}

function expectOneLineError(r: Result, pattern: RegExp): void {
  expect(r.code).not.toBe(0);
  expect(r.code).not.toBeNull();
  const lines = r.stderr.split('\n').filter((l) => l.trim() !== '');
  expect(lines, r.stderr).toHaveLength(1);
  expect(lines[0]).toMatch(pattern);
  expect(r.stderr).not.toMatch(/\n\s+at /);
}

function readF32(file: string): Float32Array {
  const b = readFileSync(file);
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const out = new Float32Array(b.byteLength / 4);
  for (let i = 0; i < out.length; i++) out[i] = dv.getFloat32(4 * i, true);
  return out;
}

function maxDiff(a: Float32Array, b: Float32Array): number {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

const ENCODE_KEYS = ['frames', 'atoms', 'bytesPerFrame', 'bytesPerAtomPerFrame', 'maxErrorAngstrom', 'encodeMBs', 'decodeMBs', 'staticBytes'];

describe('trajectory CLI on a tiny synthetic DCD', () => {
  it('inspect TRAJ --top --json prints {format, atoms, frames, timeStep, box}', () => {
    const out = json(run(['inspect', dcd, '--top', top, '--json'], true));
    expect(Object.keys(out)).toEqual(['format', 'atoms', 'frames', 'timeStep', 'box']);
    expect(out).toMatchObject({ format: 'dcd', atoms: N, frames: FRAMES });
    expect(out.timeStep as number).toBeCloseTo(1, 5);
    expect(out.box).toEqual([30, 40, 50, 90, 90, 90]);
  });

  it('inspect FILE --json without --top is still the structure summary', () => {
    const out = json(run(['inspect', top, '--json']));
    expect(Object.keys(out)).toEqual(['format', 'models', 'atoms', 'chains', 'residues', 'bbox', 'assemblies']);
    expect(out.atoms).toBe(N);
  });

  it('inspect without --json is readable', () => {
    const r = run(['inspect', dcd, '--top', top]);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/frames\s+4/);
    expect(r.stdout).toMatch(/box\s+a b c 30 40 50/);
  });

  it('dump writes the frame as float32 LE xyz in topology order', () => {
    const out = path.join(tmp.dir, 'f2.bin');
    const r = run(['dump', dcd, '--top', top, '--frame', '2', '--out', out]);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    expect(readFileSync(out).byteLength).toBe(12 * N);
    expect(Array.from(readF32(out))).toEqual(Array.from(frames[2]!));
  });

  it('dump --via-format 2 --max-error stays within the bound and differs from the plain dump', () => {
    const out = path.join(tmp.dir, 'f1-q.bin');
    const s = json(run(['dump', dcd, '--top', top, '--frame', '1', '--out', out, '--via-format', '2', '--max-error', '0.01', '--json']));
    expect(s).toMatchObject({ frame: 1, atoms: N, bytes: 12 * N, viaFormat: 2 });
    const q = readF32(out);
    const d = maxDiff(q, frames[1]!);
    expect(d).toBeLessThanOrEqual(0.01);
    expect(d).toBeGreaterThan(0);
    expect(s.maxErrorAngstrom).toBe(d);
  });

  it('encode --format 1|2 --json: the keys, in order, and a measured error within the bound', () => {
    const f2 = json(run(['encode', dcd, '--top', top, '--format', '2', '--max-error', '0.02', '--delta', '--snappy', '--json']));
    expect(Object.keys(f2)).toEqual(ENCODE_KEYS);
    expect(f2).toMatchObject({ frames: FRAMES, atoms: N });
    expect(f2.maxErrorAngstrom as number).toBeLessThanOrEqual(0.02);
    expect(f2.maxErrorAngstrom as number).toBeGreaterThan(0);
    expect(f2.staticBytes as number).toBeGreaterThan(0);
    expect(f2.bytesPerAtomPerFrame).toBeCloseTo((f2.bytesPerFrame as number) / N, 3);
    const f1 = json(run(['encode', dcd, '--top', top, '--format', '1', '--json']));
    expect(Object.keys(f1)).toEqual(ENCODE_KEYS);
    // format 1: 13 bytes per sphere (u16 xyz, f32 radius, RGB) plus the message header
    expect(f1.bytesPerFrame as number).toBeGreaterThanOrEqual(13 * N);
    expect(f1.staticBytes).toBe(f2.staticBytes);
  });

  it('encode / dump --pack bitpack: chain [1,5,6] with and without delta, error within the bound', () => {
    for (const extra of [['--delta'], ['--delta', '--snappy', '--key-interval', '2'], []]) {
      const r = json(run(['encode', dcd, '--top', top, '--format', '2', '--max-error', '0.02', '--pack', 'bitpack', ...extra, '--json']));
      expect(Object.keys(r)).toEqual(ENCODE_KEYS);
      expect(r).toMatchObject({ frames: FRAMES, atoms: N });
      expect(r.maxErrorAngstrom as number).toBeLessThanOrEqual(0.02);
      expect(r.maxErrorAngstrom as number).toBeGreaterThan(0);
    }
    const out = path.join(tmp.dir, 'f2-bitpack.bin');
    const s = json(run(['dump', dcd, '--top', top, '--frame', '2', '--out', out, '--via-format', '2', '--max-error', '0.01', '--pack', 'bitpack', '--json']));
    expect(s).toMatchObject({ frame: 2, atoms: N, viaFormat: 2 });
    expect(maxDiff(readF32(out), frames[2]!)).toBeLessThanOrEqual(0.01);
    expectOneLineError(run(['encode', dcd, '--top', top, '--format', '2', '--pack', 'zip']), /--pack must be varint or bitpack, got "zip"/);
    expectOneLineError(run(['encode', dcd, '--top', top, '--format', '1', '--pack', 'bitpack']), /--pack is for format 2/);
    expectOneLineError(run(['dump', dcd, '--top', top, '--frame', '1', '--out', out, '--pack', 'bitpack']), /--pack needs --via-format 2/);
  });

  it('usage errors: missing --top, --format, --out; bad values; flags that do not fit', () => {
    expectOneLineError(run(['inspect', dcd, '--json']), /tiny\.dcd/);
    expectOneLineError(run(['dump', dcd, '--frame', '1', '--out', path.join(tmp.dir, 'x.bin')]), /needs --top/);
    expectOneLineError(run(['encode', dcd, '--format', '2', '--json']), /needs --top/);
    expectOneLineError(run(['encode', dcd, '--top', top, '--json']), /needs --format/);
    expectOneLineError(run(['encode', dcd, '--top', top, '--format', '3']), /--format must be 1 or 2/);
    expectOneLineError(run(['encode', dcd, '--top', top, '--format', '1', '--max-error', '0.1']), /--max-error is for --format 2/);
    expectOneLineError(run(['dump', dcd, '--top', top, '--frame', '1']), /needs --out/);
    expectOneLineError(run(['dump', dcd, '--top', top, '--frame', '-1', '--out', path.join(tmp.dir, 'x.bin')]), /unknown option -1|--frame must be/);
    expectOneLineError(run(['dump', dcd, '--top', top, '--frame', 'x', '--out', path.join(tmp.dir, 'x.bin')]), /--frame must be an integer/);
    expectOneLineError(run(['encode', dcd, '--top', top, '--format', '2', '--max-error', '1e-7']), /--max-error 1e-7 .*finer than u16/);
  });

  it('a frame out of range names the file and the frame count', () => {
    expectOneLineError(run(['dump', dcd, '--top', top, '--frame', '4', '--out', path.join(tmp.dir, 'x.bin')], true), /tiny\.dcd: frame index 4 out of range \(the file has 4 frames\)/);
  });

  it('a topology with another atom count, a missing file', () => {
    const other = path.join(tmp.dir, 'other.pdb');
    const lines = fixturePdb().split('\n');
    lines.splice(lines.findIndex((l) => l.startsWith('ATOM')), 1); // one atom fewer
    writeFileSync(other, lines.join('\n'));
    expectOneLineError(run(['inspect', dcd, '--top', other, '--json']), /tiny\.dcd: header at byte 0: \d+ atoms expected/);
    expectOneLineError(run(['inspect', path.join(tmp.dir, 'nope.dcd'), '--top', top]), /nope\.dcd: cannot read \(no such file\)/);
    expectOneLineError(run(['encode', dcd, '--top', path.join(tmp.dir, 'nope.pdb'), '--format', '2']), /nope\.pdb: cannot read \(no such file\)/);
  });

  it('a truncated file: a cut header, a cut last frame (named with its byte offset)', () => {
    const bytes = readFileSync(dcd);
    const cutHeader = path.join(tmp.dir, 'cut-header.dcd');
    writeFileSync(cutHeader, bytes.subarray(0, 10));
    expectOneLineError(run(['inspect', cutHeader, '--top', top, '--json']), /cut-header\.dcd: header at byte \d+/);
    const cutFrame = path.join(tmp.dir, 'cut-frame.dcd');
    writeFileSync(cutFrame, bytes.subarray(0, bytes.byteLength - 20));
    // the complete frames still read; the cut one is reported with its offset
    expect(json(run(['inspect', cutFrame, '--top', top, '--json'])).frames).toBe(FRAMES - 1);
    expectOneLineError(
      run(['dump', cutFrame, '--top', top, '--frame', String(FRAMES - 1), '--out', path.join(tmp.dir, 'x.bin')]),
      /cut-frame\.dcd: frame 3 at byte \d+: truncated frame/,
    );
  });

  it('a corrupt frame: dump and encode name the file, the frame and the byte offset', async () => {
    const bytes = new Uint8Array(readFileSync(dcd));
    const reader = await openTrajectory(memoryByteSource(bytes), 'tiny.dcd');
    const offset = (reader as unknown as { frameOffset(i: number): number }).frameOffset(2);
    new DataView(bytes.buffer).setInt32(offset, 12345, true); // the unit-cell record marker of frame 2
    const bad = path.join(tmp.dir, 'corrupt.dcd');
    writeFileSync(bad, bytes);
    expectOneLineError(run(['dump', bad, '--top', top, '--frame', '2', '--out', path.join(tmp.dir, 'x.bin')]), new RegExp(`corrupt\\.dcd: frame 2 at byte ${offset}: record marker`));
    expectOneLineError(run(['encode', bad, '--top', top, '--format', '2', '--json']), new RegExp(`corrupt\\.dcd: frame 2 at byte ${offset}`));
  });
});

describe.skipIf(!HAS_TRAJ)(`trajectory CLI on the shared trajectories${TRAJ_SKIP}`, () => {
  it('inspect: adk 3341 atoms × 98 frames; md 17411 × 51, 20 ps', () => {
    const adk = json(run(['inspect', ADK_DCD, '--top', ADK_PSF, '--json'], true));
    expect(Object.keys(adk)).toEqual(['format', 'atoms', 'frames', 'timeStep', 'box']);
    expect(adk).toMatchObject({ format: 'dcd', atoms: 3341, frames: 98 });
    const md = json(run(['inspect', MD_XTC, '--top', MD_GRO, '--json']));
    expect(Object.keys(md)).toEqual(['format', 'atoms', 'frames', 'timeStep', 'box']);
    expect(md).toMatchObject({ format: 'xtc', atoms: 17411, frames: 51 });
    expect(md.timeStep as number).toBeCloseTo(20, 6);
    expect(md.box).toHaveLength(6);
  });

  for (const [name, traj, topo] of [
    ['adk', ADK_DCD, ADK_PSF],
    ['md', MD_XTC, MD_GRO],
  ] as const) {
    it(`${name}: dump frame 5 equals openTrajectory(...).readFrame(5) byte for byte; --via-format 2 --max-error 0.01 within 0.01 Å`, async () => {
      const reader = await openTrajectory(memoryByteSource(new Uint8Array(readFileSync(traj))), path.basename(traj));
      const expected = (await reader.readFrame(5)).positions;
      const plain = path.join(tmp.dir, `${name}-5.bin`);
      const r = run(['dump', traj, '--top', topo, '--frame', '5', '--out', plain]);
      expect(r.stderr).toBe('');
      expect(r.code).toBe(0);
      const want = Buffer.from(expected.buffer, expected.byteOffset, expected.byteLength); // the host is little-endian
      expect(readFileSync(plain).equals(want)).toBe(true);
      const lossy = path.join(tmp.dir, `${name}-5-q.bin`);
      json(run(['dump', traj, '--top', topo, '--frame', '5', '--out', lossy, '--via-format', '2', '--max-error', '0.01', '--json']));
      const q = readF32(lossy);
      const d = maxDiff(q, expected);
      expect(d).toBeLessThanOrEqual(0.01);
      expect(d).toBeGreaterThan(0);
      expect(readFileSync(lossy).equals(readFileSync(plain))).toBe(false);
    });

    it(`${name}: encode --format 2 --max-error 0.02 --delta: measured error ≤ 0.02 Å, < 6 bytes per atom per frame`, () => {
      const out = json(run(['encode', traj, '--top', topo, '--format', '2', '--max-error', '0.02', '--delta', '--json']));
      expect(Object.keys(out)).toEqual(ENCODE_KEYS);
      expect(out.frames).toBe(name === 'adk' ? 98 : 51);
      expect(out.maxErrorAngstrom as number).toBeLessThanOrEqual(0.02);
      expect(out.maxErrorAngstrom as number).toBeGreaterThan(0.005);
      expect(out.bytesPerAtomPerFrame as number).toBeLessThan(6);
      expect(out.staticBytes as number).toBeGreaterThan(0);
    });

    // Issue #3's size target: at most 3 bytes per atom per frame at 0.02 Å (md.xtc itself: ~3.55)
    it(`${name}: encode --pack bitpack --delta --max-error 0.02: <= 3.0 bytes per atom per frame, measured error <= 0.02 Å, below the varint chain`, () => {
      const base = ['encode', traj, '--top', topo, '--format', '2', '--max-error', '0.02', '--delta', '--json'];
      const bit = json(run([...base, '--pack', 'bitpack']));
      const varint = json(run([...base, '--pack', 'varint']));
      expect(bit.frames).toBe(name === 'adk' ? 98 : 51);
      expect(bit.maxErrorAngstrom as number).toBeLessThanOrEqual(0.02);
      expect(bit.maxErrorAngstrom as number).toBeGreaterThan(0.005);
      expect(bit.bytesPerAtomPerFrame as number).toBeLessThanOrEqual(3.0);
      expect(bit.bytesPerAtomPerFrame as number).toBeLessThan(varint.bytesPerAtomPerFrame as number);
      if (name === 'md') expect(bit.bytesPerAtomPerFrame as number).toBeLessThan(statSync(MD_XTC).size / 51 / 17411);
    });
  }
});
