/** Pure modules: LRU, box math, id syntax, query parsing, route path parsing, CLI flags. */
import { describe, expect, it } from 'vitest';
import { boxOfPoints, boxOfRange, boxUnderOperators, transformBox } from '../src/bbox.ts';
import { UsageError, numberFlag, parseArgs } from '../src/cli/args.ts';
import { formatOf, structureExtension } from '../src/formats.ts';
import { HttpError, describeError } from '../src/http-error.ts';
import { checkRelativePath, isInside } from '../src/jail.ts';
import { WeightedLru } from '../src/lru.ts';
import { parsePdbId } from '../src/pdb-mirror.ts';
import { parsePayloadQuery, queryKey } from '../src/query.ts';
import { parseStructurePath } from '../src/routes/structures.ts';
import { checkUploadName } from '../src/uploads.ts';
import { positionBounds } from '../src/trajectories/handle.ts';

function status(fn: () => unknown): number | undefined {
  try {
    fn();
  } catch (err) {
    return err instanceof HttpError ? err.status : -1;
  }
  return undefined;
}

describe('WeightedLru', () => {
  it('evicts the least recently used entries beyond the weight budget', () => {
    const lru = new WeightedLru<string, number>(10);
    lru.set('a', 1, 4);
    lru.set('b', 2, 4);
    expect(lru.get('a')).toBe(1); // a is now the most recent
    lru.set('c', 3, 4); // 12 > 10: evicts b
    expect(lru.has('b')).toBe(false);
    expect(lru.get('a')).toBe(1);
    expect(lru.get('c')).toBe(3);
    expect(lru.weight).toBe(8);
  });
  it('never keeps an entry heavier than the budget and bounds the entry count', () => {
    const lru = new WeightedLru<string, number>(10, 2);
    lru.set('big', 1, 11);
    expect(lru.size).toBe(0);
    lru.set('a', 1, 1);
    lru.set('b', 1, 1);
    lru.set('c', 1, 1);
    expect(lru.size).toBe(2);
    expect(lru.has('a')).toBe(false);
  });
  it('replacing a key updates its weight', () => {
    const lru = new WeightedLru<string, number>(10);
    lru.set('a', 1, 9);
    lru.set('a', 2, 3);
    expect(lru.weight).toBe(3);
    expect(lru.get('a')).toBe(2);
  });
});

describe('box math', () => {
  it('transformBox equals the box of the 8 transformed corners', () => {
    const b = { min: [-1, 2, -3] as [number, number, number], max: [4, 5, 6] as [number, number, number] };
    const c = Math.cos(0.7), s = Math.sin(0.7);
    const op = [c, -s, 0, 10, s, c, 0, -5, 0, 0, 1, 2.5];
    const got = transformBox(b, op, 0);
    const xs: number[] = [], ys: number[] = [], zs: number[] = [];
    for (const x of [b.min[0], b.max[0]])
      for (const y of [b.min[1], b.max[1]])
        for (const z of [b.min[2], b.max[2]]) {
          xs.push(op[0]! * x + op[1]! * y + op[2]! * z + op[3]!);
          ys.push(op[4]! * x + op[5]! * y + op[6]! * z + op[7]!);
          zs.push(op[8]! * x + op[9]! * y + op[10]! * z + op[11]!);
        }
    expect(got.min[0]).toBeCloseTo(Math.min(...xs), 12);
    expect(got.max[0]).toBeCloseTo(Math.max(...xs), 12);
    expect(got.min[1]).toBeCloseTo(Math.min(...ys), 12);
    expect(got.max[1]).toBeCloseTo(Math.max(...ys), 12);
    expect(got.min[2]).toBeCloseTo(Math.min(...zs), 12);
    expect(got.max[2]).toBeCloseTo(Math.max(...zs), 12);
  });
  it('the union under operators contains every transformed point', () => {
    const x = [0, 1, 2, -3], y = [5, -1, 0, 2], z = [1, 1, -4, 0];
    const ops = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 7, 1, 0, 0, 0, 0, 0, 1, -9];
    const u = boxUnderOperators(boxOfPoints(x, y, z), ops);
    for (let k = 0; k < 2; k++) {
      for (let i = 0; i < 4; i++) {
        const o = 12 * k;
        const p = [0, 1, 2].map((r) => ops[o + 4 * r]! * x[i]! + ops[o + 4 * r + 1]! * y[i]! + ops[o + 4 * r + 2]! * z[i]! + ops[o + 4 * r + 3]!);
        for (let a = 0; a < 3; a++) {
          expect(p[a]!).toBeGreaterThanOrEqual(u.min[a]! - 1e-9);
          expect(p[a]!).toBeLessThanOrEqual(u.max[a]! + 1e-9);
        }
      }
    }
    expect(boxOfRange(x, y, z, 1, 2)).toEqual({ min: [1, -1, -4], max: [2, 0, 1] });
  });
});

