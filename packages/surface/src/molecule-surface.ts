/**
 * The surface of a selection of a Structure, coloured like its atoms and encoded as a mesh
 * message: radii from vdwRadius, colours from colorAtoms over the whole structure (so a B-factor
 * scale or chain colours match the sphere view; "chain" uses the author chain), each vertex taking
 * the colour of the atom whose surface is nearest.
 */
import { type ColorScheme, type Structure, colorAtoms, residueKinds, vdwRadius } from '@vizstream/structure';
import { now } from './clock.ts';
import type { DensityAtoms } from './density.ts';
import { type EncodedSurface, type MeshIndexMode, encodeSurfaceMesh } from './encode.ts';
import { type SurfaceMesh, type SurfaceOptions, type SurfaceTimings, computeSurface } from './surface.ts';

export interface MoleculeSurfaceOptions extends Omit<SurfaceOptions, 'nearest'> {
  color?: ColorScheme;
  index?: MeshIndexMode;
}

export interface MoleculeSurface extends EncodedSurface {
  mesh: SurfaceMesh;
  atoms: number;
  timings: SurfaceTimings & { colorMs: number; encodeMs: number; totalMs: number };
}

/** Coordinates and radii of the atoms `indices` of `s`. */
export function selectionAtoms(s: Structure, indices: Uint32Array): DensityAtoms {
  const n = indices.length;
  const out: DensityAtoms = { x: new Float32Array(n), y: new Float32Array(n), z: new Float32Array(n), radius: new Float32Array(n) };
  const table = new Float32Array(256);
  for (let e = 0; e < 256; e++) table[e] = vdwRadius(e);
  for (let k = 0; k < n; k++) {
    const i = indices[k]!;
    out.x[k] = s.x[i]!;
    out.y[k] = s.y[i]!;
    out.z[k] = s.z[i]!;
    out.radius[k] = table[s.element[i]!]!;
  }
  return out;
}

export function moleculeSurface(s: Structure, indices: Uint32Array, opts: MoleculeSurfaceOptions = {}): MoleculeSurface {
  if (indices.length === 0) throw new RangeError('moleculeSurface: the selection is empty');
  const t0 = now();
  const mesh = computeSurface(selectionAtoms(s, indices), opts);
  const t1 = now();
  const atomColors = colorAtoms(opts.color ?? 'element', {
    element: s.element,
    chainIndex: s.authChainIndex,
    residueKind: residueKinds(s),
    bFactor: s.bFactor,
  });
  const V = mesh.positions.length / 3;
  const colors = new Uint8Array(4 * V);
  for (let v = 0; v < V; v++) {
    const a = 4 * indices[mesh.nearestAtom[v]!]!;
    colors.set(atomColors.subarray(a, a + 4), 4 * v);
  }
  const t2 = now();
  const encoded = encodeSurfaceMesh({ positions: mesh.positions, normals: mesh.normals, colors, indices: mesh.indices }, opts.index ?? 'auto');
  const t3 = now();
  return {
    ...encoded,
    mesh,
    atoms: indices.length,
    timings: { ...mesh.timings, colorMs: t2 - t1, encodeMs: t3 - t2, totalMs: t3 - t0 },
  };
}
