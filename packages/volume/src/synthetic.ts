/**
 * Deterministic synthetic volumes: a sum of Gaussian blobs plus two octaves of smooth value noise
 * (Perlin-like lattice noise, smoothstep-interpolated), all from a seed. Positions are in unit
 * coordinates u = (i + 0.5) / n per axis, so any dims give the same picture at another resolution.
 * The field f is clamped to [0, 1] and stored as uint8 (round(255 f)), uint16 (round(65535 f)) or
 * float32 (f). `fillSyntheticSlab` writes z-slabs, so volumes larger than memory can be streamed
 * to a file slab by slab with identical results.
 */
import { allocate, makeVolume, type Vec3, type Volume, type VolumeData } from './model.ts';

export interface SyntheticSpec {
  dims: Vec3;
  seed?: number;
  /** Number of Gaussian blobs (default 12). */
  blobs?: number;
  /** Noise amplitude (default 0.15). */
  noise?: number;
  dtype?: 'uint8' | 'uint16' | 'float32';
  spacing?: Vec3;
}

/** mulberry32: a tiny seeded PRNG, uniform in [0, 1). */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

interface Field {
  blobs: { c: Vec3; s: number; a: number }[];
  noise: number;
  octaves: { f: number; amp: number; lattice: Float32Array }[];
}

function field(spec: SyntheticSpec): Field {
  const rnd = prng(spec.seed ?? 1);
  const blobs = [];
  for (let k = 0; k < (spec.blobs ?? 12); k++) {
    blobs.push({ c: [0.15 + 0.7 * rnd(), 0.15 + 0.7 * rnd(), 0.15 + 0.7 * rnd()] as Vec3, s: 0.03 + 0.12 * rnd(), a: 0.3 + 0.7 * rnd() });
  }
  const octaves = [
    { f: 6, amp: 1 },
    { f: 24, amp: 0.5 },
  ].map(({ f, amp }) => {
    const lattice = new Float32Array((f + 1) ** 3);
    for (let i = 0; i < lattice.length; i++) lattice[i] = rnd() * 2 - 1;
    return { f, amp, lattice };
  });
  return { blobs, noise: spec.noise ?? 0.15, octaves };
}

const smooth = (t: number) => t * t * (3 - 2 * t);

/** Per-axis lattice cell and smoothstep weight of each voxel coordinate, for one octave. */
function axisTable(f: number, n: number): { cell: Int32Array; t: Float64Array } {
  const cell = new Int32Array(n);
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const x = ((i + 0.5) / n) * f;
    const c = Math.min(f - 1, Math.floor(x));
    cell[i] = c;
    t[i] = smooth(x - c);
  }
  return { cell, t };
}

/** Writes voxels z in [z0, z1) into `out` (length nx·ny·(z1 − z0), x fastest). */
export function fillSyntheticSlab(spec: SyntheticSpec, z0: number, z1: number, out: VolumeData): void {
  const [nx, ny, nz] = spec.dims;
  const F = field(spec);
  const K = F.blobs.length;
  // Separable Gaussians: exp(-|p-c|²/2s²) = gx(x)·gy(y)·gz(z).
  const table = (n: number, axis: number) => {
    const t = new Float64Array(K * n);
    for (let k = 0; k < K; k++) {
      const b = F.blobs[k]!;
      for (let i = 0; i < n; i++) {
        const d = (i + 0.5) / n - b.c[axis]!;
        t[k * n + i] = Math.exp((-d * d) / (2 * b.s * b.s));
      }
    }
    return t;
  };
  const gx = table(nx, 0);
  const gy = table(ny, 1);
  const wz = new Float64Array(K);
  const wyz = new Float64Array(K);
  const top = out instanceof Uint8Array ? 255 : out instanceof Uint16Array ? 65535 : 0;
  const oct = F.octaves.map((o) => ({ ...o, n: o.f + 1, ax: axisTable(o.f, nx), ay: axisTable(o.f, ny), az: axisTable(o.f, nz) }));
  const noiseRow = new Float64Array(nx);
  let o = 0;
  for (let z = z0; z < z1; z++) {
    const w = (z + 0.5) / nz;
    for (let k = 0; k < K; k++) {
      const b = F.blobs[k]!;
      const d = w - b.c[2];
      wz[k] = b.a * Math.exp((-d * d) / (2 * b.s * b.s));
    }
    for (let y = 0; y < ny; y++) {
      for (let k = 0; k < K; k++) wyz[k] = wz[k]! * gy[k * ny + y]!;
      noiseRow.fill(0);
      if (F.noise !== 0) {
        for (const q of oct) {
          // Bilinear in y, z once per row, then linear in x per voxel.
          const L = q.lattice;
          const n = q.n;
          const j = q.ay.cell[y]!;
          const k = q.az.cell[z]!;
          const ty = q.ay.t[y]!;
          const tz = q.az.t[z]!;
          const amp = (F.noise * q.amp) / 3;
          const r00 = n * (j + n * k);
          const r10 = n * (j + 1 + n * k);
          const r01 = n * (j + n * (k + 1));
          const r11 = n * (j + 1 + n * (k + 1));
          for (let x = 0; x < nx; x++) {
            const i = q.ax.cell[x]!;
            const tx = q.ax.t[x]!;
            const a0 = L[r00 + i]! * (1 - ty) * (1 - tz) + L[r10 + i]! * ty * (1 - tz) + L[r01 + i]! * (1 - ty) * tz + L[r11 + i]! * ty * tz;
            const a1 = L[r00 + i + 1]! * (1 - ty) * (1 - tz) + L[r10 + i + 1]! * ty * (1 - tz) + L[r01 + i + 1]! * (1 - ty) * tz + L[r11 + i + 1]! * ty * tz;
            noiseRow[x]! += amp * (a0 + (a1 - a0) * tx);
          }
        }
      }
      const base = F.noise / 2;
      for (let x = 0; x < nx; x++) {
        let f = base + noiseRow[x]!;
        for (let k = 0; k < K; k++) f += wyz[k]! * gx[k * nx + x]!;
        f = f < 0 ? 0 : f > 1 ? 1 : f;
        out[o++] = top === 0 ? f : Math.round(f * top);
      }
    }
  }
}

export function syntheticVolume(spec: SyntheticSpec): Volume {
  const [nx, ny, nz] = spec.dims;
  const dtype = spec.dtype ?? 'uint8';
  const data = allocate(dtype, nx * ny * nz);
  fillSyntheticSlab(spec, 0, nz, data);
  return makeVolume({
    name: `synthetic_${nx}x${ny}x${nz}_${dtype}`,
    format: 'synthetic',
    dims: [nx, ny, nz],
    dtype,
    spacing: spec.spacing ?? [1, 1, 1],
    origin: [0, 0, 0],
    data,
  });
}
