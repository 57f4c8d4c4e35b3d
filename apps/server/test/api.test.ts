/** The structure API over real HTTP on 127.0.0.1: listing, info, payloads, grid, caching, errors. */
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeMolecule, dequantizePositions, quantizationStep, type MoleculeMessage } from '@vizstream/codec';
import { FIXTURE_ATOMS, HAS_SHARED, IDENTITY, ROT_Z_180, SHARED_SKIP_REASON, SHARED_STRUCTURES, fixturePdb } from './fixtures.ts';
import { expectJsonError, json, startApp, tempDir, type Running } from './helpers.ts';

let app: Running;
let tmp: ReturnType<typeof tempDir>;

beforeAll(async () => {
  tmp = tempDir('api');
  const root = path.join(tmp.dir, 'root');
  mkdirSync(path.join(root, 'sub'), { recursive: true });
  writeFileSync(path.join(root, 'tiny.pdb'), fixturePdb());
  writeFileSync(path.join(root, 'sub', 'copy.ent'), fixturePdb());
  writeFileSync(path.join(root, 'notes.txt'), 'not a structure');
  app = await startApp({ dataRoots: [root], uploadDir: path.join(tmp.dir, 'uploads'), maxExpandedAtoms: 12 });
});

afterAll(async () => {
  await app?.close();
  tmp?.remove();
});

async function payload(id: string, query = ''): Promise<{ res: Response; m: MoleculeMessage }> {
  const res = await fetch(`${app.base}/api/structures/${encodeURIComponent(id)}${query}`);
  if (res.status !== 200) throw new Error(`status ${res.status}: ${await res.text()}`);
  expect(res.headers.get('content-type')).toBe('application/octet-stream');
  const m = decodeMolecule(new Uint8Array(await res.arrayBuffer()));
  return { res, m };
}

function worldPositions(m: MoleculeMessage): Float32Array {
  return dequantizePositions(m.positions, m.bboxMin, m.bboxMax);
}

describe('listing and info', () => {
  it('lists structure files recursively with id, name, format and size', async () => {
    const res = await fetch(`${app.base}/api/structures`);
    expect(res.status).toBe(200);
    const list = await json(res);
    const ids = list.map((e: { id: string }) => e.id).sort();
    expect(ids).toEqual(['sub/copy.ent', 'tiny.pdb']);
    const tiny = list.find((e: { id: string }) => e.id === 'tiny.pdb');
    expect(tiny).toEqual({ id: 'tiny.pdb', name: 'tiny.pdb', format: 'pdb', bytes: Buffer.byteLength(fixturePdb()) });
  });

  it('info gives the summary and the assemblies', async () => {
    const res = await fetch(`${app.base}/api/structures/tiny.pdb/info`);
    expect(res.status).toBe(200);
    const info = await json(res);
    expect(info.id).toBe('tiny.pdb');
    expect(info.format).toBe('pdb');
    expect(info.atoms).toBe(FIXTURE_ATOMS.length);
    expect(info.chains).toBe(2);
    expect(info.assemblies).toHaveLength(1);
    expect(info.assemblies[0]).toMatchObject({ id: '1', operators: 2, atoms: 12 });
    expect(info.bbox.min[0]).toBeCloseTo(1.0, 3);
    expect(info.bbox.max[0]).toBeCloseTo(8.0, 3);
  });

  it('ids with a slash work literally and %2F-encoded', async () => {
    const a = await fetch(`${app.base}/api/structures/sub/copy.ent/info`);
    const b = await fetch(`${app.base}/api/structures/sub%2Fcopy.ent/info`);
    expect(a.status).toBe(200);
    expect(b.status).toBe(200);
    expect((await json(a)).atoms).toBe((await json(b)).atoms);
  });
});

