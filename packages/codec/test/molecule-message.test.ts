import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CodecError, boundingBox, decodeMolecule, encodeMolecule, quantizePositions, type MoleculeMessage } from '../src/index.ts';
import { hasSharedData, readPdbCoordinates, readText, sharedData } from './helpers.ts';

function sample(n: number, withGrid: boolean): MoleculeMessage {
  const positions = new Uint16Array(3 * n).map((_, i) => (i * 7919) & 0xffff);
  const m: MoleculeMessage = {
    name: 'crambin Å ☃ 𝄞',
    atomCount: n,
    bboxMin: [-1.5, 2.25, -30.125],
    bboxMax: [40.5, 60.75, 12.0625],
    positions,
    radii: new Float32Array(n).map((_, i) => 1 + (i % 5) * 0.1),
    element: new Uint8Array(n).map((_, i) => [1, 6, 7, 8, 16][i % 5]!),
    chainIndex: new Uint16Array(n).map((_, i) => i % 3),
    residueKind: new Uint8Array(n).map((_, i) => i % 8),
    bFactor: new Float32Array(n).map((_, i) => i * 0.5),
    chainIds: ['A', 'B', 'AAA'],
    groups: [
      { start: 0, count: n, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) },
      { start: Math.min(1, n), count: Math.max(0, n - 2), operators: new Float32Array(24).map((_, i) => i) },
    ],
  };
  if (withGrid) {
    m.grid = {
      dims: [2, 1, 3],
      origin: [-1.5, 2.25, -30.125],
      cellSize: [21, 58.5, 14.0625],
      cells: new Uint32Array([0, 2, 2, 1, 3, 0, 3, 0, 3, 1, 4, 0]),
      atomIndices: new Uint32Array([0, 1, 2, 0]),
    };
  }
  return m;
}

function expectSame(a: MoleculeMessage, b: MoleculeMessage): void {
  expect(b.name).toBe(a.name);
  expect(b.atomCount).toBe(a.atomCount);
  expect(b.bboxMin).toEqual(a.bboxMin);
  expect(b.bboxMax).toEqual(a.bboxMax);
  expect(b.positions).toEqual(a.positions);
  expect(b.radii).toEqual(a.radii);
  expect(b.element).toEqual(a.element);
  expect(b.chainIndex).toEqual(a.chainIndex);
  expect(b.residueKind).toEqual(a.residueKind);
  expect(b.bFactor).toEqual(a.bFactor);
  expect(b.chainIds).toEqual(a.chainIds);
  expect(b.groups.length).toBe(a.groups.length);
  b.groups.forEach((g, i) => {
    expect(g.start).toBe(a.groups[i]!.start);
    expect(g.count).toBe(a.groups[i]!.count);
    expect(g.operators).toEqual(a.groups[i]!.operators);
  });
  if (a.grid) {
    expect(b.grid).toBeDefined();
    expect(b.grid!.dims).toEqual(a.grid.dims);
    expect(b.grid!.origin).toEqual(a.grid.origin);
    expect(b.grid!.cellSize).toEqual(a.grid.cellSize);
    expect(b.grid!.cells).toEqual(a.grid.cells);
    expect(b.grid!.atomIndices).toEqual(a.grid.atomIndices);
  } else expect(b.grid).toBeUndefined();
}

function codeOf(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    if (e instanceof CodecError) return e.code;
    throw e;
  }
  return 'no error';
}

