/** `GET /api/structures/<id>/surface` on a real server (127.0.0.1, port 0). */
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeMesh, meshAttributes, quantizationError } from '@vizstream/codec';
import { SHARED_STRUCTURES } from './fixtures.ts';
import { expectJsonError, startApp, tempDir, type Running } from './helpers.ts';
import { SURFACE_ATOMS, sharedFile, skipReason, surfacePdb } from './surface-fixtures.ts';

let tmp: ReturnType<typeof tempDir>;
let app: Running;
let shared: Running | undefined;

beforeAll(async () => {
  tmp = tempDir('surface');
  writeFileSync(path.join(tmp.dir, 'hand.pdb'), surfacePdb());
  app = await startApp({ dataRoots: [tmp.dir], uploadDir: path.join(tmp.dir, 'uploads'), maxSurfaceCells: 2_000_000 });
  if (sharedFile('1hvr.pdb') || sharedFile('4E43.pdb')) {
    shared = await startApp({ dataRoots: [SHARED_STRUCTURES], uploadDir: path.join(tmp.dir, 'uploads2') });
  }
});

afterAll(async () => {
  await app?.close();
  await shared?.close();
  tmp?.remove();
});

const url = (id: string, query: string) => `${app.base}/api/structures/${encodeURIComponent(id)}/surface?${query}`;
const q = (select: string, extra = '') => `select=${encodeURIComponent(select)}${extra}`;

async function mesh(res: Response) {
  expect(res.status, await res.clone().text().catch(() => '')).toBe(200);
  expect(res.headers.get('content-type')).toBe('application/octet-stream');
  const bytes = new Uint8Array(await res.arrayBuffer());
  expect(Number(res.headers.get('content-length'))).toBe(bytes.byteLength);
  return { bytes, msg: decodeMesh(bytes) };
}

