/**
 * Residue classes and per-atom colouring. Colours are RGBA bytes, 4 per atom, alpha 255.
 */
import { cpkColor } from './elements.ts';
import type { Structure } from './model.ts';
import { ResidueKind, knownResidueKind } from './residues.ts';

export { ResidueKind } from './residues.ts';
export type { ResidueKindValue } from './residues.ts';

/**
 * Residue class as a u8: 0 other, 1 hydrophobic, 2 polar, 3 acidic, 4 basic, 5 nucleic, 6 water,
 * 7 ligand/other hetero. Names not in the tables are ligands (7), unless `isHetero` is given as
 * false (a non-standard residue inside a polymer, ATOM record): then 0.
 */
export function residueKind(name: string, isHetero?: boolean): number {
  const k = knownResidueKind(name);
  if (k !== undefined) return k;
  return isHetero === false ? ResidueKind.Other : ResidueKind.Ligand;
}

/** `residueKind` for every atom of a structure (computed once per residue name). */
export function residueKinds(s: Structure): Uint8Array {
  const het = new Uint8Array(s.residueNames.length * 2).fill(255);
  const out = new Uint8Array(s.atomCount);
  for (let i = 0; i < s.atomCount; i++) {
    const key = s.residueNameIndex[i]! * 2 + s.isHetero[i]!;
    let k = het[key]!;
    if (k === 255) {
      k = residueKind(s.residueNames[s.residueNameIndex[i]!]!, s.isHetero[i] === 1);
      het[key] = k;
    }
    out[i] = k;
  }
  return out;
}

export type ColorScheme = 'element' | 'chain' | 'residue' | 'bfactor';

export interface ColorAttributes {
  element: Uint8Array;
  chainIndex: Uint16Array | Uint32Array;
  residueKind: Uint8Array;
  bFactor: Float32Array;
}

/** Distinct chain colours, cycled by chain index. */
// prettier-ignore
export const CHAIN_PALETTE: readonly number[] = [
  0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f,
  0xbcbd22, 0x17becf, 0xaec7e8, 0xffbb78, 0x98df8a, 0xff9896, 0xc5b0d5, 0xc49c94,
  0xf7b6d2, 0xdbdb8d, 0x9edae5, 0x393b79, 0x637939, 0x8c6d31, 0x843c39, 0x7b4173,
];

/** Colour per residue class (index = class). */
// prettier-ignore
export const RESIDUE_KIND_COLORS: readonly number[] = [
  0xbebebe, // 0 other
  0xf2c14e, // 1 hydrophobic
  0x5fbf6f, // 2 polar
  0xe0453a, // 3 acidic
  0x3d6fe0, // 4 basic
  0xb07ad9, // 5 nucleic
  0x8fd3f5, // 6 water
  0xff66cc, // 7 ligand
];

function put(out: Uint8Array, i: number, rgb: number): void {
  const o = i * 4;
  out[o] = (rgb >> 16) & 255;
  out[o + 1] = (rgb >> 8) & 255;
  out[o + 2] = rgb & 255;
  out[o + 3] = 255;
}

/** Blue (low) - white - red (high). `t` in [0, 1]. */
export function blueWhiteRed(t: number): number {
  const u = Math.max(0, Math.min(1, t));
  if (u <= 0.5) {
    const g = Math.round(255 * (u * 2));
    return (g << 16) | (g << 8) | 255;
  }
  const g = Math.round(255 * (2 - u * 2));
  return (255 << 16) | (g << 8) | g;
}

/** RGBA per atom for a scheme; `out` (4 bytes per atom) is filled and returned when given. */
export function colorAtoms(scheme: ColorScheme, attrs: ColorAttributes, out?: Uint8Array): Uint8Array {
  const n = attrs.element.length;
  const rgba = out ?? new Uint8Array(n * 4);
  if (rgba.length < n * 4) throw new RangeError(`colorAtoms: out has ${rgba.length} bytes, need ${n * 4}`);
  switch (scheme) {
    case 'element': {
      const table = new Uint32Array(256);
      for (let z = 0; z < 256; z++) table[z] = cpkColor(z);
      for (let i = 0; i < n; i++) put(rgba, i, table[attrs.element[i]!]!);
      break;
    }
    case 'chain': {
      const p = CHAIN_PALETTE;
      for (let i = 0; i < n; i++) put(rgba, i, p[attrs.chainIndex[i]! % p.length]!);
      break;
    }
    case 'residue': {
      const p = RESIDUE_KIND_COLORS;
      for (let i = 0; i < n; i++) put(rgba, i, p[attrs.residueKind[i]!] ?? p[0]!);
      break;
    }
    case 'bfactor': {
      const b = attrs.bFactor;
      let lo = Infinity;
      let hi = -Infinity;
      for (let i = 0; i < n; i++) {
        const v = b[i]!;
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
      const span = hi - lo;
      for (let i = 0; i < n; i++) put(rgba, i, blueWhiteRed(span > 0 ? (b[i]! - lo) / span : 0.5));
      break;
    }
    default:
      throw new Error(`unknown colour scheme ${String(scheme)}`);
  }
  return rgba;
}