describe('molecule message', () => {
  it('round-trips with and without grid, odd atom counts (padding)', () => {
    for (const n of [0, 1, 2, 3, 5, 101]) {
      for (const g of [false, true]) {
        const m = sample(n, g);
        const bytes = encodeMolecule(m);
        expect(bytes.length % 4).toBe(0);
        expectSame(m, decodeMolecule(bytes));
        expectSame(m, decodeMolecule(bytes.buffer as ArrayBuffer));
      }
    }
  });

  it('header: magic, kind, format, version, flags, byteLength', () => {
    const bytes = encodeMolecule(sample(3, true));
    expect(Array.from(bytes.subarray(0, 8))).toEqual([0x56, 0x5a, 0x53, 0x4d, 1, 1, 1, 0]);
    const v = new DataView(bytes.buffer);
    expect(v.getUint16(8, true)).toBe(1);
    expect(v.getUint32(12, true)).toBe(bytes.length);
    expect(v.getUint32(16, true)).toBe(3);
    expect(v.getUint32(20, true)).toBe(3);
    expect(v.getUint32(24, true)).toBe(2);
    expect(v.getFloat64(32, true)).toBe(-1.5);
  });

  it('returns views into the input buffer when aligned, copies once when not', () => {
    const bytes = encodeMolecule(sample(7, true));
    const d = decodeMolecule(bytes);
    for (const a of [d.positions, d.radii, d.element, d.chainIndex, d.residueKind, d.bFactor, d.groups[0]!.operators, d.grid!.cells, d.grid!.atomIndices]) {
      expect(a.buffer).toBe(bytes.buffer);
    }
    const shifted = new Uint8Array(bytes.length + 1);
    shifted.set(bytes, 1);
    const view = shifted.subarray(1);
    const d2 = decodeMolecule(view);
    expect(d2.positions.buffer).not.toBe(shifted.buffer);
    expectSame(sample(7, true), d2);
    // an aligned non-zero byteOffset is still zero copy
    const padded = new Uint8Array(bytes.length + 8);
    padded.set(bytes, 8);
    expect(decodeMolecule(padded.subarray(8)).radii.buffer).toBe(padded.buffer);
  });

  it('property: random messages round-trip', () => {
    const arb = fc.record({
      n: fc.integer({ min: 0, max: 60 }),
      name: fc.string({ unit: 'grapheme', maxLength: 20 }),
      chains: fc.array(fc.string({ maxLength: 5 }), { maxLength: 6 }),
      seed: fc.integer(),
      grid: fc.boolean(),
      ops: fc.array(fc.integer({ min: 0, max: 3 }), { maxLength: 4 }),
    });
    fc.assert(
      fc.property(arb, ({ n, name, chains, seed, grid, ops }) => {
        let s = seed >>> 0;
        const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
        const m: MoleculeMessage = {
          name,
          atomCount: n,
          bboxMin: [rnd() * -100, rnd() * -100, rnd() * -100],
          bboxMax: [rnd() * 100, rnd() * 100, rnd() * 100],
          positions: new Uint16Array(3 * n).map(() => rnd() * 65536),
          radii: new Float32Array(n).map(() => rnd() * 3),
          element: new Uint8Array(n).map(() => rnd() * 119),
          chainIndex: new Uint16Array(n).map(() => rnd() * Math.max(1, chains.length)),
          residueKind: new Uint8Array(n).map(() => rnd() * 8),
          bFactor: new Float32Array(n).map(() => rnd() * 100),
          chainIds: chains,
          groups: ops.map((k) => {
            const start = Math.floor(rnd() * (n + 1));
            return { start, count: Math.floor(rnd() * (n - start + 1)), operators: new Float32Array(12 * k).map(() => rnd()) };
          }),
        };
        if (grid) {
          const dims: [number, number, number] = [1 + Math.floor(rnd() * 3), 1 + Math.floor(rnd() * 3), 1 + Math.floor(rnd() * 3)];
          m.grid = {
            dims,
            origin: [rnd(), rnd(), rnd()],
            cellSize: [rnd(), rnd(), rnd()],
            cells: new Uint32Array(2 * dims[0] * dims[1] * dims[2]).map(() => rnd() * n),
            atomIndices: new Uint32Array(n).map((_, i) => i),
          };
        }
        const d = decodeMolecule(encodeMolecule(m));
        expectSame(m, d);
      }),
      { numRuns: 200 },
    );
  });

  it('typed errors: bad magic, wrong kind, newer version, unknown format, truncated, out-of-bounds', () => {
    const bytes = encodeMolecule(sample(5, true));
    const mut = (f: (b: Uint8Array, v: DataView) => void) => {
      const b = bytes.slice();
      f(b, new DataView(b.buffer));
      return b;
    };
    expect(codeOf(() => decodeMolecule(mut((b) => (b[0] = 0))))).toBe('bad-magic');
    expect(codeOf(() => decodeMolecule(mut((b) => (b[4] = 3))))).toBe('wrong-kind');
    expect(codeOf(() => decodeMolecule(mut((b) => (b[6] = 2))))).toBe('newer-version');
    expect(codeOf(() => decodeMolecule(mut((b) => (b[5] = 9))))).toBe('unknown-codec');
    expect(codeOf(() => decodeMolecule(mut((_, v) => v.setUint16(8, 6, true))))).toBe('unknown-codec');
    expect(codeOf(() => decodeMolecule(new Uint8Array(3)))).toBe('truncated');
    expect(codeOf(() => decodeMolecule(bytes.subarray(0, bytes.length - 4)))).toBe('truncated');
    expect(codeOf(() => decodeMolecule(mut((_, v) => v.setUint32(16, 0xfffffff0, true))))).toBe('out-of-bounds');
    expect(codeOf(() => decodeMolecule(mut((_, v) => v.setUint32(28, 0x7fffffff, true))))).toBe('out-of-bounds');
    expect(codeOf(() => decodeMolecule(mut((_, v) => v.setUint32(24, 0xffffffff, true))))).toBe('out-of-bounds');
    const err = (() => {
      try {
        decodeMolecule(mut((b) => (b[6] = 7)));
      } catch (e) {
        return e as CodecError;
      }
      return undefined;
    })();
    expect(err).toBeInstanceOf(CodecError);
    expect(err!.offset).toBe(6);
  });

  it('property: every truncation and every single-byte corruption either decodes or raises CodecError', () => {
    const bytes = encodeMolecule(sample(9, true));
    for (let cut = 0; cut < bytes.length; cut++) expect(codeOf(() => decodeMolecule(bytes.slice(0, cut)))).toBe('truncated');
    fc.assert(
      fc.property(fc.integer({ min: 0, max: bytes.length - 1 }), fc.integer({ min: 0, max: 255 }), (at, val) => {
        const b = bytes.slice();
        b[at] = val;
        try {
          decodeMolecule(b);
        } catch (e) {
          if (!(e instanceof CodecError)) throw e;
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('rejects inconsistent input on encode', () => {
    const m = sample(4, false);
    expect(codeOf(() => encodeMolecule({ ...m, radii: new Float32Array(3) }))).toBe('invalid');
    expect(codeOf(() => encodeMolecule({ ...m, groups: [{ start: 3, count: 2, operators: new Float32Array(12) }] }))).toBe('invalid');
  });

  it.skipIf(!hasSharedData)('real structure: 1u19.pdb round-trips', () => {
    const p = readPdbCoordinates(readText(sharedData + '/structures/1u19.pdb'));
    const n = p.x.length;
    const { min, max } = boundingBox(p.x, p.y, p.z);
    const chainIds = [...new Set(p.chains)];
    const m: MoleculeMessage = {
      name: '1u19',
      atomCount: n,
      bboxMin: min,
      bboxMax: max,
      positions: quantizePositions(p.x, p.y, p.z, min, max),
      radii: new Float32Array(n).fill(1.7),
      element: new Uint8Array(n).fill(6),
      chainIndex: Uint16Array.from(p.chains.map((c) => chainIds.indexOf(c))),
      residueKind: new Uint8Array(n),
      bFactor: p.bFactor,
      chainIds,
      groups: [{ start: 0, count: n, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) }],
    };
    const bytes = encodeMolecule(m);
    expect(bytes.length).toBeLessThan(80 + 24 * n + 200);
    expectSame(m, decodeMolecule(bytes));
  });
});
