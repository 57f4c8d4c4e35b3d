/** A hand-made structure for the surface tests: a 2-residue peptide, a 4-atom ligand, a water. */
import { existsSync } from 'node:fs';
import path from 'node:path';
import { SHARED_STRUCTURES, atomLine, type FixtureAtom } from './fixtures.ts';

export const SURFACE_ATOMS: FixtureAtom[] = [
  { name: 'N', res: 'GLY', chain: 'A', seq: 1, x: 0, y: 0, z: 0, element: 'N' },
  { name: 'CA', res: 'GLY', chain: 'A', seq: 1, x: 1.46, y: 0, z: 0, element: 'C' },
  { name: 'C', res: 'GLY', chain: 'A', seq: 1, x: 2.0, y: 1.4, z: 0, element: 'C' },
  { name: 'N', res: 'ALA', chain: 'A', seq: 2, x: 3.3, y: 1.5, z: 0, element: 'N' },
  { name: 'CA', res: 'ALA', chain: 'A', seq: 2, x: 4.0, y: 2.8, z: 0, element: 'C' },
  { name: 'C1', res: 'LIG', chain: 'A', seq: 101, x: 10, y: 0, z: 0, element: 'C', het: true },
  { name: 'C2', res: 'LIG', chain: 'A', seq: 101, x: 11.5, y: 0, z: 0, element: 'C', het: true },
  { name: 'O1', res: 'LIG', chain: 'A', seq: 101, x: 12.2, y: 1.2, z: 0, element: 'O', het: true },
  { name: 'S1', res: 'LIG', chain: 'A', seq: 101, x: 12.3, y: -1.4, z: 0.5, element: 'S', het: true },
  { name: 'O', res: 'HOH', chain: 'A', seq: 201, x: 20, y: 0, z: 0, element: 'O', het: true },
];

export function surfacePdb(): string {
  return SURFACE_ATOMS.map((a, i) => atomLine(i + 1, a)).join('\n') + '\nEND\n';
}

export function sharedFile(name: string): string | null {
  const file = path.join(SHARED_STRUCTURES, name);
  return existsSync(file) ? file : null;
}

export function skipReason(name: string): string {
  return `${name} absent from ${SHARED_STRUCTURES}: skipped`;
}