describe('molecule payloads', () => {
  it('asymmetric unit: all atoms, attributes, one identity group, positions within the quantization error', async () => {
    const { res, m } = await payload('tiny.pdb');
    expect(m.atomCount).toBe(FIXTURE_ATOMS.length);
    expect(res.headers.get('x-vizstream-atoms')).toBe(String(FIXTURE_ATOMS.length));
    expect(Number(res.headers.get('x-vizstream-parse-ms'))).toBeGreaterThanOrEqual(0);
    expect(res.headers.get('x-vizstream-preprocess-ms')).not.toBeNull();
    expect(m.groups).toHaveLength(1);
    expect(m.groups[0]!.start).toBe(0);
    expect(m.groups[0]!.count).toBe(FIXTURE_ATOMS.length);
    expect(Array.from(m.groups[0]!.operators)).toEqual(IDENTITY);
    expect(m.grid).toBeUndefined();
    expect(Array.from(m.element)).toEqual([7, 6, 6, 8, 6, 8]);
    expect(m.chainIds).toEqual(['A', 'B']);
    expect(Array.from(m.chainIndex)).toEqual([0, 0, 0, 1, 1, 1]);
    expect(Array.from(m.bFactor)).toEqual([11, 12, 13, 14, 15, 30]);
    expect(m.radii[0]).toBeGreaterThan(1);
    expect(m.radii[1]).not.toBe(m.radii[0]); // C and N differ
    expect(m.residueKind[3]).toBe(3); // ASP acidic
    expect(m.residueKind[5]).toBe(6); // HOH water
    expect(m.bboxMin).toEqual([1, -1, 0.5].map((v) => expect.closeTo(v, 4)));
    const p = worldPositions(m);
    const step = quantizationStep(m.bboxMin, m.bboxMax);
    FIXTURE_ATOMS.forEach((a, i) => {
      expect(Math.abs(p[3 * i]! - a.x)).toBeLessThanOrEqual(step[0] / 2 + 1e-4);
      expect(Math.abs(p[3 * i + 1]! - a.y)).toBeLessThanOrEqual(step[1] / 2 + 1e-4);
      expect(Math.abs(p[3 * i + 2]! - a.z)).toBeLessThanOrEqual(step[2] / 2 + 1e-4);
    });
  });

  it('assembly=1: instance groups with the operators, box covering every transformed atom', async () => {
    const { res, m } = await payload('tiny.pdb', '?assembly=1');
    expect(res.headers.get('x-vizstream-assembly')).toBe('1');
    expect(res.headers.get('x-vizstream-atoms')).toBe('12');
    let operators = 0;
    let covered = 0;
    for (const g of m.groups) {
      expect(g.start).toBe(covered); // groups contiguous, in order
      covered += g.count;
      operators += g.operators.length / 12;
    }
    expect(covered).toBe(m.atomCount);
    expect(m.atomCount).toBe(6);
    expect(operators).toBe(2 * m.groups.length);
    const allOps = m.groups.flatMap((g) => Array.from(g.operators));
    expect(allOps.slice(0, 24).map((v) => Math.round(v * 1e4) / 1e4)).toEqual([...IDENTITY, ...ROT_Z_180]);
    // The rotated copy reaches x = 50 - 1 = 49 and y down to -4.
    expect(m.bboxMax[0]).toBeGreaterThanOrEqual(49 - 1e-3);
    expect(m.bboxMin[1]).toBeLessThanOrEqual(-4 + 1e-3);
    const p = worldPositions(m);
    for (const g of m.groups) {
      for (let k = 0; k < g.operators.length / 12; k++) {
        const o = g.operators.subarray(12 * k, 12 * k + 12);
        for (let i = g.start; i < g.start + g.count; i++) {
          for (let r = 0; r < 3; r++) {
            const w = o[4 * r]! * p[3 * i]! + o[4 * r + 1]! * p[3 * i + 1]! + o[4 * r + 2]! * p[3 * i + 2]! + o[4 * r + 3]!;
            expect(w).toBeGreaterThanOrEqual(m.bboxMin[r]! - 0.01);
            expect(w).toBeLessThanOrEqual(m.bboxMax[r]! + 0.01);
          }
        }
      }
    }
  });

  it('grid=1 on the asymmetric unit builds a grid over every atom', async () => {
    const { res, m } = await payload('tiny.pdb', '?grid=1&density=5&assign=sphere');
    expect(m.grid).toBeDefined();
    const g = m.grid!;
    const cells = g.dims[0] * g.dims[1] * g.dims[2];
    expect(g.cells.length).toBe(2 * cells);
    const seen = new Set<number>();
    for (let c = 0; c < cells; c++) {
      for (let j = g.cells[2 * c]!; j < g.cells[2 * c]! + g.cells[2 * c + 1]!; j++) seen.add(g.atomIndices[j]!);
    }
    expect(seen.size).toBe(m.atomCount);
    expect(Number(res.headers.get('x-vizstream-preprocess-ms'))).toBeGreaterThanOrEqual(0);
  });

  it('grid=1 with an assembly expands it: one identity group, every copy materialized', async () => {
    const { res, m } = await payload('tiny.pdb', '?assembly=1&grid=1');
    expect(m.atomCount).toBe(12);
    expect(res.headers.get('x-vizstream-atoms')).toBe('12');
    expect(m.groups).toHaveLength(1);
    expect(Array.from(m.groups[0]!.operators)).toEqual(IDENTITY);
    expect(m.grid).toBeDefined();
    const p = worldPositions(m);
    // Copy 2 of atom 0 (1, 2, 3) under ROT_Z_180 is (49, -2, 3).
    let found = false;
    for (let i = 0; i < m.atomCount; i++) {
      if (Math.abs(p[3 * i]! - 49) < 0.01 && Math.abs(p[3 * i + 1]! + 2) < 0.01 && Math.abs(p[3 * i + 2]! - 3) < 0.01) found = true;
    }
    expect(found).toBe(true);
    expect(Array.from(m.element).filter((z) => z === 7)).toHaveLength(2);
  });

  it('refuses to expand an assembly above maxExpandedAtoms with a 413 pointing at the impostor renderer', async () => {
    const small = await startApp({ dataRoots: app.app.locals.library.config.dataRoots, uploadDir: path.join(tmp.dir, 'u2'), maxExpandedAtoms: 11 });
    try {
      const res = await fetch(`${small.base}/api/structures/tiny.pdb?assembly=1&grid=1`);
      const error = await expectJsonError(res, 413);
      expect(error).toMatch(/impostor/);
      expect(error).toMatch(/12 atoms/);
      // Without grid the same assembly is fine (instanced).
      expect((await fetch(`${small.base}/api/structures/tiny.pdb?assembly=1`)).status).toBe(200);
    } finally {
      await small.close();
    }
  });

  it('caches payloads, answers If-None-Match with 304, and HEAD without a body', async () => {
    const first = await fetch(`${app.base}/api/structures/tiny.pdb?assembly=1`);
    await first.arrayBuffer();
    const etag = first.headers.get('etag');
    expect(etag).toMatch(/^"[0-9a-f]+"$/);
    const second = await fetch(`${app.base}/api/structures/tiny.pdb?assembly=1`);
    await second.arrayBuffer();
    expect(second.headers.get('x-vizstream-cache')).toBe('hit');
    expect(second.headers.get('etag')).toBe(etag);
    const revalidate = await fetch(`${app.base}/api/structures/tiny.pdb?assembly=1`, { headers: { 'If-None-Match': etag! } });
    expect(revalidate.status).toBe(304);
    const other = await fetch(`${app.base}/api/structures/tiny.pdb?assembly=0`, { headers: { 'If-None-Match': etag! } });
    expect(other.status).toBe(200);
    expect(other.headers.get('etag')).not.toBe(etag);
    await other.arrayBuffer();
    const head = await fetch(`${app.base}/api/structures/tiny.pdb`, { method: 'HEAD' });
    expect(head.status).toBe(200);
    expect(Number(head.headers.get('content-length'))).toBeGreaterThan(0);
  });

  it('a changed file gets a new ETag and new content', async () => {
    const root = app.app.locals.library.config.dataRoots[0]!;
    const file = path.join(root, 'changing.pdb');
    writeFileSync(file, fixturePdb());
    const a = await fetch(`${app.base}/api/structures/changing.pdb`);
    const ma = decodeMolecule(new Uint8Array(await a.arrayBuffer()));
    writeFileSync(file, fixturePdb().split('\n').filter((l) => !l.includes('HOH')).join('\n'));
    const b = await fetch(`${app.base}/api/structures/changing.pdb`);
    const mb = decodeMolecule(new Uint8Array(await b.arrayBuffer()));
    expect(ma.atomCount).toBe(6);
    expect(mb.atomCount).toBe(5);
    expect(a.headers.get('etag')).not.toBe(b.headers.get('etag'));
  });
});

