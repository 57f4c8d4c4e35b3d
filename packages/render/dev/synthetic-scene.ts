/**
 * Synthetic test scenes for the dev page: seeded random spheres in a box plus two large
 * overlapping spheres in the middle (their intersection curve checks gl_FragDepth), quantized
 * with a small local helper (the dev page must not depend on the codec's progress).
 */
import type { SceneData } from '../src/index.ts';

function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface RawAtoms {
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
  colors: Uint8Array;
}

const PALETTE = [
  [230, 80, 70], [80, 170, 240], [240, 210, 90], [120, 220, 120], [200, 120, 230], [240, 240, 240],
];

/** `n` random spheres (radius 1–2 Å) in a 40 Å box, then two spheres (r = 7 and 5.5 Å) 8 Å apart at the centre. */
export function randomAtoms(n: number, seed = 1): RawAtoms {
  const rnd = mulberry32(seed);
  const total = n + 2;
  const a: RawAtoms = { x: new Float32Array(total), y: new Float32Array(total), z: new Float32Array(total), radii: new Float32Array(total), colors: new Uint8Array(4 * total) };
  const side = 40 * Math.cbrt(Math.max(n, 1) / 1000);
  for (let i = 0; i < n; i++) {
    a.x[i] = (rnd() - 0.5) * side;
    a.y[i] = (rnd() - 0.5) * side;
    a.z[i] = (rnd() - 0.5) * side;
    a.radii[i] = 1 + rnd();
    const c = PALETTE[Math.floor(rnd() * PALETTE.length)]!;
    a.colors.set([c[0]!, c[1]!, c[2]!, 255], 4 * i);
  }
  // Two overlapping big spheres, in front (towards +z) so the intersection curve is visible.
  const big = [[-4, 0, side / 2 + 4, 7, 230, 80, 70], [4, 0, side / 2 + 4, 5.5, 80, 170, 240]];
  big.forEach(([x, y, z, rad, r, g, b], k) => {
    const i = n + k;
    a.x[i] = x!; a.y[i] = y!; a.z[i] = z!; a.radii[i] = rad!;
    a.colors.set([r!, g!, b!, 255], 4 * i);
  });
  return a;
}

/** Round to u16 inside the box (same rule as the codec: q = round((v - min) / (max - min) · 65535)). */
export function quantize(a: RawAtoms): { positions: Uint16Array; bboxMin: [number, number, number]; bboxMax: [number, number, number] } {
  const axes = [a.x, a.y, a.z];
  const bboxMin = axes.map((v) => v.reduce((m, x) => Math.min(m, x), Infinity)) as [number, number, number];
  const bboxMax = axes.map((v) => v.reduce((m, x) => Math.max(m, x), -Infinity)) as [number, number, number];
  const n = a.x.length;
  const positions = new Uint16Array(3 * n);
  for (let k = 0; k < 3; k++) {
    const ext = bboxMax[k]! - bboxMin[k]!;
    const s = ext > 0 ? 65535 / ext : 0;
    for (let i = 0; i < n; i++) positions[3 * i + k] = Math.round((axes[k]![i]! - bboxMin[k]!) * s);
  }
  return { positions, bboxMin, bboxMax };
}

/** Dequantized coordinates (what the renderers draw), for building a grid that matches them exactly. */
export function dequantize(positions: Uint16Array, bboxMin: number[], bboxMax: number[]): [Float32Array, Float32Array, Float32Array] {
  const n = positions.length / 3;
  const out: [Float32Array, Float32Array, Float32Array] = [new Float32Array(n), new Float32Array(n), new Float32Array(n)];
  for (let k = 0; k < 3; k++) {
    const s = (bboxMax[k]! - bboxMin[k]!) / 65535;
    for (let i = 0; i < n; i++) out[k][i] = bboxMin[k]! + positions[3 * i + k]! * s;
  }
  return out;
}

const IDENTITY = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);

/**
 * `copies` rotated copies of the atoms around the y axis (one group, `copies` operators),
 * placed on a ring, to exercise operator instancing and culling.
 */
export function ringOperators(copies: number, ringRadius: number): Float32Array {
  if (copies <= 1) return IDENTITY.slice();
  const ops = new Float32Array(12 * copies);
  for (let k = 0; k < copies; k++) {
    const t = (2 * Math.PI * k) / copies;
    const c = Math.cos(t), s = Math.sin(t);
    ops.set([c, 0, s, ringRadius * s, 0, 1, 0, 0, -s, 0, c, ringRadius * c], 12 * k);
  }
  return ops;
}

export function sceneFromAtoms(a: RawAtoms, operators: Float32Array = IDENTITY.slice()): SceneData {
  const { positions, bboxMin, bboxMax } = quantize(a);
  const n = a.x.length;
  return { atomCount: n, bboxMin, bboxMax, positions, radii: a.radii, colors: a.colors, groups: [{ start: 0, count: n, operators }] };
}
