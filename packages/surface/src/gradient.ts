/**
 * Density gradient at grid points by central differences (one-sided on the grid's faces). Along a
 * grid edge the marching-cubes vertex interpolates the gradients of the edge's two grid points
 * linearly, which is what trilinear interpolation of the gradient field reduces to on an edge.
 */
import type { DensityGrid } from './density.ts';

/** Gradient at grid point (i, j, k) into out[o..o+2] (units: density per Å). */
export function gradientAt(g: DensityGrid, i: number, j: number, k: number, out: Float64Array, o = 0): void {
  const nx = g.dims[0];
  const ny = g.dims[1];
  const nz = g.dims[2];
  const v = g.values;
  const plane = nx * ny;
  const c = (k * ny + j) * nx + i;
  const inv = 1 / g.spacing;
  const xl = i > 0 ? 1 : 0;
  const xh = i < nx - 1 ? 1 : 0;
  const yl = j > 0 ? nx : 0;
  const yh = j < ny - 1 ? nx : 0;
  const zl = k > 0 ? plane : 0;
  const zh = k < nz - 1 ? plane : 0;
  out[o] = xl + xh === 0 ? 0 : ((v[c + xh]! - v[c - xl]!) * inv) / (xl + xh);
  out[o + 1] = yl + yh === 0 ? 0 : ((v[c + yh]! - v[c - yl]!) * inv * nx) / (yl + yh);
  out[o + 2] = zl + zh === 0 ? 0 : ((v[c + zh]! - v[c - zl]!) * inv * plane) / (zl + zh);
}
