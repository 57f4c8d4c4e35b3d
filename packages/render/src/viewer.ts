/**
 * Viewer: the OrbitCamera, the current scene and one SceneRenderer whose canvas sits inside
 * `container`. Switching renderers swaps canvases (a canvas holds one context type) and
 * re-uploads the scene. Emits `error` (ErrorEvent) on WebGL context loss and `restored` (Event)
 * once the context is back and the scene re-uploaded.
 *
 * An overlay (SceneOverlay, e.g. a VolumeRenderer created in `overlayContext`) is drawn after the
 * opaque geometry of every frame with its depth texture. It lives in the renderer's context, so a
 * renderer swap or a context restore drops it and emits `overlaylost` (Event): its owner creates
 * it again in the new `overlayContext`.
 */
import { OrbitCamera } from './camera.ts';
import type { RendererKind, SceneData, SceneOverlay, SceneRenderer } from './scene-renderer.ts';
import type { StagedPairs } from './grid-textures.ts';
import type { PlacedPairs } from './packed-grid.ts';
import type { RendererOptions } from './gl-context.ts';
import { createRenderer } from './renderer-registry.ts';
import { boxWorldBounds, maxAtomRadius, sceneWorldBounds } from './instance-bounds.ts';
import type { MeshMessage } from '@vizstream/codec';
import { DEFAULT_LIGHTING, mergeLighting, type LightingMode, type LightingSettings } from './lighting/lighting-settings.ts';

export interface ViewerOptions {
  renderer: RendererKind;
  /** Fixed CSS size; when omitted the viewer follows the container's size. */
  width?: number;
  height?: number;
  /** Device pixels per CSS pixel; default window.devicePixelRatio. */
  pixelRatio?: number;
  /** Keep drawing buffers after compositing (needed to read pixels outside `render`). */
  preserveDrawingBuffer?: boolean;
  background?: [number, number, number, number];
}

export interface RenderStats {
  /** Milliseconds spent in the draw call(s); with `sync`, including a 1-pixel read-back that waits for the GPU. */
  frameMs: number;
  atomsDrawn: number;
  /** Milliseconds per pass of the last measured frame (renderers with lighting passes; {} otherwise). */
  passMs: Record<string, number>;
  /** The grid renderer's empty-space skipping when it drew (null for other renderers). */
  emptySpaceSkip: 'chessboard' | 'octant' | null;
}

export class Viewer extends EventTarget {
  readonly camera = new OrbitCamera();
  private readonly container: HTMLElement;
  private readonly opts: ViewerOptions;
  private renderer: SceneRenderer;
  private scene: SceneData | null = null;
  /** Largest atom radius of the scene, for the camera bounds of trajectory frames. */
  private sceneMaxRadius = 0;
  private bounds: { min: [number, number, number]; max: [number, number, number] } | null = null;
  private contextLost = false;
  private resizeObserver: ResizeObserver | null = null;
  private cssSize: [number, number] = [512, 512];
  private disposed = false;
  private lightingSettings: LightingSettings = { ...DEFAULT_LIGHTING };
  private meshes: readonly MeshMessage[] = [];
  private overlay: SceneOverlay | null = null;
  private readonly onLost = (e: Event) => {
    e.preventDefault(); // allows the browser to restore the context
    this.contextLost = true;
    this.dispatchEvent(new ErrorEvent('error', { message: `WebGL context lost (${this.renderer.kind} renderer)`, error: new Error('WebGL context lost') }));
  };
  private readonly onRestored = () => {
    try {
      this.replaceRenderer(this.renderer.kind);
      this.contextLost = false;
      this.dispatchEvent(new Event('restored'));
    } catch (err) {
      this.dispatchEvent(new ErrorEvent('error', { message: `WebGL context restore failed: ${(err as Error).message}`, error: err }));
    }
  };

  constructor(container: HTMLElement, opts: ViewerOptions) {
    super();
    this.container = container;
    this.opts = { ...opts };
    this.renderer = this.makeRenderer(opts.renderer);
    this.attach(this.renderer);
    if (opts.width !== undefined && opts.height !== undefined) {
      this.cssSize = [opts.width, opts.height];
    } else {
      this.cssSize = this.containerSize();
      if (typeof ResizeObserver !== 'undefined') {
        this.resizeObserver = new ResizeObserver(() => this.resize());
        this.resizeObserver.observe(container);
      }
    }
    this.applySize();
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.canvas;
  }

  /** The current renderer (e.g. to read renderer-specific state such as ImpostorRenderer.primitiveUsed). */
  get sceneRenderer(): SceneRenderer {
    return this.renderer;
  }

  get rendererKind(): RendererKind {
    return this.renderer.kind;
  }

  /** Grid renderer: whether the scene's sphere pairs were uploaded ahead of it (stagePairs); null for other renderers. */
  get gridPairsAhead(): boolean | null {
    return this.renderer.pairsUploadedAhead ?? null;
  }

