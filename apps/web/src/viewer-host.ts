/**
 * Owns the render package's Viewer inside the page's viewport element: creates it on first use,
 * keeps its drawing buffer the size of the element, frames the molecule (every assembly operator
 * included), and reads one pixel back so a frame can be waited for.
 */
import { DEFAULT_LIGHTING, Viewer, boxFitPoints, fitPointSets, mergeLighting, scenePointSets, sceneWorldBounds, worldPointSet, type AffinePointSet, type LightingMode, type LightingSettings, type PlacedPairs, type RendererKind, type SceneData, type SceneOverlay, type StagedPairs } from '@vizstream/render';
import type { MeshMessage } from '@vizstream/codec';
import type { FrameInfo } from './render-loop.ts';

export class ViewerHost {
  private viewer: Viewer | null = null;
  private readonly observer: ResizeObserver;
  /** World box (every assembly operator, radii included) of the scene's positions, computed once per scene. */
  private bounds: { positions: Uint16Array; min: [number, number, number]; max: [number, number, number] } | null = null;

  constructor(
    readonly container: HTMLElement,
    private readonly hooks: { resized(): void; error(message: string): void; restored(): void; overlayLost?(): void },
  ) {
    // The Viewer follows the container's size itself; this one only asks for a new frame.
    this.observer = new ResizeObserver(() => {
      if (!this.viewer) return;
      this.viewer.resize();
      this.hooks.resized();
    });
    this.observer.observe(container);
  }

  get kind(): RendererKind | null {
    return this.viewer ? this.viewer.rendererKind : null;
  }

  private wantedKind: RendererKind = 'impostor';
  private lightingSettings: LightingSettings = { ...DEFAULT_LIGHTING };
  /** World points of the scene for a tight fit (recomputed when the positions array changes). */
  private fitCache: { positions: Uint16Array; sets: AffinePointSet[]; radius: number } | null = null;
  private lastPassMs: Record<string, number> = {};
  private lastSkip: 'chessboard' | 'octant' | null = null;
  /** World box of the overlay (a volume in the same scene): fit and the clip planes cover it too. */
  private overlayBounds: { min: [number, number, number]; max: [number, number, number] } | null = null;

  /** The context a same-scene volume renderer must use; null without a viewer or with a renderer that takes no overlays. */
  get overlayContext(): WebGL2RenderingContext | null {
    return this.viewer?.overlayContext ?? null;
  }

  /** Draw `overlay` after the molecule in every frame (null removes it); `bounds` joins the molecule's box. */
  setOverlay(overlay: SceneOverlay | null, bounds: { min: [number, number, number]; max: [number, number, number] } | null): void {
    const v = this.ensure();
    v.setOverlay(overlay);
    this.overlayBounds = overlay ? bounds : null;
    const scene = v.currentScene;
    if (scene) {
      const { min, max } = this.worldBox(scene);
      v.camera.setSceneBounds(min, max);
    }
  }

  /** Lighting for this and every later Viewer (validated; throws LightingError on a bad field). */
  setLighting(change: Partial<LightingSettings>): void {
    this.lightingSettings = mergeLighting(this.lightingSettings, change);
    this.viewer?.setLighting(this.lightingSettings);
  }

  get lighting(): LightingSettings {
    return { ...this.lightingSettings };
  }

  /** The mode actually drawn (phong on renderers without lighting passes or float render targets). */
  get effectiveLightingMode(): LightingMode {
    return this.viewer?.effectiveLightingMode ?? 'phong';
  }

  /** Decoded mesh messages drawn with the spheres (throws on renderers without meshes). */
  setMeshes(meshes: readonly MeshMessage[]): void {
    this.ensure().setMeshes(meshes);
  }

  /** Milliseconds per pass of the last drawn frame. */
  get passMs(): Record<string, number> {
    return { ...this.lastPassMs };
  }

  /** The grid renderer's empty-space skipping in the last drawn frame (null for other renderers). */
  get emptySpaceSkip(): 'chessboard' | 'octant' | null {
    return this.lastSkip;
  }

  /** The grid renderer: whether the scene's sphere pairs were uploaded while its worker finished the grid (null otherwise). */
  get gridPairsAhead(): boolean | null {
    return this.viewer?.gridPairsAhead ?? null;
  }

  get ready(): boolean {
    return this.viewer !== null;
  }

  get scene(): SceneData | null {
    return this.viewer?.currentScene ?? null;
  }

  get canvas(): HTMLCanvasElement | null {
    return this.viewer?.canvas ?? null;
  }

  /** Create the Viewer if there is none yet (throws with the WebGL error if it cannot). */
  ensure(kind: RendererKind = this.wantedKind): Viewer {
    if (this.viewer) return this.viewer;
    const v = new Viewer(this.container, { renderer: kind });
    v.setLighting(this.lightingSettings);
    v.addEventListener('error', (e) => this.hooks.error((e as ErrorEvent).message || 'WebGL error'));
    v.addEventListener('restored', () => this.hooks.restored());
    v.addEventListener('overlaylost', () => {
      this.overlayBounds = null;
      this.hooks.overlayLost?.();
    });
    this.viewer = v;
    return v;
  }

