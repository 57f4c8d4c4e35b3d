/**
 * Dev page: a synthetic scene rendered with the renderer chosen by ?renderer= (impostor, grid,
 * grid-webgl1, polygon). Other parameters: n (random spheres, default 2000), size (canvas CSS px,
 * default 512), ops (copies of the scene as operators on a ring, default 1), camera (OrbitCamera
 * string), ortho=1, frames (timed frames, default 5), density (grid), focus=big (close-up of the
 * two overlapping spheres), zoom (factor), detail (polygon icosphere level),
 * primitive (impostor: auto, quads, points).
 * Drag rotates, shift-drag pans, the wheel zooms; the camera is kept in the URL.
 * Exposes window.__dev for the screenshot script.
 */
import { buildGrid } from '@vizstream/grid';
import { ImpostorRenderer, isRendererKind, PolygonRenderer, registerRenderer, Viewer, type SceneData } from '../src/index.ts';
import { dequantize, randomAtoms, ringOperators, sceneFromAtoms } from './synthetic-scene.ts';

interface DevState {
  ready: boolean;
  error?: string;
  kind?: string;
  atomsDrawn?: number;
  times?: number[];
  medianMs?: number;
  camera?: string;
  pixels?: () => string;
  viewer?: Viewer;
}
declare global {
  interface Window { __dev: DevState }
}
window.__dev = { ready: false };

const params = new URLSearchParams(location.search);
const num = (k: string, d: number) => (params.has(k) ? Number(params.get(k)) : d);
const info = document.getElementById('info')!;

function buildScene(): SceneData {
  const n = num('n', 2000);
  const ops = num('ops', 1);
  const atoms = randomAtoms(n, num('seed', 1));
  const side = 40 * Math.cbrt(Math.max(n, 1) / 1000);
  const scene = sceneFromAtoms(atoms, ringOperators(ops, side * 1.2 * Math.max(1, ops / 4)));
  if (ops <= 1) {
    const [x, y, z] = dequantize(scene.positions, scene.bboxMin, scene.bboxMax);
    const g = buildGrid(x, y, z, scene.radii, { density: num('density', 5) });
    scene.grid = { dims: g.dims, origin: g.origin, cellSize: g.cellSize, cells: g.cells, atomIndices: g.atomIndices };
  }
  return scene;
}

function main(): void {
  const kind = params.get('renderer') ?? 'impostor';
  if (!isRendererKind(kind)) throw new Error(`unknown renderer "${kind}"`);
  const size = num('size', 512);
  const primitive = params.get('primitive');
  if (primitive === 'quads' || primitive === 'points' || primitive === 'auto') registerRenderer('impostor', (o) => new ImpostorRenderer({ ...o, primitive }));
  if (params.has('detail')) registerRenderer('polygon', (o) => new PolygonRenderer({ ...o, detail: num('detail', 2) }));
  const viewer = new Viewer(document.getElementById('view')!, { renderer: kind, width: size, height: size, pixelRatio: 1, preserveDrawingBuffer: true });
  viewer.addEventListener('error', (e) => (info.textContent = `error: ${(e as ErrorEvent).message}`));
  viewer.camera.perspective = params.get('ortho') !== '1';
  viewer.setScene(buildScene()); // frames the scene
  const cam = params.get('camera');
  if (cam) viewer.camera.setFromString(cam);
  else {
    viewer.camera.spin([0, 1, 0], 0.45); // turn the two big spheres so their intersection curve shows
    viewer.camera.spin([1, 0, 0], 0.3);
  }
  if (params.get('focus') === 'big') {
    // Close-up of the two big overlapping spheres (see synthetic-scene.ts).
    const side = 40 * Math.cbrt(Math.max(num('n', 2000), 1) / 1000);
    viewer.camera.target = [0, 0, side / 2 + 4];
    viewer.camera.distance = 40;
  }
  viewer.camera.zoom(num('zoom', 1));

  viewer.render({ sync: true }); // warm-up (shader compilation, uploads)
  const times: number[] = [];
  let atomsDrawn = 0;
  for (let i = 0; i < num('frames', 5); i++) {
    const s = viewer.render({ sync: true });
    times.push(s.frameMs);
    atomsDrawn = s.atomsDrawn;
  }
  const sorted = [...times].sort((a, b) => a - b);
  const medianMs = sorted[Math.floor(sorted.length / 2)] ?? 0;
  const r = viewer.sceneRenderer;
  const used = r instanceof ImpostorRenderer ? ` (${r.primitiveUsed})` : '';
  info.textContent = `${kind}${used}: ${atomsDrawn} atoms drawn, ${viewer.canvas.width}×${viewer.canvas.height}, median ${medianMs.toFixed(1)} ms (sync)\ncamera ${viewer.camera}`;
  window.__dev = {
    ready: true, kind: kind + used, atomsDrawn, times, medianMs, camera: viewer.camera.toString(), viewer,
    pixels: () => {
      const c = viewer.canvas;
      const gl = (c.getContext('webgl2') ?? c.getContext('webgl')) as WebGLRenderingContext;
      const px = new Uint8Array(4 * c.width * c.height);
      gl.readPixels(0, 0, c.width, c.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
      let s = '';
      for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
      return btoa(s);
    },
  };
  interact(viewer);
}

function interact(viewer: Viewer): void {
  let dragging = false;
  let pending = false;
  const redraw = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      const s = viewer.render();
      info.textContent = `${viewer.rendererKind}: ${s.atomsDrawn} atoms, ${s.frameMs.toFixed(1)} ms (submit)\ncamera ${viewer.camera}`;
    });
  };
  const el = document.getElementById('view')!;
  el.addEventListener('pointerdown', (e) => { dragging = true; el.setPointerCapture(e.pointerId); });
  el.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    if (e.shiftKey) viewer.camera.pan(e.movementX, e.movementY);
    else viewer.camera.rotate(e.movementX, e.movementY);
    redraw();
  });
  el.addEventListener('pointerup', () => {
    dragging = false;
    params.set('camera', viewer.camera.toString());
    history.replaceState(null, '', `?${params}`);
  });
  el.addEventListener('wheel', (e) => { e.preventDefault(); viewer.camera.zoom(Math.exp(-e.deltaY * 0.001)); redraw(); }, { passive: false });
}

try {
  main();
} catch (err) {
  info.textContent = `error: ${(err as Error).message}`;
  window.__dev = { ready: true, error: (err as Error).message };
  console.error(err);
}
