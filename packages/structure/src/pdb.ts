/**
 * PDB reader (fixed columns). One pass over the lines:
 * ATOM/HETATM of the first model, MODEL/ENDMDL counted, CRYST1, REMARK 350 (see pdb-remark350.ts),
 * END stops reading. Short lines missing trailing columns (occupancy, B-factor, element) are
 * accepted; the coordinates (columns 31-54) are required and must be numbers.
 */
import { StructureBuilder, isPlaceholderCell } from './builder.ts';
import { elementFromSymbol, elementSymbol, guessElementFromAtomName } from './elements.ts';
import { decodeHybrid36 } from './hybrid36.ts';
import { StructureParseError, type Structure, type UnitCell } from './model.ts';
import { Remark350Reader } from './pdb-remark350.ts';
import { excerpt, field, isBlank, parseNumber } from './text.ts';

function startsWith6(s: string, p: number, word: string): boolean {
  return s.startsWith(word, p);
}

export function parsePDB(text: string, fileName: string): Structure {
  const b = new StructureBuilder(fileName, 'pdb', { capacityHint: Math.ceil(text.length / 81) });
  const remark = new Remark350Reader(fileName, b.warnings);
  const n = text.length;
  let pos = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  let lineNo = 0;
  let models = 0;
  let firstModelDone = false;
  let cell: UnitCell | null = null;
  let elementGuesses = 0;

  while (pos < n) {
    lineNo++;
    let nl = text.indexOf('\n', pos);
    if (nl < 0) nl = n;
    let end = nl;
    if (end > pos && text.charCodeAt(end - 1) === 13) end--;
    const p = pos;
    pos = nl + 1;
    const len = end - p;
    if (len < 3) continue;
    const c0 = text.charCodeAt(p);

    const isAtom = c0 === 65 && startsWith6(text, p, 'ATOM');
    const isHet = c0 === 72 && startsWith6(text, p, 'HETATM');
    if (isAtom || isHet) {
      if (firstModelDone) continue;
      if (len < 54)
        throw new StructureParseError(
          fileName,
          lineNo,
          `${isAtom ? 'ATOM' : 'HETATM'} record is ${len} characters long, expected at least 54 (x, y, z in columns 31-54; truncated line?)`,
        );
      const x = parseNumber(text, p + 30, p + 38);
      const y = parseNumber(text, p + 38, p + 46);
      const z = parseNumber(text, p + 46, p + 54);
      if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
        const bad = !Number.isFinite(x) ? [30, 'x'] : !Number.isFinite(y) ? [38, 'y'] : [46, 'z'];
        const col = bad[0] as number;
        throw new StructureParseError(
          fileName,
          lineNo,
          `expected a number for ${bad[1]} in columns ${col + 1}-${col + 8}, got ${excerpt(text.slice(p + col, p + col + 8))}`,
        );
      }
      const i = b.next();
      b.x[i] = x;
      b.y[i] = y;
      b.z[i] = z;
      b.isHetero[i] = isHet ? 1 : 0;

      // Serial: columns 7-11, hybrid-36; writers that overflow past 99999 spill digits into col 6.
      let sStart = p + 6;
      if (isAtom) while (sStart > p + 4 && isDigitAt(text, sStart - 1)) sStart--;
      b.serial[i] = decodeHybrid36(text, sStart, p + 11);

      const rawName = text.slice(p + 12, p + 16);
      const atomName = rawName.trim();
      b.atomNameIndex[i] = b.atomNames.get(atomName);
      const alt = text.charCodeAt(p + 16);
      b.altLoc[i] = alt === 32 ? 0 : alt;
      // Residue name: columns 18-20, a 4th character in column 21 is accepted (CHARMM "TIP3").
      let rs = p + 17;
      let re = p + 21;
      while (rs < re && text.charCodeAt(rs) === 32) rs++;
      while (re > rs && text.charCodeAt(re - 1) === 32) re--;
      const resIndex = b.residueNames.getRange(text, rs, re);
      b.residueNameIndex[i] = resIndex;
      const chain = text.charCodeAt(p + 21);
      b.chainIndex[i] = b.chains.getRange(text, p + 21, chain === 32 ? p + 21 : p + 22);
      const seq = decodeHybrid36(text, p + 22, p + 26);
      if (seq === -1 && !isBlank(text, p + 22, p + 26) && text.slice(p + 22, p + 26).trim() !== '-1')
        b.warnings.add(`line ${lineNo}: residue number ${excerpt(text.slice(p + 22, p + 26))} unreadable, stored as -1`);
      b.residueSeq[i] = seq;
      const ins = text.charCodeAt(p + 26);
      b.insertionCode[i] = ins === 32 ? 0 : ins;

      b.occupancy[i] = optionalNumber(text, p + 54, p + 60, end, 1, b, lineNo, 'occupancy');
      b.bFactor[i] = optionalNumber(text, p + 60, p + 66, end, 0, b, lineNo, 'B-factor');

      let el = 0;
      const sym = field(text, p + 76, p + 78, end);
      if (sym.length > 0) el = elementFromSymbol(sym);
      if (el === 0) {
        el = guessElementFromAtomName(rawName, b.residueNames.values[resIndex]!);
        elementGuesses++;
        b.warnings.add(
          `line ${lineNo}: element column ${sym.length > 0 ? `${excerpt(sym)} unknown` : 'blank'}, guessed ${el === 0 ? 'nothing' : elementSymbol(el)} from atom name ${excerpt(rawName)}`,
        );
      }
      b.element[i] = el;
      continue;
    }

    if (c0 === 82 && len >= 10 && text.startsWith('REMARK 350', p)) {
      remark.line(text.slice(p + 10, end), lineNo);
      continue;
    }
    if (c0 === 77 && text.startsWith('MODEL', p) && (len === 5 || text.charCodeAt(p + 5) === 32)) {
      models++;
      if (b.count > 0) firstModelDone = true; // a MODEL without the previous ENDMDL
      continue;
    }
    if (c0 === 69) {
      if (text.startsWith('ENDMDL', p)) {
        if (b.count > 0) firstModelDone = true;
        continue;
      }
      if (text.startsWith('END', p) && isBlank(text, p + 3, end)) break;
      continue;
    }
    if (c0 === 67 && text.startsWith('CRYST1', p)) {
      cell = readCryst1(text, p, end, fileName, lineNo, b);
      continue;
    }
  }

  if (b.count === 0)
    throw new StructureParseError(fileName, lineNo, n === 0 ? 'empty file (expected ATOM/HETATM records)' : 'no ATOM/HETATM records');
  if (elementGuesses > 0 && elementGuesses === b.count) b.warnings.list.unshift(`all ${b.count} element columns blank or unknown: elements guessed from atom names`);
  const assemblies = remark.finish(b.chains.values, lineNo);
  return b.finish({ modelCount: models, cell, assemblies });
}

