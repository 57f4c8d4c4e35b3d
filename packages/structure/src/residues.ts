/**
 * Residue name tables: standard amino acids (with common protonation-state and modified names
 * used by force fields), nucleotides, water. Used for element guessing and residue classes.
 */

/** Residue classes, stored as u8 (see color.ts). */
export const ResidueKind = {
  Other: 0,
  Hydrophobic: 1,
  Polar: 2,
  Acidic: 3,
  Basic: 4,
  Nucleic: 5,
  Water: 6,
  Ligand: 7,
} as const;
export type ResidueKindValue = (typeof ResidueKind)[keyof typeof ResidueKind];

const AMINO: ReadonlyArray<[ResidueKindValue, string[]]> = [
  [ResidueKind.Hydrophobic, ['ALA', 'VAL', 'LEU', 'ILE', 'MET', 'PHE', 'TRP', 'PRO', 'GLY', 'MSE', 'NLE']],
  [ResidueKind.Polar, ['SER', 'THR', 'ASN', 'GLN', 'TYR', 'CYS', 'CYX', 'CYM', 'SEC', 'SEP', 'TPO', 'PTR']],
  [ResidueKind.Acidic, ['ASP', 'GLU', 'ASH', 'GLH']],
  [ResidueKind.Basic, ['LYS', 'ARG', 'HIS', 'HID', 'HIE', 'HIP', 'HSD', 'HSE', 'HSP', 'LYN', 'PYL']],
];

const NUCLEIC = [
  'A', 'C', 'G', 'U', 'T', 'I', 'N', 'DA', 'DC', 'DG', 'DT', 'DU', 'DI', 'DN',
  'ADE', 'CYT', 'GUA', 'THY', 'URA', 'RA', 'RC', 'RG', 'RU', 'RA5', 'RA3', 'RC5', 'RC3', 'RG5', 'RG3',
  'RU5', 'RU3', 'DA5', 'DA3', 'DC5', 'DC3', 'DG5', 'DG3', 'DT5', 'DT3', 'PSU', '5MC', '1MA', '2MG', 'M2G', 'OMG', 'OMC', 'H2U',
];

const WATER = ['HOH', 'WAT', 'H2O', 'DOD', 'SOL', 'TIP', 'TIP3', 'TIP4', 'TIP5', 'T3P', 'T4P', 'SPC', 'SPCE', 'HHO', 'OH2'];

/** Terminal caps and other polymer residues without a side-chain class. */
const OTHER_POLYMER = ['ACE', 'NME', 'NMA', 'NH2', 'UNK'];

const KIND = new Map<string, ResidueKindValue>();
for (const [kind, names] of AMINO) for (const n of names) KIND.set(n, kind);
for (const n of NUCLEIC) KIND.set(n, ResidueKind.Nucleic);
for (const n of WATER) KIND.set(n, ResidueKind.Water);
for (const n of OTHER_POLYMER) KIND.set(n, ResidueKind.Other);

function key(name: string): string {
  return name.trim().toUpperCase();
}

/** Known residue class, or undefined for names not in the tables (ligands, ions, modified residues). */
export function knownResidueKind(name: string): ResidueKindValue | undefined {
  return KIND.get(key(name));
}

/** Amino acid or nucleotide (or a polymer cap), i.e. a residue whose atoms follow PDB naming. */
export function isStandardPolymerResidue(name: string): boolean {
  const k = KIND.get(key(name));
  return k !== undefined && k !== ResidueKind.Water;
}

export function isWaterResidue(name: string): boolean {
  return KIND.get(key(name)) === ResidueKind.Water;
}
