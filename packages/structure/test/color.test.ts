import { describe, expect, it } from 'vitest';
import { CHAIN_PALETTE, RESIDUE_KIND_COLORS, colorAtoms, parsePDB, residueKind, residueKinds } from '../src/index.ts';
import { pdbAtom } from './helpers.ts';

const rgb = (c: Uint8Array, i: number): number => (c[i * 4]! << 16) | (c[i * 4 + 1]! << 8) | c[i * 4 + 2]!;

describe('residueKind', () => {
  it('classifies residues', () => {
    expect(residueKind('LEU')).toBe(1);
    expect(residueKind('GLY')).toBe(1);
    expect(residueKind('SER')).toBe(2);
    expect(residueKind('ASP')).toBe(3);
    expect(residueKind('GLU')).toBe(3);
    expect(residueKind('LYS')).toBe(4);
    expect(residueKind('ARG')).toBe(4);
    expect(residueKind('DA')).toBe(5);
    expect(residueKind('U')).toBe(5);
    expect(residueKind('HOH')).toBe(6);
    expect(residueKind('SOL')).toBe(6);
    expect(residueKind('HEM')).toBe(7);
    expect(residueKind('ZN')).toBe(7);
    expect(residueKind('XYZ', false)).toBe(0);
    expect(residueKind('ACE')).toBe(0);
    expect(residueKind('ala')).toBe(1);
  });

  it('per atom from a structure', () => {
    const s = parsePDB(
      [
        pdbAtom({ name: ' CA ', res: 'LYS', x: 0, y: 0, z: 0, element: 'C' }),
        pdbAtom({ het: true, name: ' O  ', res: 'HOH', x: 0, y: 0, z: 0, element: 'O' }),
        pdbAtom({ het: true, name: ' C1 ', res: 'LIG', x: 0, y: 0, z: 0, element: 'C' }),
        pdbAtom({ name: ' CA ', res: 'XYZ', x: 0, y: 0, z: 0, element: 'C' }),
      ].join('\n'),
      'k.pdb',
    );
    expect(Array.from(residueKinds(s))).toEqual([4, 6, 7, 0]);
  });
});

describe('colorAtoms', () => {
  const attrs = {
    element: Uint8Array.of(6, 8, 1, 0),
    chainIndex: Uint32Array.of(0, 1, 2, CHAIN_PALETTE.length),
    residueKind: Uint8Array.of(1, 3, 6, 7),
    bFactor: Float32Array.of(10, 20, 30, 20),
  };

  it('element: CPK colours, opaque', () => {
    const c = colorAtoms('element', attrs);
    expect(c).toHaveLength(16);
    expect([rgb(c, 0), rgb(c, 1), rgb(c, 2), rgb(c, 3)]).toEqual([0x909090, 0xff0d0d, 0xffffff, 0xff1493]);
    expect([c[3], c[7], c[11], c[15]]).toEqual([255, 255, 255, 255]);
  });

  it('chain: distinct palette entries, cycling', () => {
    const c = colorAtoms('chain', attrs);
    expect(new Set([rgb(c, 0), rgb(c, 1), rgb(c, 2)]).size).toBe(3);
    expect(rgb(c, 3)).toBe(rgb(c, 0));
    expect(new Set(CHAIN_PALETTE).size).toBe(CHAIN_PALETTE.length);
  });

  it('residue: one colour per class', () => {
    const c = colorAtoms('residue', attrs);
    expect([rgb(c, 0), rgb(c, 1), rgb(c, 2), rgb(c, 3)]).toEqual([1, 3, 6, 7].map((k) => RESIDUE_KIND_COLORS[k]));
  });

  it('bfactor: blue at the minimum, white in the middle, red at the maximum', () => {
    const c = colorAtoms('bfactor', attrs);
    expect(rgb(c, 0)).toBe(0x0000ff);
    expect(rgb(c, 1)).toBe(0xffffff);
    expect(rgb(c, 2)).toBe(0xff0000);
    const flat = colorAtoms('bfactor', { ...attrs, bFactor: Float32Array.of(5, 5, 5, 5) });
    expect(rgb(flat, 0)).toBe(0xffffff);
  });

  it('fills a given buffer and checks its size', () => {
    const out = new Uint8Array(16);
    expect(colorAtoms('element', attrs, out)).toBe(out);
    expect(() => colorAtoms('element', attrs, new Uint8Array(8))).toThrow(/need 16/);
  });
});
