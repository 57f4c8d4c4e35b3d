/**
 * CHARMM / NAMD / X-PLOR protein structure files (.psf): the topology half of a PSF + DCD pair.
 * Only the `!NATOM` section is read (bonds, angles, ... are skipped); a PSF has no coordinates, so
 * x/y/z are zero and the trajectory supplies the positions.
 *
 *   PSF [EXT] [CMAP] [CHEQ] [XPLOR] [DRUDE] ...     first line, flags
 *   <blank>
 *   N !NTITLE                                        then N title lines ("* ...")
 *   <blank>
 *   N !NATOM                                         then N atom lines:
 *   serial segid resid resname name type charge mass imove [CHEQ/DRUDE extras]
 *
 * Atom lines are split on blanks; a line that does not split into valid fields (a blank segid,
 * fields run together) is read by the fixed columns of the CHARMM writer instead: standard
 * `(I8,1X,A4,1X,A4,1X,A4,1X,A4,1X,A4,1X,2G14.6,I8)`, EXT `(I10,1X,A8,1X,A8,1X,A8,1X,A8,1X,A6,1X,2G14.6,I8)`.
 *
 * Mapping onto `Structure`: segid → chain (one chain per segment), resid → residueSeq (a trailing
 * letter, as in "27A", → insertion code), resname, atom name; the atom type (numeric in CHARMM
 * files, a name in X-PLOR/NAMD files), charge (e) and mass (u) are kept in the extra arrays of
 * `PSFStructure`. The element comes from the mass when it matches a standard atomic mass within
 * 0.1 u (so hydrogen-mass-repartitioned atoms fall back to the name), otherwise from the atom
 * name; particles lighter than 0.9 u (Drude particles, lone pairs) get element 0 unless every mass
 * in the file is zero.
 */
import { StructureBuilder } from './builder.ts';
import { guessElementFromAtomName } from './elements.ts';
import { StructureParseError, type Structure } from './model.ts';
import { isStandardPolymerResidue } from './residues.ts';
import { Lines, excerpt, parseInteger, parseNumber } from './text.ts';

export interface PSFStructure extends Structure {
  format: 'psf';
  /** Partial charge per atom (e). */
  charge: Float32Array;
  /** Mass per atom (u). */
  mass: Float32Array;
  /** Index into `atomTypes` (the type column as written: "56" in CHARMM files, "NH3" in X-PLOR files). */
  atomTypeIndex: Uint32Array;
  atomTypes: string[];
  /** The !NTITLE lines, without the leading "*". */
  title: string[];
  /** Flags of the first line (EXT, CMAP, CHEQ, XPLOR, DRUDE, ...). */
  flags: string[];
}

// Standard atomic masses (u) by atomic number, 1..56 plus common heavy elements; 0 = not matched.
// prettier-ignore
const MASSES: readonly number[] = [
  0,
  1.008, 4.0026,
  6.94, 9.0122, 10.81, 12.011, 14.007, 15.999, 18.998, 20.180,
  22.990, 24.305, 26.982, 28.085, 30.974, 32.06, 35.45, 39.948,
  39.098, 40.078, 44.956, 47.867, 50.942, 51.996, 54.938, 55.845, 58.933, 58.693,
  63.546, 65.38, 69.723, 72.630, 74.922, 78.971, 79.904, 83.798,
  85.468, 87.62, 88.906, 91.224, 92.906, 95.95, 0, 101.07, 102.91, 106.42,
  107.87, 112.41, 114.82, 118.71, 121.76, 127.60, 126.90, 131.29,
  132.91, 137.33,
];
const HEAVY: ReadonlyArray<[number, number]> = [
  [64, 157.25], [70, 173.05], [74, 183.84], [77, 192.22], [78, 195.08], [79, 196.97], [80, 200.59], [82, 207.2], [92, 238.03],
];
const MASS_TOLERANCE = 0.1;
const VIRTUAL_MASS = 0.9;

/** Atomic number whose standard mass is nearest to `mass` within 0.1 u, or 0. */
export function elementFromMass(mass: number): number {
  if (!(mass > VIRTUAL_MASS)) return 0;
  let best = 0;
  let bestDiff = MASS_TOLERANCE;
  const consider = (z: number, m: number): void => {
    const d = Math.abs(m - mass);
    if (m > 0 && d <= bestDiff) {
      best = z;
      bestDiff = d;
    }
  };
  for (let z = 1; z < MASSES.length; z++) consider(z, MASSES[z]!);
  for (const [z, m] of HEAVY) consider(z, m);
  return best;
}


