import { describe, expect, it } from 'vitest';
import { MoleculeClass, SelectionError, moleculeClasses, parsePDB, parseSelection, parseStructure, selectAtoms, selectionMask } from '../src/index.ts';
import { dataFile, hasData, noDataMessage, pdbAtom, readData } from './helpers.ts';
import { existsSync } from 'node:fs';

// A hand-made file: a 3-residue chain A (Gly, CSO modified residue bonded in, Ala), chain B with
// a Lys, an ATP and an ADP ligand, a glycerol, a sodium ion, two waters, a free (unbonded) HETATM Glu.
const atoms = [
  { name: ' N  ', res: 'GLY', chain: 'A', seq: 1, x: 0, y: 0, z: 0, element: 'N' }, // 0
  { name: ' CA ', res: 'GLY', chain: 'A', seq: 1, x: 1.46, y: 0, z: 0, element: 'C' },
  { name: ' C  ', res: 'GLY', chain: 'A', seq: 1, x: 2.0, y: 1.4, z: 0, element: 'C' },
  { het: true, name: ' N  ', res: 'CSO', chain: 'A', seq: 2, x: 3.3, y: 1.5, z: 0, element: 'N' }, // 3: 1.30 Å from C
  { het: true, name: ' CA ', res: 'CSO', chain: 'A', seq: 2, x: 4.0, y: 2.8, z: 0, element: 'C' },
  { het: true, name: ' C  ', res: 'CSO', chain: 'A', seq: 2, x: 5.5, y: 2.8, z: 0, element: 'C' },
  { het: true, name: ' SG ', res: 'CSO', chain: 'A', seq: 2, x: 4.0, y: 4.0, z: 1, element: 'S' },
  { name: ' N  ', res: 'ALA', chain: 'A', seq: 3, x: 6.2, y: 3.9, z: 0, element: 'N' }, // 7
  { name: ' CA ', res: 'ALA', chain: 'A', seq: 3, x: 7.6, y: 3.9, z: 0, element: 'C' },
  { name: ' CA ', res: 'LYS', chain: 'B', seq: 10, x: 20, y: 0, z: 0, element: 'C' }, // 9
  { het: true, name: ' PG ', res: 'ATP', chain: 'B', seq: 501, x: 30, y: 0, z: 0, element: 'P' }, // 10
  { het: true, name: " O5'", res: 'ATP', chain: 'B', seq: 501, x: 31, y: 0, z: 0, element: 'O' },
  { het: true, name: " C1'", res: 'ADP', chain: 'B', seq: 502, x: 40, y: 0, z: 0, element: 'C' }, // 12
  { het: true, name: ' C1 ', res: 'GOL', chain: 'B', seq: 601, x: 50, y: 0, z: 0, element: 'C' }, // 13
  { het: true, name: 'NA  ', res: 'NA', chain: 'B', seq: 701, x: 60, y: 0, z: 0, element: 'NA' }, // 14
  { het: true, name: ' O  ', res: 'HOH', chain: 'B', seq: 801, x: 70, y: 0, z: 0, element: 'O' }, // 15
  { het: true, name: ' O  ', res: 'HOH', chain: 'B', seq: 802, x: 71, y: 0, z: 0, element: 'O' },
  { het: true, name: ' N  ', res: 'GLU', chain: 'B', seq: 901, x: 80, y: 0, z: 0, element: 'N' }, // 17
  { het: true, name: ' CA ', res: 'GLU', chain: 'B', seq: 901, x: 81.5, y: 0, z: 0, element: 'C' },
  { het: true, name: ' C  ', res: 'GLU', chain: 'B', seq: 901, x: 82, y: 1.4, z: 0, element: 'C' },
];
const s = parsePDB(atoms.map((a, i) => pdbAtom({ serial: 100 + i, ...a })).join('\n') + '\nEND\n', 'hand.pdb');
const sel = (text: string) => Array.from(selectAtoms(s, text));
const range = (a: number, b: number) => Array.from({ length: b - a + 1 }, (_, i) => a + i);

