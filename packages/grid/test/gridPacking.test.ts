import { describe, expect, it } from 'vitest';
import {
  buildGrid,
  FLOAT_EXACT_LIMIT,
  packAtomList,
  packAtoms,
  packAtomsQuantized,
  packCells,
  packColors,
  texelCoord,
  texture2DLayout,
} from '../src/index.ts';
import { randomAtoms } from './helpers.ts';

/** Float32 component `c` of texel `t` read byte by byte (little-endian), as the GPU sees the upload. */
function readTexel(data: Float32Array, t: number, c: number): number {
  return new DataView(data.buffer, data.byteOffset).getFloat32(16 * t + 4 * c, true);
}

/** What a NEAREST lookup at (u, v) returns: the texel index under that coordinate. */
function texelAt(u: number, v: number, width: number, height: number): number {
  return Math.floor(u * width) + width * Math.floor(v * height);
}

describe('texture2DLayout', () => {
  it('picks a power-of-two width near √count that fits', () => {
    for (const count of [0, 1, 2, 3, 5, 17, 100, 1000, 4097, 65536, 1_000_001]) {
      const l = texture2DLayout(count, 4096);
      expect(Math.log2(l.width) % 1).toBe(0);
      expect(l.width).toBeLessThanOrEqual(4096);
      expect(l.width * l.height).toBeGreaterThanOrEqual(Math.max(count, 1));
      expect(l.width * (l.height - 1)).toBeLessThan(Math.max(count, 1));
      expect(l.width).toBeGreaterThanOrEqual(Math.sqrt(count) - 1e-9);
      expect(l.width).toBeLessThanOrEqual(2 * Math.sqrt(Math.max(count, 1)));
      expect(l.count).toBe(count);
    }
    expect(texture2DLayout(10, 3, 8)).toEqual({ width: 2, height: 5, count: 10 });
    expect(() => texture2DLayout(10, 3)).toThrow(/do not fit a 2×3/);
    expect(texture2DLayout(100_000, 256, 1024)).toEqual({ width: 256, height: 391, count: 100_000 });
  });

  it('throws when the texels cannot fit', () => {
    expect(() => texture2DLayout(17, 4)).toThrow(/17 texels do not fit a 4×4 texture/);
    expect(() => texture2DLayout(-1, 4)).toThrow(/count/);
    expect(() => texture2DLayout(2.5, 4)).toThrow(/count/);
  });

  it('address translation lands on the centre of the right texel', () => {
    for (const count of [1, 7, 64, 1000, 33333]) {
      const l = texture2DLayout(count, 1 << 14);
      for (let t = 0; t < count; t += Math.max(1, Math.floor(count / 997))) {
        const [u, v] = texelCoord(t, l);
        expect(texelAt(u, v, l.width, l.height)).toBe(t);
        // Centre: half a texel from each edge.
        expect((u * l.width) % 1).toBeCloseTo(0.5, 9);
        expect((v * l.height) % 1).toBeCloseTo(0.5, 9);
      }
    }
  });
});

describe('WebGL1 packing', () => {
  const atoms = randomAtoms(300, 42);
  const grid = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { density: 5 });

  it('cells: two per texel, start/count in R,G and B,A', () => {
    const tex = packCells(grid.cells, 64);
    const nCells = grid.cells.length / 2;
    expect(tex.count).toBe(Math.ceil(nCells / 2));
    expect(tex.data.length).toBe(tex.width * tex.height * 4);
    for (let c = 0; c < nCells; c++) {
      const t = c >> 1, half = c & 1;
      expect(readTexel(tex.data, t, 2 * half)).toBe(grid.cells[2 * c]);
      expect(readTexel(tex.data, t, 2 * half + 1)).toBe(grid.cells[2 * c + 1]);
    }
    for (let i = grid.cells.length; i < tex.data.length; i++) expect(tex.data[i]).toBe(0);
  });

  it('atom list: four indices per texel', () => {
    const tex = packAtomList(grid.atomIndices, 64);
    expect(tex.count).toBe(Math.ceil(grid.atomIndices.length / 4));
    for (let e = 0; e < grid.atomIndices.length; e++) {
      expect(readTexel(tex.data, e >> 2, e & 3)).toBe(grid.atomIndices[e]);
    }
  });

  it('atoms: x, y, z, r per texel', () => {
    const tex = packAtoms(atoms.x, atoms.y, atoms.z, atoms.radii, 64);
    for (let i = 0; i < 300; i++) {
      expect(readTexel(tex.data, i, 0)).toBe(atoms.x[i]);
      expect(readTexel(tex.data, i, 1)).toBe(atoms.y[i]);
      expect(readTexel(tex.data, i, 2)).toBe(atoms.z[i]);
      expect(readTexel(tex.data, i, 3)).toBe(atoms.radii[i]);
    }
    expect(() => packAtoms(atoms.x, atoms.y, atoms.z.subarray(1), atoms.radii, 64)).toThrow(/length/);
  });

  it('atoms from quantized positions are dequantized to world coordinates', () => {
    const q = new Uint16Array([0, 65535, 32768, 65535, 0, 1]);
    const tex = packAtomsQuantized(q, [-10, 0, 5], [10, 4, 6], new Float32Array([1.5, 2]), 16);
    expect(readTexel(tex.data, 0, 0)).toBeCloseTo(-10, 5);
    expect(readTexel(tex.data, 0, 1)).toBeCloseTo(4, 5);
    expect(readTexel(tex.data, 0, 2)).toBeCloseTo(5 + 32768 / 65535, 5);
    expect(readTexel(tex.data, 0, 3)).toBe(1.5);
    expect(readTexel(tex.data, 1, 0)).toBeCloseTo(10, 5);
    expect(readTexel(tex.data, 1, 1)).toBeCloseTo(0, 5);
    expect(readTexel(tex.data, 1, 2)).toBeCloseTo(5 + 1 / 65535, 5);
    expect(() => packAtomsQuantized(q.subarray(1), [0, 0, 0], [1, 1, 1], new Float32Array(2), 16)).toThrow(/position components/);
  });

  it('colours: RGBA8 padded to the layout', () => {
    const colors = new Uint8Array(4 * 5).map((_, i) => i + 1);
    const tex = packColors(colors, 5, 16);
    expect([tex.width, tex.height]).toEqual([4, 2]);
    expect(Array.from(tex.data.subarray(0, 20))).toEqual(Array.from(colors));
    expect(Array.from(tex.data.subarray(20))).toEqual(new Array(12).fill(0));
    const exact = new Uint8Array(4 * 8);
    expect(packColors(exact, 8, 16).data).toBe(exact);
    expect(() => packColors(new Uint8Array(7), 2, 16)).toThrow(/need 4 per atom/);
  });

  it('refuses values float32 cannot hold exactly', () => {
    expect(() => packAtomList(new Uint32Array([1, FLOAT_EXACT_LIMIT]), 64)).toThrow(/2\^24/);
    expect(() => packCells(new Uint32Array([FLOAT_EXACT_LIMIT + 1, 1]), 64)).toThrow(/2\^24/);
    expect(() => packCells(new Uint32Array(3), 64)).toThrow(/odd/);
    expect(() => packAtomList(new Uint32Array([FLOAT_EXACT_LIMIT - 1]), 64)).not.toThrow();
  });
});