describe('ids and file names', () => {
  it('accepts plain relative paths only', () => {
    expect(checkRelativePath('a/b/4E43.pdb')).toEqual(['a', 'b', '4E43.pdb']);
    for (const bad of ['', '../etc/passwd', 'a/../../b', '/etc/passwd', 'a//b', './a', 'a\\..\\b', 'C:/x', 'a\0b', 'a/\x01']) {
      expect(status(() => checkRelativePath(bad)), JSON.stringify(bad)).toBe(400);
    }
  });
  it('isInside is a path-prefix test on separators', () => {
    expect(isInside('/data', '/data/x.pdb')).toBe(true);
    expect(isInside('/data', '/data')).toBe(true);
    expect(isInside('/data', '/data2/x.pdb')).toBe(false);
    expect(isInside('/data', '/etc/passwd')).toBe(false);
  });
  it('knows the structure extensions', () => {
    expect(structureExtension('x/1BD2.cif.gz')).toBe('.cif.gz');
    expect(formatOf('A.ENT')).toBe('pdb');
    expect(formatOf('md.gro')).toBe('gro');
    expect(formatOf('x.mmcif.gz')).toBe('mmcif');
    expect(formatOf('1blu.mmtf')).toBeNull();
    expect(formatOf('.pdb')).toBeNull();
    expect(formatOf('dir.pdb/file')).toBeNull();
  });
  it('validates PDB ids and upload names', () => {
    expect(parsePdbId('pdb:4e43')).toBe('4E43');
    for (const bad of ['pdb:', 'pdb:12', 'pdb:0ABC', 'pdb:4E433', 'pdb:4E4/', 'pdb:../x']) expect(status(() => parsePdbId(bad))).toBe(400);
    expect(checkUploadName('my.pdb')).toBe('my.pdb');
    for (const bad of [undefined, '', 'a/b.pdb', '..', 'x.txt', ['a.pdb']]) expect(status(() => checkUploadName(bad))).toBe(400);
  });
  it('splits and decodes the structure route path', () => {
    expect(parseStructurePath('/')).toBeNull();
    expect(parseStructurePath('/0%2F4E43.pdb/info')).toEqual({ id: '0/4E43.pdb', info: true });
    expect(parseStructurePath('/0/4E43.pdb')).toEqual({ id: '0/4E43.pdb', info: false });
    expect(parseStructurePath('/pdb:4E43')).toEqual({ id: 'pdb:4E43', info: false });
    expect(parseStructurePath('/..%2F..%2Fetc%2Fpasswd')).toEqual({ id: '../../etc/passwd', info: false });
    expect(status(() => parseStructurePath('/%E0%A4%A'))).toBe(400);
  });
});

describe('payload query', () => {
  it('parses and normalizes', () => {
    expect(parsePayloadQuery({})).toEqual({ assembly: '0', grid: false, density: undefined, assign: undefined });
    const q = parsePayloadQuery({ assembly: '1', grid: '1', density: '2.5', assign: 'sphere' });
    expect(q).toEqual({ assembly: '1', grid: true, density: 2.5, assign: 'sphere' });
    expect(queryKey(parsePayloadQuery({ grid: '0', density: '9' }))).toBe(queryKey(parsePayloadQuery({})));
    expect(queryKey(q)).not.toBe(queryKey({ ...q, assign: 'bbox' }));
    expect(parsePayloadQuery({ assembly: 'asym' }).assembly).toBe('0');
  });
  it('rejects bad values with 400', () => {
    for (const bad of [
      { grid: '2' },
      { grid: 'yes' },
      { density: '-1' },
      { density: '0' },
      { density: 'abc' },
      { density: '1e9' },
      { density: 'Infinity' },
      { assign: 'cube' },
      { assembly: '../1' },
      { assembly: ['1', '2'] },
    ]) {
      expect(status(() => parsePayloadQuery(bad)), JSON.stringify(bad)).toBe(400);
    }
  });
  it('maps body-parser and URI errors to client statuses', () => {
    expect(describeError({ type: 'entity.too.large', status: 413, limit: 10 })).toEqual({ status: 413, message: 'request body too large (limit 10 bytes)' });
    expect(describeError(new URIError('x')).status).toBe(400);
    expect(describeError(new Error('boom\n  at x')).status).toBe(500);
    expect(describeError(new Error('boom\n  at x')).message).not.toContain('\n');
  });
});

describe('CLI argument parser', () => {
  const flags = { json: 'boolean', density: 'string', data: 'list' } as const;
  it('parses flags, values and positionals', () => {
    const a = parseArgs(['file.pdb', '--density', '3', '--json', '--data=a', '--data', 'b'], flags, 'x');
    expect(a.positionals).toEqual(['file.pdb']);
    expect(a.strings.get('density')).toBe('3');
    expect(a.booleans.has('json')).toBe(true);
    expect(a.lists.get('data')).toEqual(['a', 'b']);
    expect(numberFlag(a, 'density', 5, { min: 0, max: 10 })).toBe(3);
  });
  it('rejects unknown flags, missing values, bad numbers', () => {
    expect(() => parseArgs(['--nope'], flags, 'x')).toThrow(UsageError);
    expect(() => parseArgs(['-v'], flags, 'x')).toThrow(UsageError);
    expect(() => parseArgs(['--density'], flags, 'x')).toThrow(/needs a value/);
    expect(() => parseArgs(['--json=1'], flags, 'x')).toThrow(UsageError);
    const a = parseArgs(['--density', 'lots'], flags, 'x');
    expect(() => numberFlag(a, 'density', 5, { min: 0, max: 10 })).toThrow(/must be a number/);
  });
});

describe('positionBounds', () => {
  it('gives per-axis min and max of interleaved xyz', () => {
    const b = positionBounds(new Float32Array([1, -2, 3, -4, 5, 0.5, 2, 2, 2]));
    expect(b).toEqual({ min: [-4, -2, 0.5], max: [2, 5, 3] });
  });

  it('ignores NaN and gives 0..0 to an axis without numbers', () => {
    expect(positionBounds(new Float32Array([NaN, 1, 7, NaN, -1, 9]))).toEqual({ min: [0, -1, 7], max: [0, 1, 9] });
    expect(positionBounds(new Float32Array(0))).toEqual({ min: [0, 0, 0], max: [0, 0, 0] });
  });
});