  get currentScene(): SceneData | null {
    return this.scene;
  }

  /** sceneWorldBounds of the scene given to setScene (null before one); trajectory frames do not change it. */
  get sceneBounds(): { min: [number, number, number]; max: [number, number, number] } | null {
    return this.bounds;
  }

  get pixelRatio(): number {
    return this.opts.pixelRatio ?? (typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1);
  }

  /** Upload a scene (once; nothing per atom happens on the draw path). `fit` (default true) frames it. */
  setScene(scene: SceneData, opts: { fit?: boolean } = {}): void {
    this.renderer.setScene(scene);
    this.scene = scene;
    this.sceneMaxRadius = maxAtomRadius(scene);
    const { min, max } = (this.bounds = sceneWorldBounds(scene));
    if (opts.fit ?? true) this.camera.fit(min, max, this.cssSize[0] / Math.max(1, this.cssSize[1]));
    else this.camera.setSceneBounds(min, max);
  }

  /**
   * A coming grid's sphere pairs, uploaded now by the current renderer if it can (the grid
   * renderer); hand the result to that scene as grid.stagedPairs. Null otherwise.
   */
  stagePairs(parts: readonly PlacedPairs[]): StagedPairs | null {
    return this.renderer.stagePairs?.(parts) ?? null;
  }

  setColors(colors: Uint8Array): void {
    if (!this.scene) throw new Error('Viewer.setColors: no scene');
    this.renderer.setColors(colors);
    this.scene = { ...this.scene, colors };
  }

  /**
   * A new trajectory frame of the current scene's atoms: only the positions (3 × u16 per atom)
   * and their quantization box change. The renderer re-uploads the position buffer in place and
   * dequantizes on the GPU; the camera's near/far bounds follow the box. Throws for renderers
   * without a positions path (the grid ray casters index static atoms): trajectories need the
   * impostor or polygon renderer. The scene a later renderer swap re-uploads holds these positions.
   */
  updatePositions(positions: Uint16Array, bboxMin: [number, number, number], bboxMax: [number, number, number]): void {
    if (!this.scene) throw new Error('Viewer.updatePositions: no scene');
    const r = this.renderer;
    if (!r.updatePositions) throw new Error(`trajectories need the impostor or polygon renderer (the ${r.kind} renderer cannot update positions)`);
    r.updatePositions(positions, bboxMin, bboxMax);
    this.scene = { ...this.scene, positions, bboxMin: [...bboxMin], bboxMax: [...bboxMax] };
    const { min, max } = boxWorldBounds(this.scene, this.sceneMaxRadius);
    this.camera.setSceneBounds(min, max);
  }

  /** False while the renderer's last trajectory draw is still running on the GPU (SceneRenderer.gpuIdle; true when it cannot tell). */
  get gpuIdle(): boolean {
    return this.renderer.gpuIdle ?? true;
  }

  /** True when the current renderer can play trajectories (has `updatePositions`). */
  get canUpdatePositions(): boolean {
    return typeof this.renderer.updatePositions === 'function';
  }

  /**
   * Lighting mode and parameters (validated; throws LightingError naming a bad field). They
   * carry over renderer swaps; renderers without lighting passes (grid-webgl1, polygon) draw phong.
   */
  setLighting(change: Partial<LightingSettings>): void {
    this.lightingSettings = mergeLighting(this.lightingSettings, change);
    this.renderer.setLighting?.(this.lightingSettings);
  }

  get lighting(): LightingSettings {
    return { ...this.lightingSettings };
  }

  /** The mode the current renderer actually draws (phong without float render targets or lighting passes). */
  get effectiveLightingMode(): LightingMode {
    return this.renderer.effectiveLightingMode ?? 'phong';
  }

  /**
   * Triangle meshes (decoded mesh messages) drawn with the spheres, depth-correct; they carry over
   * renderer swaps. Throws on a renderer without meshes (grid-webgl1, polygon).
   */
  setMeshes(meshes: readonly MeshMessage[]): void {
    const r = this.renderer;
    if (!r.setMeshes) {
      if (meshes.length > 0) throw new Error(`meshes need the impostor or grid renderer (the ${r.kind} renderer cannot draw them)`);
    } else {
      r.setMeshes(meshes);
    }
    this.meshes = [...meshes];
  }

  /** The WebGL2 context an overlay must be created in; null when the renderer takes no overlays (polygon, grid-webgl1). */
  get overlayContext(): WebGL2RenderingContext | null {
    const r = this.renderer;
    return r.setOverlay && r.context ? r.context : null;
  }

  get hasOverlay(): boolean {
    return this.overlay !== null;
  }

  /** Draw `overlay` (created in `overlayContext`) after the opaque geometry of every frame; null removes it. */
  setOverlay(overlay: SceneOverlay | null): void {
    const r = this.renderer;
    if (overlay && !r.setOverlay) throw new Error(`the ${r.kind} renderer cannot draw a volume in the same scene (use impostor or grid)`);
    r.setOverlay?.(overlay);
    this.overlay = overlay;
  }

