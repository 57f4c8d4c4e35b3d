/** Uploads: good file, malformed file (422 file:line), too big (413), bad names; server survives. */
import { existsSync, readdirSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeMolecule } from '@vizstream/codec';
import { FIXTURE_ATOMS, fixturePdb, malformedPdb } from './fixtures.ts';
import { expectJsonError, json, startApp, tempDir, type Running } from './helpers.ts';

const LIMIT = 64 * 1024;
let app: Running;
let tmp: ReturnType<typeof tempDir>;
let uploadDir: string;

beforeAll(async () => {
  tmp = tempDir('upload');
  uploadDir = path.join(tmp.dir, 'uploads');
  app = await startApp({ dataRoots: [], uploadDir, maxUploadBytes: LIMIT });
});

afterAll(async () => {
  await app?.close();
  tmp?.remove();
});

function upload(name: string | null, body: string | Uint8Array): Promise<Response> {
  const q = name === null ? '' : `?name=${encodeURIComponent(name)}`;
  return fetch(`${app.base}/api/upload${q}`, { method: 'POST', body, headers: { 'Content-Type': 'application/octet-stream' } });
}

describe('POST /api/upload', () => {
  it('stores a good file under a content-hash id, lists it, and serves it', async () => {
    const res = await upload('my protein.pdb', fixturePdb());
    expect(res.status).toBe(201);
    const { id, atoms } = await json(res);
    expect(id).toMatch(/^upload:[0-9a-f]{24}\.pdb$/);
    expect(atoms).toBe(FIXTURE_ATOMS.length);
    const again = await json(await upload('other-name.pdb', fixturePdb()));
    expect(again.id).toBe(id); // same bytes, same id

    const list = await json(await fetch(`${app.base}/api/structures`));
    expect(list).toContainEqual({ id, name: 'other-name.pdb', format: 'pdb', bytes: Buffer.byteLength(fixturePdb()) });

    const payload = await fetch(`${app.base}/api/structures/${encodeURIComponent(id)}`);
    expect(payload.status).toBe(200);
    expect(decodeMolecule(new Uint8Array(await payload.arrayBuffer())).atomCount).toBe(FIXTURE_ATOMS.length);
    const info = await json(await fetch(`${app.base}/api/structures/${id}/info`));
    expect(info.atoms).toBe(FIXTURE_ATOMS.length);
  });

  it('parses immediately: a malformed file is a 422 with the parser file:line message and is not stored', async () => {
    const before = existsSync(uploadDir) ? readdirSync(uploadDir).length : 0;
    const error = await expectJsonError(await upload('bad.pdb', malformedPdb()), 422);
    expect(error).toMatch(/bad\.pdb:3\b/);
    const after = existsSync(uploadDir) ? readdirSync(uploadDir).length : 0;
    expect(after).toBe(before);
  });

  it('refuses a body over the limit with 413 JSON', async () => {
    const big = new Uint8Array(LIMIT + 4096).fill(0x41);
    const error = await expectJsonError(await upload('big.pdb', big), 413);
    expect(error).toMatch(/too large/);
  });

  it('400 for a missing or bad name and for an empty body; 405 for GET', async () => {
    await expectJsonError(await upload(null, fixturePdb()), 400);
    await expectJsonError(await upload('../evil.pdb', fixturePdb()), 400);
    await expectJsonError(await upload('notes.txt', fixturePdb()), 400);
    await expectJsonError(await upload('empty.pdb', new Uint8Array(0)), 400);
    await expectJsonError(await fetch(`${app.base}/api/upload?name=x.pdb`), 405);
    await expectJsonError(await fetch(`${app.base}/api/structures/upload:0123456789abcdef01234567.pdb`), 404);
    await expectJsonError(await fetch(`${app.base}/api/structures/upload:..%2F..%2Fx.pdb`), 400);
  });

  it('a client that hangs up mid-upload does not disturb the server', async () => {
    const url = new URL(app.base);
    await new Promise<void>((resolve) => {
      const req = http.request({ host: url.hostname, port: url.port, method: 'POST', path: '/api/upload?name=cut.pdb', headers: { 'Content-Length': '50000' } });
      req.on('error', () => resolve());
      req.write('ATOM      1  N   ALA A   1');
      setTimeout(() => {
        req.destroy();
        resolve();
      }, 50);
    });
    expect((await fetch(`${app.base}/api/structures`)).status).toBe(200);
  });

  it('still serves after all of that', async () => {
    const res = await upload('fine.pdb', fixturePdb().replace('ASP', 'GLU'));
    expect(res.status).toBe(201);
    expect((await fetch(`${app.base}/api/structures`)).status).toBe(200);
  });
});
