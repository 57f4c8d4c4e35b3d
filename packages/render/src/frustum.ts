/** View-frustum planes from a view-projection matrix (Gribb-Hartmann) and sphere tests against them. */
import { mat4Multiply } from './math/mat4.ts';
import type { ViewState } from './scene-renderer.ts';

/** 6 planes × (a, b, c, d), normalized, pointing inwards: inside when a·x + b·y + c·z + d >= 0. */
export function frustumPlanes(view: ViewState, out = new Float32Array(24)): Float32Array {
  const m = mat4Multiply(view.projection, view.view);
  // Row i of the column-major matrix: m[i], m[4 + i], m[8 + i], m[12 + i].
  const row = (i: number) => [m[i]!, m[4 + i]!, m[8 + i]!, m[12 + i]!];
  const r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  const planes = [
    r3.map((v, j) => v + r0[j]!), r3.map((v, j) => v - r0[j]!),
    r3.map((v, j) => v + r1[j]!), r3.map((v, j) => v - r1[j]!),
    r3.map((v, j) => v + r2[j]!), r3.map((v, j) => v - r2[j]!),
  ];
  planes.forEach((p, i) => {
    const l = Math.hypot(p[0]!, p[1]!, p[2]!) || 1;
    for (let j = 0; j < 4; j++) out[4 * i + j] = p[j]! / l;
  });
  return out;
}

/** False when the sphere (x, y, z, r) lies wholly outside one plane. */
export function sphereInFrustum(planes: Float32Array, x: number, y: number, z: number, r: number): boolean {
  for (let i = 0; i < 24; i += 4) {
    if (planes[i]! * x + planes[i + 1]! * y + planes[i + 2]! * z + planes[i + 3]! < -r) return false;
  }
  return true;
}
