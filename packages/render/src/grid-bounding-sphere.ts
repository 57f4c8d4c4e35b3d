/**
 * A bounding sphere of a grid scene's atoms, in the grid ray caster's grid-local coordinates
 * (world minus the grid origin). The ray caster clips every ray to it as well as to the grid's box:
 * a pixel whose ray misses it discards at once, and a ray that enters it walks the grid from there.
 * A roughly spherical structure (a virus capsid) fills about half of its box, so the rays through
 * the box's corners skip their whole walk through empty cells.
 *
 * The sphere holds every atom's sphere as the shader sees it: the u16 positions dequantized as
 * the packed spheres are (bboxMin + q × (bboxMax − bboxMin) / 65535) and the largest radius (the
 * packed radii are quantized to at most it), plus a margin for float32 rounding in the shader.
 */
import type { SceneData } from './scene-renderer.ts';

/** Centre x, y, z (grid-local) and radius, all in Å. */
export type BoundingSphere = [number, number, number, number];

export function gridBoundingSphere(scene: SceneData, gridOrigin: readonly [number, number, number]): BoundingSphere {
  const { atomCount: n, positions: q, radii, bboxMin: b0, bboxMax: b1 } = scene;
  // Centre: the middle of the quantization box, relative to the grid origin.
  const centre = [0, 1, 2].map((a) => (b0[a]! + b1[a]!) / 2 - gridOrigin[a]!) as [number, number, number];
  const sx = (b1[0] - b0[0]) / 65535, sy = (b1[1] - b0[1]) / 65535, sz = (b1[2] - b0[2]) / 65535;
  // Atom position relative to the centre: q × s + (bboxMin − middle).
  const ox = (b0[0] - b1[0]) / 2, oy = (b0[1] - b1[1]) / 2, oz = (b0[2] - b1[2]) / 2;
  let far2 = 0;
  let maxR = 0;
  for (let i = 0; i < n; i++) {
    const dx = ox + q[3 * i]! * sx, dy = oy + q[3 * i + 1]! * sy, dz = oz + q[3 * i + 2]! * sz;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > far2) far2 = d2;
    const r = radii[i]!;
    if (r > maxR) maxR = r;
  }
  const radius = Math.sqrt(far2) + maxR;
  // float32 in the shader: ~1e-7 relative on distances of the order of the radius and of the
  // distance from the grid origin; 1e-4 relative plus 0.01 Å is far above both.
  return [centre[0], centre[1], centre[2], radius * (1 + 1e-4) + 0.01];
}
