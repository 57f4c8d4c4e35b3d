/**
 * A dense turbulent field for benchmarks: no empty space, detail at every scale. Turbulence in
 * the Perlin sense, the sum over octaves o = 0 … O−1 of |n_o(u)| · 2^−o, where n_o is smooth value
 * noise (random lattice values in [−1, 1] on a (f_o + 1)³ lattice, f_o = base · 2^o,
 * smoothstep-interpolated), all from a seed. Coordinates are unit coordinates u = (i + 0.5) / n
 * per axis, as in synthetic.ts. The field is t = Σ |n_o| 2^−o / Σ 2^−o, stored as
 * f = clamp(gain · t, 0, 1) in uint8 (round(255 f)), uint16 (round(65535 f)) or float32 (f).
 * `fillTurbulentSlab` writes z-slabs, so 1024³ is streamed to a file slab by slab; every slab is
 * independent of the slab size. `turbulentValue` is the same field at one voxel (for tests).
 */
import { prng } from './synthetic.ts';
import type { Vec3, VolumeData } from './model.ts';

export interface TurbulentSpec {
  dims: Vec3;
  seed?: number;
  /** Octaves (default 5). */
  octaves?: number;
  /** Lattice cells per axis of the first octave (default 4). */
  base?: number;
  /** Contrast (default 1.8). */
  gain?: number;
}

interface Octave { f: number; amp: number; lattice: Float32Array }

function octaves(spec: TurbulentSpec): { list: Octave[]; norm: number; gain: number } {
  const rnd = prng((spec.seed ?? 1) ^ 0x7a3b);
  const list: Octave[] = [];
  let norm = 0;
  for (let o = 0; o < (spec.octaves ?? 5); o++) {
    const f = (spec.base ?? 4) << o;
    const lattice = new Float32Array((f + 1) ** 3);
    for (let i = 0; i < lattice.length; i++) lattice[i] = rnd() * 2 - 1;
    const amp = 2 ** -o;
    norm += amp;
    list.push({ f, amp, lattice });
  }
  return { list, norm, gain: spec.gain ?? 1.8 };
}

const smooth = (t: number) => t * t * (3 - 2 * t);

function cellOf(i: number, n: number, f: number): { c: number; t: number } {
  const x = ((i + 0.5) / n) * f;
  const c = Math.min(f - 1, Math.floor(x));
  return { c, t: smooth(x - c) };
}

function store(f: number, top: number): number {
  return top === 0 ? f : Math.round(f * top);
}

function topOf(out: VolumeData): number {
  return out instanceof Uint8Array ? 255 : out instanceof Uint16Array ? 65535 : 0;
}

/** Writes voxels z in [z0, z1) into `out` (length nx·ny·(z1 − z0), x fastest). */
export function fillTurbulentSlab(spec: TurbulentSpec, z0: number, z1: number, out: VolumeData): void {
  const [nx, ny, nz] = spec.dims;
  const O = octaves(spec);
  const top = topOf(out);
  const ax = O.list.map((q) => {
    const cell = new Int32Array(nx);
    const t = new Float64Array(nx);
    for (let x = 0; x < nx; x++) {
      const r = cellOf(x, nx, q.f);
      cell[x] = r.c;
      t[x] = r.t;
    }
    return { cell, t, col: new Float64Array(q.f + 1) };
  });
  const acc = new Float64Array(nx);
  let o = 0;
  for (let z = z0; z < z1; z++) {
    for (let y = 0; y < ny; y++) {
      acc.fill(0);
      O.list.forEach((q, qi) => {
        // Bilinear in y and z once per lattice column, then one lerp in x per voxel.
        const n = q.f + 1;
        const cy = cellOf(y, ny, q.f);
        const cz = cellOf(z, nz, q.f);
        const L = q.lattice;
        const r00 = n * (cy.c + n * cz.c);
        const r10 = n * (cy.c + 1 + n * cz.c);
        const r01 = n * (cy.c + n * (cz.c + 1));
        const r11 = n * (cy.c + 1 + n * (cz.c + 1));
        const w00 = (1 - cy.t) * (1 - cz.t), w10 = cy.t * (1 - cz.t), w01 = (1 - cy.t) * cz.t, w11 = cy.t * cz.t;
        const a = ax[qi]!;
        const col = a.col;
        for (let i = 0; i < n; i++) col[i] = L[r00 + i]! * w00 + L[r10 + i]! * w10 + L[r01 + i]! * w01 + L[r11 + i]! * w11;
        for (let x = 0; x < nx; x++) {
          const i = a.cell[x]!;
          const v = col[i]! + (col[i + 1]! - col[i]!) * a.t[x]!;
          acc[x]! += q.amp * Math.abs(v);
        }
      });
      const k = O.gain / O.norm;
      for (let x = 0; x < nx; x++) {
        const f = Math.min(1, acc[x]! * k);
        out[o++] = store(f, top);
      }
    }
  }
}

/** The field's value f ∈ [0, 1] at voxel (x, y, z), computed directly (trilinear form). */
export function turbulentValue(spec: TurbulentSpec, x: number, y: number, z: number): number {
  const [nx, ny, nz] = spec.dims;
  const O = octaves(spec);
  let sum = 0;
  for (const q of O.list) {
    const n = q.f + 1;
    const cx = cellOf(x, nx, q.f), cy = cellOf(y, ny, q.f), cz = cellOf(z, nz, q.f);
    let v = 0;
    for (let dz = 0; dz < 2; dz++) for (let dy = 0; dy < 2; dy++) for (let dx = 0; dx < 2; dx++) {
      const w = (dx ? cx.t : 1 - cx.t) * (dy ? cy.t : 1 - cy.t) * (dz ? cz.t : 1 - cz.t);
      v += w * q.lattice[cx.c + dx + n * (cy.c + dy + n * (cz.c + dz))]!;
    }
    sum += q.amp * Math.abs(v);
  }
  return Math.min(1, (sum * O.gain) / O.norm);
}
