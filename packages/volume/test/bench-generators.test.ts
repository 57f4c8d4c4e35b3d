/** The benchmark volume generators: slab-wise output equals a direct computation per voxel. */
import { describe, expect, it } from 'vitest';
import { AtomDensity, fillTurbulentSlab, turbulentValue, type TurbulentSpec } from '../src/index.ts';

function slabs(dims: [number, number, number], slabZ: number, fill: (z0: number, z1: number, out: Float32Array | Uint8Array) => void, type: 'f32' | 'u8'): Float32Array | Uint8Array {
  const n = dims[0] * dims[1] * dims[2];
  const all = type === 'f32' ? new Float32Array(n) : new Uint8Array(n);
  for (let z = 0; z < dims[2]; z += slabZ) {
    const z1 = Math.min(dims[2], z + slabZ);
    const part = type === 'f32' ? new Float32Array(dims[0] * dims[1] * (z1 - z)) : new Uint8Array(dims[0] * dims[1] * (z1 - z));
    fill(z, z1, part);
    all.set(part, z * dims[0] * dims[1]);
  }
  return all;
}

describe('turbulent field', () => {
  const spec: TurbulentSpec = { dims: [13, 9, 7], seed: 3, octaves: 4, base: 2 };
  it('matches the trilinear formula at every voxel, whatever the slab size', () => {
    const a = slabs(spec.dims, 2, (z0, z1, o) => fillTurbulentSlab(spec, z0, z1, o), 'f32');
    const b = slabs(spec.dims, 7, (z0, z1, o) => fillTurbulentSlab(spec, z0, z1, o), 'f32');
    expect(Array.from(a)).toEqual(Array.from(b));
    let i = 0;
    for (let z = 0; z < 7; z++) for (let y = 0; y < 9; y++) for (let x = 0; x < 13; x++) expect(a[i++]).toBeCloseTo(turbulentValue(spec, x, y, z), 5);
  });
  it('is dense (no empty space), deterministic and seed-dependent; uint8 = round(255 f)', () => {
    const big: TurbulentSpec = { dims: [32, 32, 16], seed: 1 };
    const u8 = slabs(big.dims, 5, (z0, z1, o) => fillTurbulentSlab(big, z0, z1, o), 'u8');
    const again = slabs(big.dims, 16, (z0, z1, o) => fillTurbulentSlab(big, z0, z1, o), 'u8');
    expect(Buffer.from(u8 as Uint8Array).equals(Buffer.from(again as Uint8Array))).toBe(true);
    const zeros = (u8 as Uint8Array).filter((v) => v === 0).length;
    expect(zeros / u8.length).toBeLessThan(0.05);
    expect(u8[100]).toBe(Math.round(255 * turbulentValue(big, 100 % 32, Math.floor(100 / 32), 0)));
    const other = slabs(big.dims, 16, (z0, z1, o) => fillTurbulentSlab({ ...big, seed: 2 }, z0, z1, o), 'u8');
    expect(Buffer.from(u8 as Uint8Array).equals(Buffer.from(other as Uint8Array))).toBe(false);
  });
});

describe('atom density', () => {
  const atoms = {
    x: Float32Array.from([0, 3.1, -2, 8, 8.5]),
    y: Float32Array.from([0, 1, 2.5, -4, -3]),
    z: Float32Array.from([0, -1, 4, 6, 9.5]),
    radius: Float32Array.from([1.7, 1.55, 1.52, 1.8, 1.2]),
  };
  it('slab by slab equals the plain sum over atoms at every grid point', () => {
    const d = new AtomDensity(atoms, { voxel: 1.3 });
    const [nx, ny, nz] = d.grid.dims;
    expect(nx * ny * nz).toBeGreaterThan(1000);
    const a = slabs(d.grid.dims, 3, (z0, z1, o) => d.fillSlab(z0, z1, o), 'f32');
    const b = slabs(d.grid.dims, nz, (z0, z1, o) => d.fillSlab(z0, z1, o), 'f32');
    expect(Array.from(a)).toEqual(Array.from(b));
    let i = 0, max = 0;
    for (let z = 0; z < nz; z++) for (let y = 0; y < ny; y++) for (let x = 0; x < nx; x++) {
      const want = d.value(x, y, z);
      max = Math.max(max, Math.abs(a[i++]! - want));
    }
    expect(max).toBeLessThan(1e-6);
    // The border is empty (the box is padded by the cut-off), an atom centre is dense.
    expect(a[0]).toBe(0);
    expect(Math.max(...a)).toBeGreaterThan(0.3);
  });
  it('target dims fit the padded box with an isotropic voxel', () => {
    const d = new AtomDensity(atoms, { dims: [24, 24, 24] });
    expect(d.grid.dims).toEqual([24, 24, 24]);
    const lo = [-2, -4, -1], hi = [8.5, 2.5, 9.5];
    for (let a = 0; a < 3; a++) {
      expect(d.grid.origin[a]).toBeLessThan(lo[a]!);
      expect(d.grid.origin[a]! + 24 * d.grid.voxel).toBeGreaterThan(hi[a]!);
    }
    const u8 = slabs(d.grid.dims, 5, (z0, z1, o) => d.fillSlab(z0, z1, o), 'u8');
    const f = slabs(d.grid.dims, 24, (z0, z1, o) => d.fillSlab(z0, z1, o), 'f32');
    for (let i = 0; i < u8.length; i += 97) expect(u8[i]).toBe(Math.round(255 * f[i]!));
  });
});
