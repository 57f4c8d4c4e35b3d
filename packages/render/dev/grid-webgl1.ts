/**
 * Dev page for the WebGL 1.0 grid ray caster: a few hundred seeded random spheres (or a small
 * scene of intersecting spheres), a grid from @vizstream/grid, one frame, and a per-pixel check of
 * the image's coverage against the JavaScript twin of the traversal (castRay).
 *
 * Query: ?scene=random|pair &n=300 &seed=1 &density=5 &assign=bbox|sphere
 *        &view=outside|inside|ortho &size=256 &yaw=30 &pitch=20
 * Result in window.__gridDev = { done, error?, stats?, coverage?, mismatches? }.
 */
import { buildGrid, castRay } from '@vizstream/grid';
import { GridWebGL1Renderer } from '../src/grid-webgl1/index.ts';
import type { SceneData, ViewState } from '../src/scene-renderer.ts';

type Vec3 = [number, number, number];

// --- tiny column-major matrix helpers (m[col * 4 + row]) ---------------------------------------

function sub(a: Vec3, b: Vec3): Vec3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function cross(a: Vec3, b: Vec3): Vec3 { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function dot(a: Vec3, b: Vec3): number { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function normalize(a: Vec3): Vec3 { const l = Math.hypot(...a); return [a[0] / l, a[1] / l, a[2] / l]; }

/** View matrix looking from eye at target; also returns its inverse (camera to world). */
function lookAt(eye: Vec3, target: Vec3, up: Vec3): { view: Float32Array; inverse: Float32Array } {
  const z = normalize(sub(eye, target)); // camera looks down -z
  const x = normalize(cross(up, z));
  const y = cross(z, x);
  const view = new Float32Array([
    x[0], y[0], z[0], 0,
    x[1], y[1], z[1], 0,
    x[2], y[2], z[2], 0,
    -dot(x, eye), -dot(y, eye), -dot(z, eye), 1,
  ]);
  const inverse = new Float32Array([...x, 0, ...y, 0, ...z, 0, ...eye, 1]);
  return { view, inverse };
}

function perspective(fovY: number, aspect: number, near: number, far: number): Float32Array {
  const f = 1 / Math.tan(fovY / 2);
  const m = new Float32Array(16);
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1;
  m[14] = (2 * far * near) / (near - far);
  return m;
}

function ortho(halfWidth: number, halfHeight: number, near: number, far: number): Float32Array {
  const m = new Float32Array(16);
  m[0] = 1 / halfWidth;
  m[5] = 1 / halfHeight;
  m[10] = -2 / (far - near);
  m[14] = -(far + near) / (far - near);
  m[15] = 1;
  return m;
}

// --- scenes -------------------------------------------------------------------------------------

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

interface Spheres { x: number[]; y: number[]; z: number[]; r: number[]; rgb: number[] }

function randomSpheres(n: number, seed: number): Spheres {
  const rand = rng(seed);
  const s: Spheres = { x: [], y: [], z: [], r: [], rgb: [] };
  const palette = [[230, 80, 70], [80, 170, 240], [250, 210, 80], [110, 210, 120], [220, 220, 220], [190, 110, 230]];
  for (let i = 0; i < n; i++) {
    s.x.push((rand() - 0.5) * 30);
    s.y.push((rand() - 0.5) * 24);
    s.z.push((rand() - 0.5) * 20);
    s.r.push(1 + rand() * 1.2);
    s.rgb.push(...palette[Math.floor(rand() * palette.length)]!);
  }
  return s;
}

/** Three big spheres that cut each other, a small one inside a big one, two far apart. */
function pairScene(): Spheres {
  return {
    x: [-1.3, 1.3, 0, 0.5, -6, 6],
    y: [0, 0, 0.6, 0, -3, 3],
    z: [0, 0, 1.7, 0, 0, -2],
    r: [2, 2, 1.1, 0.5, 0.8, 1.5],
    rgb: [230, 70, 60, 70, 200, 90, 80, 140, 250, 255, 255, 0, 240, 240, 240, 200, 120, 230],
  };
}

/** Quantize to u16 in the centres' box, as the server's molecule message does. */
function toScene(s: Spheres): { scene: Omit<SceneData, 'grid'>; x: Float32Array; y: Float32Array; z: Float32Array; radii: Float32Array } {
  const n = s.x.length;
  const lo: Vec3 = [Math.min(...s.x), Math.min(...s.y), Math.min(...s.z)];
  const hi: Vec3 = [Math.max(...s.x), Math.max(...s.y), Math.max(...s.z)];
  for (let a = 0; a < 3; a++) if (hi[a] === lo[a]) hi[a] = lo[a]! + 1;
  const positions = new Uint16Array(3 * n);
  const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n);
  const coords = [s.x, s.y, s.z], out = [x, y, z];
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < 3; a++) {
      const q = Math.round(((coords[a]![i]! - lo[a]!) / (hi[a]! - lo[a]!)) * 65535);
      positions[3 * i + a] = q;
      // The same dequantization the renderer does, so the grid matches what is drawn.
      out[a]![i] = lo[a]! + q * ((hi[a]! - lo[a]!) / 65535);
    }
  }
  const colors = new Uint8Array(4 * n);
  for (let i = 0; i < n; i++) colors.set([s.rgb[3 * i]!, s.rgb[3 * i + 1]!, s.rgb[3 * i + 2]!, 255], 4 * i);
  const radii = Float32Array.from(s.r);
  const scene = {
    atomCount: n,
    bboxMin: lo,
    bboxMax: hi,
    positions,
    radii,
    colors,
    groups: [{ start: 0, count: n, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) }],
  };
  return { scene, x, y, z, radii };
}

