/**
 * Interop tests on the real files of ../shared/data (counts from ../shared/data/README.md, computed
 * there with gemmi / MDAnalysis). Skipped with a message when the data folder is absent.
 */
import { describe, expect, it } from 'vitest';
import {
  AssemblyTooLargeError,
  StructureParseError,
  assemblyAtomCount,
  assemblyInstances,
  expandAssembly,
  parseStructure,
  resolveAssembly,
  summarize,
  type Structure,
} from '../src/index.ts';
import { dataRoot, hasData, noDataMessage, readData } from './helpers.ts';

if (!hasData) console.warn(noDataMessage);

const cache = new Map<string, Structure>();
function load(rel: string): Structure {
  let s = cache.get(rel);
  if (!s) {
    s = parseStructure(readData(rel), rel.slice(rel.lastIndexOf('/') + 1));
    cache.set(rel, s);
  }
  return s;
}

/** Atom identity independent of file order and chain-id convention. */
function atomKey(s: Structure, i: number): string {
  return [
    s.authChainIds[s.authChainIndex[i]!],
    s.residueSeq[i],
    s.insertionCode[i],
    s.residueNames[s.residueNameIndex[i]!],
    s.atomNames[s.atomNameIndex[i]!],
    s.altLoc[i],
  ].join('|');
}

function det3(m: ArrayLike<number>): number {
  return (
    m[0]! * (m[5]! * m[10]! - m[6]! * m[9]!) -
    m[1]! * (m[4]! * m[10]! - m[6]! * m[8]!) +
    m[2]! * (m[4]! * m[9]! - m[5]! * m[8]!)
  );
}

function expectRotation(m: ArrayLike<number>, tol: number): void {
  expect(Math.abs(det3(m) - 1)).toBeLessThan(tol);
  for (let a = 0; a < 3; a++)
    for (let b = 0; b < 3; b++) {
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += m[a * 4 + k]! * m[b * 4 + k]!;
      expect(Math.abs(dot - (a === b ? 1 : 0))).toBeLessThan(tol);
    }
}

const COUNTS: [string, number][] = [
  ['structures/1CRN.cif', 327],
  ['structures/5a7u.pdb', 455],
  ['structures/4E43.pdb', 1877],
  ['structures/1hvr.pdb', 1890],
  ['structures/3pqr.pdb', 2904],
  ['structures/3PQR.cif', 2904],
  ['structures/1u19.pdb', 5948],
  ['structures/1U19.cif', 5948],
  ['structures/3sn6.pdb', 10274],
  ['structures/4YVS.cif', 26430],
  ['structures/1BD2.cif.gz', 6378],
  ['structures/3J6R.pdb', 17214],
  ['structures/1M4X.pdb', 9693],
  ['trajectories/md.gro', 17411],
  ['trajectories/nmr_neopetrosiamide.pdb', 392],
];

