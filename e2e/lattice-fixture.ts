/** The e2e suite's large assembly: fixtures/generate-lattice-assembly.ts's lattice of helix bundles. */
import { readFileSync, writeFileSync } from 'node:fs';
import { DEFAULT_LATTICE, LATTICE_SOURCE, latticeAssemblyPdb, latticeAtoms } from '../fixtures/generate-lattice-assembly.ts';

export const LATTICE_FILE = 'helix-lattice.pdb';
/** Atoms of its assembly 1. */
export const LATTICE_ATOMS = latticeAtoms(readFileSync(LATTICE_SOURCE, 'utf8'), DEFAULT_LATTICE);

export function writeLatticeFixture(path: string): void {
  writeFileSync(path, latticeAssemblyPdb(readFileSync(LATTICE_SOURCE, 'utf8'), DEFAULT_LATTICE));
}
