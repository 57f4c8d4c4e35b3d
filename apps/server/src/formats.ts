/** Which file names are structure files, and which format the parser will pick for them. */
import type { StructureFormat } from '@vizstream/structure';

const EXTENSIONS: Record<string, StructureFormat> = {
  '.pdb': 'pdb',
  '.ent': 'pdb',
  '.cif': 'mmcif',
  '.mmcif': 'mmcif',
  '.gro': 'gro',
};

/** The structure extension of `name` (`.pdb`, `.cif.gz`, ...) or null; case-insensitive. */
export function structureExtension(name: string): string | null {
  const lower = name.slice(name.lastIndexOf('/') + 1).toLowerCase();
  const gz = lower.endsWith('.gz');
  const base = gz ? lower.slice(0, -3) : lower;
  const dot = base.lastIndexOf('.');
  if (dot <= 0) return null;
  const ext = base.slice(dot);
  if (!(ext in EXTENSIONS)) return null;
  return gz ? `${ext}.gz` : ext;
}

export function isStructureFile(name: string): boolean {
  return structureExtension(name) !== null;
}

export function formatOf(name: string): StructureFormat | null {
  const ext = structureExtension(name);
  return ext === null ? null : EXTENSIONS[ext.replace(/\.gz$/, '')]!;
}

export const STRUCTURE_EXTENSIONS_TEXT = '.pdb, .ent, .cif, .mmcif, .gro (each optionally .gz)';
