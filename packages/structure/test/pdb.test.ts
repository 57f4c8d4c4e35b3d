import { describe, expect, it } from 'vitest';
import { decodeHybrid36, parsePDB } from '../src/index.ts';
import { expectParseError, pdbAtom } from './helpers.ts';

describe('hybrid-36', () => {
  it('decodes decimal, upper- and lower-case blocks', () => {
    const d = (s: string): number => decodeHybrid36(s, 0, s.length);
    expect(d('    1')).toBe(1);
    expect(d('99999')).toBe(99999);
    expect(d('A0000')).toBe(100000);
    expect(d('A0001')).toBe(100001);
    expect(d('A000Z')).toBe(100035);
    expect(d('A0010')).toBe(100036);
    expect(d('ZZZZZ')).toBe(100000 + 26 * 36 ** 4 - 1);
    expect(d('a0000')).toBe(100000 + 26 * 36 ** 4);
    // width 4 (residue numbers)
    expect(d('9999')).toBe(9999);
    expect(d('A000')).toBe(10000);
    expect(d('  -3')).toBe(-3);
  });
  it('returns -1 for overflow markers and garbage', () => {
    const d = (s: string): number => decodeHybrid36(s, 0, s.length);
    expect(d('*****')).toBe(-1);
    expect(d('     ')).toBe(-1);
    expect(d('1A2B3')).toBe(-1);
    expect(d('Aa000')).toBe(-1);
    expect(d(' A000')).toBe(-1); // letter forms fill the field
  });
});

