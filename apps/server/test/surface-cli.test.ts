/** `vizstream surface`, spawned as a real process. */
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeMesh } from '@vizstream/codec';
import { REPO } from './fixtures.ts';
import { tempDir } from './helpers.ts';
import { sharedFile, skipReason, surfacePdb } from './surface-fixtures.ts';

const CLI = path.join(REPO, 'apps/server/src/cli.ts');
let tmp: ReturnType<typeof tempDir>;
let hand: string;

beforeAll(() => {
  tmp = tempDir('surface-cli');
  hand = path.join(tmp.dir, 'hand.pdb');
  writeFileSync(hand, surfacePdb());
});
afterAll(() => tmp?.remove());

function run(args: string[], viaPnpm = false) {
  const r = viaPnpm
    ? spawnSync('pnpm', ['-s', 'vizstream', ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 })
    : spawnSync(process.execPath, ['--import', 'tsx', CLI, ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function oneLineError(r: { code: number | null; stderr: string }, code: number, pattern: RegExp): void {
  expect(r.code).toBe(code);
  const lines = r.stderr.split('\n').filter((l) => l.trim() !== '');
  expect(lines, r.stderr).toHaveLength(1);
  expect(lines[0]).toMatch(pattern);
}

function checkJson(stdout: string) {
  const lines = stdout.trim().split('\n');
  expect(lines).toHaveLength(1);
  const out = JSON.parse(lines[0]!);
  expect(Object.keys(out)).toEqual(['vertices', 'triangles', 'bytes', 'bbox', 'ms']);
  expect(Object.keys(out.bbox)).toEqual(['min', 'max']);
  expect(out.vertices).toBeGreaterThan(0);
  expect(out.triangles).toBeGreaterThan(0);
  expect(out.ms).toBeGreaterThan(0);
  for (let a = 0; a < 3; a++) expect(out.bbox.max[a]).toBeGreaterThan(out.bbox.min[a]);
  return out as { vertices: number; triangles: number; bytes: number; bbox: { min: number[]; max: number[] }; ms: number };
}

describe('vizstream surface', () => {
  it('--json prints exactly {vertices, triangles, bytes, bbox, ms}; --out writes the same mesh', () => {
    const out = path.join(tmp.dir, 'lig.bin');
    const r = run(['surface', hand, '--select', 'ligand', '--json', '--out', out], true);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const j = checkJson(r.stdout);
    const msg = decodeMesh(new Uint8Array(readFileSync(out)));
    expect(readFileSync(out).byteLength).toBe(j.bytes);
    expect(msg.vertexCount).toBe(j.vertices);
    expect(msg.indices!.length).toBe(3 * j.triangles);
    expect(msg.bboxMin).toEqual(j.bbox.min);
    expect(j.bbox.min[0]).toBeGreaterThan(7); // the ligand at x 10..12.3, not the peptide at 0..4
  });

  it('a human-readable summary without --json; --index none gives 3 vertices per triangle', () => {
    const r = run(['surface', hand, '--select', 'protein or water', '--index', 'none', '--spacing', '0.4']);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/surface of "protein or water" \(6 atoms, spacing 0.4/);
    const v = Number(/vertices\s+(\d+)/.exec(r.stdout)![1]);
    const t = Number(/triangles\s+(\d+)/.exec(r.stdout)![1]);
    expect(v).toBe(3 * t);
    expect(r.stdout).toMatch(/drawArrays/);
  });

  it('a bad selection exits 2 with one line naming the problem', () => {
    oneLineError(run(['surface', hand, '--select', 'ligand and', '--json'], true), 2, /^vizstream surface: bad selection "ligand and": at position 10: expected a selection keyword/);
    oneLineError(run(['surface', hand, '--select', 'resid 9-1']), 2, /at position 6: expected a range whose start is not above its end/);
  });

  it('an empty selection, a too large grid and bad options fail with one line', () => {
    oneLineError(run(['surface', hand, '--select', 'chain Q']), 1, /selection "chain Q" matched no atoms \(of 10\)/);
    oneLineError(run(['surface', hand, '--spacing', '0.1', '--max-cells', '100000']), 1, /exceeds the limit of 100000 cells/);
    oneLineError(run(['surface', hand, '--color', 'pink']), 2, /--color must be one of/);
    oneLineError(run(['surface', path.join(tmp.dir, 'nope.pdb')]), 1, /cannot read \(no such file\)/);
  });

  for (const [file, select] of [
    ['1hvr.pdb', 'ligand'],
    ['4E43.pdb', 'ligand'],
  ] as const) {
    it.skipIf(!sharedFile(file))(`${file} --select ${select}${sharedFile(file) ? '' : ` (${skipReason(file)})`}`, () => {
      const r = run(['surface', sharedFile(file)!, '--select', select, '--json']);
      expect(r.stderr).toBe('');
      const j = checkJson(r.stdout);
      expect(j.bytes).toBe(80 + 16 * j.vertices + Math.ceil((3 * j.triangles * (j.vertices > 65536 ? 4 : 2)) / 4) * 4);
      console.log(`vizstream surface ${file} --select ${select}: ${JSON.stringify(j)}`);
    });
  }
});
