/** Path traversal attempts against the data-root jail, over real HTTP. */
import { mkdirSync, symlinkSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { fixturePdb } from './fixtures.ts';
import { expectJsonError, json, startApp, tempDir, type Running } from './helpers.ts';

let app: Running;
let tmp: ReturnType<typeof tempDir>;
let outside: string;

beforeAll(async () => {
  tmp = tempDir('jail');
  const root = path.join(tmp.dir, 'root');
  const second = path.join(tmp.dir, 'second');
  outside = path.join(tmp.dir, 'outside');
  mkdirSync(path.join(root, 'sub'), { recursive: true });
  mkdirSync(second);
  mkdirSync(outside);
  writeFileSync(path.join(root, 'inside.pdb'), fixturePdb());
  writeFileSync(path.join(root, 'sub', 'deep.pdb'), fixturePdb());
  writeFileSync(path.join(second, 'other.pdb'), fixturePdb());
  writeFileSync(path.join(outside, 'secret.pdb'), fixturePdb());
  symlinkSync(path.join(outside, 'secret.pdb'), path.join(root, 'escape.pdb'));
  symlinkSync(outside, path.join(root, 'escapedir'));
  symlinkSync(path.join(root, 'sub', 'deep.pdb'), path.join(root, 'alias.pdb'));
  app = await startApp({ dataRoots: [root, second], uploadDir: path.join(tmp.dir, 'uploads') });
});

afterAll(async () => {
  await app?.close();
  tmp?.remove();
});

/** A request with the path sent byte for byte (fetch would normalize `..`). */
function rawGet(base: string, rawPath: string): Promise<{ status: number; body: string; type: string | undefined }> {
  const url = new URL(base);
  return new Promise((resolve, reject) => {
    const req = http.get({ host: url.hostname, port: url.port, path: rawPath }, (res) => {
      let body = '';
      res.setEncoding('utf8');
      res.on('data', (c: string) => (body += c));
      res.on('end', () => resolve({ status: res.statusCode ?? 0, body, type: res.headers['content-type'] }));
    });
    req.on('error', reject);
  });
}

describe('data-root jail', () => {
  it('serves files inside the roots, including in-root symlinks', async () => {
    for (const id of ['0%2Finside.pdb', '0/sub/deep.pdb', '1%2Fother.pdb', '0%2Falias.pdb', 'inside.pdb', 'other.pdb']) {
      const res = await fetch(`${app.base}/api/structures/${id}/info`);
      expect(res.status, id).toBe(200);
      await res.arrayBuffer();
    }
  });

  it('lists neither escaping symlinks nor anything outside', async () => {
    const ids = (await json(await fetch(`${app.base}/api/structures`))).map((e: { id: string }) => e.id).sort();
    expect(ids).toEqual(['0/alias.pdb', '0/inside.pdb', '0/sub/deep.pdb', '1/other.pdb']);
  });

  it('refuses encoded traversal, absolute paths, NUL bytes and symlink escapes', async () => {
    const attempts: [string, number[]][] = [
      ['..%2F..%2Fetc%2Fpasswd', [400, 404]],
      ['0%2F..%2F..%2Foutside%2Fsecret.pdb', [400, 404]],
      ['..%2Foutside%2Fsecret.pdb', [400, 404]],
      ['%2Fetc%2Fpasswd', [400, 404]],
      [encodeURIComponent(path.join(outside, 'secret.pdb')), [400, 404]],
      ['0%2Finside.pdb%00.pdb', [400, 404]],
      ['inside.pdb%00', [400, 404]],
      ['0%2Fescape.pdb', [404]],
      ['escape.pdb', [404]],
      ['0%2Fescapedir%2Fsecret.pdb', [404]],
      ['0%5C..%5C..%5Coutside%5Csecret.pdb', [400, 404]],
      ['7%2Finside.pdb', [404]],
    ];
    for (const [id, statuses] of attempts) {
      for (const suffix of ['', '/info']) {
        const res = await fetch(`${app.base}/api/structures/${id}${suffix}`);
        const error = await expectJsonError(res, statuses);
        expect(error).not.toContain(tmp.dir); // no server paths leak
      }
    }
  });

  it('refuses literal ../ sent without client-side normalization', async () => {
    for (const p of ['/api/structures/../../../etc/passwd', '/api/structures/0/../../outside/secret.pdb/info', '/api/structures/..%2f..%2fetc%2fpasswd']) {
      const res = await rawGet(app.base, p);
      expect([400, 404], p).toContain(res.status);
      expect(res.type).toMatch(/^application\/json/);
      expect(JSON.parse(res.body).error).toBeTypeOf('string');
      expect(res.body).not.toContain('root:');
    }
  });

  it('keeps serving after the attempts', async () => {
    expect((await fetch(`${app.base}/api/structures/0%2Finside.pdb/info`)).status).toBe(200);
  });
});
