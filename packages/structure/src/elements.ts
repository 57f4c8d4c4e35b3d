/**
 * Periodic table data: symbols H..Og, van der Waals radii and CPK colours, plus the PDB rules for
 * guessing an element from an atom name. Atomic number 0 means "unknown".
 *
 * Radii (Å): Bondi (1964) where Bondi gives a value, Mantina et al. (2009) for the remaining main
 * group elements, Alvarez (2013)-style values for transition metals, lanthanides and actinides,
 * `DEFAULT_VDW_RADIUS` for the rest. Colours: the Jmol CPK palette (0xRRGGBB), `UNKNOWN_COLOR` for
 * unknown and super-heavy elements.
 */
import { isStandardPolymerResidue, isWaterResidue } from './residues.ts';

// prettier-ignore
const SYMBOLS = [
  'X',
  'H', 'He',
  'Li', 'Be', 'B', 'C', 'N', 'O', 'F', 'Ne',
  'Na', 'Mg', 'Al', 'Si', 'P', 'S', 'Cl', 'Ar',
  'K', 'Ca', 'Sc', 'Ti', 'V', 'Cr', 'Mn', 'Fe', 'Co', 'Ni', 'Cu', 'Zn', 'Ga', 'Ge', 'As', 'Se', 'Br', 'Kr',
  'Rb', 'Sr', 'Y', 'Zr', 'Nb', 'Mo', 'Tc', 'Ru', 'Rh', 'Pd', 'Ag', 'Cd', 'In', 'Sn', 'Sb', 'Te', 'I', 'Xe',
  'Cs', 'Ba', 'La', 'Ce', 'Pr', 'Nd', 'Pm', 'Sm', 'Eu', 'Gd', 'Tb', 'Dy', 'Ho', 'Er', 'Tm', 'Yb', 'Lu',
  'Hf', 'Ta', 'W', 'Re', 'Os', 'Ir', 'Pt', 'Au', 'Hg', 'Tl', 'Pb', 'Bi', 'Po', 'At', 'Rn',
  'Fr', 'Ra', 'Ac', 'Th', 'Pa', 'U', 'Np', 'Pu', 'Am', 'Cm', 'Bk', 'Cf', 'Es', 'Fm', 'Md', 'No', 'Lr',
  'Rf', 'Db', 'Sg', 'Bh', 'Hs', 'Mt', 'Ds', 'Rg', 'Cn', 'Nh', 'Fl', 'Mc', 'Lv', 'Ts', 'Og',
] as const;

/** Highest atomic number in the table (Og). */
export const MAX_ATOMIC_NUMBER = SYMBOLS.length - 1;
export const DEFAULT_VDW_RADIUS = 1.8;
export const UNKNOWN_COLOR = 0xff1493;

// Radii by atomic number; 0 = use the default.
// prettier-ignore
const VDW: readonly number[] = [
  0,
  1.20, 1.40,                                                 // H He
  1.82, 1.53, 1.92, 1.70, 1.55, 1.52, 1.47, 1.54,             // Li..Ne
  2.27, 1.73, 1.84, 2.10, 1.80, 1.80, 1.75, 1.88,             // Na..Ar
  2.75, 2.31, 2.58, 2.46, 2.42, 2.45, 2.45, 2.44, 2.40, 1.63, // K..Ni
  1.40, 1.39, 1.87, 2.11, 1.85, 1.90, 1.85, 2.02,             // Cu..Kr
  3.03, 2.49, 2.75, 2.52, 2.56, 2.45, 2.44, 2.46, 2.44, 1.63, // Rb..Pd
  1.72, 1.58, 1.93, 2.17, 2.06, 2.06, 1.98, 2.16,             // Ag..Xe
  3.43, 2.68, 2.98, 2.88, 2.92, 2.95, 2.90, 2.90, 2.87, 2.83, // Cs..Gd
  2.79, 2.87, 2.81, 2.83, 2.79, 2.80, 2.74,                   // Tb..Lu
  2.63, 2.53, 2.57, 2.49, 2.48, 2.41, 1.72, 1.66, 1.55,       // Hf..Hg
  1.96, 2.02, 2.07, 1.97, 2.02, 2.20,                         // Tl..Rn
  3.48, 2.83, 2.80, 2.93, 2.88, 1.86, 2.82, 2.81, 2.83, 3.05, // Fr..Cm
  3.40, 3.05, 2.70,                                           // Bk Cf Es
];

