/**
 * A surface into the mesh message (codec encodeMesh, 16-byte vertices): drawElements with u16
 * indices when they fit (≤ 65536 vertices) or u32, or drawArrays (3 vertices per triangle, no
 * index buffer). The quantization box is the vertices' bounding box.
 */
import { encodeMesh } from '@vizstream/codec';

export type MeshIndexMode = 'auto' | 'u16' | 'u32' | 'none';

export interface MeshArrays {
  positions: Float32Array;
  normals: Float32Array;
  /** RGBA per vertex */
  colors: Uint8Array;
  indices: Uint32Array;
}

export interface EncodedSurface {
  bytes: Uint8Array;
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
  /** vertices in the message (3 per triangle for drawArrays) */
  vertices: number;
  triangles: number;
  indexType: 'u16' | 'u32' | 'none';
}

export function vertexBox(p: Float32Array): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let a = 0; a < 3; a++) {
      const v = p[i + a]!;
      if (v < min[a]!) min[a] = v;
      if (v > max[a]!) max[a] = v;
    }
  }
  if (p.length === 0) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}

/** Unindexed copy: vertex k of the result is vertex indices[k] of the input. */
function expand(m: MeshArrays): MeshArrays {
  const n = m.indices.length;
  const positions = new Float32Array(3 * n);
  const normals = new Float32Array(3 * n);
  const colors = new Uint8Array(4 * n);
  for (let k = 0; k < n; k++) {
    const v = m.indices[k]!;
    positions.set(m.positions.subarray(3 * v, 3 * v + 3), 3 * k);
    normals.set(m.normals.subarray(3 * v, 3 * v + 3), 3 * k);
    colors.set(m.colors.subarray(4 * v, 4 * v + 4), 4 * k);
  }
  return { positions, normals, colors, indices: new Uint32Array(0) };
}

export function encodeSurfaceMesh(m: MeshArrays, index: MeshIndexMode = 'auto'): EncodedSurface {
  const V = m.positions.length / 3;
  const triangles = m.indices.length / 3;
  if (index === 'u16' && V > 65536) throw new RangeError(`${V} vertices do not fit u16 indices (at most 65536)`);
  const flat = index === 'none' ? expand(m) : m;
  const box = vertexBox(flat.positions);
  let indices: Uint16Array | Uint32Array | undefined;
  let indexType: EncodedSurface['indexType'] = 'none';
  if (index !== 'none') {
    const narrow = index === 'u16' || (index === 'auto' && V <= 65536);
    indices = narrow ? Uint16Array.from(m.indices) : m.indices;
    indexType = narrow ? 'u16' : 'u32';
  }
  const bytes = encodeMesh({ positions: flat.positions, normals: flat.normals, colors: flat.colors, indices, bboxMin: box.min, bboxMax: box.max });
  return { bytes, bboxMin: box.min, bboxMax: box.max, vertices: flat.positions.length / 3, triangles, indexType };
}
