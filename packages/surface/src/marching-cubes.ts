/**
 * Marching cubes over a density grid: iso-surface with shared vertices (one per crossed grid edge,
 * through a two-layer edge-vertex cache), triangles wound counter-clockwise seen from outside
 * (outside = density below the iso level), and per-vertex normals = -∇ρ (central differences at
 * the edge's two grid points, interpolated along the edge), unit length.
 * Tables: mc-tables.ts. Output is deterministic (a fixed scan order, no hashing).
 */
import type { DensityGrid } from './density.ts';
import { gradientAt } from './gradient.ts';
import { GrowableF32, GrowableU32 } from './growable.ts';
import { EDGE_AXIS, EDGE_CORNERS, TRI_EDGES, TRI_OFFSETS } from './mc-tables.ts';

export interface IsoSurface {
  /** xyz per vertex, Å */
  positions: Float32Array;
  /** unit outward normal per vertex */
  normals: Float32Array;
  /** 3 vertex indices per triangle */
  indices: Uint32Array;
}

const CORNER_OFFSET = [0, 1, 2, 3, 4, 5, 6, 7].map((c) => [c & 1, (c >> 1) & 1, (c >> 2) & 1] as const);

export function marchingCubes(g: DensityGrid, iso: number): IsoSurface {
  const [nx, ny, nz] = g.dims;
  const v = g.values;
  const h = g.spacing;
  const [ox, oy, oz] = g.origin;
  const plane = nx * ny;
  const positions = new GrowableF32();
  const normals = new GrowableF32();
  const indices = new GrowableU32();
  // x and y edges on the cube layer's bottom (0) and top (1) planes, z edges of the layer
  let xBottom = new Int32Array(plane).fill(-1);
  let xTop = new Int32Array(plane).fill(-1);
  let yBottom = new Int32Array(plane).fill(-1);
  let yTop = new Int32Array(plane).fill(-1);
  const zLayer = new Int32Array(plane);
  const g0 = new Float64Array(3);
  const g1 = new Float64Array(3);

  const vertex = (i: number, j: number, k: number, axis: number): number => {
    const a = (k * ny + j) * nx + i;
    const b = a + (axis === 0 ? 1 : axis === 1 ? nx : plane);
    const va = v[a]!;
    const t = (iso - va) / (v[b]! - va);
    positions.push3(ox + (i + (axis === 0 ? t : 0)) * h, oy + (j + (axis === 1 ? t : 0)) * h, oz + (k + (axis === 2 ? t : 0)) * h);
    gradientAt(g, i, j, k, g0);
    gradientAt(g, i + (axis === 0 ? 1 : 0), j + (axis === 1 ? 1 : 0), k + (axis === 2 ? 1 : 0), g1);
    let nxv = -(g0[0]! + t * (g1[0]! - g0[0]!));
    let nyv = -(g0[1]! + t * (g1[1]! - g0[1]!));
    let nzv = -(g0[2]! + t * (g1[2]! - g0[2]!));
    const len = Math.hypot(nxv, nyv, nzv);
    if (len > 0) {
      nxv /= len;
      nyv /= len;
      nzv /= len;
    } else {
      // flat density along the edge (not seen in practice): point from inside to outside along the edge
      nxv = axis === 0 ? Math.sign(va - iso) : 0;
      nyv = axis === 1 ? Math.sign(va - iso) : 0;
      nzv = axis === 2 ? Math.sign(va - iso) : 0;
    }
    normals.push3(nxv, nyv, nzv);
    return positions.length / 3 - 1;
  };

  for (let k = 0; k < nz - 1; k++) {
    zLayer.fill(-1);
    for (let j = 0; j < ny - 1; j++) {
      const row = (k * ny + j) * nx;
      for (let i = 0; i < nx - 1; i++) {
        const b = row + i;
        const config =
          (v[b]! > iso ? 1 : 0) |
          (v[b + 1]! > iso ? 2 : 0) |
          (v[b + nx]! > iso ? 4 : 0) |
          (v[b + nx + 1]! > iso ? 8 : 0) |
          (v[b + plane]! > iso ? 16 : 0) |
          (v[b + plane + 1]! > iso ? 32 : 0) |
          (v[b + plane + nx]! > iso ? 64 : 0) |
          (v[b + plane + nx + 1]! > iso ? 128 : 0);
        if (config === 0 || config === 255) continue;
        for (let t = TRI_OFFSETS[config]!, end = TRI_OFFSETS[config + 1]!; t < end; t++) {
          const e = TRI_EDGES[t]!;
          const axis = EDGE_AXIS[e]!;
          const o = CORNER_OFFSET[EDGE_CORNERS[e]![0]]!;
          const ci = i + o[0];
          const cj = j + o[1];
          const slot = cj * nx + ci;
          let cache: Int32Array;
          if (axis === 2) cache = zLayer;
          else if (axis === 0) cache = o[2] === 0 ? xBottom : xTop;
          else cache = o[2] === 0 ? yBottom : yTop;
          let id = cache[slot]!;
          if (id < 0) {
            id = vertex(ci, cj, k + o[2], axis);
            cache[slot] = id;
          }
          indices.push(id);
        }
      }
    }
    [xBottom, xTop] = [xTop, xBottom.fill(-1)];
    [yBottom, yTop] = [yTop, yBottom.fill(-1)];
  }
  return { positions: positions.finish(), normals: normals.finish(), indices: indices.finish() };
}