/** "  3341 !NATOM" → { count: 3341, tag: "NATOM" }; null for any other line. */
function sectionHeader(line: string): { count: number; tag: string } | null {
  const m = /^\s*(-?\d+)(?:\s+-?\d+)*\s+!(\w+)/.exec(line);
  if (m === null) return null;
  return { count: Number(m[1]), tag: m[2]!.toUpperCase() };
}

interface AtomFields {
  serial: number;
  segid: string;
  resid: string;
  resname: string;
  name: string;
  type: string;
  charge: number;
  mass: number;
}

function validFields(f: AtomFields | null): f is AtomFields {
  return (
    f !== null &&
    Number.isInteger(f.serial) &&
    /^-?\d+[A-Za-z]?$/.test(f.resid) &&
    f.resname.length > 0 &&
    f.name.length > 0 &&
    Number.isFinite(f.charge) &&
    Number.isFinite(f.mass)
  );
}

function byTokens(line: string): AtomFields | null {
  const t = line.trim().split(/\s+/);
  if (t.length < 8) return null;
  return {
    serial: parseInteger(t[0]!, 0, t[0]!.length),
    segid: t[1]!,
    resid: t[2]!,
    resname: t[3]!,
    name: t[4]!,
    type: t[5]!,
    charge: parseNumber(t[6]!, 0, t[6]!.length),
    mass: parseNumber(t[7]!, 0, t[7]!.length),
  };
}

// Column starts and ends of the CHARMM writer: serial, segid, resid, resname, name, type, charge, mass.
const STANDARD_COLUMNS = [0, 8, 9, 13, 14, 18, 19, 23, 24, 28, 29, 33, 34, 48, 48, 62] as const;
const EXT_COLUMNS = [0, 10, 11, 19, 20, 28, 29, 37, 38, 46, 47, 53, 54, 68, 68, 82] as const;

function byColumns(line: string, ext: boolean): AtomFields | null {
  const c = ext ? EXT_COLUMNS : STANDARD_COLUMNS;
  if (line.length < c[14]! + 1) return null;
  const f = (k: number): string => line.slice(c[2 * k]!, c[2 * k + 1]!).trim();
  return {
    serial: parseInteger(line, c[0]!, c[1]!),
    segid: f(1),
    resid: f(2),
    resname: f(3),
    name: f(4),
    type: f(5),
    charge: parseNumber(line, c[12]!, c[13]!),
    mass: parseNumber(line, c[14]!, Math.min(line.length, c[15]!)),
  };
}