function isDigitAt(s: string, i: number): boolean {
  const c = s.charCodeAt(i);
  return c >= 48 && c <= 57;
}

function optionalNumber(
  text: string,
  start: number,
  end: number,
  lineEnd: number,
  fallback: number,
  b: StructureBuilder,
  lineNo: number,
  what: string,
): number {
  if (start >= lineEnd) return fallback;
  const e = Math.min(end, lineEnd);
  if (isBlank(text, start, e)) return fallback;
  const v = parseNumber(text, start, e);
  if (Number.isNaN(v)) {
    b.warnings.add(`line ${lineNo}: ${what} ${excerpt(text.slice(start, e))} is not a number, using ${fallback}`);
    return fallback;
  }
  return v;
}

function readCryst1(text: string, p: number, end: number, file: string, lineNo: number, b: StructureBuilder): UnitCell | null {
  const nums = [
    [6, 15],
    [15, 24],
    [24, 33],
    [33, 40],
    [40, 47],
    [47, 54],
  ].map(([s, e]) => (p + e! <= end ? parseNumber(text, p + s!, p + e!) : Number.NaN));
  if (!nums.every(Number.isFinite)) {
    b.warnings.add(`${file}:${lineNo}: CRYST1 record unreadable, no unit cell`);
    return null;
  }
  const c: UnitCell = {
    a: nums[0]!,
    b: nums[1]!,
    c: nums[2]!,
    alpha: nums[3]!,
    beta: nums[4]!,
    gamma: nums[5]!,
    spaceGroup: field(text, p + 55, p + 66, end),
  };
  return isPlaceholderCell(c) ? null : c;
}
