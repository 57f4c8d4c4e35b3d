import { describe, expect, it } from 'vitest';
import {
  DEFAULT_VDW_RADIUS,
  MAX_ATOMIC_NUMBER,
  UNKNOWN_COLOR,
  cpkColor,
  elementFromSymbol,
  elementSymbol,
  guessElementFromAtomName,
  vdwRadii,
  vdwRadius,
} from '../src/index.ts';

describe('elements', () => {
  it('covers H..Og and round-trips symbols case-insensitively', () => {
    expect(MAX_ATOMIC_NUMBER).toBe(118);
    expect(elementSymbol(1)).toBe('H');
    expect(elementSymbol(26)).toBe('Fe');
    expect(elementSymbol(118)).toBe('Og');
    expect(elementSymbol(0)).toBe('X');
    expect(elementSymbol(119)).toBe('X');
    for (let z = 1; z <= 118; z++) {
      const s = elementSymbol(z);
      expect(elementFromSymbol(s)).toBe(z);
      expect(elementFromSymbol(s.toUpperCase())).toBe(z);
      expect(elementFromSymbol(s.toLowerCase())).toBe(z);
    }
    expect(elementFromSymbol('FE')).toBe(26);
    expect(elementFromSymbol(' C')).toBe(6);
    expect(elementFromSymbol('D')).toBe(1);
    expect(elementFromSymbol('')).toBe(0);
    expect(elementFromSymbol('Q')).toBe(0);
    expect(elementFromSymbol('XYZ')).toBe(0);
  });

  it('has Bondi radii for the common elements and a default otherwise', () => {
    expect(vdwRadius(1)).toBe(1.2);
    expect(vdwRadius(6)).toBe(1.7);
    expect(vdwRadius(7)).toBe(1.55);
    expect(vdwRadius(8)).toBe(1.52);
    expect(vdwRadius(15)).toBe(1.8);
    expect(vdwRadius(16)).toBe(1.8);
    expect(vdwRadius(0)).toBe(DEFAULT_VDW_RADIUS);
    expect(vdwRadius(200)).toBe(DEFAULT_VDW_RADIUS);
    expect(DEFAULT_VDW_RADIUS).toBeGreaterThanOrEqual(1.7);
    expect(DEFAULT_VDW_RADIUS).toBeLessThanOrEqual(2.0);
    for (let z = 1; z <= 118; z++) {
      expect(vdwRadius(z)).toBeGreaterThan(1);
      expect(vdwRadius(z)).toBeLessThan(3.6);
    }
    const r = vdwRadii(Uint8Array.of(1, 6, 0));
    expect(Array.from(r)).toEqual([1.2, 1.7, 1.8].map(Math.fround));
  });

  it('has Jmol CPK colours', () => {
    expect(cpkColor(1)).toBe(0xffffff);
    expect(cpkColor(6)).toBe(0x909090);
    expect(cpkColor(7)).toBe(0x3050f8);
    expect(cpkColor(8)).toBe(0xff0d0d);
    expect(cpkColor(16)).toBe(0xffff30);
    expect(cpkColor(26)).toBe(0xe06633);
    expect(cpkColor(0)).toBe(UNKNOWN_COLOR);
    expect(cpkColor(118)).toBe(UNKNOWN_COLOR);
    for (let z = 1; z <= 109; z++) expect(cpkColor(z)).not.toBe(UNKNOWN_COLOR);
  });

  it('guesses elements from PDB atom names', () => {
    const g = guessElementFromAtomName;
    expect(g(' CA ', 'ALA')).toBe(6); // carbon alpha
    expect(g('CA  ', 'CA')).toBe(20); // calcium ion
    expect(g('CA', 'CA')).toBe(20);
    expect(g('CA', 'ALA')).toBe(6);
    expect(g(' N  ', 'GLY')).toBe(7);
    expect(g('1HB ', 'ALA')).toBe(1);
    expect(g('1HB', 'ALA')).toBe(1);
    expect(g('HG21', 'THR')).toBe(1);
    expect(g('HG  ', 'HG')).toBe(80);
    expect(g(' HG ', 'SER')).toBe(1);
    expect(g('FE  ', 'HEM')).toBe(26);
    expect(g('FE', 'HEM')).toBe(26);
    expect(g(' NA ', 'HEM')).toBe(7);
    expect(g('ZN  ', 'ZN')).toBe(30);
    expect(g('CL', 'CL')).toBe(17);
    expect(g('CL1', 'LIG')).toBe(17);
    expect(g('NA', 'NA')).toBe(11);
    expect(g('SOD', 'SOD')).toBe(11);
    expect(g('OW', 'SOL')).toBe(8);
    expect(g('HW2', 'SOL')).toBe(1);
    expect(g("C5'", 'DA')).toBe(6);
    expect(g('SE  ', 'MSE')).toBe(34);
    expect(g('SE', 'MSE')).toBe(34);
    expect(g(' SD ', 'MET')).toBe(16);
    expect(g('MW', 'SOL')).toBe(0);
    expect(g('    ', 'ALA')).toBe(0);
  });
});
