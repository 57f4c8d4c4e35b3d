import { gzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { StructureParseError, formatFromContent, parseStructure } from '../src/index.ts';
import { expectParseError, pdbAtom } from './helpers.ts';

const enc = (s: string): Uint8Array => new TextEncoder().encode(s);

const PDB = [
  'HEADER    TEST',
  pdbAtom({ serial: 1, name: ' N  ', x: 1, y: 2, z: 3, element: 'N' }),
  pdbAtom({ serial: 2, name: ' CA ', x: 2, y: 2, z: 3, element: 'C' }),
  'END',
].join('\n');

const CIF = `data_X
loop_
_atom_site.group_PDB
_atom_site.id
_atom_site.type_symbol
_atom_site.label_atom_id
_atom_site.label_comp_id
_atom_site.label_asym_id
_atom_site.auth_seq_id
_atom_site.Cartn_x
_atom_site.Cartn_y
_atom_site.Cartn_z
ATOM 1 N N ALA A 1 1.0 2.0 3.0
ATOM 2 C CA ALA A 1 2.0 2.0 3.0
`;

const GRO = 'title\n    1\n    1ALA      N    1   0.100   0.200   0.300\n   1.0 1.0 1.0\n';

describe('parseStructure', () => {
  it('picks the parser from the extension', () => {
    expect(parseStructure(enc(PDB), 'a.pdb').format).toBe('pdb');
    expect(parseStructure(enc(PDB), 'a.ent').format).toBe('pdb');
    expect(parseStructure(enc(CIF), 'a.cif').format).toBe('mmcif');
    expect(parseStructure(enc(CIF), 'A.MMCIF').format).toBe('mmcif');
    expect(parseStructure(enc(GRO), 'a.gro').format).toBe('gro');
    expect(parseStructure(PDB, 'text-input.pdb').atomCount).toBe(2);
  });

  it('sniffs the content when the extension says nothing', () => {
    expect(parseStructure(enc(PDB), 'upload').format).toBe('pdb');
    expect(parseStructure(enc(`# comment\n${CIF}`), 'upload.txt').format).toBe('mmcif');
    expect(parseStructure(enc(GRO), 'upload').format).toBe('gro');
    expect(formatFromContent('hello world\n')).toBeNull();
    expect(() => parseStructure(enc('hello world\n'), 'notes.txt')).toThrow(/unsupported format/);
    expect(parseStructure(enc(PDB), 'x.dat', { format: 'pdb' }).atomCount).toBe(2);
  });

  it('gunzips (fflate) and strips .gz to choose the format', () => {
    const gz = gzipSync(enc(CIF));
    expect(gz[0]).toBe(0x1f);
    const s = parseStructure(gz, 'model.cif.gz');
    expect(s.format).toBe('mmcif');
    expect(s.atomCount).toBe(2);
    expect(Array.from(s.x)).toEqual([1, 2]);
    expect(s.name).toBe('model.cif.gz');
    // gzip without a telling name: sniffed after decompression
    expect(parseStructure(gzipSync(enc(PDB)), 'blob').format).toBe('pdb');
    // same result as the plain text
    const plain = parseStructure(enc(CIF), 'model.cif');
    expect(Array.from(s.element)).toEqual(Array.from(plain.element));
  });

  it('reports corrupt gzip data', () => {
    const gz = gzipSync(enc(PDB.repeat(20)));
    const cut = gz.slice(0, Math.floor(gz.length / 2));
    expectParseError(() => parseStructure(cut, 'cut.pdb.gz'), 'cut.pdb.gz', 0, /gzip/);
  });

  it('rejects MMTF, binary data and unknown formats clearly', () => {
    const msgpack = Uint8Array.of(0xde, 0x00, 0x20, 0xa9, 0x6d, 0x6d, 0x74, 0x66, 0x00, 0x01);
    expect(() => parseStructure(msgpack, '1abc.mmtf')).toThrow(/unsupported format mmtf/);
    expect(() => parseStructure(msgpack, 'blob')).toThrow(/unsupported format \(binary data, looks like MessagePack\/MMTF\)/);
    expect(() => parseStructure(enc('x'), 'a.bcif')).toThrow(/unsupported format bcif/);
    expect(() => parseStructure(enc('x'), 'a.xtc')).toThrow(StructureParseError);
  });

  it('rejects empty files', () => {
    expectParseError(() => parseStructure(new Uint8Array(0), 'e.pdb'), 'e.pdb', 0, /empty/);
    expectParseError(() => parseStructure(enc('  \n\n'), 'e.cif'), 'e.cif', 0, /empty/);
    expectParseError(() => parseStructure(gzipSync(new Uint8Array(0)), 'e.pdb.gz'), 'e.pdb.gz', 0, /empty/);
  });
});
