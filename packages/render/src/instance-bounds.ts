/**
 * World-space bounding spheres of every (group, operator) instance, computed once per scene so
 * the draw path only tests spheres against the frustum.
 */
import type { SceneData } from './scene-renderer.ts';

export interface InstanceBounds {
  /** 4 floats per instance: world centre xyz, radius. */
  spheres: Float32Array;
  /** Group index of each instance. */
  group: Uint32Array;
  /** Operator index (within its group) of each instance. */
  operator: Uint32Array;
  /**
   * 6 floats per instance: world-space axis-aligned box (min xyz, max xyz) of the atom centres,
   * where known (`boxInstanceBounds`). Much tighter than the sphere around a cube-shaped box: the
   * nearest atom is at least the box's distance away.
   */
  boxes?: Float32Array;
}

/** Distance from `p` to the box of instance k in `boxes` (0 inside): no atom centre of k is nearer. */
export function distanceToInstanceBox(boxes: Float32Array, k: number, p: ArrayLike<number>): number {
  let d2 = 0;
  for (let a = 0; a < 3; a++) {
    const lo = boxes[6 * k + a]!, hi = boxes[6 * k + 3 + a]!, v = p[a]!;
    const d = v < lo ? lo - v : v > hi ? v - hi : 0;
    d2 += d * d;
  }
  return Math.sqrt(d2);
}

/**
 * Grows the box min[minAt…minAt+3), max[maxAt…maxAt+3) by the 8 corners of box [lo, hi] under the
 * row-major 3×4 operator at ops[o…o+12).
 */
function growByOperatorBox(
  ops: ArrayLike<number>, o: number, lo: ArrayLike<number>, hi: ArrayLike<number>,
  min: { [i: number]: number }, minAt: number, max: { [i: number]: number }, maxAt: number,
): void {
  for (let c = 0; c < 8; c++) {
    const x = c & 1 ? hi[0]! : lo[0]!;
    const y = c & 2 ? hi[1]! : lo[1]!;
    const z = c & 4 ? hi[2]! : lo[2]!;
    for (let a = 0; a < 3; a++) {
      const w = ops[o + 4 * a]! * x + ops[o + 4 * a + 1]! * y + ops[o + 4 * a + 2]! * z + ops[o + 4 * a + 3]!;
      if (w < min[minAt + a]!) min[minAt + a] = w;
      if (w > max[maxAt + a]!) max[maxAt + a] = w;
    }
  }
}

/** Bounding sphere (centre of the atoms' box, max distance + max radius) of atoms [start, start + count) in local coordinates. */
export function groupLocalSphere(scene: SceneData, start: number, count: number): [number, number, number, number] {
  const q = scene.positions;
  const min = scene.bboxMin;
  const s = [0, 1, 2].map((a) => (scene.bboxMax[a]! - min[a]!) / 65535) as [number, number, number];
  let lx = Infinity, ly = Infinity, lz = Infinity, hx = -Infinity, hy = -Infinity, hz = -Infinity;
  let maxR = 0;
  for (let i = start; i < start + count; i++) {
    const x = q[3 * i]!, y = q[3 * i + 1]!, z = q[3 * i + 2]!;
    if (x < lx) lx = x; if (x > hx) hx = x;
    if (y < ly) ly = y; if (y > hy) hy = y;
    if (z < lz) lz = z; if (z > hz) hz = z;
    const r = scene.radii[i]!;
    if (r > maxR) maxR = r;
  }
  if (count === 0) return [0, 0, 0, 0];
  const c: [number, number, number] = [min[0] + ((lx + hx) / 2) * s[0], min[1] + ((ly + hy) / 2) * s[1], min[2] + ((lz + hz) / 2) * s[2]];
  let maxD2 = 0;
  for (let i = start; i < start + count; i++) {
    const dx = min[0] + q[3 * i]! * s[0] - c[0];
    const dy = min[1] + q[3 * i + 1]! * s[1] - c[1];
    const dz = min[2] + q[3 * i + 2]! * s[2] - c[2];
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > maxD2) maxD2 = d2;
  }
  return [c[0], c[1], c[2], Math.sqrt(maxD2) + maxR];
}

export function computeInstanceBounds(scene: SceneData): InstanceBounds {
  let total = 0;
  for (const g of scene.groups) total += g.operators.length / 12;
  const spheres = new Float32Array(4 * total);
  const group = new Uint32Array(total);
  const operator = new Uint32Array(total);
  let k = 0;
  scene.groups.forEach((g, gi) => {
    const [cx, cy, cz, r] = groupLocalSphere(scene, g.start, g.count);
    const ops = g.operators;
    for (let o = 0; o < ops.length / 12; o++) {
      const m = ops.subarray(12 * o, 12 * o + 12);
      // Largest column norm bounds the operator's scale (1 for the rigid operators of assemblies).
      const sc = Math.max(Math.hypot(m[0]!, m[4]!, m[8]!), Math.hypot(m[1]!, m[5]!, m[9]!), Math.hypot(m[2]!, m[6]!, m[10]!));
      spheres[4 * k] = m[0]! * cx + m[1]! * cy + m[2]! * cz + m[3]!;
      spheres[4 * k + 1] = m[4]! * cx + m[5]! * cy + m[6]! * cz + m[7]!;
      spheres[4 * k + 2] = m[8]! * cx + m[9]! * cy + m[10]! * cz + m[11]!;
      spheres[4 * k + 3] = r * sc;
      group[k] = gi;
      operator[k] = o;
      k++;
    }
  });
  return { spheres, group, operator };
}

