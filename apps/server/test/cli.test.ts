/** The `vizstream` command line, spawned as a real process. */
import { spawn, spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { FIXTURE_ATOMS, HAS_SHARED, REPO, SHARED_SKIP_REASON, SHARED_STRUCTURES, fixturePdb, malformedPdb } from './fixtures.ts';
import { tempDir } from './helpers.ts';

const CLI = path.join(REPO, 'apps/server/src/cli.ts');
let tmp: ReturnType<typeof tempDir>;
let tiny: string;
let bad: string;

beforeAll(() => {
  tmp = tempDir('cli');
  tiny = path.join(tmp.dir, 'tiny.pdb');
  bad = path.join(tmp.dir, 'bad.pdb');
  writeFileSync(tiny, fixturePdb());
  writeFileSync(bad, malformedPdb());
});

afterAll(() => tmp?.remove());

function run(args: string[], viaPnpm = false): { code: number | null; stdout: string; stderr: string } {
  const r = viaPnpm
    ? spawnSync('pnpm', ['-s', 'vizstream', ...args], { cwd: REPO, encoding: 'utf8', timeout: 60_000 })
    : spawnSync(process.execPath, ['--import', 'tsx', CLI, ...args], { cwd: REPO, encoding: 'utf8', timeout: 60_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function expectOneLineError(r: { code: number | null; stdout: string; stderr: string }, pattern: RegExp): void {
  expect(r.code).not.toBe(0);
  expect(r.code).not.toBeNull();
  const lines = r.stderr.split('\n').filter((l) => l.trim() !== '');
  expect(lines, r.stderr).toHaveLength(1);
  expect(lines[0]).toMatch(pattern);
  expect(r.stderr).not.toMatch(/\n\s+at /);
}

describe('vizstream inspect', () => {
  it('--json prints exactly the summary keys', () => {
    const r = run(['inspect', tiny, '--json'], true);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const out = JSON.parse(lines[0]!);
    expect(Object.keys(out)).toEqual(['format', 'models', 'atoms', 'chains', 'residues', 'bbox', 'assemblies']);
    expect(out).toMatchObject({ format: 'pdb', models: 1, atoms: FIXTURE_ATOMS.length, chains: 2, residues: 3 });
    expect(Object.keys(out.bbox)).toEqual(['min', 'max']);
    expect(out.bbox.min).toHaveLength(3);
    expect(out.assemblies).toEqual([{ id: '1', operators: 2, atoms: 12 }]);
  });

  it('without --json prints a readable summary', () => {
    const r = run(['inspect', tiny]);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/atoms\s+6/);
    expect(r.stdout).toMatch(/assembly 1: 2 operators, 12 atoms/);
  });

  it.skipIf(!HAS_SHARED)(`3J6R: assembly 1 has 60 operators and 1,032,840 atoms ${HAS_SHARED ? '' : `(${SHARED_SKIP_REASON})`}`, () => {
    const r = run(['inspect', path.join(SHARED_STRUCTURES, '3J6R.pdb'), '--json']);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(out.atoms).toBe(17214);
    expect(out.assemblies).toEqual([{ id: '1', operators: 60, atoms: 1_032_840 }]);
  });

  it('a malformed file: non-zero exit, one stderr line naming file and line', () => {
    expectOneLineError(run(['inspect', bad, '--json'], true), /bad\.pdb:3\b/);
  });

  it('a missing file, an unknown flag, a missing argument, an unknown command: one line each', () => {
    expectOneLineError(run(['inspect', path.join(tmp.dir, 'nope.pdb')]), /nope\.pdb.*no such file/);
    expectOneLineError(run(['inspect', tiny, '--jsno']), /unknown option --jsno/);
    expectOneLineError(run(['inspect']), /needs a structure FILE/);
    expectOneLineError(run(['frobnicate']), /unknown command/);
  });
});

describe('vizstream grid', () => {
  it('--json prints the grid statistics', () => {
    const r = run(['grid', tiny, '--density', '5', '--assign', 'sphere', '--json']);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(Object.keys(out)).toEqual(['cells', 'nonEmpty', 'maxPerCell', 'references', 'buildMs']);
    expect(out.cells).toHaveLength(3);
    expect(out.nonEmpty).toBeGreaterThan(0);
    expect(out.references).toBeGreaterThanOrEqual(FIXTURE_ATOMS.length);
    expect(out.maxPerCell).toBeGreaterThan(0);
  });

  it('--assembly 1 grids the expanded assembly (more references than the asymmetric unit)', () => {
    const au = JSON.parse(run(['grid', tiny, '--json']).stdout);
    const asm = JSON.parse(run(['grid', tiny, '--assembly', '1', '--json']).stdout);
    expect(asm.references).toBeGreaterThan(au.references);
  });

  it('bad flags are one-line errors', () => {
    expectOneLineError(run(['grid', tiny, '--density', 'lots', '--json']), /--density must be a number/);
    expectOneLineError(run(['grid', tiny, '--assign', 'cube']), /--assign must be bbox or sphere/);
    expectOneLineError(run(['grid', tiny, '--assembly', '9']), /no assembly "9"/);
    expectOneLineError(run(['grid', tiny, '--assembly', '1', '--max-atoms', '5']), /12 atoms.*--max-atoms/);
    expectOneLineError(run(['grid', bad, '--json']), /bad\.pdb:3\b/);
  });
});

describe('vizstream serve', () => {
  it('without a built app says to run pnpm build', () => {
    expectOneLineError(run(['serve', '--port', '0', '--data', tmp.dir, '--web', path.join(tmp.dir, 'no-dist')]), /pnpm build/);
    expectOneLineError(run(['serve', '--data', tmp.dir]), /--port/);
    expectOneLineError(run(['serve', '--port', '0', '--data', path.join(tmp.dir, 'missing')]), /does not exist/);
  });

  it('--port 0 prints the real port and serves the API and the app', async () => {
    const web = path.join(tmp.dir, 'dist');
    mkdirSync(web, { recursive: true });
    writeFileSync(path.join(web, 'index.html'), '<!doctype html><title>vizstream test app</title>');
    const child = spawn(process.execPath, ['--import', 'tsx', CLI, 'serve', '--port', '0', '--data', tmp.dir, '--web', web, '--upload-dir', path.join(tmp.dir, 'up')], {
      cwd: REPO,
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    try {
      const base = await new Promise<string>((resolve, reject) => {
        let out = '';
        let err = '';
        const timer = setTimeout(() => reject(new Error(`no listening line in 30 s: ${out} ${err}`)), 30_000);
        child.stdout.on('data', (c: Buffer) => {
          out += c.toString();
          const m = /vizstream listening on (http:\/\/127\.0\.0\.1:(\d+))/.exec(out);
          if (m) {
            clearTimeout(timer);
            expect(Number(m[2])).toBeGreaterThan(0);
            resolve(m[1]!);
          }
        });
        child.stderr.on('data', (c: Buffer) => (err += c.toString()));
        child.on('exit', (code) => reject(new Error(`exited ${code}: ${err}`)));
      });
      const list = (await (await fetch(`${base}/api/structures`)).json()) as { id: string }[];
      expect(list.map((e) => e.id)).toContain('tiny.pdb');
      const page = await fetch(`${base}/`);
      expect(page.status).toBe(200);
      expect(await page.text()).toContain('vizstream test app');
      const deep = await fetch(`${base}/some/client/route`, { headers: { Accept: 'text/html' } });
      expect(await deep.text()).toContain('vizstream test app');
      expect((await fetch(`${base}/api/structures/bad.pdb`)).status).toBe(422);
      expect((await fetch(`${base}/api/structures/tiny.pdb/info`)).status).toBe(200);
    } finally {
      child.kill('SIGTERM');
    }
  });
});
