/** `vizstream volume FILE --json` and `vizstream bricks FILE --json`, spawned for real and checked against direct computations and a pack. */
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { syntheticVolume } from '@vizstream/volume';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO } from './fixtures.ts';
import { tempDir } from './helpers.ts';

const SHARED = path.resolve(REPO, '../shared/data/volumes');
const HAS_BETAGAL = existsSync(path.join(SHARED, 'betaGal.mrc'));

let tmp: ReturnType<typeof tempDir>;
let raw: string;
let data: Uint16Array;

function run(args: string[]): { code: number | null; stdout: string; stderr: string } {
  const r = spawnSync('pnpm', ['-s', 'vizstream', ...args], { cwd: REPO, encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function brickBytes(dir: string): number {
  let n = 0;
  const walk = (d: string) => {
    for (const e of readdirSync(d)) {
      const p = path.join(d, e);
      if (statSync(p).isDirectory()) walk(p);
      else n += statSync(p).size;
    }
  };
  walk(path.join(dir, 'bricks'));
  return n;
}

beforeAll(() => {
  tmp = tempDir('volumes-summary');
  data = syntheticVolume({ dims: [70, 40, 33], seed: 5, dtype: 'uint16' }).data as Uint16Array;
  raw = path.join(tmp.dir, 'syn_70x40x33_uint16.raw');
  writeFileSync(raw, data);
});

afterAll(() => tmp?.remove());

describe('vizstream volume', () => {
  it('prints format, dims, dtype, spacing, origin and min/max/mean of the samples', () => {
    const r = run(['volume', raw, '--json']);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const j = JSON.parse(r.stdout);
    let min = Infinity, max = -Infinity, sum = 0;
    for (const v of data) {
      min = Math.min(min, v);
      max = Math.max(max, v);
      sum += v;
    }
    expect(j).toMatchObject({ format: 'raw', dims: [70, 40, 33], dtype: 'uint16', spacing: [1, 1, 1], origin: [0, 0, 0], min, max });
    expect(j.mean).toBeCloseTo(sum / data.length, 2);
    expect(Object.keys(j).sort()).toEqual(['dims', 'dtype', 'format', 'max', 'mean', 'min', 'origin', 'spacing']);
  });

  it('takes --dims/--type/--spacing for raw files without a layout in the name', () => {
    const f = path.join(tmp.dir, 'plain.raw');
    writeFileSync(f, Uint8Array.from({ length: 4 * 3 * 2 }, (_, i) => i * 10));
    const j = JSON.parse(run(['volume', f, '--dims', '4x3x2', '--type', 'uint8', '--spacing', '0.5,0.5,2', '--json']).stdout);
    expect(j).toMatchObject({ dims: [4, 3, 2], dtype: 'uint8', spacing: [0.5, 0.5, 2], min: 0, max: 230, mean: 115 });
  });

  it.skipIf(!existsSync(path.join(SHARED, '3pqr.ccp4.gz')))('3pqr.ccp4.gz: the γ = 120° cell adds voxelToWorld (sheared), spacing/origin unchanged', () => {
    const j = JSON.parse(run(['volume', path.join(SHARED, '3pqr.ccp4.gz'), '--json']).stdout);
    expect(j).toMatchObject({ format: 'mrc', dims: [100, 69, 59] });
    const a = 241.55 / 252;
    const m = j.voxelToWorld as number[];
    expect(m).toHaveLength(12);
    // x column (a / MX, 0, 0); y column (b cos120° / MY, b sin120° / MY, 0); z column (0, 0, c / MZ).
    [a, -a / 2, 0, 0, (a * Math.sqrt(3)) / 2, 0, 0, 0].forEach((v, i) => expect(m[[0, 1, 2, 4, 5, 6, 8, 9][i]!]).toBeCloseTo(v, 4));
    expect(m[10]).toBeCloseTo(109.8625 / 120, 4);
    expect(j.spacing[0]).toBeCloseTo(a, 5);
  });

  it.skipIf(!HAS_BETAGAL)('betaGal.mrc: MRC mode 2, 100³, 3.54 Å', () => {
    const j = JSON.parse(run(['volume', path.join(SHARED, 'betaGal.mrc'), '--json']).stdout);
    expect(j).toMatchObject({ format: 'mrc', dims: [100, 100, 100], dtype: 'float32', spacing: [3.54, 3.54, 3.54] });
    expect(j.min).toBeLessThan(j.mean);
    expect(j.mean).toBeLessThan(j.max);
  });

  it('errors: one line, exit 1 for a missing file, 2 for usage', () => {
    const a = run(['volume', path.join(tmp.dir, 'missing.mrc')]);
    expect(a.code).toBe(1);
    expect(a.stderr.trim()).toMatch(/^vizstream volume: .*missing\.mrc: cannot read/);
    const b = run(['volume']);
    expect(b.code).toBe(2);
  });
});

describe('vizstream bricks FILE', () => {
  it('levels, dims and bricks per level, totals, and byte counts equal to the packs', () => {
    const r = run(['bricks', raw, '--brick', '32', '--json']);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const j = JSON.parse(r.stdout);
    expect(j).toMatchObject({ levels: 3, dims: [[70, 40, 33], [35, 20, 17], [18, 10, 9]], bricks: [12, 2, 1], totalBricks: 15 });
    expect(j.buildMs).toBeGreaterThan(0);
    for (const snappy of [false, true]) {
      const out = path.join(tmp.dir, `pack-${snappy}`);
      expect(run(['bricks', 'pack', raw, '--out', out, '--brick', '32', ...(snappy ? ['--snappy'] : [])]).code).toBe(0);
      expect(snappy ? j.bytesCompressed : j.bytesRaw).toBe(brickBytes(out));
    }
    // order: the first 10 rows of the pack's importance.json (entropy), coarsest brick first.
    const imp = JSON.parse(readFileSync(path.join(tmp.dir, 'pack-false', 'importance.json'), 'utf8'));
    expect(j.order).toHaveLength(10);
    expect(j.order.map((o: { level: number; x: number; y: number; z: number }) => [o.level, o.x, o.y, o.z])).toEqual(imp.bricks.slice(0, 10).map((b: number[]) => b.slice(0, 4)));
    expect(j.order[0]).toMatchObject({ level: 2, x: 0, y: 0, z: 0 });
    for (let i = 2; i < 10; i++) expect(j.order[i].importance).toBeLessThanOrEqual(j.order[i - 1].importance);
  });

  it('--importance variance orders by variance', () => {
    const j = JSON.parse(run(['bricks', raw, '--brick', '32', '--importance', 'variance', '--json']).stdout);
    expect(j.measure).toBe('variance');
    expect(j.order[0].level).toBe(2);
    for (let i = 2; i < 10; i++) expect(j.order[i].importance).toBeLessThanOrEqual(j.order[i - 1].importance);
    const e = run(['bricks', raw, '--importance', 'beauty']);
    expect(e.code).toBe(2);
    expect(e.stderr).toMatch(/--importance must be one of entropy, variance, gradient/);
  });

  it('bricks pack / info still work next to the summary', () => {
    expect(run(['bricks', 'info', raw, '--brick', '64']).stdout).toMatch(/variant 64-thesis: 2 levels, 3 bricks/);
  });
});
