import { dequantizePositions, type MoleculeMessage } from '@vizstream/codec';

/**
 * CPU references for the frame checks: what a correct renderer must show, computed independently
 * of the GPU code from the page's own camera matrices (column-major, as WebGL uses them).
 */

export interface Camera {
  view: number[];        // world -> view, column-major 4×4
  projection: number[];  // view -> clip, column-major 4×4
  width: number;         // drawing-buffer pixels
  height: number;
}

/** Sphere centres and radii as parallel typed arrays (16 M spheres must not become 16 M objects). */
export interface Spheres { x: Float32Array; y: Float32Array; z: Float32Array; r: Float32Array; count: number }

type Vec3 = [number, number, number];

/** Every sphere a molecule message draws: each instance group under each of its operators, positions dequantized as the GPU does. */
export function spheresOfMolecule(m: MoleculeMessage): Spheres {
  const p = dequantizePositions(m.positions, m.bboxMin, m.bboxMax);
  let count = 0;
  for (const g of m.groups) count += g.count * (g.operators.length / 12);
  const out: Spheres = { x: new Float32Array(count), y: new Float32Array(count), z: new Float32Array(count), r: new Float32Array(count), count };
  let k = 0;
  for (const g of m.groups) {
    for (let o = 0; o < g.operators.length / 12; o++) {
      const t = g.operators.subarray(o * 12, o * 12 + 12);
      for (let i = g.start; i < g.start + g.count; i++, k++) {
        const x = p[i * 3]!, y = p[i * 3 + 1]!, z = p[i * 3 + 2]!;
        out.x[k] = t[0]! * x + t[1]! * y + t[2]! * z + t[3]!;
        out.y[k] = t[4]! * x + t[5]! * y + t[6]! * z + t[7]!;
        out.z[k] = t[8]! * x + t[9]! * y + t[10]! * z + t[11]!;
        out.r[k] = m.radii[i]!;
      }
    }
  }
  return out;
}

function mulPoint(m: number[], p: Vec3, w = 1): [number, number, number, number] {
  return [
    m[0]! * p[0] + m[4]! * p[1] + m[8]! * p[2] + m[12]! * w,
    m[1]! * p[0] + m[5]! * p[1] + m[9]! * p[2] + m[13]! * w,
    m[2]! * p[0] + m[6]! * p[1] + m[10]! * p[2] + m[14]! * w,
    m[3]! * p[0] + m[7]! * p[1] + m[11]! * p[2] + m[15]! * w,
  ];
}

/** Ray through the centre of pixel (px, py) (py counted from the top), in view space. */
function viewRay(cam: Camera, px: number, py: number): { origin: Vec3; dir: Vec3 } {
  const ndcX = ((px + 0.5) / cam.width) * 2 - 1;
  const ndcY = 1 - ((py + 0.5) / cam.height) * 2;
  const p = cam.projection;
  const perspective = Math.abs(p[11]! + 1) < 1e-6; // p[11] = -1 for a perspective matrix
  if (perspective) {
    // x_ndc = (p0 x + p8 z) / -z,  y_ndc = (p5 y + p9 z) / -z  with z = -1
    const dx = (ndcX - p[8]!) / p[0]!;
    const dy = (ndcY - p[9]!) / p[5]!;
    const len = Math.hypot(dx, dy, 1);
    return { origin: [0, 0, 0], dir: [dx / len, dy / len, -1 / len] };
  }
  const ox = (ndcX - p[12]!) / p[0]!;
  const oy = (ndcY - p[13]!) / p[5]!;
  return { origin: [ox, oy, 0], dir: [0, 0, -1] };
}

/**
 * For every pixel, the index of the nearest sphere hit by the pixel's centre ray, or -1.
 * Row 0 is the top row (as in a screenshot).
 */
export function nearestSphereLabels(cam: Camera, spheres: Spheres): Int32Array {
  return nearestSphereHits(cam, spheres).labels;
}

/** As nearestSphereLabels, plus the view-space depth (-z) of each hit (Infinity on a miss). */
export function nearestSphereHits(cam: Camera, spheres: Spheres): { labels: Int32Array; depth: Float64Array } {
  const centres: number[][] = [];
  for (let i = 0; i < spheres.count; i++) centres.push(mulPoint(cam.view, [spheres.x[i]!, spheres.y[i]!, spheres.z[i]!]));
  const out = new Int32Array(cam.width * cam.height).fill(-1);
  const depth = new Float64Array(cam.width * cam.height).fill(Infinity);
  for (let py = 0; py < cam.height; py++) {
    for (let px = 0; px < cam.width; px++) {
      const { origin, dir } = viewRay(cam, px, py);
      let best = Infinity;
      let label = -1;
      for (let i = 0; i < spheres.count; i++) {
        const c = centres[i]!;
        const ox = origin[0] - c[0]!, oy = origin[1] - c[1]!, oz = origin[2] - c[2]!;
        const b = ox * dir[0] + oy * dir[1] + oz * dir[2];
        const cc = ox * ox + oy * oy + oz * oz - spheres.r[i]! * spheres.r[i]!;
        const disc = b * b - cc;
        if (disc < 0) continue;
        const t = -b - Math.sqrt(disc);
        if (t > 0 && t < best) { best = t; label = i; }
      }
      out[py * cam.width + px] = label;
      if (label >= 0) depth[py * cam.width + px] = -(origin[2] + best * dir[2]);
    }
  }
  return { labels: out, depth };
}

/** Ray through pixel (px, py) (py from the top), view space; exported for depth references. */
export function pixelRay(cam: Camera, px: number, py: number): { origin: Vec3; dir: Vec3 } {
  return viewRay(cam, px, py);
}

/** Pixels covered by the projected spheres (a disc per sphere, exact under perspective via ray tests on a coarse pass). */
export function coverageMask(cam: Camera, spheres: Spheres): Uint8Array {
  const mask = new Uint8Array(cam.width * cam.height);
  // Bound each sphere in screen space through its projected centre and a generous radius, then test rays inside.
  for (let i = 0; i < spheres.count; i++) {
    const c = mulPoint(cam.view, [spheres.x[i]!, spheres.y[i]!, spheres.z[i]!]);
    const r = spheres.r[i]!;
    if (-c[2] <= r) continue; // camera inside or behind
    const clip = mulPoint(cam.projection, [c[0], c[1], c[2]]);
    const sx = ((clip[0] / clip[3]) * 0.5 + 0.5) * cam.width;
    const sy = (0.5 - (clip[1] / clip[3]) * 0.5) * cam.height;
    const pixPerUnit = (cam.projection[5]! * cam.height * 0.5) / -c[2];
    const rad = Math.ceil((r / Math.sqrt(Math.max(1e-9, 1 - (r * r) / (c[2] * c[2])))) * pixPerUnit * 1.2) + 2;
    const x0 = Math.max(0, Math.floor(sx - rad)), x1 = Math.min(cam.width - 1, Math.ceil(sx + rad));
    const y0 = Math.max(0, Math.floor(sy - rad)), y1 = Math.min(cam.height - 1, Math.ceil(sy + rad));
    for (let py = y0; py <= y1; py++) {
      for (let px = x0; px <= x1; px++) {
        const idx = py * cam.width + px;
        if (mask[idx]) continue;
        const { origin, dir } = viewRay(cam, px, py);
        const ox = origin[0] - c[0], oy = origin[1] - c[1], oz = origin[2] - c[2];
        const b = ox * dir[0] + oy * dir[1] + oz * dir[2];
        if (b * b - (ox * ox + oy * oy + oz * oz - r * r) >= 0) mask[idx] = 1;
      }
    }
  }
  return mask;
}
