/** `vizstream snapshot` renders a view headless to a PNG of the requested size showing the molecule. */
import { expect, test } from '@playwright/test';
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { baseUrl, foreground, fraction } from './page-helpers.ts';
import { decodePng } from './png.ts';
import { repoRoot, sharedData } from './server-process.ts';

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

const hasAdk = existsSync(join(sharedData, 'trajectories', 'adk_dims.dcd'));

async function adkTrajectoryId(): Promise<string> {
  const list = (await (await fetch(`${baseUrl()}/api/trajectories`)).json()) as { id: string; trajectory: string }[];
  const hit = list.find((t) => t.trajectory.endsWith('adk_dims.dcd'));
  if (!hit) throw new Error(`adk_dims.dcd is not listed (listed: ${list.map((t) => t.id).join(', ')})`);
  return hit.id;
}

test.describe('trajectory views', () => {
  test.skip(!hasAdk, `${join(sharedData, 'trajectories')} is absent: trajectory snapshots skipped`);

  test('vizstream snapshot renders the frame a trajectory link names', async () => {
    const id = await adkTrajectoryId();
    const dir = mkdtempSync(join(tmpdir(), 'vz-snap-'));
    const shots: number[] = [];
    for (const frame of [0, 60]) {
      const out = join(dir, `adk-${frame}.png`);
      await run(process.execPath, [...cli, `${baseUrl()}/?${new URLSearchParams({ trajectory: id, frame: String(frame) }).toString()}`, '--out', out, '--width', '320', '--height', '200'], { cwd: repoRoot, timeout: 120_000 });
      const img = decodePng(readFileSync(out));
      expect([img.width, img.height]).toEqual([320, 200]);
      const covered = fraction(foreground(img));
      expect(covered, `frame ${frame}: the molecule is drawn, not a blank canvas`).toBeGreaterThan(0.03);
      shots.push(covered);
    }
    // adk closes between frame 0 and frame 60: the two pictures differ.
    expect(Math.abs(shots[0]! - shots[1]!), 'frame 60 is not frame 0').toBeGreaterThan(0.002);
  });

  test('vizstream snapshot refuses a frame past the end of the trajectory', async () => {
    const id = await adkTrajectoryId();
    const out = join(mkdtempSync(join(tmpdir(), 'vz-snap-')), 'past.png');
    const err = await run(process.execPath, [...cli, `${baseUrl()}/?${new URLSearchParams({ trajectory: id, frame: '100000' }).toString()}`, '--out', out, '--width', '200', '--height', '200'], { cwd: repoRoot, timeout: 120_000 })
      .then(() => null, (e: { code: number; stderr: string }) => e);
    expect(err, 'the command must fail').not.toBeNull();
    expect(err!.code).toBe(1);
    expect(err!.stderr.trim().split('\n')).toHaveLength(1);
  });
});
