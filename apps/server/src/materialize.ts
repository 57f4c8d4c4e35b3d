/**
 * Which atoms a request draws: the asymmetric unit, an assembly as instance groups (atoms once,
 * operators applied on the GPU), or an assembly expanded into real coordinates (needed for a
 * server-side grid). Shared by the HTTP payload builder and the `vizstream grid` command.
 */
import { AssemblyTooLargeError, assemblyAtomCount, assemblyInstances, expandAssembly, type Structure } from '@vizstream/structure';
import { HttpError } from './http-error.ts';

/** '0' for the asymmetric unit. */
export const ASYM = '0';

/**
 * The assembly id actually used for `requested`: the asymmetric unit for '0'/'asym', and for '1'
 * on a structure that declares no assemblies (a GRO file, a PDB file without REMARK 350), as
 * `summarize` lists it. An id the file does not declare is a 400.
 */
export function resolveAssembly(s: Structure, requested: string): string {
  if (requested === ASYM || requested.toLowerCase() === 'asym') return ASYM;
  if (s.assemblies.length === 0 && requested === '1') return ASYM;
  if (s.assemblies.some((a) => a.id === requested)) return requested;
  const known = s.assemblies.map((a) => a.id).join(', ');
  throw new HttpError(400, `${s.name} has no assembly "${requested}" (assemblies: ${known}; 0 = asymmetric unit)`);
}

export interface Materialized {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  /** Source atom index per materialized atom; undefined when the atoms are the structure's own. */
  source?: Uint32Array;
}

/**
 * Coordinates of every drawn atom. Refuses (413) an assembly over `maxAtoms` before allocating,
 * with a message pointing at the instanced path.
 */
export function materialize(s: Structure, assembly: string, maxAtoms: number, hint = SERVER_HINT): Materialized {
  if (assembly === ASYM) return { x: s.x, y: s.y, z: s.z };
  const count = assemblyAtomCount(s, assembly);
  if (count > maxAtoms) throw tooManyAtoms(s, assembly, count, maxAtoms, hint);
  try {
    const e = expandAssembly(s, assembly, maxAtoms);
    return { x: e.x, y: e.y, z: e.z, source: e.source };
  } catch (err) {
    if (err instanceof AssemblyTooLargeError) throw tooManyAtoms(s, assembly, err.atoms, maxAtoms, hint);
    throw err;
  }
}

const SERVER_HINT =
  'for expanding it server-side (grid=1); request it without grid=1 to get instance groups and draw it with the impostor renderer';

function tooManyAtoms(s: Structure, assembly: string, count: number, maxAtoms: number, hint: string): HttpError {
  const n = (v: number) => v.toLocaleString('en-US');
  return new HttpError(413, `assembly ${assembly} of ${s.name} has ${n(count)} atoms, over the ${n(maxAtoms)}-atom limit ${hint}`);
}

export interface InstanceLayout {
  /** Source atom index per payload atom; each group's atoms are contiguous. */
  order: Uint32Array;
  groups: { start: number; count: number; operators: Float32Array }[];
  /** Atoms drawn: Σ count × operators. */
  drawnAtoms: number;
}

/** Lays out an assembly's instance groups contiguously. */
export function instanceLayout(s: Structure, assembly: string): InstanceLayout {
  const instances = assemblyInstances(s, assembly);
  let total = 0;
  for (const g of instances) total += g.atomIndices.length;
  const order = new Uint32Array(total);
  const groups: InstanceLayout['groups'] = [];
  let at = 0;
  let drawnAtoms = 0;
  for (const g of instances) {
    order.set(g.atomIndices, at);
    const operators = g.operators instanceof Float32Array ? g.operators : new Float32Array(g.operators);
    groups.push({ start: at, count: g.atomIndices.length, operators });
    drawnAtoms += g.atomIndices.length * Math.floor(operators.length / 12);
    at += g.atomIndices.length;
  }
  return { order, groups, drawnAtoms };
}
