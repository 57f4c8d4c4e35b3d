/**
 * Per-atom attributes of the molecule message, gathered from a parsed Structure through lookup
 * tables (one vdwRadius call per element, one residueKind call per residue name), for either all
 * atoms or a list of source atom indices (instance groups, expanded assemblies).
 */
import { residueKind, vdwRadius, type Structure } from '@vizstream/structure';
import { HttpError } from './http-error.ts';

export interface AtomAttributes {
  radii: Float32Array;
  element: Uint8Array;
  chainIndex: Uint16Array;
  residueKind: Uint8Array;
  bFactor: Float32Array;
}

/** The codec stores chain indices as u16. Chains are the author chains (what users call chain A, B...); mmCIF label_asym_id chains only drive assembly expansion. */
export const MAX_CHAINS = 65536;

export function radiusTable(): Float32Array {
  const t = new Float32Array(256);
  for (let z = 0; z < 256; z++) t[z] = vdwRadius(z);
  return t;
}

export function residueKindTable(s: Structure): Uint8Array {
  const t = new Uint8Array(s.residueNames.length);
  for (let r = 0; r < t.length; r++) t[r] = residueKind(s.residueNames[r]!);
  return t;
}

/** Attributes of atoms `source[k]` (or of every atom when `source` is omitted), in that order. */
export function gatherAttributes(s: Structure, source?: ArrayLike<number>): AtomAttributes {
  if (s.authChainIds.length > MAX_CHAINS) {
    throw new HttpError(422, `${s.name}: ${s.authChainIds.length} chains, more than the ${MAX_CHAINS} the molecule message can index`);
  }
  const n = source === undefined ? s.atomCount : source.length;
  const radii = new Float32Array(n);
  const element = new Uint8Array(n);
  const chainIndex = new Uint16Array(n);
  const kind = new Uint8Array(n);
  const bFactor = new Float32Array(n);
  const rTable = radiusTable();
  const kTable = residueKindTable(s);
  for (let k = 0; k < n; k++) {
    const i = source === undefined ? k : source[k]!;
    const z = s.element[i]!;
    element[k] = z;
    radii[k] = rTable[z]!;
    chainIndex[k] = s.authChainIndex[i]!;
    kind[k] = kTable[s.residueNameIndex[i]!]!;
    bFactor[k] = s.bFactor[i]!;
  }
  return { radii, element, chainIndex, residueKind: kind, bFactor };
}

/** Gathers x/y/z of atoms `source[k]` into fresh Float32Arrays. */
export function gatherPositions(s: Structure, source: ArrayLike<number>): { x: Float32Array; y: Float32Array; z: Float32Array } {
  const n = source.length;
  const x = new Float32Array(n);
  const y = new Float32Array(n);
  const z = new Float32Array(n);
  for (let k = 0; k < n; k++) {
    const i = source[k]!;
    x[k] = s.x[i]!;
    y[k] = s.y[i]!;
    z[k] = s.z[i]!;
  }
  return { x, y, z };
}
