/**
 * Polygon baseline for the thesis' speed/quality comparison: a three.js InstancedMesh of a
 * tessellated sphere (icosphere), one instance per drawn atom (operators are materialized into
 * instance matrices, up to `maxInstances`), its own canvas and WebGLRenderer, the camera copied
 * from the ViewState and the same Blinn-Phong lighting as the ray casters.
 */
import * as THREE from 'three';
import polygonVert from '../../../shaders/polygon.vert?raw';
import polygonFrag from '../../../shaders/polygon.frag?raw';
import type { DrawResult, RendererKind, SceneData, SceneRenderer, ViewState } from './scene-renderer.ts';
import { buildShaderSource } from './shader-source.ts';
import { createCanvas, DEFAULT_BACKGROUND, type RendererOptions } from './gl-context.ts';
import { drawnAtomCount, validateColors, validatePositions, validateScene } from './scene-validate.ts';

const WHO = 'polygon renderer';

export interface PolygonOptions extends RendererOptions {
  /** Icosphere subdivision level: 1 → 80 triangles, 2 → 320 (default), 3 → 1280. */
  detail?: number;
  /** Refuse scenes that would need more instances (atoms × operators). Default 2,000,000. */
  maxInstances?: number;
}

export class PolygonRenderer implements SceneRenderer {
  readonly kind: RendererKind = 'polygon';
  readonly canvas: HTMLCanvasElement;
  private readonly renderer: THREE.WebGLRenderer;
  private readonly threeScene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private readonly detail: number;
  private geometry: THREE.BufferGeometry;
  private readonly material: THREE.ShaderMaterial;
  private readonly maxInstances: number;
  private mesh: THREE.InstancedMesh | null = null;
  private scene: SceneData | null = null;