  /**
   * Upload a scene without moving the camera (the app decides between fit and a camera from the
   * link). The camera's near/far bounds cover every assembly operator.
   */
  setScene(scene: SceneData): void {
    const v = this.ensure();
    v.setScene(scene, { fit: false });
    const b = v.sceneBounds;
    if (b) this.bounds = { positions: scene.positions, min: b.min, max: b.max }; // not computed twice
    const { min, max } = this.worldBox(scene);
    v.camera.setSceneBounds(min, max);
  }

  /** A coming client-side grid's sphere pairs, uploaded now when the current renderer can (Viewer.stagePairs). */
  stageGridPairs(parts: readonly PlacedPairs[]): StagedPairs | null {
    return this.viewer?.stagePairs(parts) ?? null;
  }

  setColors(colors: Uint8Array): void {
    this.viewer?.setColors(colors);
  }

  /** A trajectory frame: new positions and quantization box for the scene on screen (throws for the grid renderers). */
  updatePositions(positions: Uint16Array, bboxMin: [number, number, number], bboxMax: [number, number, number]): void {
    if (!this.viewer) throw new Error('no viewer to update');
    this.viewer.updatePositions(positions, bboxMin, bboxMax);
  }

  /** False while the last trajectory draw is still running on the GPU (non-blocking; true without a viewer). */
  get gpuIdle(): boolean {
    return this.viewer?.gpuIdle ?? true;
  }

  /** True when the current renderer can play trajectories. */
  get canUpdatePositions(): boolean {
    return this.viewer?.canUpdatePositions ?? false;
  }

  /** Swap renderers; when the new one cannot take the scene the Viewer keeps the previous one and this rethrows. */
  setRenderer(kind: RendererKind): void {
    this.wantedKind = kind;
    if (!this.viewer) return;
    try {
      this.viewer.setRenderer(kind);
    } catch (e) {
      this.wantedKind = this.viewer.rendererKind;
      throw new Error(`${kind} renderer: ${(e as Error).message}`);
    }
  }

  fit(): void {
    const v = this.viewer;
    const scene = v?.currentScene;
    if (!v || !scene) return;
    const { min, max } = this.worldBox(scene);
    const r = this.container.getBoundingClientRect();
    const aspect = Math.max(1, r.width) / Math.max(1, r.height);
    v.camera.fit(min, max, aspect); // scene bounds for near/far, and the fallback framing
    // The atoms straight from their u16 positions, per group and operator (no world copy).
    if (this.fitCache?.positions !== scene.positions) this.fitCache = { positions: scene.positions, ...scenePointSets(scene) };
    const atoms = this.fitCache;
    const o = this.overlayBounds;
    // A volume in the same scene: its box corners join the atoms (radius 0 for the corners is
    // covered by framing the atoms with their radius and the corners with the same one).
    const sets = o ? [...atoms.sets, worldPointSet(boxFitPoints(o.min, o.max).xyz)] : atoms.sets;
    fitPointSets(v.camera, sets, atoms.radius, aspect);
  }

  /** The molecule's world box joined with the overlay's (same camera, same fit for a combined scene). */
  private worldBox(scene: SceneData): { min: [number, number, number]; max: [number, number, number] } {
    if (this.bounds?.positions !== scene.positions) this.bounds = { positions: scene.positions, ...sceneWorldBounds(scene) };
    const o = this.overlayBounds;
    if (!o) return this.bounds;
    const m = this.bounds;
    return {
      min: [Math.min(m.min[0], o.min[0]), Math.min(m.min[1], o.min[1]), Math.min(m.min[2], o.min[2])],
      max: [Math.max(m.max[0], o.max[0]), Math.max(m.max[1], o.max[1]), Math.max(m.max[2], o.max[2])],
    };
  }

  rotate(dx: number, dy: number): void {
    this.viewer?.camera.rotate(dx, dy);
  }

  pan(dx: number, dy: number): void {
    this.viewer?.camera.pan(dx, dy);
  }

  zoom(factor: number): void {
    this.viewer?.camera.zoom(factor);
  }

  /** Turn the molecule about the screen's vertical axis. */
  spin(radians: number): void {
    this.viewer?.camera.spin([0, 1, 0], radians);
  }

  cameraString(): string | null {
    return this.viewer ? this.viewer.camera.toString() : null;
  }

  /** Apply a camera string (throws CameraParseError on a malformed one, leaving the camera as it was). */
  setCamera(text: string): void {
    this.ensure().camera.setFromString(text);
  }

  /** Draw one frame; with `sync`, the time includes a 1-pixel read-back that waits for the GPU. */
  draw(sync: boolean): FrameInfo | null {
    if (!this.viewer || !this.viewer.currentScene) return null;
    const r = this.viewer.render({ sync });
    this.lastPassMs = r.passMs;
    this.lastSkip = r.emptySpaceSkip;
    return { frameMs: r.frameMs, atomsDrawn: r.atomsDrawn };
  }

  dispose(): void {
    this.observer.disconnect();
    this.viewer?.dispose();
    this.viewer = null;
  }
}