describe('selection keywords on a hand-made structure', () => {
  it('chain, resname, name, element, index, resid, serial', () => {
    expect(sel('chain A')).toEqual(range(0, 8));
    expect(sel('chain A+B')).toEqual(range(0, 19));
    expect(sel('chain a')).toEqual(range(0, 8)); // no exact match: case-insensitive
    expect(sel('chain Z')).toEqual([]);
    expect(sel('resname HOH')).toEqual([15, 16]);
    expect(sel('resname ATP+ADP')).toEqual([10, 11, 12]);
    expect(sel('resname atp,adp')).toEqual([10, 11, 12]);
    expect(sel('name CA')).toEqual([1, 4, 8, 9, 18]);
    expect(sel('element C')).toEqual([1, 2, 4, 5, 8, 9, 12, 13, 18, 19]);
    expect(sel('element p+Na')).toEqual([10, 14]);
    expect(sel('index 10-12')).toEqual([10, 11, 12]);
    expect(sel('index 3')).toEqual([3]);
    expect(sel('index 18-200')).toEqual([18, 19]);
    expect(sel('resid 2-3')).toEqual(range(3, 8));
    expect(sel('resid 501:502')).toEqual([10, 11, 12]);
    expect(sel('serial 100-101')).toEqual([0, 1]);
    expect(sel('all')).toEqual(range(0, 19));
    expect(sel('none')).toEqual([]);
  });

  it('molecule classes: hetero, protein, water, ion, solvent, ligand', () => {
    expect(sel('hetero')).toEqual([...range(3, 6), ...range(10, 19)]);
    expect(sel('protein')).toEqual(range(0, 9)); // CSO is bonded into chain A
    expect(sel('water')).toEqual([15, 16]);
    expect(sel('ion')).toEqual([14]);
    expect(sel('solvent')).toEqual([13]);
    // ATP, ADP and the free glutamate; not CSO, glycerol, Na or water
    expect(sel('ligand')).toEqual([10, 11, 12, 17, 18, 19]);
    expect(sel('nucleic')).toEqual([]);
  });

  it('and, or, not, parentheses and precedence (not > and > or)', () => {
    expect(sel('chain B and not water')).toEqual([...range(9, 14), ...range(17, 19)]);
    expect(sel('water or ion')).toEqual([14, 15, 16]);
    expect(sel('ligand and element P or ion')).toEqual([10, 14]);
    expect(sel('ligand and (element P or ion)')).toEqual([10]);
    expect(sel('ligand and (element P or chain A)')).toEqual([10]);
    expect(sel('not not water')).toEqual([15, 16]);
    expect(sel('NOT (chain A OR hetero)')).toEqual([9]);
    expect(sel('Chain A And Resname cso')).toEqual([3, 4, 5, 6]);
  });

  it('falls back to the solvent-table residues when nothing else is a ligand', () => {
    const onlyAdditives = parsePDB(
      [pdbAtom({ name: ' CA ', res: 'ALA', x: 0, y: 0, z: 0, element: 'C' }), pdbAtom({ het: true, serial: 2, name: ' C1 ', res: 'GOL', seq: 9, x: 9, y: 0, z: 0, element: 'C' })].join('\n'),
      'gol.pdb',
    );
    expect(Array.from(selectAtoms(onlyAdditives, 'ligand'))).toEqual([1]);
    expect(moleculeClasses(onlyAdditives)[1]! & MoleculeClass.solvent).toBeTruthy();
  });

  it('returns a mask too', () => {
    const m = selectionMask(s, 'water');
    expect(m.length).toBe(s.atomCount);
    expect(m[15]).toBe(1);
    expect(m[0]).toBe(0);
    expect(selectionMask(s, parseSelection('index 0'))[0]).toBe(1);
  });
});

describe('SelectionError', () => {
  const cases: [string, number, RegExp][] = [
    ['', 0, /a selection/],
    ['chain', 5, /a chain id after 'chain'/],
    ['chain A and', 11, /selection keyword/],
    ['chain A water', 8, /'and', 'or' or end of input/],
    ['(water', 6, /'\)' to close the '\(' at position 0/],
    ['water)', 5, /no '\)' without a matching '\('/],
    ['()', 1, /a selection inside/],
    ['foo', 0, /a selection keyword \(all, none, hetero, ligand/],
    ['resid 20-5', 6, /start is not above its end/],
    ['index -3', 6, /non-negative/],
    ['index ten', 6, /an atom index or range/],
    ['element Qq', 8, /an element symbol/],
    ['resname ATP+', 12, /a residue name after 'resname'/],
    ['chain and', 6, /a chain id/],
  ];
  for (const [text, pos, expected] of cases) {
    it(`"${text}" fails at ${pos}`, () => {
      let err: unknown;
      try {
        selectAtoms(s, text);
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(SelectionError);
      const e = err as SelectionError;
      expect(e.position).toBe(pos);
      expect(e.selection).toBe(text);
      expect(e.expected).toMatch(expected);
      expect(e.message).toContain(`at position ${pos}`);
      expect(e.message).not.toMatch(/\n/);
    });
  }
});

describe.skipIf(!hasData)('selections on real files', () => {
  if (!hasData) console.warn(noDataMessage);
  const load = (name: string) => parseStructure(readData(`structures/${name}`), name);
  const present = (name: string) => existsSync(dataFile(`structures/${name}`));

  it.skipIf(!present('1hvr.pdb'))('1hvr: the ligand is XK2 (46 atoms); the CSO residues are protein', () => {
    const s1 = load('1hvr.pdb');
    const lig = selectAtoms(s1, 'ligand');
    expect(lig.length).toBe(46);
    for (const i of lig) expect(s1.residueNames[s1.residueNameIndex[i]!]).toBe('XK2');
    expect(selectAtoms(s1, 'resname CSO and protein').length).toBe(18);
    expect(selectAtoms(s1, 'hetero and not ligand').length).toBe(18);
  });

  it.skipIf(!present('4E43.pdb'))('4E43: only additives (ACT, BME, DMS, GOL), so they are the ligands; waters are not', () => {
    const s2 = load('4E43.pdb');
    const lig = selectAtoms(s2, 'ligand');
    expect(lig.length).toBe(84);
    const names = new Set(Array.from(lig, (i) => s2.residueNames[s2.residueNameIndex[i]!]));
    expect([...names].sort()).toEqual(['ACT', 'BME', 'DMS', 'GOL']);
    expect(selectAtoms(s2, 'water').length).toBe(188);
    expect(selectAtoms(s2, 'ligand and water').length).toBe(0);
  });

  it.skipIf(!present('3sn6.pdb'))('3sn6: chain A, and its ligand P0G in chain R', () => {
    const s3 = load('3sn6.pdb');
    const a = selectAtoms(s3, 'chain A');
    expect(a.length).toBeGreaterThan(2000);
    for (const i of a) expect(s3.authChainIds[s3.authChainIndex[i]!]).toBe('A');
    expect(selectAtoms(s3, 'chain A and not protein').length).toBe(0);
    expect(Array.from(selectAtoms(s3, 'ligand'))).toEqual(Array.from(selectAtoms(s3, 'resname P0G')));
    expect(selectAtoms(s3, 'ligand').length).toBe(27);
  });
});
