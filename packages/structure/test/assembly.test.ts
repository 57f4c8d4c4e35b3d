import { describe, expect, it } from 'vitest';
import {
  AssemblyTooLargeError,
  assemblyAtomCount,
  assemblyInstances,
  assemblyOperatorCount,
  expandAssembly,
  parsePDB,
  resolveAssembly,
} from '../src/index.ts';
import { pdbAtom } from './helpers.ts';

const r = (t: string): string => `REMARK 350 ${t}`;
const atoms = [
  pdbAtom({ serial: 1, name: ' CA ', chain: 'A', x: 1, y: 0, z: 0, element: 'C' }),
  pdbAtom({ serial: 2, name: ' CA ', chain: 'B', x: 0, y: 1, z: 0, element: 'C' }),
  pdbAtom({ serial: 3, name: ' CA ', chain: 'A', seq: 2, x: 0, y: 0, z: 1, element: 'C' }),
  pdbAtom({ serial: 4, name: ' CA ', chain: 'C', x: 5, y: 5, z: 5, element: 'C' }),
];
const WITH_ASSEMBLY = [
  r('BIOMOLECULE: 1'),
  r('APPLY THE FOLLOWING TO CHAINS: A, B'),
  r('  BIOMT1   1  1.000000  0.000000  0.000000        0.00000'),
  r('  BIOMT2   1  0.000000  1.000000  0.000000        0.00000'),
  r('  BIOMT3   1  0.000000  0.000000  1.000000        0.00000'),
  r('  BIOMT1   2 -1.000000  0.000000  0.000000       10.00000'),
  r('  BIOMT2   2  0.000000 -1.000000  0.000000        0.00000'),
  r('  BIOMT3   2  0.000000  0.000000  1.000000        0.00000'),
  ...atoms,
].join('\n');

describe('assemblies', () => {
  const s = parsePDB(WITH_ASSEMBLY, 'asm.pdb');

  it('counts without materializing and instances per generator', () => {
    expect(assemblyAtomCount(s, '1')).toBe(6); // chains A, B: 3 atoms x 2 operators
    expect(assemblyOperatorCount(s, '1')).toBe(2);
    const groups = assemblyInstances(s, '1');
    expect(groups).toHaveLength(1);
    expect(Array.from(groups[0]!.atomIndices)).toEqual([0, 1, 2]);
    expect(groups[0]!.operators).toBeInstanceOf(Float32Array);
    expect(Array.from(groups[0]!.operators)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 10, 0, -1, 0, 0, 0, 0, 1, 0]);
  });

  it('expands with the operators, bounded by maxAtoms', () => {
    const e = expandAssembly(s, '1', 6);
    expect(e.fallback).toBe(false);
    expect(Array.from(e.source)).toEqual([0, 1, 2, 0, 1, 2]);
    expect(Array.from(e.x)).toEqual([1, 0, 0, 9, 10, 10]);
    expect(Array.from(e.y)).toEqual([0, 1, 0, 0, -1, 0]);
    expect(Array.from(e.z)).toEqual([0, 0, 1, 0, 0, 1]);
    expect(() => expandAssembly(s, '1', 5)).toThrow(AssemblyTooLargeError);
    expect(() => expandAssembly(s, '1', 5)).toThrow(/6 atoms, more than the limit of 5/);
  });

  it('"0" and "asym" are the asymmetric unit with the identity', () => {
    for (const id of ['0', 'asym']) {
      expect(assemblyAtomCount(s, id)).toBe(4);
      const g = assemblyInstances(s, id);
      expect(g).toHaveLength(1);
      expect(Array.from(g[0]!.atomIndices)).toEqual([0, 1, 2, 3]);
      expect(Array.from(g[0]!.operators)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);
      const e = expandAssembly(s, id, 10);
      expect(Array.from(e.x)).toEqual(Array.from(s.x));
      expect(e.fallback).toBe(false);
    }
  });

  it('assembly "1" falls back to the asymmetric unit when the file has none, and says so', () => {
    const bare = parsePDB(atoms.join('\n'), 'bare.pdb');
    expect(bare.assemblies).toEqual([]);
    const res = resolveAssembly(bare, '1');
    expect(res.fallback).toBe(true);
    expect(res.warning).toMatch(/no assembly records/);
    expect(assemblyAtomCount(bare, '1')).toBe(4);
    const e = expandAssembly(bare, '1', 10);
    expect(e.fallback).toBe(true);
    expect(e.atomCount).toBe(4);
  });

  it('rejects unknown assembly ids', () => {
    expect(() => assemblyAtomCount(s, '7')).toThrow(/assembly "7" not found in asm.pdb \(available: 0, 1\)/);
    const bare = parsePDB(atoms.join('\n'), 'bare.pdb');
    expect(() => assemblyAtomCount(bare, '2')).toThrow(/not found/);
  });
});
