/** `vizstream snapshot` renders a view headless to a PNG of the requested size showing the molecule. */
import { expect, test } from '@playwright/test';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { baseUrl, foreground, fraction } from './page-helpers.ts';
import { decodePng } from './png.ts';
import { repoRoot } from './server-process.ts';

const run = promisify(execFile);
const cli = ['--import', 'tsx', join(repoRoot, 'apps/server/src/cli.ts'), 'snapshot'];

test('vizstream snapshot writes a PNG of the view at the requested size', async () => {
  const out = join(mkdtempSync(join(tmpdir(), 'vz-snap-')), 'view.png');
  const { stdout } = await run(process.execPath, [...cli, `${baseUrl()}/?color=chain`, '--out', out, '--width', '320', '--height', '200'], { cwd: repoRoot, timeout: 120_000 });
  expect(stdout).toContain('wrote');
  const img = decodePng(readFileSync(out));
  expect([img.width, img.height]).toEqual([320, 200]);
  const covered = fraction(foreground(img));
  expect(covered, 'the molecule is drawn, not a blank canvas').toBeGreaterThan(0.03);
  expect(covered).toBeLessThan(0.9);
});

test('vizstream snapshot refuses a view that fails to load, with one line naming the problem', async () => {
  const out = join(mkdtempSync(join(tmpdir(), 'vz-snap-')), 'bad.png');
  const err = await run(process.execPath, [...cli, `${baseUrl()}/?structure=no-such-file.pdb`, '--out', out, '--width', '200', '--height', '200'], { cwd: repoRoot, timeout: 120_000 })
    .then(() => null, (e: { code: number; stderr: string }) => e);
  expect(err, 'the command must fail').not.toBeNull();
  expect(err!.code).toBe(1);
  expect(err!.stderr.trim().split('\n')).toHaveLength(1);
  expect(err!.stderr).toMatch(/did not load/);
});