/** Parses the !NATOM section of a PSF file into a `Structure` (coordinates zero). */
export function parsePSF(text: string, fileName: string): PSFStructure {
  const l = new Lines(text);
  if (!l.next()) throw new StructureParseError(fileName, 0, 'empty file (expected a PSF header line)');
  const first = l.line().trim();
  if (!/^PSF(\s|$)/i.test(first)) {
    throw new StructureParseError(fileName, 1, `not a PSF file: the first line must start with "PSF", got ${excerpt(first)}`);
  }
  const flags = first.split(/\s+/).slice(1).map((s) => s.toUpperCase());
  const ext = flags.includes('EXT');

  // Title, then the atom section header; other sections before !NATOM are not expected.
  const title: string[] = [];
  let natom = -1;
  while (natom < 0) {
    if (!l.next()) throw new StructureParseError(fileName, l.lineNo, 'no !NATOM section (truncated file?)');
    const line = l.line();
    if (line.trim() === '') continue;
    const h = sectionHeader(line);
    if (h === null) {
      throw new StructureParseError(fileName, l.lineNo, `expected a "N !NTITLE" or "N !NATOM" line, got ${excerpt(line.trim())}`);
    }
    if (h.tag === 'NTITLE') {
      if (h.count < 0) throw new StructureParseError(fileName, l.lineNo, `negative title line count ${h.count}`);
      for (let k = 0; k < h.count; k++) {
        if (!l.next()) throw new StructureParseError(fileName, l.lineNo + 1, `expected title line ${k + 1} of ${h.count}, got end of file`);
        title.push(l.line().replace(/^\s*\*\s?/, '').trimEnd());
      }
    } else if (h.tag === 'NATOM') {
      if (h.count <= 0) throw new StructureParseError(fileName, l.lineNo, `expected a positive atom count, got ${h.count}`);
      // Each atom line holds at least 8 fields: serial, segid, resid, resname, name, type, charge, mass.
      const room = Math.floor((text.length - l.pos) / 16) + 1;
      if (h.count > room) {
        throw new StructureParseError(fileName, l.lineNo, `declares ${h.count} atoms, but the rest of the file holds at most ${room} atom lines (truncated?)`);
      }
      natom = h.count;
    } else {
      throw new StructureParseError(fileName, l.lineNo, `section !${h.tag} before !NATOM`);
    }
  }

  const b = new StructureBuilder(fileName, 'psf', { capacityHint: natom });
  const charge = new Float32Array(natom);
  const mass = new Float32Array(natom);
  const atomTypeIndex = new Uint32Array(natom);
  const types = new Map<string, number>();
  const atomTypes: string[] = [];
  const nameGuess = new Uint8Array(natom);
  let outOfOrder = 0;
  let byColumn = 0;
  let prevRes = '';
  let prevHet = 0;
  for (let k = 0; k < natom; k++) {
    if (!l.next()) throw new StructureParseError(fileName, l.lineNo + 1, `expected atom line ${k + 1} of ${natom}, got end of file`);
    const line = l.line();
    let f = byTokens(line);
    if (!validFields(f)) {
      f = byColumns(line, ext);
      if (!validFields(f)) {
        if (sectionHeader(line) !== null || line.trim() === '') {
          throw new StructureParseError(fileName, l.lineNo, `expected atom line ${k + 1} of ${natom}, got ${excerpt(line.trim())} (atom count too large?)`);
        }
        throw new StructureParseError(
          fileName,
          l.lineNo,
          `expected "serial segid resid resname name type charge mass", got ${excerpt(line.trim(), 60)}`,
        );
      }
      byColumn++;
    }
    const i = b.next();
    if (f.serial !== k + 1) outOfOrder++;
    b.serial[i] = f.serial;
    b.chainIndex[i] = b.chains.get(f.segid);
    const m = /^(-?\d+)([A-Za-z]?)$/.exec(f.resid)!;
    b.residueSeq[i] = Number(m[1]);
    b.insertionCode[i] = m[2] ? m[2].charCodeAt(0) : 0;
    const resIndex = b.residueNames.get(f.resname);
    b.residueNameIndex[i] = resIndex;
    b.atomNameIndex[i] = b.atomNames.get(f.name);
    b.occupancy[i] = 1;
    if (f.resname !== prevRes) {
      prevRes = f.resname;
      prevHet = isStandardPolymerResidue(f.resname) ? 0 : 1;
    }
    b.isHetero[i] = prevHet;
    let t = types.get(f.type);
    if (t === undefined) {
      t = atomTypes.length;
      atomTypes.push(f.type);
      types.set(f.type, t);
    }
    atomTypeIndex[i] = t;
    charge[i] = f.charge;
    mass[i] = f.mass;
    nameGuess[i] = guessElementFromAtomName(f.name, f.resname);
  }

  // Elements: from the mass when it is a standard atomic mass, else from the name.
  let anyMass = false;
  for (let i = 0; i < natom; i++) if (mass[i]! > 0) anyMass = true;
  let fromName = 0;
  let virtual = 0;
  let unknown = 0;
  for (let i = 0; i < natom; i++) {
    let z = anyMass ? elementFromMass(mass[i]!) : 0;
    if (z === 0) {
      if (anyMass && mass[i]! < VIRTUAL_MASS) {
        virtual++;
      } else {
        z = nameGuess[i]!;
        if (anyMass) fromName++;
        if (z === 0) unknown++;
      }
    }
    b.element[i] = z;
  }
  if (outOfOrder > 0) b.warnings.add(`${outOfOrder} atoms whose serial number is not their position in !NATOM`);
  if (byColumn > 0) b.warnings.add(`${byColumn} atom lines read by fixed columns (blank or run-together fields)`);
  if (!anyMass) b.warnings.add('every mass is zero: elements guessed from atom names');
  if (fromName > 0) b.warnings.add(`${fromName} atoms whose mass is not a standard atomic mass: element guessed from the atom name`);
  if (virtual > 0) b.warnings.add(`${virtual} particles lighter than ${VIRTUAL_MASS} u (Drude particles, lone pairs): element 0`);
  if (unknown > 0) b.warnings.add(`${unknown} atoms with no recognizable element (element 0)`);

  const s = b.finish({ modelCount: 1, cell: null, assemblies: [] });
  return { ...s, format: 'psf', charge, mass, atomTypeIndex, atomTypes, title, flags };
}