  /** True when the current renderer draws meshes and the deferred lighting modes. */
  get canDrawMeshes(): boolean {
    return typeof this.renderer.setMeshes === 'function';
  }

  /**
   * Switch renderer kind: the new renderer gets its own canvas and the current scene. If it cannot
   * show the scene (e.g. no grid), it throws and the previous renderer stays in place.
   */
  setRenderer(kind: RendererKind): void {
    if (kind === this.renderer.kind && !this.contextLost) return;
    this.replaceRenderer(kind);
  }

  private replaceRenderer(kind: RendererKind): void {
    const next = this.makeRenderer(kind);
    try {
      next.resize(...this.bufferSize());
      if (this.scene) next.setScene(this.scene);
      next.setLighting?.(this.lightingSettings);
      if (this.meshes.length > 0) next.setMeshes?.(this.meshes);
    } catch (err) {
      next.dispose();
      throw err;
    }
    const prev = this.renderer;
    this.detach(prev);
    prev.dispose();
    this.renderer = next;
    this.attach(next);
    this.applySize();
    if (this.overlay) {
      // The overlay's GPU objects belonged to the previous context.
      this.overlay = null;
      this.dispatchEvent(new Event('overlaylost'));
    }
  }

  /** Draw one frame with the current camera. Does not wait for the GPU unless `sync` is set. */
  render(opts: { sync?: boolean } = {}): RenderStats {
    if (this.contextLost || this.disposed) return { frameMs: 0, atomsDrawn: 0, passMs: {}, emptySpaceSkip: null };
    const [w, h] = this.bufferSize();
    const view = this.camera.viewState(w, h);
    const t0 = performance.now();
    const skip = this.renderer.emptySpaceSkip ?? null; // as the draw below uses it (it may upgrade afterwards)
    const { atomsDrawn } = this.renderer.draw(view, { sync: opts.sync ?? false });
    if (opts.sync) this.readPixel(0, 0);
    return { frameMs: performance.now() - t0, atomsDrawn, passMs: this.renderer.passMs ?? {}, emptySpaceSkip: skip };
  }

  /**
   * RGBA of one drawing-buffer pixel, (0, 0) = top left. Reliable right after `render` in the same
   * task, or at any time with `preserveDrawingBuffer`. Waits for the GPU.
   */
  readPixel(x: number, y: number): Uint8Array {
    const canvas = this.renderer.canvas;
    const gl = (canvas.getContext('webgl2') ?? canvas.getContext('webgl')) as WebGLRenderingContext | WebGL2RenderingContext | null;
    const out = new Uint8Array(4);
    if (!gl) return out;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(Math.floor(x), canvas.height - 1 - Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  /** Set a fixed CSS size, or (no arguments) re-read the container's size. */
  resize(width?: number, height?: number): void {
    if (width !== undefined && height !== undefined) {
      this.cssSize = [width, height];
    } else if (this.opts.width === undefined || this.opts.height === undefined) {
      this.cssSize = this.containerSize();
    }
    this.applySize();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.resizeObserver?.disconnect();
    this.detach(this.renderer);
    this.renderer.dispose();
    this.scene = null;
  }

  private makeRenderer(kind: RendererKind): SceneRenderer {
    const ro: RendererOptions = {};
    if (this.opts.preserveDrawingBuffer !== undefined) ro.preserveDrawingBuffer = this.opts.preserveDrawingBuffer;
    if (this.opts.background !== undefined) ro.background = this.opts.background;
    return createRenderer(kind, ro);
  }

  private containerSize(): [number, number] {
    const r = this.container.getBoundingClientRect();
    return [r.width > 0 ? Math.round(r.width) : 512, r.height > 0 ? Math.round(r.height) : 512];
  }

  private bufferSize(): [number, number] {
    const pr = this.pixelRatio;
    return [Math.max(1, Math.round(this.cssSize[0] * pr)), Math.max(1, Math.round(this.cssSize[1] * pr))];
  }

  private applySize(): void {
    const c = this.renderer.canvas;
    c.style.width = `${this.cssSize[0]}px`;
    c.style.height = `${this.cssSize[1]}px`;
    const [w, h] = this.bufferSize();
    if (c.width !== w || c.height !== h) this.renderer.resize(w, h);
  }

  private attach(r: SceneRenderer): void {
    r.canvas.style.display = 'block';
    r.canvas.addEventListener('webglcontextlost', this.onLost);
    r.canvas.addEventListener('webglcontextrestored', this.onRestored);
    this.container.appendChild(r.canvas);
  }

  private detach(r: SceneRenderer): void {
    r.canvas.removeEventListener('webglcontextlost', this.onLost);
    r.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    r.canvas.remove();
  }
}
