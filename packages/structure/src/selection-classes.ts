/**
 * Molecule classes used by the selection keywords `protein`, `nucleic`, `water`, `ion`, `solvent`
 * and `ligand`, computed per residue (a run of atoms with the same author chain, residue number,
 * insertion code and residue name).
 *
 * Rules (also in the README):
 * * water: a residue name of the water table (HOH, WAT, SOL, TIP3, ...);
 * * polymer-linked: a residue (HETATM, or a name outside the tables) bonded into a chain — its N within 1.75 Å of the previous
 *   residue's C or its C within 1.75 Å of the next residue's N (a modified amino acid such as CSO),
 *   or its P within 1.9 Å of the previous residue's O3' (a modified nucleotide);
 * * protein: ATOM records with an amino-acid name of the residue table, or polymer-linked residues
 *   with N, CA and C (a HETATM amino acid that is not bonded into a chain, e.g. a free glutamate, is
 *   a ligand);
 * * nucleic: ATOM records with a nucleotide name, or polymer-linked residues with P;
 * * het-like: a HETATM residue, or any residue whose name is in no residue table (files without
 *   HETATM records, such as GRO, still get ligands), that is not polymer-linked;
 * * ion: het-like and either a name of the ION table (NA, CL, ZN, SO4, PO4, ...)
 *   or a residue of a single non-hydrogen atom that is not C, N, O or S;
 * * solvent: het-like, a name of the SOLVENT table (crystallization additives and cryo-protectants:
 *   GOL, EDO, PEG, DMS, ACT, BME, MPD, TRS, ...);
 * * ligand: het-like, not water, not ion, not solvent. When a structure has no
 *   such atom at all, its solvent-table residues are the ligands instead (a fragment screen such
 *   as 4E43 has nothing but additives, and "the ligand" then means them).
 */
import { elementFromSymbol } from './elements.ts';
import type { Structure } from './model.ts';
import { ResidueKind, knownResidueKind } from './residues.ts';

// prettier-ignore
const ION_NAMES = new Set([
  'LI', 'NA', 'K', 'RB', 'CS', 'MG', 'CA', 'SR', 'BA', 'AL', 'MN', 'FE', 'FE2', 'CO', 'NI', 'CU', 'CU1', 'ZN',
  'CD', 'HG', 'PB', 'PT', 'AU', 'AG', 'YB', 'GD', 'SM', 'TB', 'EU', 'LA', 'CR', 'F', 'CL', 'BR', 'IOD', 'NH4',
  'SO4', 'PO4', 'NO3', 'CO3', 'SCN', 'AZI', 'CYN', 'OH', 'PI', 'SUL', 'BCT', 'IUM', 'O', 'UNX',
]);

// prettier-ignore
const SOLVENT_NAMES = new Set([
  'GOL', 'EDO', 'PEG', 'PGE', 'PG4', '1PE', 'P6G', '2PE', '12P', '15P', 'PE4', 'PE8', 'P33', 'MPD', 'DMS',
  'ACT', 'ACY', 'FMT', 'EOH', 'MOH', 'IPA', 'BME', 'DTT', 'TRS', 'MES', 'EPE', 'CIT', 'FLC', 'TAR', 'MLI',
  'BU3', 'DIO', 'IMD', 'ACN', 'BEN', 'PGO', 'PGR', 'SIN', 'CXS', 'MRD', 'NHE', 'HEZ', 'ETF', 'DMF', 'TFA',
]);

const AMINO_KINDS: ReadonlySet<number> = new Set([ResidueKind.Hydrophobic, ResidueKind.Polar, ResidueKind.Acidic, ResidueKind.Basic]);
const CARBON = elementFromSymbol('C');
const NITROGEN = elementFromSymbol('N');
const OXYGEN = elementFromSymbol('O');
const SULFUR = elementFromSymbol('S');
const HYDROGEN = elementFromSymbol('H');
const DEUTERIUM_NAME = 'D';

/** Class bits per atom. */
export const MoleculeClass = { protein: 1, nucleic: 2, water: 4, ion: 8, solvent: 16, ligand: 32 } as const;

/** Residue boundaries: atoms [starts[r], starts[r + 1]) form residue r. */
export function residueStarts(s: Structure): Uint32Array {
  const out: number[] = [];
  for (let i = 0; i < s.atomCount; i++) {
    if (
      i === 0 ||
      s.authChainIndex[i] !== s.authChainIndex[i - 1] ||
      s.residueSeq[i] !== s.residueSeq[i - 1] ||
      s.insertionCode[i] !== s.insertionCode[i - 1] ||
      s.residueNameIndex[i] !== s.residueNameIndex[i - 1]
    ) {
      out.push(i);
    }
  }
  out.push(s.atomCount);
  return Uint32Array.from(out);
}

