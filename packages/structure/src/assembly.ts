/**
 * Biological assemblies: counting, instancing (atoms + operators, for drawing each group once per
 * operator) and bounded materialization.
 *
 * Ids: "0" or "asym" is the asymmetric unit (every atom, identity). A structure without assembly
 * records answers assembly "1" with the asymmetric unit too, flagged `fallback: true`.
 */
import type { AssemblyGenerator, Structure } from './model.ts';
import { identityOperator } from './operators.ts';

export interface InstanceGroup {
  /** Atoms drawn by this group, ascending. */
  atomIndices: Uint32Array;
  /** 12 floats per operator, row-major 3×4. */
  operators: Float32Array;
}

export interface ResolvedAssembly {
  /** The id asked for. */
  id: string;
  /** True for the asymmetric unit ("0"/"asym", or a fallback). */
  asymmetricUnit: boolean;
  /** True when the id was "1" and the file has no assembly records: the asymmetric unit is used. */
  fallback: boolean;
  /** Human-readable note when `fallback` is set. */
  warning?: string;
  generators: AssemblyGenerator[];
}

export class AssemblyTooLargeError extends Error {
  constructor(
    readonly assemblyId: string,
    readonly atoms: number,
    readonly maxAtoms: number,
  ) {
    super(`assembly ${assemblyId} has ${atoms} atoms, more than the limit of ${maxAtoms}; draw it instanced instead`);
    this.name = 'AssemblyTooLargeError';
  }
}

export function isAsymmetricUnitId(id: string): boolean {
  return id === '0' || id.toLowerCase() === 'asym';
}

/** The generators of an assembly id (see module comment for "0", "asym" and the fallback). */
export function resolveAssembly(s: Structure, id: string): ResolvedAssembly {
  const asym = (fallback: boolean, warning?: string): ResolvedAssembly => ({
    id,
    asymmetricUnit: true,
    fallback,
    ...(warning ? { warning } : {}),
    generators: [{ chains: [...s.chainIds], operators: [identityOperator()], operatorIds: ['1'] }],
  });
  if (isAsymmetricUnitId(id)) return asym(false);
  const a = s.assemblies.find((x) => x.id === id);
  if (a) return { id, asymmetricUnit: false, fallback: false, generators: a.generators };
  if (id === '1' && s.assemblies.length === 0)
    return asym(true, `${s.name} has no assembly records: assembly 1 is the asymmetric unit`);
  const known = ['0', ...s.assemblies.map((x) => x.id)].join(', ');
  throw new Error(`assembly "${id}" not found in ${s.name} (available: ${known})`);
}

const chainCountCache = new WeakMap<Structure, Uint32Array>();

function atomsPerChain(s: Structure): Uint32Array {
  let c = chainCountCache.get(s);
  if (!c) {
    c = new Uint32Array(s.chainIds.length);
    const ci = s.chainIndex;
    for (let i = 0; i < s.atomCount; i++) c[ci[i]!]!++;
    chainCountCache.set(s, c);
  }
  return c;
}

/** Chain indices selected by a generator (unknown chain ids select nothing). */
function generatorChainMask(s: Structure, g: AssemblyGenerator): Uint8Array {
  const mask = new Uint8Array(s.chainIds.length);
  const index = new Map(s.chainIds.map((c, i) => [c, i]));
  for (const c of g.chains) {
    const i = index.get(c);
    if (i !== undefined) mask[i] = 1;
  }
  return mask;
}

/** Atoms of the assembly, counted without materializing anything per atom. */
export function assemblyAtomCount(s: Structure, id: string): number {
  const r = resolveAssembly(s, id);
  const perChain = atomsPerChain(s);
  let total = 0;
  for (const g of r.generators) {
    const mask = generatorChainMask(s, g);
    let atoms = 0;
    for (let c = 0; c < mask.length; c++) if (mask[c]) atoms += perChain[c]!;
    total += atoms * g.operators.length;
  }
  return total;
}

/** Number of operators over all generators. */
export function assemblyOperatorCount(s: Structure, id: string): number {
  return resolveAssembly(s, id).generators.reduce((n, g) => n + g.operators.length, 0);
}

/** Ascending indices of the atoms whose chain the generator lists. */
function generatorAtoms(s: Structure, g: AssemblyGenerator): Uint32Array {
  const mask = generatorChainMask(s, g);
  const perChain = atomsPerChain(s);
  let n = 0;
  for (let c = 0; c < mask.length; c++) if (mask[c]) n += perChain[c]!;
  const atomIndices = new Uint32Array(n);
  let k = 0;
  const ci = s.chainIndex;
  for (let i = 0; i < s.atomCount; i++) if (mask[ci[i]!]) atomIndices[k++] = i;
  return atomIndices;
}

/** One group per generator: the atoms of its chains and its operators (Float32, 12 per operator). */
export function assemblyInstances(s: Structure, id: string): InstanceGroup[] {
  return resolveAssembly(s, id).generators.map((g) => {
    const operators = new Float32Array(g.operators.length * 12);
    g.operators.forEach((m, j) => operators.set(m, j * 12));
    return { atomIndices: generatorAtoms(s, g), operators };
  });
}

export interface ExpandedAssembly {
  atomCount: number;
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  /** Index of the source atom in the structure, per expanded atom. */
  source: Uint32Array;
  fallback: boolean;
  warning?: string;
}

/**
 * Materialize the assembly: for each generator, its atoms transformed by each of its operators
 * (operator order outer, atom order inner), in Float64 arithmetic. Throws `AssemblyTooLargeError`
 * before allocating when the result would exceed `maxAtoms`.
 */
export function expandAssembly(s: Structure, id: string, maxAtoms: number): ExpandedAssembly {
  const r = resolveAssembly(s, id);
  const total = assemblyAtomCount(s, id);
  if (total > maxAtoms) throw new AssemblyTooLargeError(id, total, maxAtoms);
  const x = new Float32Array(total);
  const y = new Float32Array(total);
  const z = new Float32Array(total);
  const source = new Uint32Array(total);
  const sx = s.x;
  const sy = s.y;
  const sz = s.z;
  let k = 0;
  for (const g of r.generators) {
    const idx = generatorAtoms(s, g);
    for (const m of g.operators) {
      const r00 = m[0]!, r01 = m[1]!, r02 = m[2]!, t0 = m[3]!;
      const r10 = m[4]!, r11 = m[5]!, r12 = m[6]!, t1 = m[7]!;
      const r20 = m[8]!, r21 = m[9]!, r22 = m[10]!, t2 = m[11]!;
      for (let j = 0; j < idx.length; j++) {
        const a = idx[j]!;
        const px = sx[a]!;
        const py = sy[a]!;
        const pz = sz[a]!;
        x[k] = r00 * px + r01 * py + r02 * pz + t0;
        y[k] = r10 * px + r11 * py + r12 * pz + t1;
        z[k] = r20 * px + r21 * py + r22 * pz + t2;
        source[k] = a;
        k++;
      }
    }
  }
  return { atomCount: total, x, y, z, source, fallback: r.fallback, ...(r.warning ? { warning: r.warning } : {}) };
}