// Jmol colours by atomic number (up to Mt, 109).
// prettier-ignore
const CPK: readonly number[] = [
  UNKNOWN_COLOR,
  0xffffff, 0xd9ffff,
  0xcc80ff, 0xc2ff00, 0xffb5b5, 0x909090, 0x3050f8, 0xff0d0d, 0x90e050, 0xb3e3f5,
  0xab5cf2, 0x8aff00, 0xbfa6a6, 0xf0c8a0, 0xff8000, 0xffff30, 0x1ff01f, 0x80d1e3,
  0x8f40d4, 0x3dff00, 0xe6e6e6, 0xbfc2c7, 0xa6a6ab, 0x8a99c7, 0x9c7ac7, 0xe06633, 0xf090a0, 0x50d050,
  0xc88033, 0x7d80b0, 0xc28f8f, 0x668f8f, 0xbd80e3, 0xffa100, 0xa62929, 0x5cb8d1,
  0x702eb0, 0x00ff00, 0x94ffff, 0x94e0e0, 0x73c2c9, 0x54b5b5, 0x3b9e9e, 0x248f8f, 0x0a7d8c, 0x006985,
  0xc0c0c0, 0xffd98f, 0xa67573, 0x668080, 0x9e63b5, 0xd47a00, 0x940094, 0x429eb0,
  0x57178f, 0x00c900, 0x70d4ff, 0xffffc7, 0xd9ffc7, 0xc7ffc7, 0xa3ffc7, 0x8fffc7, 0x61ffc7, 0x45ffc7,
  0x30ffc7, 0x1fffc7, 0x00ff9c, 0x00e675, 0x00d452, 0x00bf38, 0x00ab24,
  0x4dc2ff, 0x4da6ff, 0x2194d6, 0x267dab, 0x266696, 0x175487, 0xd0d0e0, 0xffd123, 0xb8b8d0,
  0xa6544d, 0x575961, 0x9e4fb5, 0xab5c00, 0x754f45, 0x428296,
  0x420066, 0x007d00, 0x70abfa, 0x00baff, 0x00a1ff, 0x008fff, 0x0080ff, 0x006bff, 0x545cf2, 0x785ce3,
  0x8a4fe3, 0xa136d4, 0xb31fd4, 0xb31fba, 0xb30da6, 0xbd0d87, 0xc70066,
  0xcc0059, 0xd1004f, 0xd90045, 0xe00038, 0xe6002e, 0xeb0026,
];

const BY_SYMBOL = new Map<string, number>();
for (let z = 1; z < SYMBOLS.length; z++) BY_SYMBOL.set(SYMBOLS[z]!.toUpperCase(), z);
BY_SYMBOL.set('D', 1); // deuterium (neutron structures)

/** Atomic number for a symbol, case-insensitive ("FE", "Fe", "fe", " C "); 0 when unknown. */
export function elementFromSymbol(symbol: string): number {
  let s = symbol;
  if (s.length > 2 || s.charCodeAt(0) === 32 || s.charCodeAt(s.length - 1) === 32) s = s.trim();
  if (s.length === 0 || s.length > 2) return 0;
  return BY_SYMBOL.get(s.toUpperCase()) ?? 0;
}

/** Symbol for an atomic number ("X" for 0 or out of range). */
export function elementSymbol(z: number): string {
  return (z >= 1 && z <= MAX_ATOMIC_NUMBER && SYMBOLS[z]) || 'X';
}

/** Van der Waals radius in Å; `DEFAULT_VDW_RADIUS` for unknown elements. */
export function vdwRadius(z: number): number {
  const r = z >= 1 && z < VDW.length ? VDW[z]! : 0;
  return r > 0 ? r : DEFAULT_VDW_RADIUS;
}

/** CPK (Jmol) colour as 0xRRGGBB; `UNKNOWN_COLOR` for unknown elements. */
export function cpkColor(z: number): number {
  return z >= 1 && z < CPK.length ? CPK[z]! : UNKNOWN_COLOR;
}

/** Radius per atom for a whole element array. */
export function vdwRadii(element: Uint8Array, out?: Float32Array): Float32Array {
  const table = new Float32Array(256);
  for (let z = 0; z < 256; z++) table[z] = vdwRadius(z);
  const r = out ?? new Float32Array(element.length);
  if (r.length < element.length) throw new RangeError(`vdwRadii: out has ${r.length} slots, need ${element.length}`);
  for (let i = 0; i < element.length; i++) r[i] = table[element[i]!]!;
  return r;
}

