/**
 * Brick batches (`GET /api/volumes/<id>/<variant>/bricks?list=…`) over real HTTP on 127.0.0.1:0:
 * the body is the listed bricks' messages, byte for byte the per-brick URLs' answers, in list
 * order; versioning and caching as single bricks; malformed, unknown and huge lists are JSON
 * errors with their status, refused before the volume is loaded.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { decodeBrick, ensureSnappy } from '@vizstream/codec';
import { syntheticVolume, type VolumeMeta } from '@vizstream/volume';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createApp } from '../src/app.ts';
import { IMMUTABLE } from '../src/volumes/volumes-router.ts';
import { MAX_BATCH_BRICKS } from '../src/volumes/brick-list.ts';
import { expectJsonError, tempDir } from './helpers.ts';

const SYN = syntheticVolume({ dims: [70, 40, 33], seed: 7 });
const ID = 'syn_70x40x33_uint8.raw';
let tmp: ReturnType<typeof tempDir>;
let server: Server;
let base: string;
let app: ReturnType<typeof createApp>;

beforeAll(async () => {
  await ensureSnappy();
  tmp = tempDir('volumes-batch');
  const root = path.join(tmp.dir, 'root');
  mkdirSync(root, { recursive: true });
  writeFileSync(path.join(root, ID), SYN.data);
  app = createApp({ dataRoots: [root], uploadDir: path.join(tmp.dir, 'uploads'), pdbMirror: 'http://127.0.0.1:9/unused', maxUploadBytes: 1 << 20, maxExpandedAtoms: 1000, log: () => undefined });
  server = await new Promise<Server>((ok, fail) => {
    const s = app.listen(0, '127.0.0.1', (err?: Error) => (err ? fail(err) : ok(s)));
  });
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}/api/volumes/${encodeURIComponent(ID)}`;
});

afterAll(async () => {
  server?.closeAllConnections();
  await new Promise<void>((ok) => (server ? server.close(() => ok()) : ok()));
  tmp?.remove();
});

async function meta(variant: string): Promise<VolumeMeta> {
  return (await (await fetch(`${base}/${variant}/meta.json`)).json()) as VolumeMeta;
}

function split(body: Uint8Array): Uint8Array[] {
  const out: Uint8Array[] = [];
  for (let off = 0; off < body.length; ) {
    const len = new DataView(body.buffer, body.byteOffset + off, 16).getUint32(12, true);
    out.push(body.subarray(off, off + len));
    off += len;
  }
  return out;
}

describe('brick batches', () => {
  for (const variant of ['32-thesis', '32-u8-snappy', '64-native']) {
    it(`${variant}: the listed bricks, byte for byte the per-brick answers, in list order`, async () => {
      const m = await meta(variant);
      const list = ['0/1_0_0', '1/0_0_0', '0/0_1_0', '0/2_0_1', '0/0_0_0'].filter((s) => {
        const [l, b] = s.split('/');
        const lv = m.levels[Number(l)];
        return lv !== undefined && b!.split('_').every((v, a) => Number(v) < lv.bricks[a]!);
      });
      expect(list.length).toBeGreaterThan(1);
      const res = await fetch(`${base}/${variant}/bricks?list=${list.join(',')}&v=${m.version}`);
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toBe('application/octet-stream');
      expect(res.headers.get('x-vizstream-bricks')).toBe(String(list.length));
      expect(res.headers.get('cache-control')).toBe(IMMUTABLE);
      const msgs = split(new Uint8Array(await res.arrayBuffer()));
      expect(msgs.length).toBe(list.length);
      for (let i = 0; i < list.length; i++) {
        const [l, b] = list[i]!.split('/');
        const single = new Uint8Array(await (await fetch(`${base}/${variant}/bricks/${l}/${b}.bin?v=${m.version}`)).arrayBuffer());
        expect(Buffer.from(msgs[i]!).equals(Buffer.from(single)), list[i]).toBe(true);
        const d = decodeBrick(msgs[i]!);
        expect([d.level, ...d.brick]).toEqual([Number(l), ...b!.split('_').map(Number)]);
      }
    });
  }

  it('ETag and 304 on revalidation; without v: no-cache; a stale v: 404 JSON', async () => {
    const m = await meta('32-thesis');
    const u = `${base}/32-thesis/bricks?list=1/0_0_0,0/0_0_0`;
    const a = await fetch(u);
    expect(a.status).toBe(200);
    expect(a.headers.get('cache-control')).toBe('no-cache');
    const etag = a.headers.get('etag')!;
    expect(etag).toMatch(new RegExp(`^"${m.version}-32-thesis-batch-[0-9a-f]{16}"$`));
    await a.arrayBuffer();
    const b = await fetch(u, { headers: { 'if-none-match': etag } });
    expect(b.status).toBe(304);
    // Another list, another tag.
    const c = await fetch(`${base}/32-thesis/bricks?list=0/0_0_0,1/0_0_0`);
    expect(c.headers.get('etag')).not.toBe(etag);
    await c.arrayBuffer();
    expect(await expectJsonError(await fetch(`${u}&v=0000000000000000`), 404)).toMatch(/has changed/);
  });

  it('HEAD answers the headers without a body', async () => {
    const res = await fetch(`${base}/32-thesis/bricks?list=1/0_0_0`, { method: 'HEAD' });
    expect(res.status).toBe(200);
    expect(res.headers.get('x-vizstream-bricks')).toBe('1');
    expect((await res.arrayBuffer()).byteLength).toBe(0);
  });

  it('malformed lists are 400 JSON errors, refused before the volume is built', async () => {
    const fresh = `${base.replace(encodeURIComponent(ID), 'never_loaded_8x8x8_uint8.raw')}`;
    const loads = app.locals.volumes.stats.loads;
    const cases: [string, RegExp][] = [
      ['', /needs \?list=/],
      ['?list=', /item 1 "" is not/],
      ['?list=0/0_0', /item 1 "0\/0_0" is not/],
      ['?list=0/0_0_0,x', /item 2 "x" is not/],
      ['?list=-1/0_0_0', /is not/],
      ['?list=00/0_0_0', /is not/],
      ['?list=0/0_0_0,0/0_0_0', /twice/],
      ['?list=0/0_0_0&list=0/1_0_0', /once/],
      ['?list=0/0_0_0&v=a&v=b', /v must be given once/],
    ];
    for (const [q, re] of cases) {
      expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks${q}`), 400), q).toMatch(re);
    }
    expect(await expectJsonError(await fetch(`${base}/33-thesis/bricks?list=0/0_0_0`), 400)).toMatch(/unknown variant/);
    expect(await expectJsonError(await fetch(`${fresh}/32-thesis/bricks?list=0/0_0_0,0/0_0_0`), [400, 404])).toBeTruthy();
    expect(app.locals.volumes.stats.loads).toBe(loads);
  });

  it(`huge lists (over ${MAX_BATCH_BRICKS} bricks, or too long) are refused with 400`, async () => {
    const many = Array.from({ length: MAX_BATCH_BRICKS + 1 }, (_, i) => `0/${i}_0_0`).join(',');
    expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks?list=${many}`), 400)).toMatch(new RegExp(`at most ${MAX_BATCH_BRICKS}`));
    // Longer than any list of at most 256 items (under Node's 16 KiB header limit, which answers 431 itself).
    const long = `0/0_0_0,${'9'.repeat(7000)}`;
    expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks?list=${long}`), 400)).toMatch(/characters long: at most 256 bricks/);
  });

  it('a brick outside the layout is a 404 JSON error naming it (nothing streamed)', async () => {
    expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks?list=0/0_0_0,0/9_0_0`), 404)).toMatch(/no brick 9_0_0 at level 0: it has 3x2x2 bricks/);
    expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks?list=7/0_0_0`), 404)).toMatch(/no level 7/);
  });

  it('POST is refused with 405', async () => {
    expect(await expectJsonError(await fetch(`${base}/32-thesis/bricks?list=0/0_0_0`, { method: 'POST' }), 405)).toMatch(/not allowed/);
  });
});
