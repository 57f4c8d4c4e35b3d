/** `vizstream bricks pack|info`, spawned for real; the pack equals what the HTTP API serves, byte for byte. */
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { syntheticVolume, type VolumeMeta } from '@vizstream/volume';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createApp } from '../src/app.ts';
import { REPO } from './fixtures.ts';
import { tempDir } from './helpers.ts';

const SHARED_VOLUMES = path.resolve(REPO, '../shared/data/volumes');
const HAS_SHARED = existsSync(path.join(SHARED_VOLUMES, 'betaGal.mrc'));
if (!HAS_SHARED) console.warn(`[apps/server tests] shared volumes absent (${SHARED_VOLUMES}): real-volume pack test skipped`);

let tmp: ReturnType<typeof tempDir>;
let root: string;
let base: string;
let server: Server;

function run(args: string[]): { code: number | null; stdout: string; stderr: string } {
  const r = spawnSync('pnpm', ['-s', 'vizstream', ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function filesUnder(dir: string, rel = ''): string[] {
  const out: string[] = [];
  for (const name of readdirSync(path.join(dir, rel)).sort()) {
    const r = rel ? `${rel}/${name}` : name;
    if (statSync(path.join(dir, r)).isDirectory()) out.push(...filesUnder(dir, r));
    else out.push(r);
  }
  return out;
}

/** Fetches meta.json, importance.json and every brick of a variant; compares each with the pack. */
async function expectPackEqualsHttp(id: string, variant: string, dir: string): Promise<number> {
  const prefix = `${base}/api/volumes/${encodeURIComponent(id)}/${variant}/`;
  const expected = ['meta.json', 'importance.json', 'head.bin'];
  const metaRes = await fetch(prefix + 'meta.json');
  expect(metaRes.status).toBe(200);
  const metaBytes = new Uint8Array(await metaRes.arrayBuffer());
  const m = JSON.parse(new TextDecoder().decode(metaBytes)) as VolumeMeta;
  expect(new Uint8Array(readFileSync(path.join(dir, 'meta.json')))).toEqual(metaBytes);
  const imp = new Uint8Array(await (await fetch(prefix + 'importance.json')).arrayBuffer());
  expect(new Uint8Array(readFileSync(path.join(dir, 'importance.json')))).toEqual(imp);
  const head = new Uint8Array(await (await fetch(prefix + 'head.bin')).arrayBuffer());
  if (Buffer.compare(head, new Uint8Array(readFileSync(path.join(dir, 'head.bin')))) !== 0) throw new Error('head.bin differs between the pack and HTTP');
  let bricks = 0;
  for (const l of m.levels)
    for (let z = 0; z < l.bricks[2]; z++)
      for (let y = 0; y < l.bricks[1]; y++)
        for (let x = 0; x < l.bricks[0]; x++) {
          const rel = m.brickUrl.replace('{level}', String(l.level)).replace('{x}', String(x)).replace('{y}', String(y)).replace('{z}', String(z));
          const file = rel.split('?')[0]!;
          expected.push(file);
          const res = await fetch(prefix + rel);
          expect(res.status).toBe(200);
          const body = new Uint8Array(await res.arrayBuffer());
          const onDisk = new Uint8Array(readFileSync(path.join(dir, file)));
          if (Buffer.compare(body, onDisk) !== 0) throw new Error(`${file} differs between the pack and HTTP`);
          bricks++;
        }
  expect(filesUnder(dir).sort()).toEqual(expected.sort());
  expect(bricks).toBe(m.brickCount);
  return bricks;
}

beforeAll(async () => {
  tmp = tempDir('volumes-cli');
  root = path.join(tmp.dir, 'root');
  mkdirSync(root, { recursive: true });
  writeFileSync(path.join(root, 'syn_70x40x33_uint16.raw'), syntheticVolume({ dims: [70, 40, 33], seed: 21, dtype: 'uint16' }).data);
  if (HAS_SHARED) copyFileSync(path.join(SHARED_VOLUMES, 'betaGal.mrc'), path.join(root, 'betaGal.mrc'));
  const app = createApp({ dataRoots: [root], uploadDir: path.join(tmp.dir, 'uploads'), pdbMirror: 'http://127.0.0.1:9/unused', maxUploadBytes: 1 << 20, maxExpandedAtoms: 1000, log: () => undefined });
  server = await new Promise<Server>((resolve, reject) => {
    const s = app.listen(0, '127.0.0.1', (err?: Error) => (err ? reject(err) : resolve(s)));
  });
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

afterAll(async () => {
  await new Promise<void>((resolve) => {
    server?.closeAllConnections();
    server ? server.close(() => resolve()) : resolve();
  });
  tmp?.remove();
});

describe('vizstream bricks pack', () => {
  it('writes the same bytes the HTTP API serves (32-u16-snappy on a synthetic uint16 raw)', async () => {
    const out = path.join(tmp.dir, 'pack-syn');
    const r = run(['bricks', 'pack', path.join(root, 'syn_70x40x33_uint16.raw'), '--out', out, '--brick', '32', '--encoding', 'u16', '--snappy', '--json']);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    expect(summary).toMatchObject({ dims: [70, 40, 33], dtype: 'uint16', variant: '32-u16-snappy', levels: 3, bricks: 15, files: 18 });
    expect(await expectPackEqualsHttp('syn_70x40x33_uint16.raw', '32-u16-snappy', out)).toBe(15);
    // packing again into the same directory replaces the previous pack
    const again = run(['bricks', 'pack', path.join(root, 'syn_70x40x33_uint16.raw'), '--out', out, '--brick', '64']);
    expect(again.code).toBe(0);
    expect(again.stdout).toMatch(/variant 64-thesis: 2 levels, 3 bricks/);
    expect(await expectPackEqualsHttp('syn_70x40x33_uint16.raw', '64-thesis', out)).toBe(3);
  });

  it.skipIf(!HAS_SHARED)('betaGal.mrc, default variant 64-thesis, equals HTTP byte for byte', async () => {
    const out = path.join(tmp.dir, 'pack-betagal');
    const r = run(['bricks', 'pack', path.join(root, 'betaGal.mrc'), '--out', out]);
    expect(r.code, r.stderr).toBe(0);
    expect(await expectPackEqualsHttp('betaGal.mrc', '64-thesis', out)).toBe(9);
  });

  it('usage and file errors: one line, exit 2 / 1', () => {
    const cases: [string[], number, RegExp][] = [
      [['bricks'], 2, /bricks needs a subcommand/],
      [['bricks', 'pack', path.join(root, 'syn_70x40x33_uint16.raw')], 2, /needs --out DIR/],
      [['bricks', 'pack', path.join(root, 'syn_70x40x33_uint16.raw'), '--out', tmp.dir + '/x', '--brick', '48'], 2, /--brick must be one of 32, 64, 128, 256, 512/],
      [['bricks', 'info', path.join(root, 'missing.mrc')], 1, /missing\.mrc: cannot read \(no such file\)/],
      [['bricks', 'pack', path.join(root, 'syn_70x40x33_uint16.raw'), '--out', root], 1, /not empty and not a previous pack/],
      [['bricks', 'info', path.join(root, 'syn_70x40x33_uint16.raw'), '--dims', '10x10x10'], 1, /size mismatch: 10x10x10 uint16 needs 2000 bytes/],
    ];
    for (const [args, code, pattern] of cases) {
      const r = run(args);
      expect(r.code, args.join(' ')).toBe(code);
      const lines = r.stderr.split('\n').filter((l) => l.trim() !== '');
      expect(lines, r.stderr).toHaveLength(1);
      expect(lines[0]).toMatch(pattern);
    }
  });
});
