/** `summarize(s)`: the JSON of `vizstream inspect` and of `GET /api/structures/:id/info`. */
import { assemblyAtomCount, assemblyOperatorCount } from './assembly.ts';
import type { Structure, StructureFormat, UnitCell } from './model.ts';

export interface AssemblySummary {
  id: string;
  /** Operators over all generators. */
  operators: number;
  /** Atoms after expansion. */
  atoms: number;
  details: string;
  /** Present (true) for the asymmetric unit standing in for a file without assembly records. */
  fallback?: boolean;
}

export interface StructureSummary {
  name: string;
  format: StructureFormat;
  models: number;
  /** ATOM/HETATM records of the first model, every alternate location counted. */
  atoms: number;
  /** Distinct author chains. */
  chains: number;
  residues: number;
  /** Box of the atom centers (Å). */
  bbox: { min: [number, number, number]; max: [number, number, number] };
  cell: UnitCell | null;
  assemblies: AssemblySummary[];
  warnings: string[];
}

export function boundingBox(x: Float32Array, y: Float32Array, z: Float32Array): StructureSummary['bbox'] {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < x.length; i++) {
    const a = x[i]!;
    const b = y[i]!;
    const c = z[i]!;
    if (a < min[0]) min[0] = a;
    if (a > max[0]) max[0] = a;
    if (b < min[1]) min[1] = b;
    if (b > max[1]) max[1] = b;
    if (c < min[2]) min[2] = c;
    if (c > max[2]) max[2] = c;
  }
  if (x.length === 0) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}

export function summarize(s: Structure): StructureSummary {
  const assemblies: AssemblySummary[] = s.assemblies.map((a) => ({
    id: a.id,
    operators: assemblyOperatorCount(s, a.id),
    atoms: assemblyAtomCount(s, a.id),
    details: a.details,
  }));
  if (assemblies.length === 0)
    assemblies.push({ id: '1', operators: 1, atoms: s.atomCount, details: 'asymmetric unit (no assembly records)', fallback: true });
  return {
    name: s.name,
    format: s.format,
    models: s.modelCount,
    atoms: s.atomCount,
    chains: s.chainCount,
    residues: s.residueCount,
    bbox: boundingBox(s.x, s.y, s.z),
    cell: s.cell,
    assemblies,
    warnings: s.warnings,
  };
}
