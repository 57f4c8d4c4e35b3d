import { describe, expect, it } from 'vitest';
import { decodeMesh, meshAttributes, quantizationError } from '@vizstream/codec';
import { computeSurface, encodeSurfaceMesh, NearestAtom, type MeshArrays } from '../src/index.ts';
import { randomAtoms, rng } from './helpers.ts';

function meshOf(n: number, seed: number, spacing = 0.5): MeshArrays {
  const m = computeSurface(randomAtoms(n, seed, 10), { spacing });
  const colors = new Uint8Array((4 * m.positions.length) / 3);
  for (let v = 0; v < colors.length / 4; v++) colors.set([m.nearestAtom[v]! * 10, 20, 30, 255], 4 * v);
  return { positions: m.positions, normals: m.normals, colors, indices: m.indices };
}

describe('encodeSurfaceMesh', () => {
  it('decodes within the quantization error, with the normals and colours given', () => {
    const m = meshOf(12, 5);
    const e = encodeSurfaceMesh(m);
    const msg = decodeMesh(e.bytes);
    expect(msg.vertexCount).toBe(m.positions.length / 3);
    expect(e.indexType).toBe('u16');
    expect(msg.indices).toBeInstanceOf(Uint16Array);
    expect(Array.from(msg.indices!)).toEqual(Array.from(m.indices));
    const back = meshAttributes(msg);
    const err = quantizationError(e.bboxMin, e.bboxMax);
    for (let i = 0; i < m.positions.length; i++) {
      const a = i % 3;
      expect(Math.abs(back.positions[i]! - m.positions[i]!)).toBeLessThanOrEqual(err[a]! + 1e-5);
      expect(Math.abs(back.normals[i]! - m.normals[i]!)).toBeLessThan(1e-3);
    }
    expect(back.colors).toEqual(m.colors);
    expect(e.bytes.length).toBe(80 + 16 * msg.vertexCount + Math.ceil((2 * m.indices.length) / 4) * 4);
  });

  it('u32 on request and the drawArrays variant', () => {
    const m = meshOf(6, 9);
    const wide = encodeSurfaceMesh(m, 'u32');
    expect(decodeMesh(wide.bytes).indices).toBeInstanceOf(Uint32Array);
    const flat = encodeSurfaceMesh(m, 'none');
    const msg = decodeMesh(flat.bytes);
    expect(msg.indices).toBeUndefined();
    expect(msg.vertexCount).toBe(m.indices.length);
    expect(flat.triangles).toBe(m.indices.length / 3);
    const back = meshAttributes(msg);
    const err = quantizationError(flat.bboxMin, flat.bboxMax);
    for (let k = 0; k < m.indices.length; k++) {
      const v = m.indices[k]!;
      for (let a = 0; a < 3; a++) expect(Math.abs(back.positions[3 * k + a]! - m.positions[3 * v + a]!)).toBeLessThanOrEqual(err[a]! + 1e-5);
    }
  });

  it('switches to u32 above 65536 vertices and refuses u16 then', () => {
    const strip = (V: number): MeshArrays => ({
      positions: Float32Array.from({ length: 3 * V }, (_, i) => i % 97),
      normals: Float32Array.from({ length: 3 * V }, (_, i) => (i % 3 === 2 ? 1 : 0)),
      colors: new Uint8Array(4 * V),
      indices: Uint32Array.from({ length: 3 * (V - 2) }, (_, i) => Math.floor(i / 3) + (i % 3)),
    });
    const m = strip(65537);
    const e = encodeSurfaceMesh(m);
    expect(e.indexType).toBe('u32');
    expect(decodeMesh(e.bytes).indices![3 * 65535 - 1]).toBe(65536);
    expect(encodeSurfaceMesh(strip(65536)).indexType).toBe('u16');
    expect(() => encodeSurfaceMesh(m, 'u16')).toThrow(/u16/);
  });

  it('is byte-for-byte deterministic', () => {
    expect(encodeSurfaceMesh(meshOf(20, 1)).bytes).toEqual(encodeSurfaceMesh(meshOf(20, 1)).bytes);
  });
});

describe('NearestAtom', () => {
  it('agrees with brute force (distance to the atom surface)', () => {
    const a = randomAtoms(300, 8, 30);
    const finder = new NearestAtom(a);
    const next = rng(99);
    for (let q = 0; q < 500; q++) {
      const p = [next() * 40 - 5, next() * 40 - 5, next() * 40 - 5] as const;
      let best = -1;
      let score = Infinity;
      for (let i = 0; i < 300; i++) {
        const s = Math.hypot(a.x[i]! - p[0], a.y[i]! - p[1], a.z[i]! - p[2]) - a.radius[i]!;
        if (s < score) {
          score = s;
          best = i;
        }
      }
      const got = finder.query(p[0], p[1], p[2]);
      const gotScore = Math.hypot(a.x[got]! - p[0], a.y[got]! - p[1], a.z[got]! - p[2]) - a.radius[got]!;
      expect(gotScore).toBeCloseTo(score, 5);
      if (Math.abs(gotScore - score) > 1e-9) expect(got).toBe(best);
    }
  });
});
