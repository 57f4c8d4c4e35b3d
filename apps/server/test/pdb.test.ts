/** `pdb:XXXX` through a loopback mirror: fetched once and cached on disk; mirror failures are 502. */
import { existsSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeMolecule } from '@vizstream/codec';
import { fixtureCif } from './fixtures.ts';
import { expectJsonError, json, startApp, tempDir, type Running } from './helpers.ts';

let mirror: Server;
let mirrorBase: string;
const hits: string[] = [];
let tmp: ReturnType<typeof tempDir>;

beforeAll(async () => {
  tmp = tempDir('pdb');
  mirror = createServer((req, res) => {
    hits.push(req.url ?? '');
    if (req.url === '/download/1ABC.cif') {
      res.writeHead(200, { 'Content-Type': 'chemical/x-mmcif' });
      res.end(fixtureCif('1ABC'));
    } else if (req.url === '/download/2BAD.cif') {
      res.writeHead(200, { 'Content-Type': 'text/html' });
      res.end('<html>loop_ this is not a structure\n_atom_site.id\n1 2 3\n</html>');
    } else if (req.url === '/download/3BIG.cif') {
      res.writeHead(200, { 'Content-Type': 'chemical/x-mmcif' });
      res.end('x'.repeat(20_000));
    } else {
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end('not found');
    }
  });
  await new Promise<void>((resolve) => mirror.listen(0, '127.0.0.1', resolve));
  mirrorBase = `http://127.0.0.1:${(mirror.address() as AddressInfo).port}/download`;
});

afterAll(async () => {
  mirror?.closeAllConnections();
  await new Promise<void>((resolve) => (mirror ? mirror.close(() => resolve()) : resolve()));
  tmp?.remove();
});

function start(cacheDir: string, pdbMirror = mirrorBase): Promise<Running> {
  return startApp({ dataRoots: [], uploadDir: path.join(tmp.dir, 'uploads'), cacheDir, pdbMirror, maxDownloadBytes: 10_000 });
}

describe('pdb:XXXX ids', () => {
  it('fetches XXXX.cif from the mirror once, caches it on disk, serves info and payload', async () => {
    const cacheDir = path.join(tmp.dir, 'cache-a');
    const app = await start(cacheDir);
    try {
      const info = await json(await fetch(`${app.base}/api/structures/pdb:1abc/info`));
      expect(info.id).toBe('pdb:1ABC');
      expect(info.atoms).toBe(3);
      expect(info.format).toBe('mmcif');
      const res = await fetch(`${app.base}/api/structures/pdb:1ABC`);
      expect(res.status).toBe(200);
      expect(decodeMolecule(new Uint8Array(await res.arrayBuffer())).atomCount).toBe(3);
      expect(hits.filter((h) => h === '/download/1ABC.cif')).toHaveLength(1);
      expect(existsSync(path.join(cacheDir, 'pdb', '1ABC.cif'))).toBe(true);
    } finally {
      await app.close();
    }
    // A fresh server (empty memory caches) reads the disk cache: no second download.
    const again = await start(cacheDir);
    try {
      expect((await fetch(`${again.base}/api/structures/pdb:1ABC/info`)).status).toBe(200);
      expect(hits.filter((h) => h === '/download/1ABC.cif')).toHaveLength(1);
    } finally {
      await again.close();
    }
  });

  it('concurrent first requests share one download', async () => {
    const app = await start(path.join(tmp.dir, 'cache-b'));
    try {
      const before = hits.filter((h) => h === '/download/1ABC.cif').length;
      const results = await Promise.all([1, 2, 3, 4].map(() => fetch(`${app.base}/api/structures/pdb:1ABC/info`)));
      for (const r of results) expect(r.status).toBe(200);
      expect(hits.filter((h) => h === '/download/1ABC.cif').length - before).toBe(1);
    } finally {
      await app.close();
    }
  });

  it('mirror 404 -> 502 with the upstream status; garbage and oversize -> 502, not cached; bad ids -> 400', async () => {
    const cacheDir = path.join(tmp.dir, 'cache-c');
    const app = await start(cacheDir);
    try {
      expect(await expectJsonError(await fetch(`${app.base}/api/structures/pdb:9ZZZ`), 502)).toMatch(/404/);
      expect(await expectJsonError(await fetch(`${app.base}/api/structures/pdb:2BAD/info`), 502)).toMatch(/2BAD/);
      expect(existsSync(path.join(cacheDir, 'pdb', '2BAD.cif'))).toBe(false);
      expect(await expectJsonError(await fetch(`${app.base}/api/structures/pdb:3BIG`), 502)).toMatch(/limit/);
      for (const bad of ['pdb:12', 'pdb:ABCD', 'pdb:1ABCD', 'pdb:..%2F1']) {
        await expectJsonError(await fetch(`${app.base}/api/structures/${bad}`), 400);
      }
      // Still serving.
      expect((await fetch(`${app.base}/api/structures/pdb:1ABC/info`)).status).toBe(200);
    } finally {
      await app.close();
    }
  });

  it('an unreachable mirror is a 502', async () => {
    const closed = createServer();
    await new Promise<void>((resolve) => closed.listen(0, '127.0.0.1', resolve));
    const port = (closed.address() as AddressInfo).port;
    await new Promise<void>((resolve) => closed.close(() => resolve()));
    const app = await start(path.join(tmp.dir, 'cache-d'), `http://127.0.0.1:${port}`);
    try {
      expect(await expectJsonError(await fetch(`${app.base}/api/structures/pdb:1ABC`), 502)).toMatch(/unreachable/);
    } finally {
      await app.close();
    }
  });
});
