import { describe, expect, it } from 'vitest';
import { assemblyAtomCount, expandAssembly, parseMmCIF } from '../src/index.ts';
import { ASSEMBLY, ATOMS, FILE, HEADER } from './fixtures.ts';
import { expectParseError } from './helpers.ts';

describe('parseMmCIF', () => {
  it('reads atom_site with columns in any order, first model only', () => {
    const s = parseMmCIF(FILE, 'test.cif');
    expect(s.format).toBe('mmcif');
    expect(s.atomCount).toBe(6);
    expect(s.modelCount).toBe(2);
    expect(Array.from(s.x)).toEqual([1, 2, 2.1, 3, 4, 5].map(Math.fround));
    expect(Array.from(s.element)).toEqual([7, 6, 6, 6, 30, 8]);
    expect(s.atomNames[s.atomNameIndex[3]!]).toBe("C5'");
    expect(Array.from(s.altLoc)).toEqual([0, 65, 66, 0, 0, 0]);
    expect(Array.from(s.insertionCode)).toEqual([0, 0, 0, 65, 0, 0]);
    expect(Array.from(s.isHetero)).toEqual([0, 0, 0, 0, 1, 1]);
    expect(Array.from(s.serial)).toEqual([1, 2, 3, 4, 5, 6]);
    expect(Array.from(s.residueSeq)).toEqual([1, 1, 1, 5, 101, 201]);
    expect(s.occupancy[1]).toBeCloseTo(0.5);
    expect(s.bFactor[5]).toBeCloseTo(15);
    // label_asym_id for chainIndex, auth_asym_id for authChainIndex
    expect(s.chainIds).toEqual(['A', 'B', 'C', 'D']);
    expect(s.authChainIds).toEqual(['A', 'B']);
    expect(Array.from(s.chainIndex)).toEqual([0, 0, 0, 1, 2, 3]);
    expect(Array.from(s.authChainIndex)).toEqual([0, 0, 0, 1, 0, 0]);
    expect(s.chainCount).toBe(2);
    expect(s.residueCount).toBe(4);
    expect(s.residueNames[s.residueNameIndex[0]!]).toBe('MET');
    expect(s.cell).toEqual({ a: 40.96, b: 18.65, c: 22.52, alpha: 90, beta: 90.77, gamma: 90, spaceGroup: 'P 1 21 1' });
  });

  it('builds assemblies from label_asym_id lists and operator expressions', () => {
    const s = parseMmCIF(FILE, 'test.cif');
    expect(s.assemblies.map((a) => [a.id, a.details])).toEqual([
      ['1', 'author_defined_assembly'],
      ['2', 'software_defined_assembly'],
    ]);
    const [g1, g2] = s.assemblies[0]!.generators;
    expect(g1!.chains).toEqual(['A', 'C']);
    expect(g1!.operatorIds).toEqual(['1', '2', '3']);
    expect(g2!.chains).toEqual(['B']);
    expect(g2!.operatorIds).toEqual(['P']);
    // A (3 atoms) + C (1 atom) three times, B (1 atom) once
    expect(assemblyAtomCount(s, '1')).toBe(13);

    // (1,2)(4,5): every combination, left factor applied last: M = M_left * M_right
    const prod = s.assemblies[1]!.generators[0]!;
    expect(prod.operatorIds).toEqual(['1x4', '1x5', '2x4', '2x5']);
    // 2x4: first translate by (100,0,0), then rotate 90° about z: (x,y) -> (-y, x)
    expect(Array.from(prod.operators[2]!)).toEqual([0, -1, 0, 0, 1, 0, 0, 100, 0, 0, 1, 0]);
    const e = expandAssembly(s, '2', 1000);
    expect(e.atomCount).toBe(12);
    // atom 0 (1,2,3) under "2x4": translate -> (101,2,3), rotate -> (-2,101,3)
    const k = 2 * 3; // third operator, first atom
    expect([e.x[k], e.y[k], e.z[k]]).toEqual([-2, 101, 3]);
    expect(e.source[k]).toBe(0);
  });

  it('accepts a single atom written as tag/value pairs and missing optional columns', () => {
    const text = `data_one
_atom_site.id 1
_atom_site.Cartn_x 1.5
_atom_site.Cartn_y -2
_atom_site.Cartn_z 3e1
_atom_site.label_atom_id CA
_atom_site.label_comp_id ALA
_atom_site.label_asym_id A
`;
    const s = parseMmCIF(text, 'one.cif');
    expect(s.atomCount).toBe(1);
    expect([s.x[0], s.y[0], s.z[0]]).toEqual([1.5, -2, 30]);
    expect(s.element[0]).toBe(6); // guessed, no type_symbol
    expect(s.warnings.length).toBeGreaterThan(0);
    expect(s.occupancy[0]).toBe(1);
    expect(s.bFactor[0]).toBe(0);
    expect(s.assemblies).toEqual([]);
    expect(s.cell).toBeNull();
  });

  it('rejects a loop whose value count is not a multiple of its columns', () => {
    // drop the last value of atom 8 (line 31 of FILE's ATOMS part)
    const broken = HEADER + ATOMS.replace('10.0 2\n#', '10.0\n#');
    const line = (HEADER + ATOMS).split('\n').findIndex((l) => l.startsWith('ATOM   8')) + 1;
    expectParseError(() => parseMmCIF(broken, 'loop.cif'), 'loop.cif', line, /loop _atom_site .* not a multiple of its 17 columns/);
  });

  it('rejects a file cut in the middle of the atom loop', () => {
    const text = HEADER + ATOMS;
    const cut = text.slice(0, text.indexOf('ATOM   4') + 20);
    const line = cut.split('\n').length;
    expectParseError(() => parseMmCIF(cut, 'cut.cif'), 'cut.cif', line, /not a multiple/);
  });

  it('rejects a file cut inside a quoted value or a text field', () => {
    const text = HEADER + ATOMS;
    const cutQuote = text.slice(0, text.indexOf(`"C5'"`) + 3);
    expectParseError(() => parseMmCIF(cutQuote, 'q.cif'), 'q.cif', cutQuote.split('\n').length, /unterminated double-quoted/);
    const cutText = HEADER.slice(0, HEADER.indexOf('and a second'));
    expectParseError(() => parseMmCIF(cutText, 't.cif'), 't.cif', 5, /unterminated text field/);
  });

  it('names file and line for non-numeric coordinates', () => {
    const bad = FILE.replace('HETATM 5  4.000 2.000', 'HETATM 5  4.000 2.0a0');
    const line = FILE.split('\n').findIndex((l) => l.startsWith('HETATM 5')) + 1;
    expectParseError(() => parseMmCIF(bad, 'nan.cif'), 'nan.cif', line, /Cartn_y, got "2\.0a0"/);
    const unknown = FILE.replace('HETATM 5  4.000', 'HETATM 5  ?');
    expectParseError(() => parseMmCIF(unknown, 'nan.cif'), 'nan.cif', line, /Cartn_x/);
  });

  it('rejects unknown operators, bad expressions and missing coordinate columns', () => {
    expectParseError(
      () => parseMmCIF(FILE.replace("1 '(1-3)'", "1 '(1-9)'"), 'op.cif'),
      'op.cif',
      FILE.split('\n').findIndex((l) => l.startsWith("1 '(1-3)'")) + 1,
      /operator "6" of expression "\(1-9\)" is not in _pdbx_struct_oper_list/,
    );
    expect(() => parseMmCIF(FILE.replace("1 '(1-3)'", "1 '(1-3'"), 'op.cif')).toThrow(/unbalanced/);
    expect(() => parseMmCIF(FILE.replace('_atom_site.Cartn_z', '_atom_site.Cartn_q'), 'z.cif')).toThrow(/lacks the column _atom_site.Cartn_z/);
  });

  it('rejects files without atoms', () => {
    expectParseError(() => parseMmCIF('', 'e.cif'), 'e.cif', 0, /no _atom_site/);
    expect(() => parseMmCIF(HEADER, 'h.cif')).toThrow(/no _atom_site/);
    const header = ATOMS.slice(0, ATOMS.indexOf('ATOM   1'));
    expect(() => parseMmCIF(HEADER + header, 'h.cif')).toThrow(/has no atoms/);
  });
});