// --- page ---------------------------------------------------------------------------------------

declare global {
  interface Window {
    __gridDev?: { done: boolean; error?: string; stats?: unknown; coverage?: number; mismatches?: number; pixels?: number };
  }
}

function main(): void {
  const q = new URLSearchParams(location.search);
  const size = Number(q.get('size') ?? 256);
  const sceneKind = q.get('scene') ?? 'random';
  const spheres = sceneKind === 'pair' ? pairScene() : randomSpheres(Number(q.get('n') ?? 300), Number(q.get('seed') ?? 1));
  const { scene, x, y, z, radii } = toScene(spheres);
  const assign = q.get('assign') === 'sphere' ? 'sphere' : 'bbox';
  const grid = buildGrid(x, y, z, radii, { density: Number(q.get('density') ?? 5), assign });
  const full: SceneData = { ...scene, grid };

  const renderer = new GridWebGL1Renderer({ preserveDrawingBuffer: true, background: [0.1, 0.1, 0.12, 1] });
  renderer.resize(size, size);
  document.getElementById('view')!.appendChild(renderer.canvas);
  renderer.setScene(full);

  // Camera orbiting the grid box centre.
  const center: Vec3 = [0, 1, 2].map((a) => grid.origin[a]! + (grid.dims[a]! * grid.cellSize[a]!) / 2) as Vec3;
  const boxRadius = 0.5 * Math.hypot(...[0, 1, 2].map((a) => grid.dims[a]! * grid.cellSize[a]!));
  const viewKind = q.get('view') ?? 'outside';
  const yaw = (Number(q.get('yaw') ?? 30) * Math.PI) / 180, pitch = (Number(q.get('pitch') ?? 20) * Math.PI) / 180;
  const dir: Vec3 = [Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch)];
  const distance = viewKind === 'inside' ? 0.15 * boxRadius : 2.0 * boxRadius;
  const eye: Vec3 = [center[0] + dir[0] * distance, center[1] + dir[1] * distance, center[2] + dir[2] * distance];
  const { view, inverse } = lookAt(eye, center, [0, 1, 0]);
  const near = viewKind === 'inside' ? 0.5 : Math.max(0.1, distance - boxRadius);
  const far = distance + boxRadius * 1.5;
  const isOrtho = viewKind === 'ortho';
  const projection = isOrtho ? ortho(boxRadius, boxRadius, near, far) : perspective((50 * Math.PI) / 180, 1, near, far);
  const light = normalize([0.4, 0.5, 0.8]);
  const state: ViewState = {
    view, projection, viewInverse: inverse, eye, width: size, height: size,
    lightDirView: light, perspective: !isOrtho, near, far,
  };
  const t0 = performance.now();
  renderer.draw(state);

  // Coverage check against the JS twin: background vs sphere per pixel centre.
  const probe = document.createElement('canvas');
  probe.width = size;
  probe.height = size;
  const ctx = probe.getContext('2d')!;
  ctx.drawImage(renderer.canvas, 0, 0);
  const frameMs = performance.now() - t0;
  const img = ctx.getImageData(0, 0, size, size).data;
  const bg = [0.1 * 255, 0.1 * 255, 0.12 * 255];
  const forward: Vec3 = [-inverse[8]!, -inverse[9]!, -inverse[10]!];
  const right: Vec3 = [inverse[0]!, inverse[1]!, inverse[2]!], up: Vec3 = [inverse[4]!, inverse[5]!, inverse[6]!];
  let covered = 0, mismatches = 0;
  for (let py = 0; py < size; py++) {
    for (let px = 0; px < size; px++) {
      const nx = ((px + 0.5) / size) * 2 - 1, ny = 1 - ((py + 0.5) / size) * 2;
      let o: Vec3, d: Vec3, tMin: number;
      if (isOrtho) {
        o = [0, 1, 2].map((a) => eye[a]! + right[a]! * nx * boxRadius + up[a]! * ny * boxRadius) as Vec3;
        d = forward;
        tMin = near;
      } else {
        const vx = nx / projection[0]!, vy = ny / projection[5]!;
        d = normalize([0, 1, 2].map((a) => right[a]! * vx + up[a]! * vy + forward[a]!) as Vec3);
        o = eye;
        tMin = near / dot(d, forward);
      }
      const hit = castRay(grid, { x, y, z, radii }, o, d, tMin) !== null;
      const i = 4 * (py * size + px);
      const drawn = Math.abs(img[i]! - bg[0]!) + Math.abs(img[i + 1]! - bg[1]!) + Math.abs(img[i + 2]! - bg[2]!) > 6;
      if (drawn) covered++;
      if (drawn !== hit) mismatches++;
    }
  }
  const result = {
    done: true,
    stats: { ...grid.stats, frameMs, fragDepth: renderer.writesHitDepth, view: viewKind, scene: sceneKind, assign },
    coverage: covered / (size * size),
    mismatches,
    pixels: size * size,
  };
  window.__gridDev = result;
  document.getElementById('info')!.textContent = JSON.stringify(result, null, 1);
}

try {
  main();
} catch (e) {
  window.__gridDev = { done: true, error: String((e as Error).stack ?? e) };
  document.getElementById('info')!.textContent = String(e);
}
