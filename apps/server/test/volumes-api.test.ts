/** The volume API over real HTTP on 127.0.0.1:0: list, summary, meta, importance, bricks, caching, errors, concurrency, aborts. */
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import net, { type AddressInfo } from 'node:net';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { decodeBrick, decodeVolumeHead, ensureSnappy } from '@vizstream/codec';
import { downsample, syntheticVolume, type Vec3, type VolumeData, type VolumeMeta } from '@vizstream/volume';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createApp } from '../src/app.ts';
import { parseRawSpacing, type VolumeConfig } from '../src/volumes/volume-config.ts';
import { REPO } from './fixtures.ts';
import { expectJsonError, json, tempDir } from './helpers.ts';

interface App {
  base: string;
  app: ReturnType<typeof createApp>;
  close(): Promise<void>;
}

async function start(root: string, extra: VolumeConfig = {}): Promise<App> {
  const app = createApp({ dataRoots: [root], uploadDir: path.join(root, '..', 'uploads'), pdbMirror: 'http://127.0.0.1:9/unused', maxUploadBytes: 1 << 20, maxExpandedAtoms: 1000, log: () => undefined, ...extra });
  const server = await new Promise<Server>((resolve, reject) => {
    const s = app.listen(0, '127.0.0.1', (err?: Error) => (err ? reject(err) : resolve(s)));
  });
  const { port } = server.address() as AddressInfo;
  return {
    base: `http://127.0.0.1:${port}`,
    app,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

/** A CCP4 map, columns along y (MAPC,MAPR,MAPS = 2,1,3), float32, little-endian. */
function ccp4(dims: Vec3, value: (x: number, y: number, z: number) => number): Uint8Array {
  const [nx, ny, nz] = dims;
  const out = new Uint8Array(1024 + nx * ny * nz * 4);
  const dv = new DataView(out.buffer);
  [ny, nx, nz].forEach((v, k) => dv.setInt32(4 * k, v, true));
  dv.setInt32(12, 2, true);
  [nx, ny, nz].forEach((v, k) => dv.setInt32(28 + 4 * k, v, true));
  [nx * 2, ny * 2, nz * 2].forEach((v, k) => dv.setFloat32(40 + 4 * k, v, true));
  [90, 90, 90].forEach((v, k) => dv.setFloat32(52 + 4 * k, v, true));
  [2, 1, 3].forEach((v, k) => dv.setInt32(64 + 4 * k, v, true));
  out.set([0x4d, 0x41, 0x50, 0x20, 0x44, 0x44, 0, 0], 208);
  let i = 0;
  for (let z = 0; z < nz; z++) for (let x = 0; x < nx; x++) for (let y = 0; y < ny; y++) dv.setFloat32(1024 + 4 * i++, value(x, y, z), true);
  return out;
}

const SYN = syntheticVolume({ dims: [70, 40, 33], seed: 11 });
const MAP_DIMS: Vec3 = [20, 13, 9];
const mapValue = (x: number, y: number, z: number) => Math.sin(x / 3) + y * 0.1 - z * 0.05;

let tmp: ReturnType<typeof tempDir>;
let root: string;
let srv: App;

beforeAll(async () => {
  await ensureSnappy();
  tmp = tempDir('volumes-api');
  root = path.join(tmp.dir, 'root');
  mkdirSync(path.join(root, 'sub'), { recursive: true });
  writeFileSync(path.join(root, 'syn_70x40x33_uint8.raw'), SYN.data);
  writeFileSync(path.join(root, 'sub', 'map.ccp4'), ccp4(MAP_DIMS, mapValue));
  writeFileSync(path.join(root, 'sub', 'ct_8x8x8_int16.raw.gz'), gzipSync(Buffer.from(Int16Array.from({ length: 512 }, (_, i) => i * 10 - 2000).buffer)));
  writeFileSync(path.join(root, 'bad_10x10x10_uint8.raw'), new Uint8Array(999));
  writeFileSync(path.join(root, 'huge_100000x100000x100000_uint8.raw'), new Uint8Array(8));
  writeFileSync(path.join(root, 'detached.nhdr'), 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\ndata file: detached.bin\n');
  writeFileSync(path.join(root, 'detached.bin'), Uint8Array.from({ length: 64 }, (_, i) => i * 3));
  writeFileSync(path.join(root, 'escape.nhdr'), 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\ndata file: ../outside.bin\n');
  writeFileSync(path.join(tmp.dir, 'outside.bin'), new Uint8Array(64));
  writeFileSync(path.join(root, 'tiny.pdb'), 'ATOM      1  N   ALA A   1       1.000   2.000   3.000  1.00 10.00           N\n');
  writeFileSync(path.join(root, 'notes.txt'), 'not a volume');
  srv = await start(root);
});

afterAll(async () => {
  await srv?.close();
  tmp?.remove();
});

const enc = encodeURIComponent;
const url = (id: string, rest = '') => `${srv.base}/api/volumes/${enc(id)}${rest}`;

async function meta(id: string, variant = '32-thesis', app = srv): Promise<{ res: Response; meta: VolumeMeta }> {
  const res = await fetch(`${app.base}/api/volumes/${enc(id)}/${variant}/meta.json`);
  if (res.status !== 200) throw new Error(`meta ${res.status}: ${await res.text()}`);
  return { res, meta: (await res.json()) as VolumeMeta };
}

function brickUrl(m: VolumeMeta, level: number, b: readonly number[]): string {
  return m.brickUrl.replace('{level}', String(level)).replace('{x}', String(b[0])).replace('{y}', String(b[1])).replace('{z}', String(b[2]));
}

/** Levels of a volume computed in the test: level 0 from the source, then downsample (checked against brute force in packages/volume). */
function levelsOf(data: VolumeData, dims: Vec3, count: number): { data: VolumeData; dims: Vec3 }[] {
  const out = [{ data, dims }];
  while (out.length < count) out.push(downsample(out[out.length - 1]!.data, out[out.length - 1]!.dims));
  return out;
}

function region(l: { data: VolumeData; dims: Vec3 }, S: number, b: readonly number[]): number[] {
  const out: number[] = [];
  const [nx, ny, nz] = l.dims;
  for (let z = b[2]! * S; z < Math.min(nz, (b[2]! + 1) * S); z++)
    for (let y = b[1]! * S; y < Math.min(ny, (b[1]! + 1) * S); y++)
      for (let x = b[0]! * S; x < Math.min(nx, (b[0]! + 1) * S); x++) out.push(l.data[x + nx * (y + ny * z)]!);
  return out;
}

describe('listing and metadata', () => {
  it('lists volume files only, recursively, with id, name, format, bytes', async () => {
    const res = await fetch(`${srv.base}/api/volumes`);
    expect(res.status).toBe(200);
    const list = await json(res);
    expect(list.map((e: { id: string }) => e.id).sort()).toEqual(
      ['bad_10x10x10_uint8.raw', 'detached.nhdr', 'escape.nhdr', 'huge_100000x100000x100000_uint8.raw', 'sub/ct_8x8x8_int16.raw.gz', 'sub/map.ccp4', 'syn_70x40x33_uint8.raw'].sort(),
    );
    expect(list.find((e: { id: string }) => e.id === 'syn_70x40x33_uint8.raw')).toEqual({ id: 'syn_70x40x33_uint8.raw', name: 'syn_70x40x33_uint8.raw', format: 'raw', bytes: 70 * 40 * 33 });
  });

  it('summary gives the variants and the default base URL without loading the volume', async () => {
    const before = srv.app.locals.volumes.stats.loads;
    const s = await json(await fetch(url('sub/map.ccp4')));
    expect(s).toMatchObject({ id: 'sub/map.ccp4', name: 'map.ccp4', defaultVariant: '64-thesis', base: `/api/volumes/${enc('sub/map.ccp4')}/64-thesis/` });
    expect(s.variants.brickSizes).toEqual([32, 64, 128, 256, 512]);
    expect(srv.app.locals.volumes.stats.loads).toBe(before);
  });

  it('meta.json: dims, brick size, levels, dtype, value range, spacing; ETag and no-cache', async () => {
    const { res, meta: m } = await meta('sub/map.ccp4');
    expect(res.headers.get('content-type')).toMatch(/^application\/json/);
    expect(res.headers.get('cache-control')).toBe('no-cache');
    expect(res.headers.get('etag')).toMatch(/^"[0-9a-f]{16}-32-thesis-meta"$/);
    expect(m.dims).toEqual(MAP_DIMS);
    expect(m.dtype).toBe('float32');
    expect(m.spacing).toEqual([2, 2, 2]);
    expect(m.brickSize).toBe(32);
    expect(m.levelCount).toBe(1);
    expect(m.levels[0]!.bricks).toEqual([1, 1, 1]);
    expect(m.valueRange[0]).toBeLessThan(m.valueRange[1]);
    const syn = (await meta('syn_70x40x33_uint8.raw')).meta;
    expect(syn.levels.map((l) => l.dims)).toEqual([[70, 40, 33], [35, 20, 17], [18, 10, 9]]);
    expect(syn.brickCount).toBe(15);
    expect(syn.brickUrl).toBe(`bricks/{level}/{x}_{y}_{z}.bin?v=${syn.version}`);
    const again = await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/meta.json'), { headers: { 'If-None-Match': res.headers.get('etag')! } });
    expect(again.status).toBe(200); // another volume's tag does not match
    const etag = (await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/meta.json'))).headers.get('etag')!;
    const nm = await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/meta.json'), { headers: { 'If-None-Match': etag } });
    expect(nm.status).toBe(304);
  });

  it('raw spacing from the config (by file name or id) reaches meta.json, with a new version; a sheared map carries voxelToWorld', async () => {
    const plain = await meta('syn_70x40x33_uint8.raw');
    expect(plain.meta.spacing).toEqual([1, 1, 1]);
    expect(plain.meta.voxelToWorld).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);
    for (const key of ['syn_70x40x33_uint8.raw', 'sub/ct_8x8x8_int16.raw.gz']) {
      const other = await start(root, { rawSpacing: { [key]: [1.40625, 1.40625, 2.5] } });
      try {
        const id = key;
        const { meta: m } = await meta(id, '32-thesis', other);
        expect(m.spacing).toEqual([1.40625, 1.40625, 2.5]);
        expect(m.voxelToWorld).toEqual([1.40625, 0, 0, 0, 0, 1.40625, 0, 0, 0, 0, 2.5, 0]);
        expect(m.levels[1]?.voxelSize ?? [2.8125, 2.8125, 5]).toEqual([2.8125, 2.8125, 5]);
        if (id === 'syn_70x40x33_uint8.raw') expect(m.version).not.toBe(plain.meta.version);
      } finally {
        await other.close();
      }
    }
    expect(() => parseRawSpacing(['x.raw=1,2'])).toThrow(/NAME=SX,SY,SZ/);
    expect(() => parseRawSpacing(['x.raw=1,0,2'])).toThrow(/positive/);
    expect(parseRawSpacing(['a=b.raw=1,2,3'])).toEqual({ 'a=b.raw': [1, 2, 3] });
  });

  it('importance.json: every brick once, the coarsest first, then by entropy', async () => {
    const m = (await meta('syn_70x40x33_uint8.raw')).meta;
    const doc = await json(await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/importance.json')));
    expect(doc.measure).toBe('entropy');
    expect(doc.bricks).toHaveLength(m.brickCount);
    expect(doc.bricks[0].slice(0, 4)).toEqual([m.levelCount - 1, 0, 0, 0]);
    for (let i = 2; i < doc.bricks.length; i++) expect(doc.bricks[i - 1][4]).toBeGreaterThanOrEqual(doc.bricks[i][4]);
    expect(new Set(doc.bricks.map((b: number[]) => b.slice(0, 4).join('/'))).size).toBe(m.brickCount);
  });
});

describe('head.bin', () => {
  it('is meta.json and the coarsest brick byte for byte, in one response; ETag, no-cache, 304', async () => {
    for (const variant of ['32-thesis', '32-u16-snappy']) {
      const { meta: m } = await meta('syn_70x40x33_uint8.raw', variant);
      const metaText = await (await fetch(url('syn_70x40x33_uint8.raw', `/${variant}/meta.json`))).text();
      const brick = new Uint8Array(await (await fetch(url('syn_70x40x33_uint8.raw', `/${variant}/${brickUrl(m, m.levelCount - 1, [0, 0, 0])}`))).arrayBuffer());
      const res = await fetch(url('syn_70x40x33_uint8.raw', `/${variant}/head.bin`));
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toBe('application/octet-stream');
      expect(res.headers.get('cache-control')).toBe('no-cache');
      const head = decodeVolumeHead(new Uint8Array(await res.arrayBuffer()));
      expect(head.metaJson).toBe(metaText);
      expect(Array.from(head.brick)).toEqual(Array.from(brick));
      const again = await fetch(url('syn_70x40x33_uint8.raw', `/${variant}/head.bin`), { headers: { 'If-None-Match': res.headers.get('etag')! } });
      expect(again.status).toBe(304);
    }
  });
});

describe('bricks', () => {
  it('every brick of 32-thesis decodes to the right voxels (format 1), immutable with ?v=', async () => {
    const m = (await meta('syn_70x40x33_uint8.raw')).meta;
    const levels = levelsOf(SYN.data, SYN.dims, m.levelCount);
    for (const l of m.levels) {
      for (let z = 0; z < l.bricks[2]; z++)
        for (let y = 0; y < l.bricks[1]; y++)
          for (let x = 0; x < l.bricks[0]; x++) {
            const res = await fetch(url('syn_70x40x33_uint8.raw', `/32-thesis/${brickUrl(m, l.level, [x, y, z])}`));
            expect(res.status).toBe(200);
            expect(res.headers.get('content-type')).toBe('application/octet-stream');
            expect(res.headers.get('cache-control')).toBe('public, max-age=31536000, immutable');
            const b = decodeBrick(new Uint8Array(await res.arrayBuffer()));
            expect(b.format).toBe(1);
            expect([b.level, ...b.brick]).toEqual([l.level, x, y, z]);
            expect(Array.from(b.data)).toEqual(region(levels[l.level]!, 32, [x, y, z]));
          }
    }
  });

  it('u16, native and Snappy variants of an axis-reordered CCP4 map', async () => {
    for (const variant of ['32-native', '32-native-snappy', '32-u16', '64-u8-snappy', '128-thesis-snappy']) {
      const m = (await meta('sub/map.ccp4', variant)).meta;
      const res = await fetch(url('sub/map.ccp4', `/${variant}/${brickUrl(m, 0, [0, 0, 0])}`));
      expect(res.status).toBe(200);
      const b = decodeBrick(new Uint8Array(await res.arrayBuffer()));
      const want: number[] = [];
      for (let z = 0; z < MAP_DIMS[2]; z++) for (let y = 0; y < MAP_DIMS[1]; y++) for (let x = 0; x < MAP_DIMS[0]; x++) want.push(Math.fround(mapValue(x, y, z)));
      const [lo, hi] = m.valueRange;
      const top = variant.includes('u16') ? 65535 : 255;
      const expected = variant.includes('native') ? want : want.map((v) => Math.min(top, Math.max(0, Math.round(((v - lo) / (hi - lo)) * top))));
      expect(Array.from(b.data)).toEqual(expected);
      if (b.format === 2) expect(b.codec).toBe(variant.endsWith('snappy') ? 'snappy' : 'raw');
    }
  });

  it('ETag → 304 without work; without v: no-cache; a stale v: 404', async () => {
    const m = (await meta('syn_70x40x33_uint8.raw')).meta;
    const u = url('syn_70x40x33_uint8.raw', `/32-thesis/${brickUrl(m, 1, [1, 0, 0])}`);
    const first = await fetch(u);
    const etag = first.headers.get('etag')!;
    expect(etag).toBe(`"${m.version}-32-thesis-1-1_0_0"`);
    const encoded = srv.app.locals.volumes.stats.bricksEncoded;
    const second = await fetch(u, { headers: { 'If-None-Match': `"other", ${etag}` } });
    expect(second.status).toBe(304);
    expect((await second.arrayBuffer()).byteLength).toBe(0);
    expect(srv.app.locals.volumes.stats.bricksEncoded).toBe(encoded);
    const plain = await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/bricks/1/1_0_0.bin'));
    expect(plain.status).toBe(200);
    expect(plain.headers.get('cache-control')).toBe('no-cache');
    expect(new Uint8Array(await plain.arrayBuffer())).toEqual(new Uint8Array(await first.arrayBuffer()));
    const stale = await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/bricks/1/1_0_0.bin?v=0123456789abcdef'));
    expect(await expectJsonError(stale, 404)).toMatch(/has changed/);
    expect(stale.headers.get('cache-control')).toBe('no-store');
  });

  it('HEAD answers headers only', async () => {
    const res = await fetch(url('syn_70x40x33_uint8.raw', '/32-thesis/bricks/0/0_0_0.bin'), { method: 'HEAD' });
    expect(res.status).toBe(200);
    expect(Number(res.headers.get('content-length'))).toBeGreaterThan(32 * 32 * 32);
    expect((await res.arrayBuffer()).byteLength).toBe(0);
  });

  it('detached NRRD data inside the root works, outside it is refused', async () => {
    const m = (await meta('detached.nhdr')).meta;
    const b = decodeBrick(new Uint8Array(await (await fetch(url('detached.nhdr', `/32-thesis/${brickUrl(m, 0, [0, 0, 0])}`))).arrayBuffer()));
    expect(Array.from(b.data)).toEqual(Array.from({ length: 64 }, (_, i) => i * 3));
    expect(await expectJsonError(await fetch(url('escape.nhdr', '/32-thesis/meta.json')), 422)).toMatch(/outside the data root/);
  });
});

describe('errors', () => {
  it('bad ids, variants, brick paths and indices are JSON 4xx, never cacheable', async () => {
    const cases: [string, number, RegExp, RequestInit?][] = [
      [`/api/volumes/${enc('../x.raw')}/32-thesis/meta.json`, 400, /invalid path segment/],
      ['/api/volumes/nope_2x2x2_uint8.raw/32-thesis/meta.json', 404, /unknown volume/],
      ['/api/volumes/tiny.pdb/32-thesis/meta.json', 404, /unknown volume/],
      ['/api/volumes/notes.txt', 404, /unknown volume/],
      ['/api/volumes/syn_70x40x33_uint8.raw/48-thesis/meta.json', 400, /unknown variant "48-thesis"/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-jpeg/bricks/0/0_0_0.bin', 400, /unknown variant/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/0/0_0.bin', 400, /bad brick path/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/x/0_0_0.bin', 400, /bad brick path/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/0/3_0_0.bin', 404, /no brick 3_0_0 at level 0: it has 3x2x2 bricks/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/3/0_0_0.bin', 404, /no level 3: variant 32-thesis has levels 0..2/],
      ['/api/volumes/bad_10x10x10_uint8.raw/32-thesis/meta.json', 422, /size mismatch: 10x10x10 uint8 needs 1000 bytes, the file has 999/],
      ['/api/volumes/huge_100000x100000x100000_uint8.raw/32-thesis/meta.json', 422, /exceed the limit/],
      ['/api/volumes/syn_70x40x33_uint8.raw/32-thesis/meta.json', 405, /not allowed/, { method: 'POST' }],
    ];
    for (const [p, status, pattern, init] of cases) {
      const res = await fetch(srv.base + p, init);
      expect(await expectJsonError(res, status), p).toMatch(pattern);
      if (status !== 405) expect(res.headers.get('cache-control'), p).toBe('no-store');
      expect(res.headers.get('etag') ?? '', p).not.toMatch(/^"[0-9a-f]{16}-/); // none of ours (express may add a weak one)
    }
  });
});

describe('concurrency and aborts', () => {
  it('60 concurrent requests on a cold volume share one build and all get the right bytes', async () => {
    const app = await start(root);
    try {
      const m0 = levelsOf(SYN.data, SYN.dims, 3);
      const paths: [number, number[]][] = [];
      for (let i = 0; i < 60; i++) {
        const level = i % 3;
        const nb = [[3, 2, 2], [2, 1, 1], [1, 1, 1]][level]!;
        paths.push([level, [i % nb[0]!, (i >> 2) % nb[1]!, (i >> 3) % nb[2]!]]);
      }
      const results = await Promise.all(paths.map(([l, b]) => fetch(`${app.base}/api/volumes/syn_70x40x33_uint8.raw/32-u8/bricks/${l}/${b.join('_')}.bin`).then(async (r) => ({ status: r.status, bytes: new Uint8Array(await r.arrayBuffer()) }))));
      expect(app.app.locals.volumes.stats.loads).toBe(1);
      results.forEach((r, i) => {
        expect(r.status).toBe(200);
        const b = decodeBrick(r.bytes);
        expect(Array.from(b.data)).toEqual(region(m0[paths[i]![0]]!, 32, paths[i]![1]));
      });
    } finally {
      await app.close();
    }
  });

  it('a client that disconnects before its brick is ready costs no encoding, and the server carries on', async () => {
    const app = await start(root);
    try {
      const { port } = new URL(app.base);
      const sock = net.connect(Number(port), '127.0.0.1');
      await new Promise<void>((resolve) => sock.once('connect', () => resolve()));
      sock.write(`GET /api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/0/0_0_0.bin HTTP/1.1\r\nHost: x\r\n\r\n`);
      sock.destroy();
      const stats = app.app.locals.volumes.stats;
      for (let i = 0; i < 200 && stats.abandoned === 0; i++) await new Promise((r) => setTimeout(r, 10));
      expect(stats.abandoned).toBe(1);
      expect(stats.bricksEncoded).toBe(0);
      const res = await fetch(`${app.base}/api/volumes/syn_70x40x33_uint8.raw/32-thesis/bricks/0/0_0_0.bin`);
      expect(res.status).toBe(200);
      expect(stats.bricksEncoded).toBe(1);
      expect(stats.loads).toBe(1);
    } finally {
      await app.close();
    }
  });

  it('the built-volume cache is bounded (LRU): a tiny budget keeps nothing, rebuilding on demand', async () => {
    const app = await start(root, { volumeCacheBytes: 1000 });
    try {
      for (let i = 0; i < 2; i++) expect((await fetch(`${app.base}/api/volumes/syn_70x40x33_uint8.raw/32-thesis/meta.json`)).status).toBe(200);
      expect(app.app.locals.volumes.stats.loads).toBe(2);
    } finally {
      await app.close();
    }
  });
});

const SHARED_VOLUMES = path.resolve(REPO, '../shared/data/volumes');
const HAS_SHARED_VOLUMES = existsSync(path.join(SHARED_VOLUMES, 'betaGal.mrc'));
if (!HAS_SHARED_VOLUMES) console.warn(`[apps/server tests] shared volumes absent (${SHARED_VOLUMES}): real-volume API tests skipped`);

describe.skipIf(!HAS_SHARED_VOLUMES)('the real volumes over HTTP', () => {
  it('lists all four; meta and the first brick of the importance list of each', async () => {
    const app = await start(SHARED_VOLUMES);
    try {
      const list = await json(await fetch(`${app.base}/api/volumes`));
      const ids = list.map((e: { id: string }) => e.id).sort();
      expect(ids).toEqual(['3pqr.ccp4.gz', 'betaGal.mrc', 'esp.dx', 'lidc2_256x256x133_uint8.raw.gz']);
      const dims: Record<string, Vec3> = { '3pqr.ccp4.gz': [100, 69, 59], 'betaGal.mrc': [100, 100, 100], 'esp.dx': [57, 52, 26], 'lidc2_256x256x133_uint8.raw.gz': [256, 256, 133] };
      for (const id of ids) {
        const m = (await meta(id, '64-thesis', app)).meta;
        expect(m.dims, id).toEqual(dims[id]);
        const doc = await json(await fetch(`${app.base}/api/volumes/${enc(id)}/64-thesis/importance.json`));
        const [level, x, y, z] = doc.bricks[0];
        expect(level).toBe(m.levelCount - 1);
        const res = await fetch(`${app.base}/api/volumes/${enc(id)}/64-thesis/${brickUrl(m, level, [x, y, z])}`);
        expect(res.status).toBe(200);
        const b = decodeBrick(new Uint8Array(await res.arrayBuffer()));
        expect(b.data.length).toBe(m.levels[level]!.dims.reduce((a, c) => a * c, 1));
      }
    } finally {
      await app.close();
    }
  });
});