function atomNamed(s: Structure, from: number, to: number, name: string): number {
  for (let i = from; i < to; i++) if (s.atomNames[s.atomNameIndex[i]!] === name) return i;
  return -1;
}

function near(s: Structure, a: number, b: number, limit: number): boolean {
  if (a < 0 || b < 0) return false;
  const dx = s.x[a]! - s.x[b]!;
  const dy = s.y[a]! - s.y[b]!;
  const dz = s.z[a]! - s.z[b]!;
  return dx * dx + dy * dy + dz * dz <= limit * limit;
}

function isHydrogenAtom(s: Structure, i: number): boolean {
  return s.element[i] === HYDROGEN || s.atomNames[s.atomNameIndex[i]!] === DEUTERIUM_NAME;
}

function sameChain(s: Structure, starts: Uint32Array, r: number, q: number): boolean {
  return q >= 0 && q < starts.length - 1 && s.authChainIndex[starts[q]!] === s.authChainIndex[starts[r]!];
}

/** N, CA and C present, and N bonded to the previous residue's C or C to the next residue's N. */
function peptideLinked(s: Structure, starts: Uint32Array, r: number): boolean {
  const from = starts[r]!;
  const to = starts[r + 1]!;
  const n = atomNamed(s, from, to, 'N');
  const c = atomNamed(s, from, to, 'C');
  if (n < 0 || c < 0 || atomNamed(s, from, to, 'CA') < 0) return false;
  if (sameChain(s, starts, r, r - 1) && near(s, n, atomNamed(s, starts[r - 1]!, from, 'C'), 1.75)) return true;
  return sameChain(s, starts, r, r + 1) && near(s, c, atomNamed(s, to, starts[r + 2]!, 'N'), 1.75);
}

/** P bonded to the previous residue's O3'. */
function phosphodiesterLinked(s: Structure, starts: Uint32Array, r: number): boolean {
  const from = starts[r]!;
  const p = atomNamed(s, from, starts[r + 1]!, 'P');
  return p >= 0 && sameChain(s, starts, r, r - 1) && near(s, p, atomNamed(s, starts[r - 1]!, from, "O3'"), 1.9);
}

/** One non-hydrogen atom that is not C, N, O or S (a metal or halide ion). */
function isSingleIon(s: Structure, from: number, to: number): boolean {
  let heavy = 0;
  let z = 0;
  for (let i = from; i < to; i++) {
    if (!isHydrogenAtom(s, i)) {
      heavy++;
      z = s.element[i]!;
    }
  }
  return heavy === 1 && z !== CARBON && z !== NITROGEN && z !== OXYGEN && z !== SULFUR;
}

/** Per-atom `MoleculeClass` bits (see the rules above). */
export function moleculeClasses(s: Structure): Uint8Array {
  const out = new Uint8Array(s.atomCount);
  const starts = residueStarts(s);
  const residues = starts.length - 1;
  let ligandAtoms = 0;
  const deferred: number[] = []; // solvent residues, ligands when there is no other ligand
  for (let r = 0; r < residues; r++) {
    const from = starts[r]!;
    const to = starts[r + 1]!;
    const name = s.residueNames[s.residueNameIndex[from]!]!.trim().toUpperCase();
    const kind = knownResidueKind(name);
    const hetero = s.isHetero[from] === 1;
    let cls = 0;
    if (kind === ResidueKind.Water) cls = MoleculeClass.water;
    else if (!hetero && kind !== undefined && AMINO_KINDS.has(kind)) cls = MoleculeClass.protein;
    else if (!hetero && kind === ResidueKind.Nucleic) cls = MoleculeClass.nucleic;
    else if (peptideLinked(s, starts, r)) cls = MoleculeClass.protein;
    else if (phosphodiesterLinked(s, starts, r)) cls = MoleculeClass.nucleic;
    else if (hetero || kind === undefined) {
      if (ION_NAMES.has(name) || isSingleIon(s, from, to)) cls = MoleculeClass.ion;
      else if (SOLVENT_NAMES.has(name)) {
        cls = MoleculeClass.solvent;
        deferred.push(r);
      } else {
        cls = MoleculeClass.ligand;
        ligandAtoms += to - from;
      }
    }
    if (cls !== 0) out.fill(cls, from, to);
  }
  if (ligandAtoms === 0) {
    for (const r of deferred) {
      for (let i = starts[r]!; i < starts[r + 1]!; i++) out[i] = out[i]! | MoleculeClass.ligand;
    }
  }
  return out;
}
