/** The static-molecule datasets: Table 4.1's structures, the shipped default and two tiled systems. */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { defaultTileSource, generateTiledSystem, generatedDir } from '../../../fixtures/generate-tiled-system.ts';

export interface Dataset {
  key: string;
  label: string;
  file: string;
  format: 'pdb' | 'mmcif';
  assembly: '0' | '1';
  /** Atoms drawn (assembly applied), for the plots' x axis; checked against the page. */
  atoms: number;
  root: 'fixtures' | 'shared' | 'generated';
  note?: string;
}

export const DATASETS: Dataset[] = [
  { key: 'default', label: 'helix bundle (default)', file: 'helix-bundle.pdb', format: 'pdb', assembly: '0', atoms: 848, root: 'fixtures' },
  { key: '1CRN', label: '1CRN', file: '1CRN.cif', format: 'mmcif', assembly: '0', atoms: 327, root: 'shared' },
  { key: '4E43', label: '4E43', file: '4E43.pdb', format: 'pdb', assembly: '0', atoms: 1877, root: 'shared' },
  { key: '3sn6', label: '3sn6', file: '3sn6.pdb', format: 'pdb', assembly: '0', atoms: 10274, root: 'shared' },
  { key: '4YVS', label: '4YVS', file: '4YVS.cif', format: 'mmcif', assembly: '0', atoms: 26430, root: 'shared' },
  { key: 'tiled-50k', label: 'adk ×15 (tiled)', file: 'tiled-15x-50115.pdb', format: 'pdb', assembly: '0', atoms: 50115, root: 'generated', note: 'adk_open.pdb tiled 5×3×1 (fixtures/generate-tiled-system.ts)' },
  { key: '3J6R-1', label: '3J6R assembly 1', file: '3J6R.pdb', format: 'pdb', assembly: '1', atoms: 1032840, root: 'shared', note: '60 BIOMT operators on 17,214 atoms' },
  { key: 'tiled-1M', label: 'adk ×300 (tiled)', file: 'tiled-300x-1002300.pdb', format: 'pdb', assembly: '0', atoms: 1002300, root: 'generated', note: 'adk_open.pdb tiled 10×6×5 (fixtures/generate-tiled-system.ts)' },
];

export const QUICK_KEYS = ['default', '1CRN', '4E43'];
export const FULL_KEYS = DATASETS.map((d) => d.key);

/** Writes the tiled systems the chosen datasets need (kept when already there). */
export function ensureGenerated(keys: string[], log: (m: string) => void): void {
  const wants: Record<string, number> = { 'tiled-50k': 15, 'tiled-1M': 300 };
  for (const k of keys) {
    const copies = wants[k];
    if (!copies) continue;
    if (!existsSync(defaultTileSource)) { log(`${k}: ${defaultTileSource} is absent, skipped`); continue; }
    const r = generateTiledSystem({ copies });
    log(`${r.generated ? 'generated' : 'reusing'} ${r.file} (${r.atoms} atoms)`);
  }
}

export function datasetPath(d: Dataset, roots: { fixtures: string; shared: string }): string {
  return join(d.root === 'fixtures' ? roots.fixtures : d.root === 'shared' ? roots.shared : generatedDir, d.file);
}

/** Where the dataset roots of `datasetPath` are, from the repository root. */
export function structureRoots(repoRoot: string): { fixtures: string; shared: string } {
  return { fixtures: join(repoRoot, 'fixtures', 'structures'), shared: join(repoRoot, '..', 'shared', 'data', 'structures') };
}
