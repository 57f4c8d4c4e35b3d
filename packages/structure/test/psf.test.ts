import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { elementFromMass, parsePSF } from '../src/psf.ts';
import { dataFile, expectParseError } from './helpers.ts';

/** A CHARMM-style atom line (standard, non-EXT columns, as written by CHARMM). */
function psfAtom(serial: number, seg: string, resid: string, res: string, name: string, type: string, q: number, m: number): string {
  return (
    String(serial).padStart(8) +
    ' ' +
    seg.padEnd(4) +
    ' ' +
    resid.padEnd(4) +
    ' ' +
    res.padEnd(4) +
    ' ' +
    name.padEnd(4) +
    ' ' +
    type.padStart(4) +
    ' ' +
    q.toFixed(6).padStart(14) +
    m.toFixed(4).padStart(14) +
    '0'.padStart(12)
  );
}

function psf(atoms: string[], opts: { header?: string; natom?: number; titles?: string[] } = {}): string {
  const titles = opts.titles ?? ['* test system', '*  DATE: today'];
  return [
    opts.header ?? 'PSF CMAP',
    '',
    `${String(titles.length).padStart(8)} !NTITLE`,
    ...titles,
    '',
    `${String(opts.natom ?? atoms.length).padStart(8)} !NATOM`,
    ...atoms,
    '',
    `${String(0).padStart(8)} !NBOND: bonds`,
    '',
  ].join('\n');
}

const ATOMS = [
  psfAtom(1, 'PROA', '1', 'MET', 'N', '54', -0.3, 14.007),
  psfAtom(2, 'PROA', '1', 'MET', 'HT1', '2', 0.33, 1.008),
  psfAtom(3, 'PROA', '1', 'MET', 'CA', '22', 0.21, 12.011),
  psfAtom(4, 'PROA', '1', 'MET', 'SD', '81', -0.09, 32.06),
  psfAtom(5, 'PROA', '27A', 'GLY', 'O', '70', -0.51, 15.9994),
  psfAtom(6, 'WAT', '1', 'TIP3', 'OH2', '75', -0.834, 15.9994),
  psfAtom(7, 'ION', '1', 'SOD', 'SOD', '90', 1, 22.98977),
  psfAtom(8, 'ION', '2', 'CLA', 'CLA', '91', -1, 35.45),
  psfAtom(9, 'ION', '3', 'CAL', 'CAL', '92', 2, 40.08),
];