describe.skipIf(!hasData)(`real structures in ${dataRoot}`, () => {
  it.each(COUNTS)('%s has %i atoms (first model, every altloc)', (rel, atoms) => {
    const s = load(rel);
    expect(s.atomCount).toBe(atoms);
    const sum = summarize(s);
    expect(sum.atoms).toBe(atoms);
    // every atom has a known element and finite coordinates inside the bbox
    let unknown = 0;
    for (let i = 0; i < s.atomCount; i++) if (s.element[i] === 0) unknown++;
    expect(unknown).toBe(0);
    for (let k = 0; k < 3; k++) {
      expect(Number.isFinite(sum.bbox.min[k])).toBe(true);
      expect(sum.bbox.max[k]).toBeGreaterThan(sum.bbox.min[k]!);
    }
    expect(sum.residues).toBeGreaterThan(0);
    expect(sum.residues).toBeLessThanOrEqual(atoms);
  });

  it('formats and models', () => {
    expect(load('structures/1BD2.cif.gz').format).toBe('mmcif');
    expect(load('trajectories/md.gro').format).toBe('gro');
    expect(load('structures/3sn6.pdb').format).toBe('pdb');
    const nmr = load('trajectories/nmr_neopetrosiamide.pdb');
    expect(nmr.modelCount).toBe(24);
    expect(summarize(nmr).models).toBe(24);
    expect(load('structures/1CRN.cif').residueCount).toBe(46);
    expect(load('structures/1CRN.cif').cell).toMatchObject({ a: 40.96, b: 18.65, c: 22.52, beta: 90.77, spaceGroup: 'P 1 21 1' });
    expect(load('structures/3J6R.pdb').cell).toBeNull(); // 1 Å P 1 placeholder of an EM entry
  });

  it('md.gro: nm converted to Å, box, elements of water and ions', () => {
    const s = load('trajectories/md.gro');
    // first atom "  348ILE      N    1   3.177   3.229   3.169"
    expect(s.x[0]).toBeCloseTo(31.77, 4);
    expect(s.y[0]).toBeCloseTo(32.29, 4);
    expect(s.z[0]).toBeCloseTo(31.69, 4);
    expect(s.residueSeq[0]).toBe(348);
    expect(s.cell!.a).toBeCloseTo(56.064, 3);
    const last = s.atomCount - 1; // " 6122CL      CL17411"
    expect(s.element[last]).toBe(17);
    expect(s.residueNames[s.residueNameIndex[last]!]).toBe('CL');
    expect(s.serial[last]).toBe(17411);
  });

  it('4E43 assembly 1: one operator, 1877 atoms', () => {
    const s = load('structures/4E43.pdb');
    const a = summarize(s).assemblies.find((x) => x.id === '1')!;
    expect(a.operators).toBe(1);
    expect(a.atoms).toBe(1877);
    expect(assemblyAtomCount(s, '1')).toBe(1877);
    const e = expandAssembly(s, '1', 1877);
    expect(e.atomCount).toBe(1877);
  });

  // The 1U19 files themselves disagree on the record type of the ACE cap (HETATM in the PDB file,
  // ATOM in the mmCIF file: 6 atoms), so the hetero flag is compared for 3PQR only.
  it.each([
    ['structures/3pqr.pdb', 'structures/3PQR.cif', true],
    ['structures/1u19.pdb', 'structures/1U19.cif', false],
  ])('%s and %s agree atom for atom', (pdbFile, cifFile, sameHetero) => {
    const p = load(pdbFile);
    const c = load(cifFile);
    expect(c.atomCount).toBe(p.atomCount);
    expect(c.residueCount).toBe(p.residueCount);
    expect(c.chainCount).toBe(p.chainCount);
    const byKey = new Map<string, number>();
    for (let i = 0; i < c.atomCount; i++) byKey.set(atomKey(c, i), i);
    expect(byKey.size).toBe(c.atomCount);
    let worst = 0;
    for (let i = 0; i < p.atomCount; i++) {
      const j = byKey.get(atomKey(p, i));
      expect(j, `atom ${atomKey(p, i)} of ${pdbFile} missing in ${cifFile}`).toBeDefined();
      worst = Math.max(worst, Math.abs(p.x[i]! - c.x[j!]!), Math.abs(p.y[i]! - c.y[j!]!), Math.abs(p.z[i]! - c.z[j!]!));
      if (sameHetero && p.isHetero[i] !== c.isHetero[j!]) expect.fail(`record type of ${atomKey(p, i)} differs`);
      if (p.element[i] !== c.element[j!] || Math.abs(p.bFactor[i]! - c.bFactor[j!]!) > 0.01)
        expect.fail(`atom ${atomKey(p, i)} differs between ${pdbFile} and ${cifFile}`);
      if (Math.abs(p.occupancy[i]! - c.occupancy[j!]!) > 0.005) expect.fail(`occupancy of ${atomKey(p, i)} differs`);
    }
    expect(worst).toBeLessThan(1e-4);
    const sp = summarize(p);
    const sc = summarize(c);
    expect(sc.bbox).toEqual(sp.bbox);
    const het = (s: Structure): number => s.isHetero.reduce((n, h) => n + h, 0);
    expect(het(p) - het(c)).toBe(sameHetero ? 0 : 6);
  });

  it('3PQR keeps its alternate locations (same in both formats)', () => {
    const p = load('structures/3pqr.pdb');
    const c = load('structures/3PQR.cif');
    const alts = (s: Structure): number => s.altLoc.reduce((n, a) => n + (a !== 0 ? 1 : 0), 0);
    expect(alts(p)).toBeGreaterThan(0);
    expect(alts(c)).toBe(alts(p));
    // mmCIF chainIds are label_asym_id (ligands/waters separate), author chains A, B
    expect(c.authChainIds).toEqual(['A', 'B']);
    expect(c.chainIds.length).toBeGreaterThan(2);
  });

  it('4YVS: mmCIF assembly 1 with 12 operators over every asym unit chain', () => {
    const s = load('structures/4YVS.cif');
    const r = resolveAssembly(s, '1');
    expect(r.generators).toHaveLength(1);
    expect(r.generators[0]!.operatorIds).toEqual(Array.from({ length: 12 }, (_, i) => String(i + 1)));
    expect(assemblyAtomCount(s, '1')).toBe(26430 * 12);
    for (const m of r.generators[0]!.operators) expectRotation(m, 1e-6);
  });

  it('3J6R: 60 BIOMT operators -> 1,032,840 atoms; operator 1 is the identity, all are rotations', () => {
    const s = load('structures/3J6R.pdb');
    const r = resolveAssembly(s, '1');
    expect(r.generators).toHaveLength(1);
    expect(r.generators[0]!.chains).toEqual(['B', 'A', 'E', 'D', 'C', 'F']);
    const ops = r.generators[0]!.operators;
    expect(ops).toHaveLength(60);
    expect(Array.from(ops[0]!)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);
    // REMARK 350 BIOMT1..3 2: 0.309017 -0.809017 0.5 0 / 0.809017 0.5 0.309017 0 / -0.5 0.309017 0.809017 0
    expect(Array.from(ops[1]!)).toEqual([0.309017, -0.809017, 0.5, 0, 0.809017, 0.5, 0.309017, 0, -0.5, 0.309017, 0.809017, 0]);
    for (const m of ops) expectRotation(m, 1e-5);
    expect(assemblyAtomCount(s, '1')).toBe(1_032_840);
    expect(summarize(s).assemblies[0]).toMatchObject({ id: '1', operators: 60, atoms: 1_032_840 });

    const e = expandAssembly(s, '1', 1_100_000);
    expect(e.atomCount).toBe(1_032_840);
    // operator 2 applied to atom 0, computed here independently
    const m = ops[1]!;
    const k = 17214 + 0;
    expect(e.source[k]).toBe(0);
    expect(e.x[k]).toBeCloseTo(m[0]! * s.x[0]! + m[1]! * s.y[0]! + m[2]! * s.z[0]! + m[3]!, 3);
    expect(e.y[k]).toBeCloseTo(m[4]! * s.x[0]! + m[5]! * s.y[0]! + m[6]! * s.z[0]! + m[7]!, 3);
    expect(e.z[k]).toBeCloseTo(m[8]! * s.x[0]! + m[9]! * s.y[0]! + m[10]! * s.z[0]! + m[11]!, 3);
    // An icosahedral capsid is centred on its symmetry axes: the expanded centroid is at the
    // origin while the asymmetric unit's is far from it.
    const centroid = (x: Float32Array, y: Float32Array, z: Float32Array): number[] => {
      let a = 0;
      let b = 0;
      let c = 0;
      for (let i = 0; i < x.length; i++) {
        a += x[i]!;
        b += y[i]!;
        c += z[i]!;
      }
      return [a / x.length, b / x.length, c / x.length];
    };
    const asym = centroid(s.x, s.y, s.z);
    expect(Math.hypot(asym[0]!, asym[1]!, asym[2]!)).toBeGreaterThan(100);
    const full = centroid(e.x, e.y, e.z);
    expect(Math.hypot(full[0]!, full[1]!, full[2]!)).toBeLessThan(0.5);
  });

  it('1M4X: 1680 operators -> 16,284,240 atoms, counted and instanced without materializing', () => {
    const s = load('structures/1M4X.pdb');
    expect(assemblyAtomCount(s, '1')).toBe(16_284_240);
    const groups = assemblyInstances(s, '1');
    expect(groups).toHaveLength(1);
    expect(groups[0]!.atomIndices.length).toBe(9693);
    expect(groups[0]!.operators.length).toBe(1680 * 12);
    const r = resolveAssembly(s, '1');
    expect(r.generators[0]!.chains).toEqual(['A', 'B', 'C']);
    for (const m of r.generators[0]!.operators) expectRotation(m, 1e-4);
    expect(summarize(s).assemblies[0]).toMatchObject({ operators: 1680, atoms: 16_284_240 });
    let err: unknown;
    try {
      expandAssembly(s, '1', 5_000_000);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(AssemblyTooLargeError);
    expect((err as AssemblyTooLargeError).atoms).toBe(16_284_240);
    expect((err as Error).message).toMatch(/16284240 atoms, more than the limit of 5000000/);
  });

  it('files without assembly records fall back to the asymmetric unit for assembly 1', () => {
    const s = load('trajectories/md.gro');
    const a = summarize(s).assemblies;
    expect(a).toEqual([expect.objectContaining({ id: '1', operators: 1, atoms: 17411, fallback: true })]);
    expect(expandAssembly(s, '1', 20000).fallback).toBe(true);
  });

  it('1blu.mmtf: a clear unsupported-format error', () => {
    const bytes = readData('structures/1blu.mmtf');
    expect(() => parseStructure(bytes, '1blu.mmtf')).toThrow(StructureParseError);
    expect(() => parseStructure(bytes, '1blu.mmtf')).toThrow(/unsupported format mmtf/);
    // without the extension the content is recognized as binary
    expect(() => parseStructure(bytes, 'upload')).toThrow(/unsupported format \(binary data/);
  });
});
