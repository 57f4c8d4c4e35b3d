/**
 * Tiny structure files written by the tests themselves (PDB fixed columns, mmCIF), and the
 * locations of the shared real data (tests using it skip when it is absent).
 */
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
export const SHARED_STRUCTURES = path.resolve(REPO, '../shared/data/structures');
export const HAS_SHARED = existsSync(path.join(SHARED_STRUCTURES, '4E43.pdb')) && existsSync(path.join(SHARED_STRUCTURES, '3J6R.pdb'));
export const SHARED_SKIP_REASON = `shared data absent (${SHARED_STRUCTURES}): real-file tests skipped`;
if (!HAS_SHARED) console.warn(`[apps/server tests] ${SHARED_SKIP_REASON}`);

export interface FixtureAtom {
  name: string;
  res: string;
  chain: string;
  seq: number;
  x: number;
  y: number;
  z: number;
  element: string;
  b?: number;
  het?: boolean;
}

/** One ATOM/HETATM record in PDB fixed columns. */
export function atomLine(serial: number, a: FixtureAtom): string {
  const rec = a.het ? 'HETATM' : 'ATOM  ';
  const name = a.name.length < 4 ? ` ${a.name.padEnd(3)}` : a.name;
  return (
    rec +
    String(serial).padStart(5) +
    ' ' +
    name +
    ' ' +
    a.res.padStart(3) +
    ' ' +
    a.chain +
    String(a.seq).padStart(4) +
    '    ' +
    a.x.toFixed(3).padStart(8) +
    a.y.toFixed(3).padStart(8) +
    a.z.toFixed(3).padStart(8) +
    '  1.00' +
    (a.b ?? 10).toFixed(2).padStart(6) +
    ' '.repeat(10) +
    a.element.padStart(2)
  );
}

/** BIOMT lines of one operator (row-major 3×4). */
export function biomtLines(k: number, op: number[]): string[] {
  const lines: string[] = [];
  for (let r = 0; r < 3; r++) {
    lines.push(
      `REMARK 350   BIOMT${r + 1}${String(k).padStart(4)}` +
        `${op[4 * r]!.toFixed(6).padStart(10)}${op[4 * r + 1]!.toFixed(6).padStart(10)}${op[4 * r + 2]!.toFixed(6).padStart(10)}` +
        `${op[4 * r + 3]!.toFixed(5).padStart(15)}`,
    );
  }
  return lines;
}

export const FIXTURE_ATOMS: FixtureAtom[] = [
  { name: 'N', res: 'ALA', chain: 'A', seq: 1, x: 1.0, y: 2.0, z: 3.0, element: 'N', b: 11 },
  { name: 'CA', res: 'ALA', chain: 'A', seq: 1, x: 2.4, y: 2.1, z: 3.2, element: 'C', b: 12 },
  { name: 'C', res: 'ALA', chain: 'A', seq: 1, x: 3.0, y: 3.5, z: 3.1, element: 'C', b: 13 },
  { name: 'O', res: 'ASP', chain: 'B', seq: 2, x: 4.2, y: 3.6, z: 2.9, element: 'O', b: 14 },
  { name: 'CB', res: 'ASP', chain: 'B', seq: 2, x: 5.0, y: 4.0, z: 6.0, element: 'C', b: 15 },
  { name: 'O', res: 'HOH', chain: 'B', seq: 101, x: 8.0, y: -1.0, z: 0.5, element: 'O', b: 30, het: true },
];

export const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];
/** 180° about z, then +50 Å along x. */
export const ROT_Z_180 = [-1, 0, 0, 50, 0, -1, 0, 0, 0, 0, 1, 0];

/** A 6-atom PDB with assembly 1 = chains A, B under two operators (12 atoms drawn). */
export function fixturePdb(): string {
  const lines = [
    'HEADER    TEST FIXTURE                            01-JAN-24   TEST              ',
    'REMARK 350 BIOMOLECULE: 1                                                       ',
    'REMARK 350 APPLY THE FOLLOWING TO CHAINS: A, B                                  ',
    ...biomtLines(1, IDENTITY),
    ...biomtLines(2, ROT_Z_180),
    ...FIXTURE_ATOMS.map((a, i) => atomLine(i + 1, a)),
    'END',
  ];
  return lines.join('\n') + '\n';
}

/** A PDB whose third line has an unreadable x coordinate. */
export function malformedPdb(): string {
  const good = atomLine(1, FIXTURE_ATOMS[0]!);
  const second = atomLine(2, FIXTURE_ATOMS[1]!);
  const bad = atomLine(3, FIXTURE_ATOMS[2]!).slice(0, 30) + '  abc.de' + atomLine(3, FIXTURE_ATOMS[2]!).slice(38);
  return [good, second, bad, 'END'].join('\n') + '\n';
}

/** A 3-atom mmCIF, as a PDB mirror would serve it. */
export function fixtureCif(code: string): string {
  return `data_${code}
#
loop_
_atom_site.group_PDB
_atom_site.id
_atom_site.type_symbol
_atom_site.label_atom_id
_atom_site.label_alt_id
_atom_site.label_comp_id
_atom_site.label_asym_id
_atom_site.label_entity_id
_atom_site.label_seq_id
_atom_site.pdbx_PDB_ins_code
_atom_site.Cartn_x
_atom_site.Cartn_y
_atom_site.Cartn_z
_atom_site.occupancy
_atom_site.B_iso_or_equiv
_atom_site.auth_seq_id
_atom_site.auth_comp_id
_atom_site.auth_asym_id
_atom_site.auth_atom_id
_atom_site.pdbx_PDB_model_num
ATOM 1 N N . GLY A 1 1 ? 10.000 11.000 12.000 1.00 20.00 1 GLY A N 1
ATOM 2 C CA . GLY A 1 1 ? 11.400 11.100 12.200 1.00 21.00 1 GLY A CA 1
ATOM 3 O O . GLY A 1 1 ? 12.000 12.500 12.100 1.00 22.00 1 GLY A O 1
#
`;
}
