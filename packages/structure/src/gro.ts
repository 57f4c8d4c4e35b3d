/**
 * GROMACS .gro reader. Per frame: a title line, the atom count, one fixed-column line per atom
 * (residue number 1-5, residue name 6-10, atom name 11-15, atom number 16-20, then x y z in nm with
 * a field width taken from the distance between the first two decimal points, 8 by default,
 * optionally velocities), and a box line (3 or 9 numbers, nm). Only the first frame's atoms are
 * stored; further frames are checked for shape and counted as models. Coordinates are converted to
 * Å. GRO has no chains (one chain "") and no element column (elements guessed from atom names).
 */
import { StructureBuilder } from './builder.ts';
import { guessElementFromAtomName } from './elements.ts';
import { StructureParseError, type Structure, type UnitCell } from './model.ts';
import { isStandardPolymerResidue } from './residues.ts';
import { Lines, excerpt, parseInteger, parseNumber } from './text.ts';

/** Minimum characters an atom line takes: 20 fixed columns, 3 coordinates of >= 4, a newline. */
const MIN_ATOM_LINE = 20 + 3 * 4 + 1;


function readCount(l: Lines, file: string, frame: number): number {
  if (!l.next()) throw new StructureParseError(file, l.lineNo + 1, `expected the atom count of frame ${frame}, got end of file`);
  const n = parseInteger(l.text, l.start, l.end);
  if (!Number.isInteger(n) || n <= 0)
    throw new StructureParseError(file, l.lineNo, `expected a positive atom count, got ${excerpt(l.text.slice(l.start, l.end))}`);
  const room = Math.floor((l.text.length - l.pos) / MIN_ATOM_LINE);
  if (n > room)
    throw new StructureParseError(file, l.lineNo, `declares ${n} atoms, but the rest of the file holds at most ${room} atom lines (truncated?)`);
  return n;
}

function readBox(l: Lines, file: string): UnitCell {
  if (!l.next()) throw new StructureParseError(file, l.lineNo + 1, 'expected the box line, got end of file');
  const parts = l.text.slice(l.start, l.end).trim().split(/\s+/);
  const v = parts.map(Number);
  if ((parts.length !== 3 && parts.length !== 9) || !v.every(Number.isFinite))
    throw new StructureParseError(file, l.lineNo, `expected a box line of 3 or 9 numbers, got ${excerpt(l.text.slice(l.start, l.end))}`);
  const s = 10; // nm -> Å
  // Vectors: v1 = (v1x, v1y, v1z) etc.; file order v1x v2y v3z v1y v1z v2x v2z v3x v3y.
  const a = [v[0]!, v[3] ?? 0, v[4] ?? 0];
  const bb = [v[5] ?? 0, v[1]!, v[6] ?? 0];
  const c = [v[7] ?? 0, v[8] ?? 0, v[2]!];
  const len = (u: number[]): number => Math.hypot(u[0]!, u[1]!, u[2]!);
  const angle = (u: number[], w: number[]): number => {
    const d = len(u) * len(w);
    if (d === 0) return 90;
    const cos = (u[0]! * w[0]! + u[1]! * w[1]! + u[2]! * w[2]!) / d;
    return (Math.acos(Math.max(-1, Math.min(1, cos))) * 180) / Math.PI;
  };
  return { a: len(a) * s, b: len(bb) * s, c: len(c) * s, alpha: angle(bb, c), beta: angle(a, c), gamma: angle(a, bb), spaceGroup: '' };
}

/** Width of the coordinate fields, from the distance between the first two decimal points. */
function fieldWidth(text: string, start: number, end: number): number {
  const d1 = text.indexOf('.', start + 20);
  if (d1 < 0 || d1 >= end) return 8;
  const d2 = text.indexOf('.', d1 + 1);
  if (d2 < 0 || d2 >= end) return 8;
  const w = d2 - d1;
  return w >= 4 && w <= 20 ? w : 8;
}

export function parseGRO(text: string, fileName: string): Structure {
  const l = new Lines(text);
  if (!l.next()) throw new StructureParseError(fileName, 0, 'empty file (expected a GRO title line)');
  const count = readCount(l, fileName, 1);
  const b = new StructureBuilder(fileName, 'gro', { capacityHint: count });
  const chain = b.chains.get('');
  let width = 0;
  let unguessed = 0;
  let prevRes = '';
  let prevHet = 0;
  for (let k = 0; k < count; k++) {
    if (!l.next())
      throw new StructureParseError(fileName, l.lineNo + 1, `expected atom line ${k + 1} of ${count}, got end of file`);
    const t = text;
    const p = l.start;
    if (width === 0) width = fieldWidth(t, p, l.end);
    const need = 20 + 3 * width;
    if (l.end - p < need)
      throw new StructureParseError(fileName, l.lineNo, `atom line is ${l.end - p} characters long, expected at least ${need} (truncated?)`);
    const x = parseNumber(t, p + 20, p + 20 + width);
    const y = parseNumber(t, p + 20 + width, p + 20 + 2 * width);
    const z = parseNumber(t, p + 20 + 2 * width, p + 20 + 3 * width);
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)))
      throw new StructureParseError(
        fileName,
        l.lineNo,
        `expected x, y, z numbers in columns 21-${need}, got ${excerpt(t.slice(p + 20, p + need))}`,
      );
    const i = b.next();
    b.x[i] = x * 10;
    b.y[i] = y * 10;
    b.z[i] = z * 10;
    const seq = parseInteger(t, p, p + 5);
    b.residueSeq[i] = Number.isNaN(seq) ? 0 : seq;
    let rs = p + 5;
    let re = p + 10;
    while (rs < re && t.charCodeAt(rs) === 32) rs++;
    while (re > rs && t.charCodeAt(re - 1) === 32) re--;
    const resIndex = b.residueNames.getRange(t, rs, re);
    b.residueNameIndex[i] = resIndex;
    const atomName = t.slice(p + 10, p + 15).trim();
    b.atomNameIndex[i] = b.atomNames.get(atomName);
    const serial = parseInteger(t, p + 15, p + 20);
    b.serial[i] = Number.isNaN(serial) ? -1 : serial;
    b.chainIndex[i] = chain;
    b.occupancy[i] = 1;
    const res = b.residueNames.values[resIndex]!;
    if (res !== prevRes) {
      prevRes = res;
      prevHet = isStandardPolymerResidue(res) ? 0 : 1;
    }
    b.isHetero[i] = prevHet;
    const el = guessElementFromAtomName(atomName, res);
    if (el === 0) unguessed++;
    b.element[i] = el;
  }
  const cell = readBox(l, fileName);

  // Further frames: title, count, atom lines, box.
  let frames = 1;
  while (!l.atEnd()) {
    l.next(); // title
    const n = readCount(l, fileName, frames + 1);
    for (let k = 0; k < n; k++)
      if (!l.next())
        throw new StructureParseError(fileName, l.lineNo + 1, `expected atom line ${k + 1} of ${n} in frame ${frames + 1}, got end of file`);
    readBox(l, fileName);
    frames++;
  }

  b.warnings.add('GRO has no element column: elements guessed from atom names');
  if (unguessed > 0) b.warnings.add(`${unguessed} atoms with no recognizable element in their name (element 0)`);
  return b.finish({ modelCount: frames, cell, assemblies: [] });
}