describe('parsePSF', () => {
  it('reads the !NATOM section: segid as chain, resid, names, types, charges, masses, elements', () => {
    const s = parsePSF(psf(ATOMS), 't.psf');
    expect(s.format).toBe('psf');
    expect(s.name).toBe('t.psf');
    expect(s.atomCount).toBe(9);
    expect(s.modelCount).toBe(1);
    expect(s.chainIds).toEqual(['PROA', 'WAT', 'ION']);
    expect(s.authChainIds).toEqual(s.chainIds);
    expect(s.chainCount).toBe(3);
    expect(Array.from(s.chainIndex)).toEqual([0, 0, 0, 0, 0, 1, 2, 2, 2]);
    expect(Array.from(s.residueSeq)).toEqual([1, 1, 1, 1, 27, 1, 1, 2, 3]);
    expect(s.insertionCode[4]).toBe('A'.charCodeAt(0));
    expect(s.insertionCode[0]).toBe(0);
    expect(s.residueCount).toBe(6);
    expect(Array.from(s.atomNameIndex, (i) => s.atomNames[i])).toEqual(['N', 'HT1', 'CA', 'SD', 'O', 'OH2', 'SOD', 'CLA', 'CAL']);
    expect(Array.from(s.residueNameIndex, (i) => s.residueNames[i])).toEqual(['MET', 'MET', 'MET', 'MET', 'GLY', 'TIP3', 'SOD', 'CLA', 'CAL']);
    expect(Array.from(s.atomTypeIndex, (i) => s.atomTypes[i])).toEqual(['54', '2', '22', '81', '70', '75', '90', '91', '92']);
    expect(s.charge[0]).toBeCloseTo(-0.3, 6);
    expect(s.charge[8]).toBeCloseTo(2, 6);
    expect(s.mass[6]).toBeCloseTo(22.98977, 4);
    // N H C S O O Na Cl Ca: calcium "CAL" from its mass, not carbon from the name.
    expect(Array.from(s.element)).toEqual([7, 1, 6, 16, 8, 8, 11, 17, 20]);
    expect(Array.from(s.serial)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(Array.from(s.isHetero)).toEqual([0, 0, 0, 0, 0, 1, 1, 1, 1]);
    expect(Array.from(s.x).every((v) => v === 0)).toBe(true);
    expect(Array.from(s.occupancy).every((v) => v === 1)).toBe(true);
    expect(s.title).toEqual(['test system', ' DATE: today']);
    expect(s.flags).toEqual(['CMAP']);
    expect(s.cell).toBeNull();
    expect(s.assemblies).toEqual([]);
    expect(s.warnings).toEqual([]);
  });

  it('maps masses to elements and leaves repartitioned or virtual masses to the name', () => {
    expect(elementFromMass(1.008)).toBe(1);
    expect(elementFromMass(12.011)).toBe(6);
    expect(elementFromMass(12.01)).toBe(6);
    expect(elementFromMass(39.0983)).toBe(19);
    expect(elementFromMass(40.08)).toBe(20);
    expect(elementFromMass(55.847)).toBe(26);
    expect(elementFromMass(65.37)).toBe(30);
    expect(elementFromMass(3.024)).toBe(0); // HMR hydrogen
    expect(elementFromMass(0)).toBe(0);
    expect(elementFromMass(Number.NaN)).toBe(0);
    const s = parsePSF(
      psf([
        psfAtom(1, 'P', '1', 'ALA', 'HA', '6', 0.09, 3.024), // hydrogen mass repartitioning
        psfAtom(2, 'P', '1', 'ALA', 'CB', '24', -0.27, 7.979),
        psfAtom(3, 'P', '1', 'ALA', 'DCB', '200', 0.1, 0.4), // Drude particle
        psfAtom(4, 'W', '1', 'TIP4', 'OM', '201', -1.04, 0),
      ]),
      'hmr.psf',
    );
    expect(Array.from(s.element)).toEqual([1, 6, 0, 0]);
    expect(s.warnings.some((w) => /2 atoms whose mass is not a standard/.test(w))).toBe(true);
    expect(s.warnings.some((w) => /2 particles lighter/.test(w))).toBe(true);
  });

  it('guesses elements from names when every mass is zero', () => {
    const s = parsePSF(psf([psfAtom(1, 'P', '1', 'ALA', 'N', 'NH1', 0, 0), psfAtom(2, 'P', '1', 'ALA', 'CA', 'CT1', 0, 0)]), 'zero.psf');
    expect(Array.from(s.element)).toEqual([7, 6]);
    expect(s.warnings).toContain('every mass is zero: elements guessed from atom names');
  });

  it('reads X-PLOR / EXT files with string types and no CMAP/CHEQ columns', () => {
    const line = (i: number, name: string, type: string, m: number): string =>
      `${String(i).padStart(10)} ${'SEGA'.padEnd(8)} ${'12'.padEnd(8)} ${'LYS'.padEnd(8)} ${name.padEnd(8)} ${type.padEnd(6)} ${(0.1).toFixed(6).padStart(14)}${m.toFixed(4).padStart(14)}${'0'.padStart(8)}`;
    const s = parsePSF(psf([line(1, 'NZ', 'NH3', 14.007), line(2, 'HZ1', 'HC', 1.008)], { header: 'PSF EXT XPLOR' }), 'x.psf');
    expect(s.flags).toEqual(['EXT', 'XPLOR']);
    expect(s.atomTypes).toEqual(['NH3', 'HC']);
    expect(Array.from(s.element)).toEqual([7, 1]);
    expect(s.chainIds).toEqual(['SEGA']);
    expect(s.residueSeq[1]).toBe(12);
  });

  it('falls back to fixed columns for a blank segid', () => {
    const s = parsePSF(psf([psfAtom(1, '', '5', 'ALA', 'CA', '22', 0.07, 12.011), psfAtom(2, '', '5', 'ALA', 'HA', '6', 0.09, 1.008)]), 'blank.psf');
    expect(s.chainIds).toEqual(['']);
    expect(Array.from(s.residueSeq)).toEqual([5, 5]);
    expect(Array.from(s.element)).toEqual([6, 1]);
    expect(s.warnings.some((w) => /2 atom lines read by fixed columns/.test(w))).toBe(true);
  });

  it('rejects bad input with file and line', () => {
    expectParseError(() => parsePSF('', 'e.psf'), 'e.psf', 0, /empty/);
    expectParseError(() => parsePSF('HEADER    PROTEIN\nATOM      1  N   ALA A   1\n', 'p.psf'), 'p.psf', 1, /not a PSF file/);
    expectParseError(() => parsePSF('PSF\n\n       1 !NTITLE\n* t\n', 'n.psf'), 'n.psf', 4, /no !NATOM section/);
    expectParseError(() => parsePSF('PSF\n\n garbage here\n', 'g.psf'), 'g.psf', 3, /expected a "N !NTITLE" or "N !NATOM" line/);
    expectParseError(() => parsePSF('PSF\n\n       0 !NATOM\n', 'z.psf'), 'z.psf', 3, /positive atom count/);
    // Truncated: declares more atoms than the file holds.
    expectParseError(() => parsePSF(psf(ATOMS.slice(0, 2), { natom: 500 }), 't.psf'), 't.psf', 7, /declares 500 atoms/);
    // Declares 3, gives 2 then the next section.
    expectParseError(() => parsePSF(psf(ATOMS.slice(0, 2), { natom: 3 }), 'c.psf'), 'c.psf', 10, /expected atom line 3 of 3/);
    // A malformed atom line: charge is not a number.
    const bad = ATOMS[1]!.replace('0.330000', '0.33x000');
    expectParseError(() => parsePSF(psf([ATOMS[0]!, bad]), 'b.psf'), 'b.psf', 9, /expected "serial segid resid resname name type charge mass"/);
    // End of file inside the atom section.
    const cut = psf(ATOMS.slice(0, 3)).split('\n').slice(0, 9).join('\n');
    expectParseError(() => parsePSF(cut.replace('       3 !NATOM', '       3 !NATOM'), 'eof.psf'), 'eof.psf', 10, /expected atom line 3 of 3, got end of file/);
  });
});

const ADK = dataFile('trajectories/adk.psf');
describe.skipIf(!existsSync(ADK))('real PSF files (../shared/data/trajectories)', () => {
  it('adk.psf: 3341 atoms, 214 residues, one segment 4AKE, CHARMM elements', () => {
    const s = parsePSF(readFileSync(ADK, 'utf8'), 'adk.psf');
    expect(s.atomCount).toBe(3341);
    expect(s.residueCount).toBe(214);
    expect(s.chainIds).toEqual(['4AKE']);
    const counts = new Map<number, number>();
    for (const z of s.element) counts.set(z, (counts.get(z) ?? 0) + 1);
    expect(counts.get(0)).toBeUndefined();
    expect(counts.get(16)).toBe(7); // sulfurs: mass 32.06 in 7 atom lines (MET SD, CYS SG)
    expect(s.warnings).toEqual([]);
    let q = 0;
    for (const c of s.charge) q += c;
    expect(Math.abs(q - Math.round(q))).toBeLessThan(1e-3); // integral net charge
  });

  it('ala3.psf: 42 atoms', () => {
    const s = parsePSF(readFileSync(dataFile('trajectories/ala3.psf'), 'utf8'), 'ala3.psf');
    expect(s.atomCount).toBe(42);
    expect(s.residueNames).toEqual(['ALA']);
  });
});