describe('errors', () => {
  it('400 for bad parameters, 404 for unknown ids and routes, JSON always', async () => {
    for (const q of ['?grid=2', '?density=-3', '?density=abc', '?assign=cube', '?assembly=%2E%2E%2F1', '?assembly=7', '?grid=1&grid=0']) {
      await expectJsonError(await fetch(`${app.base}/api/structures/tiny.pdb${q}`), 400);
    }
    await expectJsonError(await fetch(`${app.base}/api/structures/nope.pdb`), 404);
    await expectJsonError(await fetch(`${app.base}/api/structures/nope.pdb/info`), 404);
    await expectJsonError(await fetch(`${app.base}/api/structures/notes.txt`), 404);
    await expectJsonError(await fetch(`${app.base}/api/nothing-here`), 404);
    await expectJsonError(await fetch(`${app.base}/`), 404); // no webDist configured
    await expectJsonError(await fetch(`${app.base}/api/structures/tiny.pdb`, { method: 'DELETE' }), 405);
    await expectJsonError(await fetch(`${app.base}/api/structures/%E0%A4%A`), 400);
    // Still serving.
    expect((await fetch(`${app.base}/api/structures`)).status).toBe(200);
  });

  it('a file that does not parse is a 422 naming file and line; others are still served', async () => {
    const root = app.app.locals.library.config.dataRoots[0]!;
    writeFileSync(path.join(root, 'broken.pdb'), (await import('./fixtures.ts')).malformedPdb());
    const error = await expectJsonError(await fetch(`${app.base}/api/structures/broken.pdb`), 422);
    expect(error).toMatch(/broken\.pdb:3\b/);
    await expectJsonError(await fetch(`${app.base}/api/structures/broken.pdb/info`), 422);
    expect((await fetch(`${app.base}/api/structures/tiny.pdb/info`)).status).toBe(200);
  });
});