// Ion and ligand residue naming used by force fields (CHARMM/AMBER/GROMACS) for single-atom ions.
const ION_RESIDUES: ReadonlyMap<string, number> = new Map([
  ['SOD', 11], ['NA+', 11], ['POT', 19], ['K+', 19], ['CLA', 17], ['CL-', 17], ['CAL', 20], ['CA2', 20],
  ['MG2', 12], ['ZN2', 30], ['CES', 55], ['LIT', 3], ['RUB', 37],
]);

// Two-letter elements that are plausible in a hetero residue when the name starts with them.
// Ambiguous pairs that usually mean carbon/nitrogen/oxygen/hydrogen atoms (CA, CD, CE, NE, ND, OS,
// HO, HF, NB, CS, ...) are left out: for those only the residue-equals-name rule picks the metal.
const HETERO_TWO_LETTER = new Set([
  'FE', 'ZN', 'MG', 'MN', 'CL', 'BR', 'CU', 'CO', 'NI', 'SE', 'LI', 'AL', 'SI', 'AS', 'BE', 'AU',
  'AG', 'PT', 'PD', 'RU', 'RH', 'IR', 'MO', 'GD', 'YB', 'SR', 'BA', 'RB', 'CR', 'TI', 'GA', 'SB',
  'TE', 'XE', 'KR', 'AR', 'SN', 'PB', 'TL', 'BI', 'SM', 'EU', 'TB', 'LA', 'LU', 'ZR', 'RE', 'OS',
]);

function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}
function isLetter(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122);
}

/**
 * Guess the element of an atom from its name, PDB conventions first. `atomName` may be the raw
 * 4-character PDB field (columns 13-16, spaces kept: the element is right-justified in columns
 * 13-14, so " CA " is a carbon alpha and "CA  " calcium) or a trimmed name (mmCIF, GRO).
 * Returns 0 when nothing sensible can be guessed.
 */
export function guessElementFromAtomName(atomName: string, residueName: string): number {
  const res = residueName.trim().toUpperCase();
  const raw = atomName.toUpperCase();
  const name = raw.trim();
  if (name.length === 0) return 0;

  // Single-atom ions named after themselves: residue "CA" atom "CA" is calcium, "ZN"/"ZN" zinc.
  if (name === res) {
    const z = ION_RESIDUES.get(res) ?? elementFromSymbol(name.replace(/[0-9+-]+$/, ''));
    if (z > 0) return z;
  }
  const ion = ION_RESIDUES.get(res);
  if (ion !== undefined && !isStandardPolymerResidue(res)) return ion;

  // Selenium of selenomethionine / selenocysteine, the one two-letter element in polymer residues.
  if (name === 'SE' && (res === 'MSE' || res === 'SEC')) return 34;
  const polymer = isStandardPolymerResidue(res) || isWaterResidue(res);

  // Raw, column-aligned PDB field.
  if (raw.length === 4 && raw !== name) {
    const c0 = raw.charCodeAt(0);
    const c1 = raw.charCodeAt(1);
    if (c0 === 32 || isDigit(c0)) {
      // " CA ", " N  ", "1HB " / "2HG1": element in column 14 (leading digit = hydrogen numbering).
      return isLetter(c1) ? elementFromSymbol(raw[1]!) : 0;
    }
    if (isLetter(c0) && isLetter(c1) && !polymer) {
      // Left-justified two-letter element in columns 13-14: "FE  ", "CL1 ", "ZN  ".
      const z2 = elementFromSymbol(raw.slice(0, 2));
      if (z2 > 0 && c0 !== 72 /* H: "HG21" hydrogens */) return z2;
    }
  }

  // Trimmed names: drop leading digits ("1HB" -> "HB").
  let i = 0;
  while (i < name.length && isDigit(name.charCodeAt(i))) i++;
  const letters = name.slice(i);
  if (letters.length === 0 || !isLetter(letters.charCodeAt(0))) return 0;
  if (!polymer && letters.length >= 2 && isLetter(letters.charCodeAt(1))) {
    const two = letters.slice(0, 2);
    if (HETERO_TWO_LETTER.has(two)) return elementFromSymbol(two);
  }
  const z1 = elementFromSymbol(letters[0]!);
  if (z1 > 0) return z1;
  // Names like "MW" (virtual site) or an odd letter: try two letters before giving up.
  return letters.length >= 2 ? elementFromSymbol(letters.slice(0, 2)) : 0;
}
