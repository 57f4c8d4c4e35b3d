/**
 * Small volumes the e2e server serves from a temporary root: a smooth synthetic field (two
 * Gaussian blobs inside a thin shell, 48×40×36 u8, x fastest) and a corrupt raw file whose size
 * does not match the dims in its name (the server answers 422). Plus a probe structure for the
 * combined scene: two clusters of caesium atoms (r = 3.43 Å) on the line of sight through the
 * blobs (the volume's box is [−0.5, 47.5] × [−0.5, 39.5] × [−0.5, 35.5] Å: spacing 1, origin 0),
 * one in front of the box (z = 70), one behind it (z = −36).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

export const SYNTHETIC_VOLUME = 'blobs_48x40x36_uint8.raw';
export const CORRUPT_VOLUME = 'corrupt_32x32x32_uint8.raw';
export const PROBE_STRUCTURE = 'blobs-probe.pdb';
/** The shared chest CT and its voxel size in mm (../shared/data/README.md), given to the server with --raw-spacing. */
export const LIDC_CT = 'lidc2_256x256x133_uint8.raw.gz';
export const LIDC_SPACING: [number, number, number] = [1.40625, 1.40625, 2.5];
/**
 * A 12-bit uint16 volume (32³, value range 0 … 4095 from two corner voxels) whose halves differ by
 * less than one 8-bit step: x < 16 holds 990, x ≥ 16 holds 1002 (both 62 of 255 at 8 bits,
 * 15843 and 16035 of 65535 at 16 bits).
 */
export const STEPS16_VOLUME = 'steps16_32x32x32_uint16.raw';

export function steps16(): Uint16Array {
  const n = 32;
  const out = new Uint16Array(n * n * n);
  for (let z = 0; z < n; z++) for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) out[x + n * (y + n * z)] = x < 16 ? 990 : 1002;
  out[0] = 0;
  out[out.length - 1] = 4095;
  return out;
}
/** Centres of the probe's clusters (Å). */
export const PROBE_FRONT: [number, number, number] = [14, 20, 70];
export const PROBE_BEHIND: [number, number, number] = [34, 20, -36];

/** PDB text: 3 × 3 caesium atoms 2.5 Å apart (in x and y) around each cluster centre. */
export function probePdb(): string {
  const lines: string[] = [];
  let n = 0;
  const f = (v: number) => v.toFixed(3).padStart(8);
  for (const [chain, c] of [['A', PROBE_FRONT], ['B', PROBE_BEHIND]] as const)
    for (let dy = -1; dy <= 1; dy++)
      for (let dx = -1; dx <= 1; dx++) {
        n++;
        lines.push(`HETATM${String(n).padStart(5)} CS    CS ${chain}${String(n).padStart(4)}    ${f(c[0] + 2.5 * dx)}${f(c[1] + 2.5 * dy)}${f(c[2])}  1.00  0.00          CS`);
      }
  return `${lines.join('\n')}\nEND\n`;
}

export function syntheticBlobs(nx = 48, ny = 40, nz = 36): Uint8Array {
  const out = new Uint8Array(nx * ny * nz);
  const blobs = [
    { c: [0.35, 0.45, 0.5], s: 0.12, a: 230 },
    { c: [0.68, 0.55, 0.45], s: 0.09, a: 160 },
  ];
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++) {
        const p = [(x + 0.5) / nx, (y + 0.5) / ny, (z + 0.5) / nz];
        let v = 0;
        for (const b of blobs) {
          const d2 = (p[0]! - b.c[0]!) ** 2 + (p[1]! - b.c[1]!) ** 2 + (p[2]! - b.c[2]!) ** 2;
          v += b.a * Math.exp(-d2 / (2 * b.s * b.s));
        }
        const r = Math.hypot(p[0]! - 0.5, p[1]! - 0.5, p[2]! - 0.5);
        v += 90 * Math.exp(-(((r - 0.42) / 0.025) ** 2));
        out[x + nx * (y + ny * z)] = Math.min(255, Math.round(v));
      }
  return out;
}

/** Writes both volumes into `dir` (created). */
export function writeVolumeFixtures(dir: string): void {
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, SYNTHETIC_VOLUME), syntheticBlobs());
  writeFileSync(join(dir, CORRUPT_VOLUME), new Uint8Array(1000));
  writeFileSync(join(dir, PROBE_STRUCTURE), probePdb());
  const s16 = steps16();
  writeFileSync(join(dir, STEPS16_VOLUME), new Uint8Array(s16.buffer, s16.byteOffset, s16.byteLength));
}