describe.skipIf(!HAS_SHARED)(`real structures from ../shared/data (${HAS_SHARED ? 'present' : SHARED_SKIP_REASON})`, () => {
  let real: Running;
  beforeAll(async () => {
    real = await startApp({ dataRoots: [SHARED_STRUCTURES, path.join(tmp.dir, 'root')], uploadDir: path.join(tmp.dir, 'u3') });
  });
  afterAll(async () => {
    await real?.close();
  });

  it('lists the shared files with root-index prefixes', async () => {
    const list = await json(await fetch(`${real.base}/api/structures`));
    const ids = list.map((e: { id: string }) => e.id);
    expect(ids).toContain('0/4E43.pdb');
    expect(ids).toContain('0/1BD2.cif.gz');
    expect(ids).toContain('1/tiny.pdb');
    expect(ids).not.toContain('0/1blu.mmtf');
    expect(list.find((e: { id: string }) => e.id === '0/1BD2.cif.gz').format).toBe('mmcif');
  });

  it('4E43: 1877 atoms', async () => {
    const res = await fetch(`${real.base}/api/structures/${encodeURIComponent('0/4E43.pdb')}`);
    expect(res.status).toBe(200);
    const m = decodeMolecule(new Uint8Array(await res.arrayBuffer()));
    expect(m.atomCount).toBe(1877);
    expect(res.headers.get('x-vizstream-atoms')).toBe('1877');
    // Unprefixed ids are looked up in each root.
    const again = await fetch(`${real.base}/api/structures/4E43.pdb/info`);
    expect((await json(again)).atoms).toBe(1877);
  });

  it('4E43 grid=1: a grid referencing every atom', async () => {
    const res = await fetch(`${real.base}/api/structures/0%2F4E43.pdb?grid=1`);
    expect(res.status).toBe(200);
    const m = decodeMolecule(new Uint8Array(await res.arrayBuffer()));
    expect(m.atomCount).toBe(1877);
    const g = m.grid!;
    const seen = new Uint8Array(m.atomCount);
    for (let j = 0; j < g.atomIndices.length; j++) seen[g.atomIndices[j]!] = 1;
    expect(seen.reduce((a, b) => a + b, 0)).toBe(1877);
  });

  it('3J6R assembly=1: 17214 atoms sent once, 60 operators, 1,032,840 drawn', async () => {
    const res = await fetch(`${real.base}/api/structures/0%2F3J6R.pdb?assembly=1`);
    expect(res.status).toBe(200);
    const m = decodeMolecule(new Uint8Array(await res.arrayBuffer()));
    expect(m.atomCount).toBe(17214);
    let drawn = 0;
    let covered = 0;
    for (const g of m.groups) {
      expect(g.operators.length / 12).toBe(60);
      expect(g.start).toBe(covered);
      covered += g.count;
      drawn += g.count * (g.operators.length / 12);
    }
    expect(covered).toBe(17214);
    expect(drawn).toBe(1_032_840);
    expect(res.headers.get('x-vizstream-atoms')).toBe('1032840');
    // The capsid is far larger than one asymmetric unit.
    const info = await json(await fetch(`${real.base}/api/structures/0%2F3J6R.pdb/info`));
    const auExtent = info.bbox.max[0] - info.bbox.min[0];
    expect(m.bboxMax[0] - m.bboxMin[0]).toBeGreaterThan(1.5 * auExtent);
    expect(info.assemblies[0]).toMatchObject({ id: '1', operators: 60, atoms: 1_032_840 });
  });

  it('1M4X assembly=1&grid=1 (16 M atoms) is refused with 413; instanced it is served', async () => {
    const error = await expectJsonError(await fetch(`${real.base}/api/structures/0%2F1M4X.pdb?assembly=1&grid=1`), 413);
    expect(error).toMatch(/16,284,240/);
    const res = await fetch(`${real.base}/api/structures/0%2F1M4X.pdb?assembly=1`);
    expect(res.status).toBe(200);
    expect(res.headers.get('x-vizstream-atoms')).toBe('16284240');
    await res.arrayBuffer();
  });
});
