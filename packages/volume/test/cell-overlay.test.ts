/**
 * 3pqr's X-ray map (γ = 120°) overlays its model: the densest voxels inside the model's box,
 * placed with the map's voxelToWorld, lie on atoms of 3pqr.pdb (the map's box is larger than the
 * model and also holds density of symmetry mates, hence the restriction to the model's box), and
 * the atoms sit on high density; the axis-aligned approximation (spacing / origin) fails both.
 * Skipped, with a message, when ../shared/data is absent.
 */
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { applyAffine, orthogonalAffine, readVolume, volumeAffine, type Affine3x4, type Volume } from '../src/index.ts';

const DATA = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../../shared/data');
const MAP = path.join(DATA, 'volumes/3pqr.ccp4.gz');
const PDB = path.join(DATA, 'structures/3pqr.pdb');
const HAS = existsSync(MAP) && existsSync(PDB);
if (!HAS) console.warn(`[packages/volume tests] ${MAP} or ${PDB} absent: the 3pqr map/model overlay check is skipped`);

function atoms(text: string): Float64Array {
  const out: number[] = [];
  for (const line of text.split('\n')) {
    if (line.startsWith('ENDMDL')) break;
    if (line.startsWith('ATOM  ') || line.startsWith('HETATM')) out.push(Number(line.slice(30, 38)), Number(line.slice(38, 46)), Number(line.slice(46, 54)));
  }
  return Float64Array.from(out);
}

function box(xyz: Float64Array): { lo: number[]; hi: number[] } {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let a = 0; a < xyz.length; a += 3)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k]!, xyz[a + k]!);
      hi[k] = Math.max(hi[k]!, xyz[a + k]!);
    }
  return { lo, hi };
}

/** Indices of the `n` densest voxels whose centres (placed with `m`) fall inside the box. */
function densestInside(v: Volume, m: Affine3x4, n: number, b: { lo: number[]; hi: number[] }): number[] {
  const [nx, ny] = v.dims;
  const idx: number[] = [];
  for (let i = 0; i < v.data.length; i++) {
    const p = applyAffine(m, [i % nx, Math.floor(i / nx) % ny, Math.floor(i / (nx * ny))]);
    if (p.every((x, k) => x >= b.lo[k]! && x <= b.hi[k]!)) idx.push(i);
  }
  idx.sort((a, c) => v.data[c]! - v.data[a]!);
  return idx.slice(0, n);
}

/** Share of the atoms whose nearest voxel (placed with `m`) is above mean + 1σ of the map. */
function atomsOnDensity(v: Volume, m: Affine3x4, xyz: Float64Array): number {
  let sum = 0;
  let sq = 0;
  for (let i = 0; i < v.data.length; i++) {
    sum += v.data[i]!;
    sq += v.data[i]! ** 2;
  }
  const mean = sum / v.data.length;
  const threshold = mean + Math.sqrt(sq / v.data.length - mean * mean);
  // Inverse of the 3 × 3 part (Cramer) for world → voxel index.
  const [a, b, c, , d, e, f, , g, h, k] = m;
  const det = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
  const inv = [(e * k - f * h) / det, (c * h - b * k) / det, (b * f - c * e) / det, (f * g - d * k) / det, (a * k - c * g) / det, (c * d - a * f) / det, (d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det];
  const [nx, ny, nz] = v.dims;
  let on = 0;
  for (let t = 0; t < xyz.length; t += 3) {
    const w = [xyz[t]! - m[3], xyz[t + 1]! - m[7], xyz[t + 2]! - m[11]];
    const ijk = [0, 1, 2].map((r) => Math.round(inv[3 * r]! * w[0]! + inv[3 * r + 1]! * w[1]! + inv[3 * r + 2]! * w[2]!));
    const [i, j, l] = ijk as [number, number, number];
    if (i < 0 || j < 0 || l < 0 || i >= nx || j >= ny || l >= nz) continue;
    if (v.data[i + nx * (j + ny * l)]! > threshold) on++;
  }
  return on / (xyz.length / 3);
}

/** Share of the voxels within `cutoff` Å of an atom. */
function shareNearAtoms(v: Volume, m: Affine3x4, voxels: number[], xyz: Float64Array, cutoff: number): number {
  const [nx, ny] = v.dims;
  let near = 0;
  for (const i of voxels) {
    const p = applyAffine(m, [i % nx, Math.floor(i / nx) % ny, Math.floor(i / (nx * ny))]);
    let best = Infinity;
    for (let a = 0; a < xyz.length; a += 3) {
      const d = (xyz[a]! - p[0]) ** 2 + (xyz[a + 1]! - p[1]) ** 2 + (xyz[a + 2]! - p[2]) ** 2;
      if (d < best) best = d;
    }
    if (best <= cutoff * cutoff) near++;
  }
  return near / voxels.length;
}

describe.skipIf(!HAS)('3pqr map on its model', () => {
  it('the 1000 densest voxels in the model box lie within 2 Å of an atom with the cell matrix, not without it', () => {
    const v = readVolume(new Uint8Array(readFileSync(MAP)), '3pqr.ccp4.gz');
    expect(v.voxelToWorld, 'a γ = 120° cell carries a voxel-to-world matrix').toBeDefined();
    const xyz = atoms(readFileSync(PDB, 'utf8'));
    expect(xyz.length / 3).toBe(2904);
    const b = box(xyz);
    const report: string[] = [];
    const share = (name: string, m: Affine3x4) => {
      const near = shareNearAtoms(v, m, densestInside(v, m, 1000, b), xyz, 2);
      const on = atomsOnDensity(v, m, xyz);
      report.push(`${name}: ${(100 * near).toFixed(1)}% of the densest voxels within 2 Å of an atom, ${(100 * on).toFixed(1)}% of the atoms on density > mean + 1σ`);
      return { near, on };
    };
    const sheared = share('cell matrix', volumeAffine(v));
    const axisAligned = share('axis-aligned', orthogonalAffine(v.spacing, v.origin));
    console.log(`3pqr: ${report.join('; ')}`);
    expect(sheared.near).toBeGreaterThan(0.75);
    expect(sheared.on).toBeGreaterThan(0.8);
    // Inside the model's box, voxels are often near some atom by chance: the wrong placement scores
    // clearly lower, and far fewer atoms sit on its density.
    expect(axisAligned.near).toBeLessThan(sheared.near - 0.1);
    expect(axisAligned.on).toBeLessThan(0.5);
  });
});