/** Axis-aligned box of atoms [start, start + count) in local coordinates, grown by the largest radius. */
export function groupLocalBox(scene: SceneData, start: number, count: number): { min: [number, number, number]; max: [number, number, number] } | null {
  if (count <= 0) return null;
  const q = scene.positions;
  const lo = [65535, 65535, 65535], hi = [0, 0, 0];
  let maxR = 0;
  for (let i = start; i < start + count; i++) {
    for (let a = 0; a < 3; a++) {
      const v = q[3 * i + a]!;
      if (v < lo[a]!) lo[a] = v;
      if (v > hi[a]!) hi[a] = v;
    }
    if (scene.radii[i]! > maxR) maxR = scene.radii[i]!;
  }
  const m = scene.bboxMin, M = scene.bboxMax;
  const at = (a: number, v: number) => m[a]! + (v * (M[a]! - m[a]!)) / 65535;
  return {
    min: [at(0, lo[0]!) - maxR, at(1, lo[1]!) - maxR, at(2, lo[2]!) - maxR],
    max: [at(0, hi[0]!) + maxR, at(1, hi[1]!) + maxR, at(2, hi[2]!) + maxR],
  };
}

/**
 * World-space box around every drawn sphere (all groups × operators: the 8 corners of each
 * group's local box under each operator), for framing the camera. Falls back to the
 * quantization box for an empty scene.
 */
export function sceneWorldBounds(scene: SceneData): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const g of scene.groups) {
    const box = groupLocalBox(scene, g.start, g.count);
    if (!box) continue;
    const ops = g.operators;
    for (let o = 0; o < ops.length; o += 12) growByOperatorBox(ops, o, box.min, box.max, min, 0, max, 0);
  }
  if (!(min[0] <= max[0])) return { min: [...scene.bboxMin], max: [...scene.bboxMax] };
  return { min, max };
}

/** Largest radius of the scene's atoms (0 for an empty scene). */
export function maxAtomRadius(scene: SceneData): number {
  let r = 0;
  for (let i = 0; i < scene.atomCount; i++) if (scene.radii[i]! > r) r = scene.radii[i]!;
  return r;
}

/**
 * Bounding spheres of every (group, operator) instance from the quantization box alone (every
 * atom lies inside it by construction), grown by `maxRadius`: no per-atom work, so trajectory
 * frames can move atoms without a pass over them. Looser than `computeInstanceBounds`.
 */
export function boxInstanceBounds(scene: SceneData, maxRadius: number): InstanceBounds {
  let total = 0;
  for (const g of scene.groups) total += g.operators.length / 12;
  const spheres = new Float32Array(4 * total);
  const group = new Uint32Array(total);
  const operator = new Uint32Array(total);
  const boxes = new Float32Array(6 * total);
  const lo = scene.bboxMin, hi = scene.bboxMax;
  const cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2, cz = (lo[2] + hi[2]) / 2;
  const r = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2 + maxRadius;
  let k = 0;
  scene.groups.forEach((g, gi) => {
    const ops = g.operators;
    for (let o = 0; o < ops.length / 12; o++) {
      const m = ops.subarray(12 * o, 12 * o + 12);
      const sc = Math.max(Math.hypot(m[0]!, m[4]!, m[8]!), Math.hypot(m[1]!, m[5]!, m[9]!), Math.hypot(m[2]!, m[6]!, m[10]!));
      spheres[4 * k] = m[0]! * cx + m[1]! * cy + m[2]! * cz + m[3]!;
      spheres[4 * k + 1] = m[4]! * cx + m[5]! * cy + m[6]! * cz + m[7]!;
      spheres[4 * k + 2] = m[8]! * cx + m[9]! * cy + m[10]! * cz + m[11]!;
      spheres[4 * k + 3] = g.count > 0 ? r * sc : 0;
      boxes.fill(Infinity, 6 * k, 6 * k + 3);
      boxes.fill(-Infinity, 6 * k + 3, 6 * k + 6);
      growByOperatorBox(ops, 12 * o, lo, hi, boxes, 6 * k, boxes, 6 * k + 3);
      group[k] = gi;
      operator[k] = o;
      k++;
    }
  });
  return { spheres, group, operator, boxes };
}

/** World box of the quantization box under every operator, grown by `maxRadius` (no per-atom work). */
export function boxWorldBounds(scene: SceneData, maxRadius: number): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  const lo = scene.bboxMin, hi = scene.bboxMax;
  for (const g of scene.groups) {
    if (g.count === 0) continue;
    const ops = g.operators;
    for (let o = 0; o < ops.length; o += 12) growByOperatorBox(ops, o, lo, hi, min, 0, max, 0);
  }
  if (!(min[0] <= max[0])) return { min: [...scene.bboxMin], max: [...scene.bboxMax] };
  for (let a = 0; a < 3; a++) {
    min[a] = min[a]! - maxRadius;
    max[a] = max[a]! + maxRadius;
  }
  return { min, max };
}
