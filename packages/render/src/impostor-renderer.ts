/**
 * Impostor spheres on WebGL2: one instanced quad per atom (4-vertex strip, `drawArraysInstanced`),
 * u16 positions as normalized vertex attributes dequantized in the vertex shader, ray-sphere
 * intersection and `gl_FragDepth` in the fragment shader.
 *
 * Instance groups: atoms [start, start + count) are drawn once per operator, with view · operator
 * as a uniform and the attribute pointers moved to `start` — a 16-million-atom assembly never
 * exists as atoms. Operators whose bounding sphere is outside the frustum are skipped, the rest
 * are drawn front to back.
 *
 * Primitive: instanced quads (the default on GPUs), or one point sprite per atom with plain
 * `drawArrays(POINTS, start, count)`. SwiftShader spends ~10 µs per instance whatever its size
 * (measured: 2,000 fully culled instanced quads cost 18 ms, 20,000 cost 200 ms), so 'auto'
 * picks points on software rasterizers. An operator instance falls back to quads whenever one of
 * its spheres could project larger than the largest point size (camera close to or inside it).
 */
import impostorVert from '../../../shaders/impostor.vert?raw';
import impostorFrag from '../../../shaders/impostor.frag?raw';
import type { DrawOptions, DrawResult, RendererKind, SceneData, SceneRenderer, ViewState } from './scene-renderer.ts';
import { LitFrame } from './lighting/lit-frame.ts';
import { LitSphereRenderer } from './lit-sphere-renderer.ts';
import { ProgramCache } from './shader-source.ts';
import { createCanvas, createWebGL2Context, DEFAULT_BACKGROUND, type RendererOptions } from './gl-context.ts';
import { validateColors, validatePositions, validateScene } from './scene-validate.ts';
import { boxInstanceBounds, computeInstanceBounds, distanceToInstanceBox, maxAtomRadius, type InstanceBounds } from './instance-bounds.ts';
import { frustumPlanes, sphereInFrustum } from './frustum.ts';
import { mat4FromOperator, mat4Multiply } from './math/mat4.ts';

const WHO = 'impostor renderer';
const LOC_POSITION = 0;
const LOC_RADIUS = 1;
const LOC_COLOR = 2;

export type ImpostorPrimitive = 'auto' | 'quads' | 'points';

export interface ImpostorOptions extends RendererOptions {
  /** Sort visible operator instances front to back (default true). */
  sortFrontToBack?: boolean;
  /** 'auto' (default): points on software rasterizers (SwiftShader, llvmpipe), quads elsewhere. */
  primitive?: ImpostorPrimitive;
}

