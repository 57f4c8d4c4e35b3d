/**
 * Tight framing for the current orientation: the camera keeps its rotation and moves (target and
 * distance) so that every given sphere projects inside the canvas with a small margin — instead
 * of framing the bounding sphere of the axis-aligned box, which for an elongated molecule leaves
 * most of the canvas empty.
 *
 * For a point at view-aligned offsets (x, y, z) from the target (z towards the eye) and a radius
 * r, perspective needs distance D with (|x| + r) ≤ (D − z − r)·tan(halfH) and the same for y
 * with tan(halfV); orthographic needs a view height ≥ |y| + r and width ≥ |x| + r. The target
 * is the centre of the view-aligned extent, so the framing is centred on screen.
 */
import type { OrbitCamera } from './camera.ts';
import { quatToBasis } from './math/quat.ts';
import { add3, scale3 } from './math/vec3.ts';
import type { SceneData } from './scene-renderer.ts';

/** Spheres in world space: x, y, z per sphere (`radius` is common to all; use the largest). */
export interface FitPoints {
  xyz: ArrayLike<number>;
  radius: number;
}

/** Extra room around the tight frame (fraction of the half extent). */
export const FIT_MARGIN = 0.04;

/** Frame `pts` for the camera's current rotation; false (camera unchanged) when there are no points. */
export function fitPoints(camera: OrbitCamera, pts: FitPoints, aspect: number, margin = FIT_MARGIN): boolean {
  const n = Math.floor(pts.xyz.length / 3);
  if (n === 0) return false;
  const [right, up, back] = quatToBasis(camera.rotation);
  const p = pts.xyz;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const px = p[3 * i]!, py = p[3 * i + 1]!, pz = p[3 * i + 2]!;
    const x = px * right[0] + py * right[1] + pz * right[2];
    const y = px * up[0] + py * up[1] + pz * up[2];
    const z = px * back[0] + py * back[1] + pz * back[2];
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
    if (z < z0) z0 = z; if (z > z1) z1 = z;
  }
  if (!Number.isFinite(x0 + x1 + y0 + y1 + z0 + z1)) return false;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, cz = (z0 + z1) / 2;
  camera.target = add3(add3(scale3(right, cx), scale3(up, cy)), scale3(back, cz));
  const r = Math.max(pts.radius, 0);
  const grow = 1 + margin;
  const tanV = Math.tan(camera.fov / 2);
  const tanH = tanV * Math.max(aspect, 1e-6);
  if (!camera.perspective) {
    // View height is distance · tan(fov/2) (camera.ts); fit both half extents.
    const halfY = ((y1 - y0) / 2 + r) * grow;
    const halfX = ((x1 - x0) / 2 + r) * grow;
    camera.distance = Math.max(halfY / tanV, halfX / tanH, 1e-4);
    return true;
  }
  let d = 1e-4;
  for (let i = 0; i < n; i++) {
    const px = p[3 * i]!, py = p[3 * i + 1]!, pz = p[3 * i + 2]!;
    const x = Math.abs(px * right[0] + py * right[1] + pz * right[2] - cx);
    const y = Math.abs(px * up[0] + py * up[1] + pz * up[2] - cy);
    const z = px * back[0] + py * back[1] + pz * back[2] - cz;
    const need = z + r + Math.max(((x + r) * grow) / tanH, ((y + r) * grow) / tanV);
    if (need > d) d = need;
  }
  camera.distance = d;
  return true;
}

/** At most this many world points for a fit (instanced assemblies are subsampled evenly). */
export const FIT_MAX_POINTS = 2_000_000;

/**
 * World positions of the scene's atoms (every instance of every group; subsampled evenly to at
 * most `maxPoints`), and the largest atom radius, for `fitPoints`.
 */
export function sceneFitPoints(scene: SceneData, maxPoints = FIT_MAX_POINTS): FitPoints {
  let total = 0;
  for (const g of scene.groups) total += g.count * (g.operators.length / 12);
  const stride = Math.max(1, Math.ceil(total / maxPoints));
  let kept = 0;
  for (const g of scene.groups) kept += Math.ceil(g.count / stride) * (g.operators.length / 12);
  const out = new Float32Array(3 * kept);
  const q = scene.positions, m = scene.bboxMin, M = scene.bboxMax;
  const s = [(M[0] - m[0]) / 65535, (M[1] - m[1]) / 65535, (M[2] - m[2]) / 65535];
  let k = 0, radius = 0;
  for (const g of scene.groups) {
    for (let i = g.start; i < g.start + g.count; i++) if (scene.radii[i]! > radius) radius = scene.radii[i]!;
    const ops = g.operators;
    for (let o = 0; o < ops.length; o += 12) {
      for (let i = g.start; i < g.start + g.count; i += stride) {
        const x = m[0] + q[3 * i]! * s[0]!, y = m[1] + q[3 * i + 1]! * s[1]!, z = m[2] + q[3 * i + 2]! * s[2]!;
        for (let a = 0; a < 3; a++) out[k + a] = ops[o + 4 * a]! * x + ops[o + 4 * a + 1]! * y + ops[o + 4 * a + 2]! * z + ops[o + 4 * a + 3]!;
        k += 3;
      }
    }
  }
  return { xyz: out.subarray(0, k), radius };
}

/** The 8 corners of a box, as fit points (for volumes and other box-shaped scenes). */
export function boxFitPoints(min: ArrayLike<number>, max: ArrayLike<number>): FitPoints {
  const xyz = new Float32Array(24);
  for (let c = 0; c < 8; c++) {
    xyz[3 * c] = c & 1 ? max[0]! : min[0]!;
    xyz[3 * c + 1] = c & 2 ? max[1]! : min[1]!;
    xyz[3 * c + 2] = c & 4 ? max[2]! : min[2]!;
  }
  return { xyz, radius: 0 };
}