describe('surface route on a hand-made file', () => {
  it('returns the mesh of the ligand with timing headers', async () => {
    const res = await fetch(url('hand.pdb', q('ligand', '&spacing=0.4')));
    const { msg } = await mesh(res);
    expect(msg.mode).toBe(4);
    expect(msg.indices).toBeInstanceOf(Uint16Array);
    expect(Number(res.headers.get('x-vizstream-vertices'))).toBe(msg.vertexCount);
    expect(Number(res.headers.get('x-vizstream-triangles'))).toBe(msg.indices!.length / 3);
    expect(res.headers.get('x-vizstream-atoms')).toBe('4');
    expect(res.headers.get('x-vizstream-grid')).toMatch(/^\d+x\d+x\d+$/);
    for (const h of ['parse', 'select', 'density', 'march', 'color', 'encode', 'build']) {
      expect(Number(res.headers.get(`x-vizstream-${h}-ms`)), h).toBeGreaterThanOrEqual(0);
    }
    expect(res.headers.get('x-vizstream-cache')).toBe('miss');
    expect(res.headers.get('etag')).toMatch(/^"[0-9a-f]{32}"$/);
    // only the ligand (x 10..12.3) is in the box, not the peptide or the water
    const lig = SURFACE_ATOMS.filter((a) => a.het && a.res === 'LIG');
    expect(msg.bboxMin[0]).toBeGreaterThan(Math.min(...lig.map((a) => a.x)) - 2.5);
    expect(msg.bboxMax[0]).toBeLessThan(Math.max(...lig.map((a) => a.x)) + 2.5);
    const back = meshAttributes(msg);
    const err = quantizationError(msg.bboxMin, msg.bboxMax);
    for (let v = 0; v < msg.vertexCount; v++) {
      expect(back.positions[3 * v]!).toBeGreaterThanOrEqual(msg.bboxMin[0] - err[0]!);
      expect(back.positions[3 * v]!).toBeLessThanOrEqual(msg.bboxMax[0] + err[0]!);
    }
  });

  it('caches (bounded LRU) and revalidates with the ETag', async () => {
    const first = await fetch(url('hand.pdb', q('protein')));
    const a = await mesh(first);
    const second = await fetch(url('hand.pdb', q('protein')));
    const b = await mesh(second);
    expect(second.headers.get('x-vizstream-cache')).toBe('hit');
    expect(b.bytes).toEqual(a.bytes);
    const etag = first.headers.get('etag')!;
    const again = await fetch(url('hand.pdb', q('protein')), { headers: { 'If-None-Match': etag } });
    expect(again.status).toBe(304);
    // the same selection written differently is the same surface
    const same = await fetch(url('hand.pdb', q('  PROTEIN ')));
    expect(same.headers.get('etag')).toBe(etag);
    const other = await fetch(url('hand.pdb', q('protein', '&color=chain')));
    expect(other.headers.get('etag')).not.toBe(etag);
  });

  it('index=u32 and index=none (drawArrays)', async () => {
    const wide = await mesh(await fetch(url('hand.pdb', q('ligand', '&index=u32'))));
    expect(wide.msg.indices).toBeInstanceOf(Uint32Array);
    const flat = await mesh(await fetch(url('hand.pdb', q('ligand', '&index=none'))));
    expect(flat.msg.indices).toBeUndefined();
    expect(flat.msg.vertexCount).toBe(wide.msg.indices!.length);
  });

  it('a bad selection is 400 naming the position and what was expected', async () => {
    const msg = await expectJsonError(await fetch(url('hand.pdb', q('chain A and (water'))), 400);
    expect(msg).toMatch(/bad selection "chain A and \(water": at position 18: expected '\)' to close the '\(' at position 12, got end of input/);
    const kw = await expectJsonError(await fetch(url('hand.pdb', q('ligandz'))), 400);
    expect(kw).toMatch(/at position 0: expected a selection keyword/);
  });

  it('an empty selection is 422, too large a grid 413, bad parameters 400, unknown ids 404', async () => {
    expect(await expectJsonError(await fetch(url('hand.pdb', q('chain Z'))), 422)).toMatch(/selection "chain Z" matched no atoms in hand\.pdb/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&spacing=0.1'))), 413)).toMatch(/exceeds the limit of 2000000 cells \(use a spacing of at least/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&spacing=0'))), 400)).toMatch(/bad spacing "0"/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&color=rainbow'))), 400)).toMatch(/bad color/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&index=u8'))), 400)).toMatch(/bad index/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&iso=-1'))), 400)).toMatch(/bad iso/);
    expect(await expectJsonError(await fetch(url('hand.pdb', q('all', '&bogus=1'))), 400)).toMatch(/unknown parameter "bogus"/);
    expect(await expectJsonError(await fetch(url('hand.pdb', 'select=all&select=water')), 400)).toMatch(/more than once/);
    expect(await expectJsonError(await fetch(url('missing.pdb', q('all'))), 404)).toBeTruthy();
    const failed = await fetch(url('hand.pdb', q('chain Z')));
    expect(failed.headers.get('etag') ?? '').not.toMatch(/^"[0-9a-f]{32}"$/); // not our surface ETag (express may add a weak one)
  });

  it('the molecule payload and info routes still answer next to it', async () => {
    const info = await fetch(`${app.base}/api/structures/hand.pdb/info`);
    expect(info.status).toBe(200);
    const payload = await fetch(`${app.base}/api/structures/hand.pdb`);
    expect(payload.status).toBe(200);
  });
});

describe('surface route on shared real files', () => {
  for (const [file, select, minVertices] of [
    ['1hvr.pdb', 'ligand', 1000],
    ['4E43.pdb', 'ligand', 1000],
  ] as const) {
    it.skipIf(!sharedFile(file))(`${file} "${select}"${sharedFile(file) ? '' : ` (${skipReason(file)})`}`, async () => {
      const res = await fetch(`${shared!.base}/api/structures/${file}/surface?${q(select)}`);
      const { msg } = await mesh(res);
      expect(msg.vertexCount).toBeGreaterThan(minVertices);
      const idx = msg.indices!;
      // watertight: every undirected edge in exactly two triangles
      const edges = new Map<number, number>();
      const V = msg.vertexCount;
      for (let t = 0; t < idx.length; t += 3) {
        for (let k = 0; k < 3; k++) {
          const a = idx[t + k]!;
          const b = idx[t + ((k + 1) % 3)]!;
          const key = Math.min(a, b) * V + Math.max(a, b);
          edges.set(key, (edges.get(key) ?? 0) + 1);
        }
      }
      expect([...edges.values()].every((n) => n === 2)).toBe(true);
      console.log(
        `${file} ${select}: ${res.headers.get('x-vizstream-atoms')} atoms, ${V} vertices, ${idx.length / 3} triangles, ` +
          `grid ${res.headers.get('x-vizstream-grid')}, build ${res.headers.get('x-vizstream-build-ms')} ms`,
      );
    });
  }
});
