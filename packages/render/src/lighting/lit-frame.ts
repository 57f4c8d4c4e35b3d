/**
 * One frame of a WebGL2 sphere renderer (impostor, grid), lighting-aware: `begin` binds and
 * clears the canvas (phong, forward — exactly the renderers' old state) or the G-buffer
 * (deferred modes), the renderer draws its spheres, `meshes` adds the triangle meshes into the
 * same depth buffer, and `end` runs the screen-space passes. Per-pass times in `passMs`.
 * With an overlay (scene-renderer.ts SceneOverlay), a phong frame draws into an off-screen colour +
 * depth texture target that `end` blits to the canvas; then the overlay composites over the canvas
 * with the opaque depth texture (the G-buffer's in the deferred modes).
 * Deferred modes fall back to forward shading when float render targets are missing
 * (`deferredSupported` false; `effectiveMode` then says 'phong').
 */
import type { SceneOverlay, ViewState } from '../scene-renderer.ts';
import type { ProgramCache } from '../shader-source.ts';
import { MeshLayer } from '../mesh-layer.ts';
import { DeferredPipeline } from './deferred-pipeline.ts';
import { DEFAULT_LIGHTING, mergeLighting, type LightingMode, type LightingSettings } from './lighting-settings.ts';
import { PassTimer } from './pass-timer.ts';
import { createOpaqueTarget, deleteOpaqueTarget, floatTargetsSupported, type OpaqueTarget } from './render-targets.ts';

export class LitFrame {
  readonly meshes: MeshLayer;
  readonly deferredSupported: boolean;
  private readonly timer: PassTimer;
  private pipeline: DeferredPipeline | null = null;
  private settings: LightingSettings = { ...DEFAULT_LIGHTING };
  private frameDeferred = false;
  private opaque: OpaqueTarget | null = null;
  overlay: SceneOverlay | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    programs: ProgramCache,
    private readonly background: readonly [number, number, number, number],
  ) {
    this.meshes = new MeshLayer(gl, programs);
    this.timer = new PassTimer(gl);
    this.deferredSupported = floatTargetsSupported(gl);
  }

  get lighting(): LightingSettings {
    return { ...this.settings };
  }

  setLighting(change: Partial<LightingSettings>): void {
    this.settings = mergeLighting(this.settings, change);
  }

  /** The mode actually drawn (phong when the deferred pipeline is unavailable). */
  get effectiveMode(): LightingMode {
    return this.deferredSupported ? this.settings.mode : 'phong';
  }

  /**
   * Whether anything after the sphere pass reads this frame's depth (valid between begin and end):
   * meshes depth-tested against the spheres, an overlay compositing over them, or the deferred
   * passes. Without any of them a sphere pass may skip writing depth.
   */
  get depthNeeded(): boolean {
    return this.frameDeferred || this.overlay !== null || this.meshes.count > 0;
  }

  /** Whether the current frame writes the G-buffer (valid between begin and end). */
  get deferred(): boolean {
    return this.frameDeferred;
  }

  get passMs(): Record<string, number> {
    return this.timer.passMs;
  }

  get timingSource(): 'gpu' | 'cpu' {
    return this.timer.source;
  }

  /** Bind and clear the frame's target, set the sphere passes' depth state, start timing the spheres. */
  begin(width: number, height: number, sync: boolean): void {
    const gl = this.gl;
    this.frameDeferred = this.effectiveMode !== 'phong';
    this.timer.beginFrame(sync);
    this.timer.begin('spheres');
    if (this.frameDeferred) {
      this.pipeline ??= new DeferredPipeline(gl);
      this.pipeline.beginGeometry(width, height);
    } else {
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.overlay ? this.opaqueTarget(width, height).framebuffer : null);
      gl.viewport(0, 0, width, height);
      gl.clearColor(...this.background);
      gl.clearDepth(1);
      gl.depthMask(true);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    }
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.BLEND);
  }

  /** Meshes (if any) into the same depth buffer, then the screen-space passes; ends the frame's timing. */
  end(view: ViewState): void {
    if (this.meshes.count > 0) {
      this.timer.begin('meshes');
      this.meshes.draw(view, this.frameDeferred);
    }
    if (this.frameDeferred) this.pipeline!.resolve(view, this.settings, this.background, this.timer);
    const overlay = this.overlay;
    if (overlay) {
      const gl = this.gl;
      let depth: WebGLTexture;
      if (this.frameDeferred) depth = this.pipeline!.depthTexture!;
      else {
        const t = this.opaque!;
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.framebuffer);
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
        gl.blitFramebuffer(0, 0, t.width, t.height, 0, 0, t.width, t.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
        depth = t.depth;
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      this.timer.begin('overlay');
      overlay.draw(view, depth);
      this.timer.end();
    }
    this.timer.endFrame();
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, null);
  }

  private opaqueTarget(width: number, height: number): OpaqueTarget {
    const t = this.opaque;
    if (t && t.width === width && t.height === height) return t;
    if (t) deleteOpaqueTarget(this.gl, t);
    this.opaque = createOpaqueTarget(this.gl, width, height);
    return this.opaque;
  }

  dispose(): void {
    this.meshes.clear();
    this.timer.dispose();
    this.pipeline?.dispose();
    this.pipeline = null;
    if (this.opaque) deleteOpaqueTarget(this.gl, this.opaque);
    this.opaque = null;
    this.overlay = null;
  }
}