describe('parsePDB', () => {
  it('reads fixed columns', () => {
    const text = [
      'HEADER    TEST',
      'CRYST1   58.290   86.259   46.299  90.00  90.00  90.00 P 21 21 2     8          ',
      pdbAtom({ serial: 1, name: ' N  ', res: 'MET', chain: 'A', seq: 1, x: 1.5, y: -2.25, z: 3.125, occ: 0.5, b: 20.5, element: 'N' }),
      pdbAtom({ serial: 2, name: ' CA ', res: 'MET', chain: 'A', seq: 1, x: 2, y: 3, z: 4, element: 'C' }),
      pdbAtom({ het: true, serial: 3, name: 'FE  ', res: 'HEM', chain: 'B', seq: 201, x: 5, y: 6, z: 7, element: 'FE' }),
      'END',
      pdbAtom({ serial: 4, name: ' C  ', x: 0, y: 0, z: 0, element: 'C' }), // after END: ignored
    ].join('\n');
    const s = parsePDB(text, 't.pdb');
    expect(s.atomCount).toBe(3);
    expect(s.format).toBe('pdb');
    expect(Array.from(s.x)).toEqual([1.5, 2, 5]);
    expect(s.y[0]).toBeCloseTo(-2.25);
    expect(s.z[0]).toBeCloseTo(3.125);
    expect(s.occupancy[0]).toBeCloseTo(0.5);
    expect(s.bFactor[0]).toBeCloseTo(20.5);
    expect(Array.from(s.element)).toEqual([7, 6, 26]);
    expect(Array.from(s.isHetero)).toEqual([0, 0, 1]);
    expect(Array.from(s.serial)).toEqual([1, 2, 3]);
    expect(s.atomNames[s.atomNameIndex[1]!]).toBe('CA');
    expect(s.residueNames[s.residueNameIndex[2]!]).toBe('HEM');
    expect(s.chainIds).toEqual(['A', 'B']);
    expect(s.authChainIds).toEqual(['A', 'B']);
    expect(s.residueSeq[2]).toBe(201);
    expect(s.residueCount).toBe(2);
    expect(s.chainCount).toBe(2);
    expect(s.cell).toEqual({ a: 58.29, b: 86.259, c: 46.299, alpha: 90, beta: 90, gamma: 90, spaceGroup: 'P 21 21 2' });
    expect(s.warnings).toEqual([]);
  });

  it('tolerates hybrid-36 serials, ***** and serial overflow into column 6', () => {
    const lines = [
      pdbAtom({ serial: '99999', name: ' C  ', x: 0, y: 0, z: 0, element: 'C' }),
      pdbAtom({ serial: 'A0000', name: ' C  ', x: 1, y: 0, z: 0, element: 'C' }),
      pdbAtom({ serial: 'A0001', name: ' C  ', x: 2, y: 0, z: 0, element: 'C' }),
      pdbAtom({ serial: '*****', name: ' C  ', x: 3, y: 0, z: 0, element: 'C' }),
      pdbAtom({ serial: 'x?!#1', name: ' C  ', x: 4, y: 0, z: 0, element: 'C' }),
    ];
    // A writer that prints a 6-digit serial as "ATOM 123456" (columns 6-11), keeping the columns after it.
    const overflow = pdbAtom({ serial: '23456', name: ' O  ', x: 5, y: 0, z: 0, element: 'O' });
    lines.push(`ATOM 1${overflow.slice(6)}`);
    const s = parsePDB(lines.join('\n'), 'h36.pdb');
    expect(Array.from(s.serial)).toEqual([99999, 100000, 100001, -1, -1, 123456]);
    expect(Array.from(s.x)).toEqual([0, 1, 2, 3, 4, 5]);
    expect(s.element[5]).toBe(8);
  });

  it('keeps alternate locations and insertion codes', () => {
    const text = [
      pdbAtom({ serial: 1, name: ' CA ', alt: 'A', res: 'SER', seq: 10, x: 1, y: 1, z: 1, occ: 0.6, element: 'C' }),
      pdbAtom({ serial: 2, name: ' CA ', alt: 'B', res: 'SER', seq: 10, x: 1.2, y: 1, z: 1, occ: 0.4, element: 'C' }),
      pdbAtom({ serial: 3, name: ' CA ', res: 'GLY', seq: 10, ins: 'A', x: 4, y: 1, z: 1, element: 'C' }),
      pdbAtom({ serial: 4, name: ' CA ', res: 'GLY', seq: 10, ins: 'B', x: 7, y: 1, z: 1, element: 'C' }),
      pdbAtom({ serial: 5, name: ' CA ', res: 'ALA', seq: 11, x: 10, y: 1, z: 1, element: 'C' }),
    ].join('\n');
    const s = parsePDB(text, 'alt.pdb');
    expect(s.atomCount).toBe(5);
    expect(Array.from(s.altLoc)).toEqual([65, 66, 0, 0, 0]);
    expect(Array.from(s.insertionCode)).toEqual([0, 0, 65, 66, 0]);
    expect(Array.from(s.occupancy).map((v) => +v.toFixed(2))).toEqual([0.6, 0.4, 1, 1, 1]);
    // residues: 10, 10A, 10B, 11 (the two altlocs are one residue)
    expect(s.residueCount).toBe(4);
  });

  it('guesses a missing element column from the atom name, with a warning', () => {
    const text = [
      pdbAtom({ serial: 1, name: ' CA ', res: 'ALA', x: 0, y: 0, z: 0 }),
      pdbAtom({ het: true, serial: 2, name: 'CA  ', res: 'CA', chain: 'B', x: 1, y: 0, z: 0 }),
      pdbAtom({ serial: 3, name: '1HB ', res: 'ALA', x: 2, y: 0, z: 0 }),
      pdbAtom({ het: true, serial: 4, name: 'ZN  ', res: 'ZN', chain: 'B', seq: 2, x: 3, y: 0, z: 0 }),
      pdbAtom({ serial: 5, name: ' OG ', res: 'SER', x: 4, y: 0, z: 0, element: 'Q' }),
    ].join('\n');
    const s = parsePDB(text, 'el.pdb');
    expect(Array.from(s.element)).toEqual([6, 20, 1, 30, 8]);
    expect(s.warnings.some((w) => w.startsWith('line 1:') && w.includes('guessed C'))).toBe(true);
    expect(s.warnings.some((w) => w.startsWith('line 2:') && w.includes('guessed Ca'))).toBe(true);
    expect(s.warnings.some((w) => w.startsWith('line 5:') && w.includes('unknown'))).toBe(true);
  });

  it('accepts short lines without occupancy, B-factor and element', () => {
    const full = pdbAtom({ serial: 1, name: ' N  ', res: 'GLY', x: 1, y: 2, z: 3, element: 'N' });
    const short = full.slice(0, 54);
    const s = parsePDB(`${short}\n${full.slice(0, 60)}\r\n`, 'short.pdb');
    expect(s.atomCount).toBe(2);
    expect(s.occupancy[0]).toBe(1);
    expect(s.bFactor[0]).toBe(0);
    expect(s.occupancy[1]).toBe(1);
    expect(s.element[0]).toBe(7);
    expect(Array.from(s.z)).toEqual([3, 3]);
  });

  it('stores only the first model and counts models', () => {
    const model = (k: number): string[] => [
      `MODEL     ${String(k).padStart(4)}`,
      pdbAtom({ serial: 1, name: ' N  ', x: k, y: 0, z: 0, element: 'N' }),
      pdbAtom({ serial: 2, name: ' CA ', x: k, y: 1, z: 0, element: 'C' }),
      'ENDMDL',
    ];
    const s = parsePDB([...model(1), ...model(2), ...model(3), 'END'].join('\n'), 'nmr.pdb');
    expect(s.modelCount).toBe(3);
    expect(s.atomCount).toBe(2);
    expect(Array.from(s.x)).toEqual([1, 1]);
  });

  it('reads REMARK 350 with "AND CHAINS:" continuation and several biomolecules', () => {
    const r = (t: string): string => `REMARK 350 ${t}`.padEnd(80);
    const text = [
      r('BIOMOLECULE: 1'),
      r('APPLY THE FOLLOWING TO CHAINS: A, B,'),
      r('                   AND CHAINS: C'),
      r('  BIOMT1   1  1.000000  0.000000  0.000000        0.00000'),
      r('  BIOMT2   1  0.000000  1.000000  0.000000        0.00000'),
      r('  BIOMT3   1  0.000000  0.000000  1.000000        0.00000'),
      r('  BIOMT1   2  0.000000 -1.000000  0.000000       10.00000'),
      r('  BIOMT2   2  1.000000  0.000000  0.000000       20.00000'),
      r('  BIOMT3   2  0.000000  0.000000  1.000000       30.00000'),
      r('APPLY THE FOLLOWING TO CHAINS: D'),
      r('  BIOMT1   3  1.000000  0.000000  0.000000        5.00000'),
      r('  BIOMT2   3  0.000000  1.000000  0.000000        0.00000'),
      r('  BIOMT3   3  0.000000  0.000000  1.000000        0.00000'),
      r(''),
      r('BIOMOLECULE: 2'),
      r('APPLY THE FOLLOWING TO CHAINS: A'),
      r('  BIOMT1   1  1.000000  0.000000  0.000000        0.00000'),
      r('  BIOMT2   1  0.000000  1.000000  0.000000        0.00000'),
      r('  BIOMT3   1  0.000000  0.000000  1.000000        0.00000'),
      ...['A', 'B', 'C', 'D', 'E'].map((c, i) => pdbAtom({ serial: i + 1, name: ' CA ', chain: c, x: i, y: 0, z: 0, element: 'C' })),
    ].join('\n');
    const s = parsePDB(text, 'asm.pdb');
    expect(s.assemblies.map((a) => a.id)).toEqual(['1', '2']);
    const a1 = s.assemblies[0]!;
    expect(a1.generators.map((g) => g.chains)).toEqual([['A', 'B', 'C'], ['D']]);
    expect(a1.generators[0]!.operatorIds).toEqual(['1', '2']);
    expect(Array.from(a1.generators[0]!.operators[1]!)).toEqual([0, -1, 0, 10, 1, 0, 0, 20, 0, 0, 1, 30]);
    expect(a1.generators[1]!.operators[0]![3]).toBe(5);
    expect(s.assemblies[1]!.generators[0]!.chains).toEqual(['A']);
  });

  it('rejects an incomplete BIOMT operator with its line', () => {
    const r = (t: string): string => `REMARK 350 ${t}`;
    const text = [
      r('BIOMOLECULE: 1'),
      r('APPLY THE FOLLOWING TO CHAINS: A'),
      r('  BIOMT1   1  1.000000  0.000000  0.000000        0.00000'),
      r('  BIOMT3   1  0.000000  0.000000  1.000000        0.00000'),
      pdbAtom({ name: ' CA ', x: 0, y: 0, z: 0, element: 'C' }),
    ].join('\n');
    expectParseError(() => parsePDB(text, 'bad350.pdb'), 'bad350.pdb', 4, /expected BIOMT2 1/);
    const bad = text.replace('0.000000  0.000000        0.00000', 'abc  0.000000        0.00000');
    expectParseError(() => parsePDB(bad, 'bad350.pdb'), 'bad350.pdb', 3, /four numbers/);
  });

  it('names file and line for non-numeric coordinates', () => {
    const text = [
      'HEADER    TEST',
      pdbAtom({ serial: 1, name: ' N  ', x: 1, y: 2, z: 3, element: 'N' }),
      pdbAtom({ serial: 2, name: ' CA ', x: 1, y: '   1.2x4', z: 3, element: 'C' }),
    ].join('\n');
    expectParseError(() => parsePDB(text, 'coords.pdb'), 'coords.pdb', 3, /number for y in columns 39-46.*1\.2x4/);
    const nan = text.replace('   1.2x4', '     nan');
    expectParseError(() => parsePDB(nan, 'coords.pdb'), 'coords.pdb', 3, /number for y/);
  });

  it('rejects a file cut in the middle of an ATOM line', () => {
    const full = [1, 2, 3].map((k) => pdbAtom({ serial: k, name: ' CA ', x: k, y: 10.123, z: 20.456, element: 'C' })).join('\n');
    const cut = full.slice(0, full.length - 80 + 50); // third line ends inside z
    expectParseError(() => parsePDB(cut, 'cut.pdb'), 'cut.pdb', 3, /expected at least 54/);
    const cutInsideZ = full.slice(0, full.length - 80 + 52); // z would read "  20.4"
    expectParseError(() => parsePDB(cutInsideZ, 'cut.pdb'), 'cut.pdb', 3, /truncated/);
  });

  it('rejects empty input and files without atoms', () => {
    expectParseError(() => parsePDB('', 'empty.pdb'), 'empty.pdb', 0, /empty/);
    expect(() => parsePDB('HEADER    X\nREMARK   1 nothing\nEND\n', 'none.pdb')).toThrow(/no ATOM\/HETATM/);
  });
});