/** True for CPU rasterizers, where per-instance overhead dominates. */
export function isSoftwareRenderer(gl: WebGL2RenderingContext): boolean {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

/** Trajectory position buffers at most (the drawn one included). */
const RING = 3;

export class ImpostorRenderer extends LitSphereRenderer implements SceneRenderer {
  readonly kind: RendererKind = 'impostor';
  readonly canvas: HTMLCanvasElement;
  protected readonly gl: WebGL2RenderingContext;
  private readonly programs: ProgramCache;
  /** Per-instance attributes (divisor 1) for quads; per-vertex (divisor 0) for points. */
  private readonly vaoQuads: WebGLVertexArrayObject;
  private readonly vaoPoints: WebGLVertexArrayObject;
  private readonly primitive: ImpostorPrimitive;
  private readonly software: boolean;
  private readonly maxPointSize: number;
  private lastPrimitive: 'quads' | 'points' | 'mixed' = 'quads';
  private readonly buffers: { position: WebGLBuffer; radius: WebGLBuffer; color: WebGLBuffer };
  /**
   * Trajectory frames: position buffers other than the drawn one (`buffers.position`), each with
   * the fence of the last draw that read it (null once known finished). Created by updatePositions,
   * at most RING - 1 of them.
   */
  private backPositions: { buffer: WebGLBuffer; fence: WebGLSync | null }[] = [];
  /** Fence of the drawn position buffer's last draw, and of the last draw of all. */
  private frontFence: WebGLSync | null = null;
  private lastDrawFence: WebGLSync | null = null;
  /** Fence after the last `updatePositions` copy: until it passes, the copy may still hold the command buffer's transfer memory. */
  private lastUploadFence: WebGLSync | null = null;
  private readonly background: [number, number, number, number];
  private readonly sortFrontToBack: boolean;
  private scene: SceneData | null = null;
  private bounds: InstanceBounds | null = null;
  private maxRadius = 0;
  private readonly planes = new Float32Array(24);
  private readonly opMatrix = new Float32Array(16);
  private readonly modelView = new Float32Array(16);
  protected readonly frame: LitFrame;

  constructor(opts: ImpostorOptions = {}) {
    super();
    this.canvas = createCanvas(opts);
    const gl = createWebGL2Context(this.canvas, opts, WHO);
    this.gl = gl;
    this.background = opts.background ?? DEFAULT_BACKGROUND;
    this.sortFrontToBack = opts.sortFrontToBack ?? true;
    this.programs = new ProgramCache(gl);
    this.frame = new LitFrame(gl, this.programs, this.background);
    this.primitive = opts.primitive ?? 'auto';
    this.software = isSoftwareRenderer(gl);
    this.maxPointSize = (gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE) as Float32Array)[1] ?? 1;
    this.buffers = { position: gl.createBuffer()!, radius: gl.createBuffer()!, color: gl.createBuffer()! };
    this.vaoQuads = gl.createVertexArray()!;
    this.vaoPoints = gl.createVertexArray()!;
    for (const [vao, divisor] of [[this.vaoQuads, 1], [this.vaoPoints, 0]] as const) {
      gl.bindVertexArray(vao);
      for (const loc of [LOC_POSITION, LOC_RADIUS, LOC_COLOR]) {
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribDivisor(loc, divisor);
      }
      this.pointAttributes(0);
    }
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    // Compile the variants up front so shader errors surface at construction.
    for (const perspective of [true, false]) for (const points of [false, true]) this.program(perspective, points);
  }

  /** The primitive(s) of the last draw: 'points', 'quads', or 'mixed' (per operator instance). */
  get primitiveUsed(): 'quads' | 'points' | 'mixed' {
    return this.lastPrimitive;
  }

  private program(perspective: boolean, points: boolean, deferred = false) {
    return this.programs.get('impostor.vert', impostorVert, 'impostor.frag', impostorFrag, { PERSPECTIVE: perspective, POINTS: points, DEFERRED: deferred });
  }

  setScene(scene: SceneData): void {
    validateScene(scene, WHO);
    const gl = this.gl;
    const n = scene.atomCount;
    // Another scene: the trajectory back buffers (sized for the old one) go.
    this.dropBackPositions();
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.position);
    gl.bufferData(gl.ARRAY_BUFFER, scene.positions.subarray(0, 3 * n), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.radius);
    gl.bufferData(gl.ARRAY_BUFFER, scene.radii.subarray(0, n), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.color);
    gl.bufferData(gl.ARRAY_BUFFER, scene.colors.subarray(0, 4 * n), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.scene = scene;
    this.bounds = computeInstanceBounds(scene);
    this.maxRadius = maxAtomRadius(scene);
  }

  /** True when `fence` is null or the GPU has passed it (non-blocking query). */
  private passed(fence: WebGLSync | null): boolean {
    if (fence === null) return true;
    const gl = this.gl;
    const status = gl.getSyncParameter(fence, gl.SYNC_STATUS) as number | null;
    // null: context lost (nothing is pending any more)
    return status === null || status === gl.SIGNALED;
  }

  /**
   * Trajectory flow control (non-blocking): true when the last draw has finished on the GPU, so
   * an upload now neither waits behind it in the command stream nor writes a buffer it reads, and
   * the GPU process has also copied the last uploaded frame. A frame of ~1 M atoms is ~6 MB of
   * transfer memory; uploading the next before the last was copied filled Chromium's command
   * buffer transfer ring, and the main thread then blocked in WaitForToken (73 ms tasks at 959 k
   * atoms, wire speed, traced).
   */
  get gpuIdle(): boolean {
    if (this.lastDrawFence !== null && this.passed(this.lastDrawFence)) {
      this.lastDrawFence = null;
    }
    if (this.lastUploadFence !== null && this.passed(this.lastUploadFence)) {
      this.lastUploadFence = null;
    }
    return this.lastDrawFence === null && this.lastUploadFence === null;
  }

  /**
   * A new frame of the same atoms: uploads only positions and takes the new quantization box,
   * which the vertex shader uses to dequantize. Ring of up to RING position buffers: the frame
   * goes into a buffer no pending draw reads (its fence signalled; `bufferSubData`, same size),
   * which then becomes the one drawn, so an upload never writes a buffer a queued draw reads.
   * Call it when `gpuIdle` to never wait behind a draw at all (the player's wire-speed mode).
   * Culling switches to spheres around the quantization box (no per-atom pass).
   */
  updatePositions(positions: Uint16Array, bboxMin: [number, number, number], bboxMax: [number, number, number]): void {
    if (!this.scene) throw new Error(`${WHO}: updatePositions before setScene`);
    validatePositions(this.scene, positions, bboxMin, bboxMax, WHO);
    const gl = this.gl;
    const n = this.scene.atomCount;
    // a back buffer whose last draw has finished, else a new one while the ring has room, else the oldest
    let i = this.backPositions.findIndex((b) => this.passed(b.fence));
    if (i < 0 && this.backPositions.length < RING - 1) {
      const buffer = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, 6 * n, gl.DYNAMIC_DRAW);
      this.backPositions.push({ buffer, fence: null });
      i = this.backPositions.length - 1;
    }
    if (i < 0) i = 0;
    const slot = this.backPositions.splice(i, 1)[0]!;
    const back = slot.buffer;
    gl.bindBuffer(gl.ARRAY_BUFFER, back);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, positions, 0, 3 * n);
    const copied = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (copied !== null) {
      this.lastUploadFence = copied;
      gl.flush();
    }
    // the buffer drawn until now joins the ring's tail with the fence of its last draw
    this.backPositions.push({ buffer: this.buffers.position, fence: this.frontFence });
    this.frontFence = null;
    this.buffers.position = back;
    for (const vao of [this.vaoQuads, this.vaoPoints]) {
      gl.bindVertexArray(vao);
      this.pointAttributes(0);
    }
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.scene = { ...this.scene, positions, bboxMin: [...bboxMin], bboxMax: [...bboxMax] };
    this.bounds = boxInstanceBounds(this.scene, this.maxRadius);
  }

  setColors(colors: Uint8Array): void {
    if (!this.scene) throw new Error(`${WHO}: setColors before setScene`);
    validateColors(this.scene, colors, WHO);
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.color);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, colors.subarray(0, 4 * this.scene.atomCount));
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.scene = { ...this.scene, colors };
  }

  /** Point the per-atom attributes of the bound VAO at atom `start` of the buffers. */
  private pointAttributes(start: number): void {
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.position);
    gl.vertexAttribPointer(LOC_POSITION, 3, gl.UNSIGNED_SHORT, true, 6, start * 6);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.radius);
    gl.vertexAttribPointer(LOC_RADIUS, 1, gl.FLOAT, false, 4, start * 4);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers.color);
    gl.vertexAttribPointer(LOC_COLOR, 4, gl.UNSIGNED_BYTE, true, 4, start * 4);
  }

  /** Visible (group, operator) instances, front to back if sorting is on. */
  private visibleInstances(view: ViewState): number[] {
    const b = this.bounds!;
    const planes = frustumPlanes(view, this.planes);
    const s = b.spheres;
    const visible: number[] = [];
    for (let k = 0; k < b.group.length; k++) {
      if (s[4 * k + 3]! > 0 && sphereInFrustum(planes, s[4 * k]!, s[4 * k + 1]!, s[4 * k + 2]!, s[4 * k + 3]!)) visible.push(k);
    }
    if (this.sortFrontToBack && visible.length > 1) {
      const v = view.view;
      // View-space z of each centre; larger (less negative) is nearer.
      const depth = new Float32Array(b.group.length);
      for (const k of visible) depth[k] = v[2]! * s[4 * k]! + v[6]! * s[4 * k + 1]! + v[10]! * s[4 * k + 2]! + v[14]!;
      visible.sort((a, c) => depth[c]! - depth[a]!);
    }
    return visible;
  }

  /**
   * Whether every sphere of instance k projects small enough for a point sprite: bounds the
   * half size in NDC from the largest radius and the nearest possible atom of the instance,
   * doubled because a point's centre is clamped to the screen edge.
   */
  private pointsFit(view: ViewState, k: number): boolean {
    const s = this.bounds!.spheres;
    const rMax = this.maxRadius;
    const p = view.projection;
    const scale = Math.max(Math.abs(p[0]!), Math.abs(p[5]!));
    let h: number;
    if (view.perspective) {
      const [ex, ey, ez] = view.eye;
      // nearest possible atom centre: from the bounding sphere, and from the box where known (a
      // trajectory frame's quantization box; format 1's is a cube whose sphere can reach past the eye)
      const boxes = this.bounds!.boxes;
      const dSphere = Math.hypot(s[4 * k]! - ex, s[4 * k + 1]! - ey, s[4 * k + 2]! - ez) - s[4 * k + 3]! + rMax;
      const dMin = boxes ? Math.max(dSphere, distanceToInstanceBox(boxes, k, view.eye)) : dSphere;
      if (!(dMin > 1.5 * rMax) || dMin < view.near + rMax) return false;
      const tanT = rMax / (dMin - rMax);
      const tanEdge = Math.hypot(1 / Math.abs(p[0]!), 1 / Math.abs(p[5]!)) + tanT;
      h = scale * tanT * (1 + tanEdge * tanEdge) * 1.1;
    } else {
      h = scale * rMax;
    }
    return 2 * h * Math.max(view.width, view.height) + 4 <= this.maxPointSize;
  }

  private setUniforms(view: ViewState, points: boolean) {
    const gl = this.gl;
    const scene = this.scene!;
    const p = this.program(view.perspective, points, this.frame.deferred);
    gl.useProgram(p.program);
    gl.uniform2f(p.u('uViewport'), this.canvas.width, this.canvas.height);
    gl.uniform1f(p.u('uMaxPointSize'), this.maxPointSize);
    gl.uniformMatrix4fv(p.u('uProjection'), false, view.projection);
    gl.uniform1f(p.u('uNear'), view.near);
    gl.uniform3fv(p.u('uLightDir'), view.lightDirView);
    gl.uniform3fv(p.u('uBboxMin'), scene.bboxMin);
    gl.uniform3f(p.u('uBboxExtent'), scene.bboxMax[0] - scene.bboxMin[0], scene.bboxMax[1] - scene.bboxMin[1], scene.bboxMax[2] - scene.bboxMin[2]);
    return p.u('uModelView');
  }

  draw(view: ViewState, opts: DrawOptions = {}): DrawResult {
    this.frame.begin(this.canvas.width, this.canvas.height, opts.sync ?? false);
    const result = this.drawSpheres(view);
    this.frame.end(view);
    if (this.backPositions.length > 0 || this.frontFence !== null || this.lastDrawFence !== null) {
      // trajectory playing: fence this draw (the drawn buffer's and the last draw's)
      const gl = this.gl;
      // one fence per draw, shared by the drawn buffer and "last draw"; never deleted explicitly
      // (a fence may sit in several places), the garbage collector releases it
      const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      if (fence !== null) {
        this.frontFence = fence;
        this.lastDrawFence = fence;
        gl.flush();
      }
    }
    return result;
  }

  private dropBackPositions(): void {
    const gl = this.gl;
    for (const b of this.backPositions) gl.deleteBuffer(b.buffer);
    this.backPositions = [];
    this.frontFence = null;
    this.lastDrawFence = null;
    this.lastUploadFence = null;
  }

  private drawSpheres(view: ViewState): DrawResult {
    const gl = this.gl;
    gl.disable(gl.CULL_FACE);
    const scene = this.scene;
    if (!scene || scene.atomCount === 0) return { atomsDrawn: 0 };

    // Split the visible instances by primitive (each list keeps the front-to-back order).
    const visible = this.visibleInstances(view);
    const tryPoints = this.primitive === 'points' || (this.primitive === 'auto' && this.software);
    const pointList: number[] = [];
    const quadList: number[] = [];
    for (const k of visible) (tryPoints && this.pointsFit(view, k) ? pointList : quadList).push(k);
    this.lastPrimitive = quadList.length === 0 && pointList.length > 0 ? 'points' : pointList.length === 0 ? 'quads' : 'mixed';

    const b = this.bounds!;
    let atomsDrawn = 0;
    for (const points of [true, false]) {
      const list = points ? pointList : quadList;
      if (list.length === 0) continue;
      const uModelView = this.setUniforms(view, points);
      gl.bindVertexArray(points ? this.vaoPoints : this.vaoQuads);
      let boundGroup = -1;
      for (const k of list) {
        const gi = b.group[k]!;
        const g = scene.groups[gi]!;
        if (g.count === 0) continue;
        mat4FromOperator(g.operators, 12 * b.operator[k]!, this.opMatrix);
        gl.uniformMatrix4fv(uModelView, false, mat4Multiply(view.view, this.opMatrix, this.modelView));
        if (points) {
          gl.drawArrays(gl.POINTS, g.start, g.count);
        } else {
          if (gi !== boundGroup) {
            this.pointAttributes(g.start);
            boundGroup = gi;
          }
          gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, g.count);
        }
        atomsDrawn += g.count;
      }
    }
    gl.bindVertexArray(null);
    return { atomsDrawn };
  }

  resize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.round(width));
    this.canvas.height = Math.max(1, Math.round(height));
  }

  dispose(): void {
    const gl = this.gl;
    this.frame.dispose();
    this.programs.dispose();
    gl.deleteVertexArray(this.vaoQuads);
    gl.deleteVertexArray(this.vaoPoints);
    this.dropBackPositions();
    for (const buf of Object.values(this.buffers)) gl.deleteBuffer(buf);
    this.scene = null;
    this.bounds = null;
  }
}