  constructor(opts: PolygonOptions = {}) {
    this.canvas = createCanvas(opts);
    this.renderer = new THREE.WebGLRenderer({
      canvas: this.canvas,
      antialias: opts.antialias ?? false,
      alpha: false,
      preserveDrawingBuffer: opts.preserveDrawingBuffer ?? false,
      powerPreference: 'high-performance',
    });
    this.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    this.renderer.setPixelRatio(1);
    const bg = opts.background ?? DEFAULT_BACKGROUND;
    this.renderer.setClearColor(new THREE.Color().setRGB(bg[0], bg[1], bg[2], THREE.LinearSRGBColorSpace), bg[3]);
    this.maxInstances = opts.maxInstances ?? 2_000_000;
    this.detail = opts.detail ?? 2;
    this.geometry = new THREE.IcosahedronGeometry(1, this.detail);
    this.material = new THREE.ShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: buildShaderSource('polygon.vert', polygonVert),
      fragmentShader: buildShaderSource('polygon.frag', polygonFrag),
      uniforms: { uLightDir: { value: new THREE.Vector3(0, 0, 1) }, uPerspective: { value: 1 } },
    });
    this.camera.matrixAutoUpdate = false;
  }

  get trianglesPerSphere(): number {
    const index = this.geometry.getIndex();
    return (index ? index.count : this.geometry.getAttribute('position').count) / 3;
  }

  setScene(scene: SceneData): void {
    validateScene(scene, WHO);
    const total = drawnAtomCount(scene);
    if (total > this.maxInstances) {
      throw new Error(`${WHO}: the scene draws ${total} atoms, above the polygon baseline's limit of ${this.maxInstances} instances`);
    }
    const matrices = instanceMatrices(scene, new Float32Array(16 * total));
    this.disposeMesh();
    // A fresh geometry per scene: disposing the old one frees its per-instance colour buffer.
    this.geometry.dispose();
    this.geometry = new THREE.IcosahedronGeometry(1, this.detail);
    const mesh = new THREE.InstancedMesh(this.geometry, this.material, total);
    mesh.instanceMatrix = new THREE.InstancedBufferAttribute(matrices, 16);
    mesh.frustumCulled = false;
    this.mesh = mesh;
    this.scene = scene;
    this.applyColors(scene.colors);
    this.threeScene.add(mesh);
  }

  private applyColors(colors: Uint8Array): void {
    const scene = this.scene!;
    const total = drawnAtomCount(scene);
    const rgba = new Uint8Array(4 * total);
    let k = 0;
    for (const g of scene.groups) {
      const src = colors.subarray(4 * g.start, 4 * (g.start + g.count));
      for (let o = 0; o < g.operators.length / 12; o++, k += src.length) rgba.set(src, k);
    }
    const old = this.geometry.getAttribute('instanceRGBA');
    if (old instanceof THREE.InstancedBufferAttribute && old.array.length === rgba.length) {
      (old.array as Uint8Array).set(rgba);
      old.needsUpdate = true;
    } else {
      this.geometry.setAttribute('instanceRGBA', new THREE.InstancedBufferAttribute(rgba, 4, true));
    }
  }

  setColors(colors: Uint8Array): void {
    if (!this.scene) throw new Error(`${WHO}: setColors before setScene`);
    validateColors(this.scene, colors, WHO);
    this.applyColors(colors);
    this.scene = { ...this.scene, colors };
  }

  /** A new trajectory frame: rewrites the instance matrices in place (same instance count, no new buffer). */
  updatePositions(positions: Uint16Array, bboxMin: [number, number, number], bboxMax: [number, number, number]): void {
    if (!this.scene || !this.mesh) throw new Error(`${WHO}: updatePositions before setScene`);
    validatePositions(this.scene, positions, bboxMin, bboxMax, WHO);
    this.scene = { ...this.scene, positions, bboxMin: [...bboxMin], bboxMax: [...bboxMax] };
    const attr = this.mesh.instanceMatrix;
    instanceMatrices(this.scene, attr.array as Float32Array);
    attr.needsUpdate = true;
  }

  draw(view: ViewState): DrawResult {
    const cam = this.camera;
    cam.matrix.fromArray(view.viewInverse);
    cam.matrixWorld.fromArray(view.viewInverse);
    cam.matrixWorldInverse.fromArray(view.view);
    cam.projectionMatrix.fromArray(view.projection);
    cam.projectionMatrixInverse.copy(cam.projectionMatrix).invert();
    const u = this.material.uniforms;
    (u.uLightDir!.value as THREE.Vector3).set(...view.lightDirView);
    u.uPerspective!.value = view.perspective ? 1 : 0;
    this.renderer.render(this.threeScene, cam);
    return { atomsDrawn: this.mesh ? this.mesh.count : 0 };
  }

  resize(width: number, height: number): void {
    this.renderer.setSize(Math.max(1, Math.round(width)), Math.max(1, Math.round(height)), false);
  }

  private disposeMesh(): void {
    if (!this.mesh) return;
    this.threeScene.remove(this.mesh);
    this.mesh.dispose();
    this.mesh = null;
  }

  dispose(): void {
    this.disposeMesh();
    this.geometry.dispose();
    this.material.dispose();
    this.renderer.dispose();
    this.scene = null;
  }
}

/** Column-major operator · translate(position) · scale(radius) of every drawn atom, written into `matrices`. */
function instanceMatrices(scene: SceneData, matrices: Float32Array): Float32Array {
  const [mx, my, mz] = scene.bboxMin;
  const sx = (scene.bboxMax[0] - mx) / 65535, sy = (scene.bboxMax[1] - my) / 65535, sz = (scene.bboxMax[2] - mz) / 65535;
  const q = scene.positions;
  let k = 0;
  for (const g of scene.groups) {
    const ops = g.operators;
    for (let o = 0; o < ops.length; o += 12) {
      const [a, b, c, tx, d, e, f, ty, h, i, j, tz] = ops.subarray(o, o + 12) as unknown as number[];
      for (let at = g.start; at < g.start + g.count; at++) {
        const x = mx + q[3 * at]! * sx, y = my + q[3 * at + 1]! * sy, z = mz + q[3 * at + 2]! * sz;
        const r = scene.radii[at]!;
        const m = 16 * k++;
        // Column-major operator · translate(x, y, z) · scale(r).
        matrices[m] = a! * r; matrices[m + 1] = d! * r; matrices[m + 2] = h! * r;
        matrices[m + 4] = b! * r; matrices[m + 5] = e! * r; matrices[m + 6] = i! * r;
        matrices[m + 8] = c! * r; matrices[m + 9] = f! * r; matrices[m + 10] = j! * r;
        matrices[m + 12] = a! * x + b! * y + c! * z + tx!;
        matrices[m + 13] = d! * x + e! * y + f! * z + ty!;
        matrices[m + 14] = h! * x + i! * y + j! * z + tz!;
        matrices[m + 15] = 1;
      }
    }
  }
  return matrices;
}
