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

/**
 * Points given as stored, with the affine map to world space: world = m · (p, 1), m a row-major
 * 3×4 matrix (12 numbers). Points start, start + step, … below end (indices of xyz triples) of
 * `p`. The scene's u16 positions are framed this way without a world-space copy (scenePointSets).
 */
export interface AffinePointSet {
  p: ArrayLike<number>;
  start: number;
  end: number;
  step: number;
  m: ArrayLike<number>;
}

const IDENTITY_3X4 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];

/** Frame `pts` for the camera's current rotation; false (camera unchanged) when there are no points. */
export function fitPoints(camera: OrbitCamera, pts: FitPoints, aspect: number, margin = FIT_MARGIN): boolean {
  return fitPointSets(camera, [worldPointSet(pts.xyz)], pts.radius, aspect, margin);
}

/** World points as an AffinePointSet (the identity map). */
export function worldPointSet(xyz: ArrayLike<number>): AffinePointSet {
  return { p: xyz, start: 0, end: Math.floor(xyz.length / 3), step: 1, m: IDENTITY_3X4 };
}

/**
 * The view axis `axis` (a unit vector) of a set's points as an affine function of the stored
 * coordinates: axis · (m · (p, 1)) = c[0] p.x + c[1] p.y + c[2] p.z + c[3].
 */
function axisCoefficients(m: ArrayLike<number>, axis: readonly number[], c: Float64Array, at: number): void {
  for (let k = 0; k < 4; k++) c[at + k] = axis[0]! * m[k]! + axis[1]! * m[4 + k]! + axis[2]! * m[8 + k]!;
}

/**
 * fitPoints over point sets that share one radius: the same framing (see the file comment),
 * every point projected straight from its stored coordinates.
 */
export function fitPointSets(camera: OrbitCamera, sets: readonly AffinePointSet[], radius: number, aspect: number, margin = FIT_MARGIN): boolean {
  const [right, up, back] = quatToBasis(camera.rotation);
  const c = new Float64Array(12);
  let any = false;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  for (const set of sets) {
    if (set.end <= set.start) continue;
    any = true;
    axisCoefficients(set.m, right, c, 0);
    axisCoefficients(set.m, up, c, 4);
    axisCoefficients(set.m, back, c, 8);
    const p = set.p, step = set.step;
    const a0 = c[0]!, a1 = c[1]!, a2 = c[2]!, a3 = c[3]!, b0 = c[4]!, b1 = c[5]!, b2 = c[6]!, b3 = c[7]!, e0 = c[8]!, e1 = c[9]!, e2 = c[10]!, e3 = c[11]!;
    for (let i = set.start; i < set.end; i += step) {
      const px = p[3 * i]!, py = p[3 * i + 1]!, pz = p[3 * i + 2]!;
      const x = a0 * px + a1 * py + a2 * pz + a3;
      const y = b0 * px + b1 * py + b2 * pz + b3;
      const z = e0 * px + e1 * py + e2 * pz + e3;
      if (x < x0) x0 = x; if (x > x1) x1 = x;
      if (y < y0) y0 = y; if (y > y1) y1 = y;
      if (z < z0) z0 = z; if (z > z1) z1 = z;
    }
  }
  if (!any || !Number.isFinite(x0 + x1 + y0 + y1 + z0 + z1)) return false;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, cz = (z0 + z1) / 2;
  camera.target = add3(add3(scale3(right, cx), scale3(up, cy)), scale3(back, cz));
  const r = Math.max(radius, 0);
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
  for (const set of sets) {
    if (set.end <= set.start) continue;
    axisCoefficients(set.m, right, c, 0);
    axisCoefficients(set.m, up, c, 4);
    axisCoefficients(set.m, back, c, 8);
    const p = set.p, step = set.step;
    // Offsets from the centre folded into the constants; grow / tan folded into the x and y rows.
    const gh = grow / tanH, gv = grow / tanV;
    const a0 = c[0]!, a1 = c[1]!, a2 = c[2]!, a3 = c[3]! - cx, b0 = c[4]!, b1 = c[5]!, b2 = c[6]!, b3 = c[7]! - cy;
    const e0 = c[8]!, e1 = c[9]!, e2 = c[10]!, e3 = c[11]! - cz + r;
    for (let i = set.start; i < set.end; i += step) {
      const px = p[3 * i]!, py = p[3 * i + 1]!, pz = p[3 * i + 2]!;
      const x = Math.abs(a0 * px + a1 * py + a2 * pz + a3);
      const y = Math.abs(b0 * px + b1 * py + b2 * pz + b3);
      const need = e0 * px + e1 * py + e2 * pz + e3 + Math.max((x + r) * gh, (y + r) * gv);
      if (need > d) d = need;
    }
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

/**
 * The scene's atoms as point sets for fitPointSets, one per group and operator, straight from the
 * u16 positions (subsampled evenly to at most `maxPoints` as sceneFitPoints), and the largest
 * atom radius: the same points as sceneFitPoints without building them.
 */
export function scenePointSets(scene: SceneData, maxPoints = FIT_MAX_POINTS): { sets: AffinePointSet[]; radius: number } {
  let total = 0;
  for (const g of scene.groups) total += g.count * (g.operators.length / 12);
  const stride = Math.max(1, Math.ceil(total / maxPoints));
  const m = scene.bboxMin, M = scene.bboxMax;
  const s = [(M[0] - m[0]) / 65535, (M[1] - m[1]) / 65535, (M[2] - m[2]) / 65535];
  const sets: AffinePointSet[] = [];
  let radius = 0;
  for (const g of scene.groups) {
    for (let i = g.start; i < g.start + g.count; i++) if (scene.radii[i]! > radius) radius = scene.radii[i]!;
    const ops = g.operators;
    for (let o = 0; o + 12 <= ops.length; o += 12) {
      // world = R (min + q ∘ step) + t: the columns of R scaled by the step, the offset R min + t.
      const a = new Float64Array(12);
      for (let r = 0; r < 3; r++) {
        const row = ops.subarray(o + 4 * r, o + 4 * r + 4);
        for (let k = 0; k < 3; k++) a[4 * r + k] = row[k]! * s[k]!;
        a[4 * r + 3] = row[0]! * m[0] + row[1]! * m[1] + row[2]! * m[2] + row[3]!;
      }
      sets.push({ p: scene.positions, start: g.start, end: g.start + g.count, step: stride, m: a });
    }
  }
  return { sets, radius };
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
