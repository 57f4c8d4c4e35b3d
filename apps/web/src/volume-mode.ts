/**
 * Volume mode (`/?volume=ID`): a VolumeRenderer on its own canvas inside the viewport (the
 * molecule canvas is hidden meanwhile), an orbit camera, the brick-fetch worker, the panel and
 * the address bar. The image is drawn as soon as the first (coarsest) brick is uploaded and
 * refines as bricks arrive; the camera stays live throughout. A failing request (HTTP error, a
 * brick that does not decode) puts its message in the banner and leaves the image on screen.
 *
 * With a structure on screen (`/?structure=S&volume=ID`, or openVolume after a structure, or a
 * structure loaded while a volume is shown) the volume joins the molecule's scene instead: the
 * VolumeRenderer lives in the molecule renderer's context as its overlay (drawn after the spheres
 * with their depth texture, so rays stop at the atoms), with the molecule's camera and a fit to
 * the union of both boxes. `setVisible` hides and shows it without re-streaming.
 */
import { OrbitCamera, VolumeRenderer, type VolumeSetup, boxToWorldFromAffine, transferFunctionPreset, type ResidencyScheme, type SceneOverlay, type TransferFunctionPreset, type ViewState, type VolumeRenderSettings } from '@vizstream/render';
import { ViewDeferred as Deferred } from './deferred.ts';
import type { FrameInfo, RenderLoop } from './render-loop.ts';
import type { ScreenHandover } from './app.ts';
import { listVolumes, variantBase } from './volume-api.ts';
import { VolumeClient } from './volume-client.ts';
import { VolumeControls } from './volume-controls.ts';
import { isImportanceMeasure, type ImportanceMeasure, type VolumeMetaDoc } from './volume-meta.ts';
import type { VolumeBrickReply, VolumeMetaReply, VolumePreviewReply } from './volume-protocol.ts';
import type { VolumeStats } from './volume-stats.ts';
import { RefinementPacer } from './refinement-pacer.ts';
import { transferFunctionFromFile } from './volume-tf-file.ts';
import { DEFAULT_VARIANT, isVariant, readVolumeFromUrl, sixteenBitVariant, writeVolumeToUrl, type VolumeLink } from './volume-url.ts';

type WorldBox = { min: [number, number, number]; max: [number, number, number] };

/** The molecule viewer, seen from a volume that joins its scene. */
export interface MoleculeScene {
  /** Its WebGL2 context while a structure is on screen with a renderer that takes overlays; else null. */
  overlayContext(): WebGL2RenderingContext | null;
  /** Draw `overlay` in the molecule's frames (null removes it); `bounds` joins the molecule's box. */
  setOverlay(overlay: SceneOverlay | null, bounds: WorldBox | null): void;
  /** Frame the union of the molecule's and the overlay's boxes. */
  fit(): void;
}

export interface VolumeModeDeps {
  container: HTMLElement;
  molecule: MoleculeScene;
  loop: RenderLoop;
  error(message: string): void;
  ok(): void;
  /** The volume took over the viewport (leave structure / trajectory state); `handover` settles with its first image. */
  entered(handover: ScreenHandover): void;
  /** The user picked "none": show structures again. */
  left(): void;
}

export interface OpenVolumeOptions {
  volume: string;
  variant?: string;
  scheme?: ResidencyScheme;
  importance?: ImportanceMeasure;
  mode?: 'mip' | 'tf';
  step?: number;
  /** Test hook: fetch only this many bricks until `releaseHold()` (the first image waits for them). */
  holdAfter?: number | null;
  /**
   * Voxel precision on the GPU: 16 keeps 16-bit sources (CT) at 16 bits (R16 / R32F / R16F, u16
   * bricks normalized to the value range; a thesis/u8 variant becomes the u16 one of the same
   * brick size); falls back to 8 where the GPU filters no 16-bit format. Default: as before (8).
   */
  bits?: 8 | 16;
  /** Test hook: largest single 3D texture of the mip scheme in bytes (a larger level 0 goes into z slabs). */
  textureBudget?: number;
}

export interface RenderingChange {
  mode?: 'mip' | 'tf';
  step?: number;
  importance?: ImportanceMeasure;
  shading?: boolean;
  skipping?: boolean;
  earlyTermination?: boolean;
  jitter?: boolean;
  /** Voxel precision (8 | 16): re-streams the volume on screen. */
  bits?: 8 | 16;
}

interface Request {
  seq: number;
  volume: string;
  variant: string;
  scheme: ResidencyScheme;
  /** Precision of this request's plans (16 only where the GPU takes it). */
  bits: 8 | 16;
  textureBudget: number | undefined;
  startedAt: number;
  meta: VolumeMetaReply | null;
  first: Deferred<void>;
  done: Deferred<void>;
  received: number;
  /** Plans that arrived before the first image (from the preview) was drawn: applied right after it. */
  pending: VolumeBrickReply[];
  /** The worker's done came while plans were pending. */
  donePending: boolean;
  /** The first image came from a preview (its bytes are counted there). */
  previewed: boolean;
}

export class VolumeMode {
  readonly camera = new OrbitCamera();
  readonly controls: VolumeControls;
  private readonly client: VolumeClient;
  private renderer: VolumeRenderer | null = null;
  /** The renderer draws in the molecule's context, as its overlay (a combined scene). */
  private inScene = false;
  private visible = true;
  /** The volume to open in the molecule's scene once a structure is shown. */
  private pendingScene: OpenVolumeOptions | null = null;
  private fittedVolume: string | null = null;
  private tf: Uint8Array = transferFunctionPreset('grey');
  private readonly overlay: SceneOverlay = { draw: (view, depth) => this.drawInScene(view, depth) };
  private request: Request | null = null;
  /** The request whose data is on screen. */
  private shown: Request | null = null;
  private active_ = false;
  private importance: ImportanceMeasure = 'entropy';
  private preset: TransferFunctionPreset | null = 'grey';
  private settings: VolumeRenderSettings | null = null;
  private stats_: Omit<VolumeStats, 'mode' | 'step' | 'importance' | 'scheme' | 'combined' | 'visible' | 'bits' | 'voxelFormat' | 'textureBytes' | 'slabs'> = VolumeMode.emptyStats();
  /** ms from the request to meta.json at the main thread, for the request not shown yet. */
  private metaMs: number | null = null;
  private scheme: ResidencyScheme = 'thesis';
  private bits: 8 | 16 = 8;
  private firstPending = false;
  /** The first image of the volume's own view since it took the screen, for the page's `loaded` (see open). */
  private screenFirst: Deferred<FrameInfo> | null = null;
  /** Timer of a streamed frame waiting for the GPU (0: none). */
  private frameWait = 0;
  /** Timer of the poll that sees the last frame finished on the GPU (0: none). */
  private fenceWatch = 0;
  private readonly pacer = new RefinementPacer();
  /** Bricks were uploaded since the last drawn frame (a waiting streamed frame is still needed). */
  private undrawn = false;
  private lastReadout = 0;
  private readonly observer: ResizeObserver;
  private cssSize: [number, number] = [1, 1];

  constructor(private readonly d: VolumeModeDeps) {
    this.client = new VolumeClient({
      meta: (r) => this.onMeta(r),
      preview: (r) => this.onPreview(r),
      brick: (r) => this.onBrick(r),
      done: () => this.onDone(),
      error: (m) => this.onError(m),
    });
    this.controls = new VolumeControls({
      select: (id) => {
        if (id) void this.open({ volume: id }).catch(() => undefined);
        else this.close();
      },
      mode: (mode) => void this.setRendering({ mode }).catch(() => undefined),
      preset: (p) => this.setPreset(p),
      file: (f) => void this.loadTransferFile(f).catch(() => undefined),
      step: (step) => void this.setRendering({ step }).catch(() => undefined),
      importance: (importance) => void this.setRendering({ importance }).catch(() => undefined),
      scheme: (scheme) => {
        if (this.shown || this.request) void this.open({ volume: (this.request ?? this.shown)!.volume, variant: (this.request ?? this.shown)!.variant, scheme }).catch(() => undefined);
        else this.scheme = scheme;
      },
      flags: (f) => void this.setRendering(f).catch(() => undefined),
      visible: (v) => void this.setVisible(v).catch(() => undefined),
      bits: (bits) => void this.setRendering({ bits }).catch(() => undefined),
    });
    this.observer = new ResizeObserver(() => {
      if (this.active_) this.applySize();
    });
    this.observer.observe(d.container);
  }

  private static emptyStats(): Omit<VolumeStats, 'mode' | 'step' | 'importance' | 'scheme' | 'combined' | 'visible' | 'bits' | 'voxelFormat' | 'textureBytes' | 'slabs'> {
    return { firstImage: { metaMs: null, fetchMs: null, decodeMs: null, brickMs: null, uploadMs: null, drawMs: null, textureBytes: null }, volume: null, variant: null, bricksLoaded: 0, bricksTotal: 0, bytesReceived: 0, firstImageMs: null, firstBrickMs: null, refinementMs: null, fullResolutionFraction: 0, bricksRedundant: 0, work: { decodeMs: 0, planMs: 0, uploadMs: 0, frames: 0, frameGpuMs: 0 }, frameMs: 0, dims: null, levels: 0, loading: false, error: null };
  }

  /** The volume has the viewport to itself (its own canvas and camera). */
  get active(): boolean {
    return this.active_;
  }

  /** The volume is part of the molecule's scene. */
  get combined(): boolean {
    return this.inScene;
  }

  /** The volume named by the page's link, if any. */
  linked(): VolumeLink | null {
    return readVolumeFromUrl();
  }

  async refreshList(): Promise<void> {
    this.controls.setEntries(await listVolumes(), this.request?.volume ?? this.shown?.volume ?? null);
  }

  /** The current renderer, or one on its own canvas when there is none yet. */
  private ensureRenderer(): VolumeRenderer {
    return this.renderer ?? this.rendererFor(null);
  }

  /**
   * A renderer in `ctx` (the molecule's context; null: its own canvas), replacing one elsewhere.
   * Transfer function and settings carry over; the new renderer holds no volume yet.
   */
  private rendererFor(ctx: WebGL2RenderingContext | null): VolumeRenderer {
    const cur = this.renderer;
    // A renderer whose context is lost (e.g. an allocation the GPU could not hold) is replaced by
    // one on a fresh canvas and context: the next volume loads instead of failing on a dead one.
    if (cur && !cur.gl.isContextLost() && (ctx ? this.inScene && cur.gl === ctx : !this.inScene)) return cur;
    const r = ctx ? new VolumeRenderer({ gl: ctx }) : new VolumeRenderer();
    if (!ctx) {
      r.canvas.dataset.testid = 'volume-canvas';
      r.canvas.style.display = 'none';
      r.canvas.addEventListener('webglcontextlost', () => {
        this.onError('WebGL context lost (volume renderer): the GPU gave up on this volume');
      });
      if (cur && !this.inScene) {
        // Take the old canvas's place (and visibility) in the viewport.
        r.canvas.style.display = cur.canvas.style.display;
        cur.canvas.replaceWith(r.canvas);
      } else this.d.container.appendChild(r.canvas);
    }
    r.setTransferFunction(this.tf);
    if (this.settings) r.setSettings(this.settings);
    this.settings = { ...r.settings };
    if (cur) this.dropRenderer();
    this.renderer = r;
    this.inScene = ctx !== null;
    return r;
  }

  /** Dispose the renderer (removing its overlay or canvas); what it showed must be streamed again. */
  private dropRenderer(): void {
    const r = this.renderer;
    if (!r) return;
    if (this.inScene) {
      this.d.molecule.setOverlay(null, null);
      try {
        r.dispose();
      } catch {
        /* its context is gone */
      }
    } else {
      r.canvas.remove();
      r.dispose();
    }
    this.renderer = null;
    this.inScene = false;
    this.shown = null;
  }

  /** Settles the first image of the volume's own view (see open), once. */
  private settleScreenFirst(outcome: FrameInfo | Error): void {
    const d = this.screenFirst;
    if (!d) return;
    this.screenFirst = null;
    if (outcome instanceof Error) d.reject(outcome);
    else d.resolve(outcome);
  }

  /** Shows the volume's own canvas in place of the molecule's; true when it was not shown yet. */
  private enter(): boolean {
    if (this.active_) return false;
    const r = this.rendererFor(null);
    for (const c of Array.from(this.d.container.querySelectorAll('canvas'))) if (c !== r.canvas) c.style.visibility = 'hidden';
    r.canvas.style.display = 'block';
    this.d.container.classList.add('volume-view');
    this.active_ = true;
    this.applySize();
    return true;
  }

  /** Close the volume: stop fetching, remove it from the molecule's scene or hide its canvas (showing the molecule canvas again). */
  exit(): void {
    this.pendingScene = null;
    if (this.inScene) {
      this.client.close();
      if (this.request && this.request !== this.shown) this.request.first.reject(new Error('volume closed'));
      this.settleScreenFirst(new Error('volume closed'));
      this.request = null;
      this.dropRenderer();
      this.fittedVolume = null;
      this.visible = true;
      this.stats_ = VolumeMode.emptyStats();
      this.controls.show(this.view());
      this.controls.readoutStats(null);
      writeVolumeToUrl(null);
      this.d.loop.request();
      return;
    }
    if (!this.active_) return;
    this.leaveViewport();
    writeVolumeToUrl(null);
  }

  /** Close the volume; a volume that had the viewport to itself gives it back to the structures. */
  close(): void {
    const own = this.active_ && !this.inScene;
    this.exit();
    if (own) this.d.left();
  }

  /** Own view only: stop fetching and hide the volume canvas (the link stays). */
  private leaveViewport(): void {
    if (!this.active_) return;
    this.active_ = false;
    this.client.close();
    if (this.request && this.request !== this.shown) this.request.first.reject(new Error('volume view closed'));
    this.settleScreenFirst(new Error('volume view closed'));
    this.request = null;
    if (this.renderer) this.renderer.canvas.style.display = 'none';
    for (const c of Array.from(this.d.container.querySelectorAll('canvas'))) c.style.visibility = '';
    this.d.container.classList.remove('volume-view');
    this.controls.show(this.view());
    this.controls.readoutStats(null);
  }

  /**
   * A structure is being requested: a volume on its own canvas gives the viewport back and joins
   * the structure's scene once that is shown (`structureShown`); one already in the scene stays.
   */
  structureRequested(): void {
    if (!this.active_) return;
    const v = this.request ?? this.shown;
    this.pendingScene = v ? { volume: v.volume, variant: v.variant, scheme: v.scheme } : null;
    this.leaveViewport();
  }

  /** Open `o` in the molecule's scene once a structure is shown (a link naming both). */
  openWithStructure(o: OpenVolumeOptions): void {
    this.pendingScene = o;
  }

  /** A structure is on screen: a pending volume joins its scene. */
  structureShown(): void {
    const o = this.pendingScene;
    if (!o || !this.d.molecule.overlayContext()) return;
    this.pendingScene = null;
    void this.open(o).catch(() => undefined);
  }

  /** The molecule's renderer was replaced (its context with it): stream the volume again into the new one. */
  overlayLost(): void {
    if (!this.inScene) return;
    const v = this.request ?? this.shown;
    this.client.close();
    try {
      this.renderer?.dispose();
    } catch {
      /* its context is gone */
    }
    this.renderer = null;
    this.inScene = false;
    this.shown = null;
    this.request = null;
    if (!v) return;
    const o: OpenVolumeOptions = { volume: v.volume, variant: v.variant, scheme: v.scheme };
    if (this.d.molecule.overlayContext()) void this.open(o).catch(() => undefined);
    else {
      this.pendingScene = o;
      this.d.error('This renderer cannot draw a volume in the same scene (use impostor or grid)');
    }
  }

  /** Show or hide a volume that is part of the molecule's scene (no re-streaming); resolves once drawn. */
  setVisible(visible: boolean): Promise<FrameInfo> {
    if (!this.inScene) return Promise.reject(new Error('no volume in the molecule scene (open a structure, then a volume)'));
    this.visible = visible;
    if (this.shown && this.renderer) this.d.molecule.setOverlay(visible ? this.overlay : null, visible ? this.renderer.worldBounds() : null);
    this.syncUi();
    return this.d.loop.nextFrame();
  }

  private applySize(): void {
    const r = this.renderer;
    if (!r) return;
    const rect = this.d.container.getBoundingClientRect();
    this.cssSize = [Math.max(1, Math.round(rect.width)), Math.max(1, Math.round(rect.height))];
    const pr = typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1;
    r.canvas.style.width = `${this.cssSize[0]}px`;
    r.canvas.style.height = `${this.cssSize[1]}px`;
    r.resize(Math.max(1, Math.round(this.cssSize[0] * pr)), Math.max(1, Math.round(this.cssSize[1] * pr)));
    this.d.loop.request();
  }

  /** Open a server volume; resolves once its first image (the first brick) is drawn. */
  open(o: OpenVolumeOptions): Promise<void> {
    const variant = o.variant ?? this.request?.variant ?? this.shown?.variant ?? DEFAULT_VARIANT;
    if (!isVariant(variant)) return Promise.reject(new Error(`unknown variant "${variant}" (e.g. 64-thesis, 32-u8-snappy)`));
    if (o.scheme !== undefined && o.scheme !== 'thesis' && o.scheme !== 'mip') return Promise.reject(new Error(`scheme must be thesis or mip, got "${String(o.scheme)}"`));
    if (o.importance !== undefined && !isImportanceMeasure(o.importance)) return Promise.reject(new Error(`unknown importance measure "${String(o.importance)}"`));
    if (o.bits !== undefined && o.bits !== 8 && o.bits !== 16) return Promise.reject(new Error(`bits must be 8 or 16, got "${String(o.bits)}"`));
    const ctx = this.d.molecule.overlayContext();
    let r: VolumeRenderer;
    let entered = false;
    try {
      if (ctx) {
        this.pendingScene = null;
        r = this.rendererFor(ctx);
      } else {
        entered = this.enter();
        r = this.rendererFor(null);
      }
    } catch (e) {
      return Promise.reject(e as Error);
    }
    if (entered) {
      // The page's `loaded` now stands for this view: the first image drawn in it, whichever
      // request (this one, or one that supersedes it) draws it.
      const first = new Deferred<FrameInfo>();
      this.screenFirst = first;
      this.d.entered({ structure: o.volume, drawn: first.promise });
    }
    try {
      const s: Partial<VolumeRenderSettings> = {};
      if (o.mode !== undefined) s.mode = o.mode;
      if (o.step !== undefined) s.step = o.step;
      r.setSettings(s);
      this.settings = { ...r.settings };
    } catch (e) {
      this.settleScreenFirst(e as Error);
      return Promise.reject(e as Error);
    }
    if (o.scheme) this.scheme = o.scheme;
    if (o.importance) this.importance = o.importance;
    if (o.bits) this.bits = o.bits;
    const bits: 8 | 16 = this.bits === 16 && r.voxelFormatFor(16) !== 'r8' ? 16 : 8;
    const fetched = bits === 16 ? sixteenBitVariant(variant) : variant;
    if (this.request && this.request !== this.shown) this.request.first.reject(new Error('superseded by another volume request'));
    const startedAt = performance.now();
    const seq = this.client.open({ base: variantBase(o.volume, fetched), scheme: this.scheme, measure: this.importance, holdAfter: o.holdAfter ?? null, bits });
    const req: Request = { seq, volume: o.volume, variant: fetched, scheme: this.scheme, bits, textureBudget: o.textureBudget, startedAt, meta: null, first: new Deferred<void>(), done: new Deferred<void>(), received: 0, pending: [], donePending: false, previewed: false };
    req.first.promise.catch(() => undefined);
    req.done.promise.catch(() => undefined);
    this.request = req;
    this.stats_.loading = true;
    this.syncUi();
    return req.first.promise;
  }

  /** Resolves once every brick of the current request is uploaded and drawn. */
  whenRefined(): Promise<void> {
    const r = this.request ?? this.shown;
    return r ? r.done.promise : Promise.reject(new Error('no volume open'));
  }

  /** Test hook: fetch the rest of the bricks after `holdAfter`. */
  releaseHold(): void {
    this.client.hold(null);
  }

  private onMeta(r: VolumeMetaReply): void {
    const req = this.request;
    if (!req || req.seq !== r.seq) return;
    req.meta = r;
    this.metaMs = performance.now() - req.startedAt;
  }

  /** The renderer shows request `req` from now on (its first data arrived): stats, camera, overlay, link. */
  private show(req: Request, r: VolumeRenderer, setVolume: (r: VolumeRenderer, setup: VolumeSetup) => void): boolean {
    const meta: VolumeMetaDoc = req.meta!.meta;
    const sameVolume = this.fittedVolume === req.volume;
    const arrived = performance.now();
    try {
      const layout = { dims: meta.dims, brickSize: meta.brickSize, levels: meta.levels.map((l) => ({ dims: l.dims, bricks: l.bricks })) };
      const placement = { spacing: meta.spacing, origin: meta.origin, ...(meta.voxelToWorld ? { voxelToWorld: boxToWorldFromAffine(meta.voxelToWorld) } : {}) };
      setVolume(r, { layout, scheme: req.scheme, placement, occupancyCell: req.meta!.occupancyCell, bits: req.bits, ...(req.textureBudget !== undefined ? { maxTextureBytes: req.textureBudget } : {}) });
    } catch (e) {
      this.onError((e as Error).message);
      return false;
    }
    this.shown = req;
    const uploaded = performance.now();
    this.stats_ = { ...VolumeMode.emptyStats(), volume: req.volume, variant: req.variant, bricksTotal: req.meta!.bricksTotal, dims: meta.dims, levels: meta.levels.length, loading: true, firstBrickMs: arrived - req.startedAt };
    this.stats_.firstImage = { metaMs: this.metaMs, fetchMs: null, decodeMs: null, brickMs: arrived - req.startedAt, uploadMs: uploaded - arrived, drawMs: null, textureBytes: null };
    const box = r.worldBounds()!;
    if (this.inScene) {
      this.d.molecule.setOverlay(this.visible ? this.overlay : null, this.visible ? box : null);
      if (!sameVolume) this.d.molecule.fit();
    } else if (!sameVolume) {
      this.camera.fit(box.min, box.max, this.cssSize[0] / this.cssSize[1]);
    }
    this.fittedVolume = req.volume;
    this.firstPending = true;
    this.d.ok();
    writeVolumeToUrl(this.link());
    return true;
  }

  /** The coarsest brick alone: the first image, in a texture of its size (no full-size allocation yet). */
  private onPreview(p: VolumePreviewReply): void {
    const req = this.request;
    if (!req || req.seq !== p.seq || !req.meta || this.shown === req) return;
    const r = this.ensureRenderer();
    if (!this.show(req, r, (rr, setup) => rr.setPreview(setup, p.level, p.data))) return;
    req.previewed = true;
    this.stats_.firstImage.fetchMs = p.fetchMs;
    this.stats_.firstImage.decodeMs = p.decodeMs;
    this.stats_.bytesReceived += p.bytes;
    this.stats_.bricksLoaded = 1;
    this.d.loop.request();
  }

  private onBrick(b: VolumeBrickReply): void {
    const req = this.request;
    if (!req || req.seq !== b.seq || !req.meta) return;
    const r = this.ensureRenderer();
    if (this.shown !== req) {
      // The first brick of a new request without a preview: the new volume replaces the old image now.
      const t = performance.now();
      if (!this.show(req, r, (rr, setup) => rr.setVolume(setup))) return;
      this.stats_.firstImage.fetchMs = b.fetchMs;
      this.stats_.firstImage.decodeMs = b.decodeMs;
      this.applyBrick(b);
      this.stats_.firstImage.uploadMs = performance.now() - t;
      return;
    } else if ((this.firstPending && (!this.inScene || this.visible)) || req.pending.length > 0) {
      // The first image (from the preview) is not drawn yet: no full-size texture before it.
      req.pending.push(b);
      return;
    }
    this.applyBrick(b);
  }

  private applyBrick(b: VolumeBrickReply): void {
    const r = this.renderer;
    if (!r) return;
    const t = performance.now();
    try {
      r.apply(b.plan);
    } catch (e) {
      this.onError(`brick ${b.plan.level}/${b.plan.brick.join('_')}: ${(e as Error).message}`);
      return;
    }
    const s = this.stats_;
    s.work.uploadMs += performance.now() - t;
    s.work.decodeMs += b.decodeMs;
    s.work.planMs += b.planMs;
    s.bricksLoaded = b.delivered;
    // The preview already counted the first brick's bytes.
    if (b.delivered > 1 || !this.shown?.previewed) s.bytesReceived += b.bytes;
    s.fullResolutionFraction = b.plan.fullResolutionFraction;
    if (b.plan.claimed === 0) s.bricksRedundant++;
    this.requestStreamFrame();
  }

  /**
   * A frame for newly uploaded bricks, paced (refinement-pacer.ts): never while the GPU still
   * works on the last frame, so at most one streamed frame is queued, and no sooner than the
   * pacer allows, so refinement frames leave the machine to the brick worker and the uploads.
   */
  private requestStreamFrame(): void {
    const r = this.renderer;
    this.undrawn = true;
    if (!r) {
      this.d.loop.request();
      return;
    }
    if (this.frameWait !== 0) return;
    const poll = () => {
      this.frameWait = 0;
      // A frame drawn meanwhile (one someone waited for) already shows the uploads: no other one.
      if (this.renderer !== r || !this.undrawn) return;
      // The last frame's end is seen by watchFrame's poll (null here until then).
      const now = performance.now();
      const at = this.pacer.nextAt(now);
      if (at !== null && at <= now) this.d.loop.request();
      else this.frameWait = window.setTimeout(poll, at === null ? 8 : at - now);
    };
    poll();
  }

  /** A frame was submitted: its cost for the pacer is measured by polling the GPU's fence. */
  private watchFrame(r: VolumeRenderer): void {
    this.pacer.drawn(performance.now());
    if (this.stats_.loading) this.stats_.work.frames++;
    if (this.fenceWatch !== 0) return;
    const poll = () => {
      this.fenceWatch = 0;
      if (this.renderer !== r || !this.pacer.waiting) return;
      if (r.idle) {
        this.pacer.finished(performance.now());
        if (this.stats_.loading) this.stats_.work.frameGpuMs += this.pacer.lastCostMs ?? 0;
      } else this.fenceWatch = window.setTimeout(poll, 8);
    };
    this.fenceWatch = window.setTimeout(poll, 8);
  }

  /** After the first image: the plans that waited for it (the first allocates the full-size textures). */
  private flushPending(req: Request): void {
    if (this.request !== req || this.shown !== req) return;
    const queued = req.pending.splice(0);
    for (const b of queued) {
      this.applyBrick(b);
      if (this.request !== req) return;
    }
    if (req.donePending) {
      req.donePending = false;
      this.onDone();
    }
  }

  private onDone(): void {
    const req = this.request;
    if (!req || this.shown !== req) return;
    if (req.pending.length > 0 || (this.firstPending && (!this.inScene || this.visible))) {
      req.donePending = true;
      return;
    }
    this.stats_.refinementMs = performance.now() - req.startedAt;
    this.stats_.loading = false;
    void this.d.loop.nextFrame().then(
      () => req.done.resolve(),
      (e: Error) => req.done.reject(e),
    );
    this.syncUi();
  }

  private onError(message: string): void {
    const req = this.request;
    this.stats_.error = message;
    this.stats_.loading = false;
    this.d.error(message);
    if (req) {
      req.first.reject(new Error(message));
      req.done.reject(new Error(message));
    }
    this.settleScreenFirst(new Error(message));
    this.client.close();
    // The image on screen stays; the request is over.
    this.request = null;
    this.syncUi();
    this.d.loop.request();
  }

  /** Render loop: draw the volume (null before any brick). */
  draw(sync: boolean): FrameInfo | null {
    const r = this.renderer;
    if (!r || !this.active_ || this.inScene) return null;
    const [w, h] = [r.canvas.width, r.canvas.height];
    const view = this.camera.viewState(w, h);
    const first = this.firstPending;
    const t0 = performance.now();
    const res = r.draw(view);
    if (res.drawn) {
      this.undrawn = false;
      this.watchFrame(r);
    }
    if (sync || this.firstPending) r.readPixel(0, 0);
    if (first && res.drawn) {
      this.stats_.firstImage.drawMs = performance.now() - t0;
      this.stats_.firstImage.textureBytes = r.textureBytes;
    }
    return this.afterDraw(res);
  }

  /** The overlay's draw in the molecule's frame: composite over it, rays stopped at its depth. */
  private drawInScene(view: ViewState, depth: WebGLTexture): void {
    const r = this.renderer;
    if (!r || !this.inScene) return;
    const res = r.draw(view, { clear: false, depth });
    if (res.drawn) {
      this.undrawn = false;
      this.watchFrame(r);
    }
    if (this.firstPending) r.readPixel(0, 0);
    this.afterDraw(res);
  }

  private afterDraw(res: { frameMs: number; drawn: boolean }): FrameInfo {
    const frameMs = res.frameMs;
    this.stats_.frameMs = frameMs;
    if (this.firstPending && res.drawn && this.shown) {
      this.firstPending = false;
      this.stats_.firstImageMs = performance.now() - this.shown.startedAt;
      this.shown.first.resolve();
      this.settleScreenFirst({ frameMs, atomsDrawn: 0 });
      const req = this.shown;
      // The rest once this frame is out (a task later: the first image is not held up by it).
      if (req.pending.length > 0 || req.donePending) setTimeout(() => this.flushPending(req), 0);
    }
    const now = performance.now();
    if (now - this.lastReadout > 200 || !this.stats_.loading) {
      this.lastReadout = now;
      this.controls.readoutStats(this.stats());
    }
    return { frameMs, atomsDrawn: 0 };
  }

  stats(): VolumeStats {
    const s = this.settings ?? this.renderer?.settings;
    return { ...this.stats_, firstImage: { ...this.stats_.firstImage }, work: { ...this.stats_.work }, textureBytes: this.renderer?.textureBytes ?? 0, slabs: this.renderer?.slabCount ?? 0, mode: s?.mode ?? 'tf', step: s?.step ?? 0.5, importance: this.importance, scheme: this.shown?.scheme ?? this.scheme, combined: this.inScene, visible: this.visible, bits: this.shown?.bits ?? this.bits, voxelFormat: this.renderer?.voxelFormat ?? null };
  }

  /** Rendering settings; resolves once a frame with them is drawn. */
  setRendering(c: RenderingChange): Promise<FrameInfo> {
    const r = this.ensureRenderer();
    if (c.importance !== undefined) {
      if (!isImportanceMeasure(c.importance)) return Promise.reject(new Error(`unknown importance measure "${String(c.importance)}" (entropy, variance or gradient)`));
      this.importance = c.importance;
      this.client.measure(c.importance);
    }
    if (c.bits !== undefined && c.bits !== 8 && c.bits !== 16) return Promise.reject(new Error(`bits must be 8 or 16, got "${String(c.bits)}"`));
    const s: Partial<VolumeRenderSettings> = {};
    for (const k of ['mode', 'step', 'shading', 'skipping', 'earlyTermination', 'jitter'] as const) if (c[k] !== undefined) (s as Record<string, unknown>)[k] = c[k];
    try {
      r.setSettings(s);
    } catch (e) {
      return Promise.reject(e as Error);
    }
    this.settings = { ...r.settings };
    const cur = this.request ?? this.shown;
    if (c.bits !== undefined && c.bits !== this.bits) {
      this.bits = c.bits;
      // Other voxels on the GPU: stream the volume on screen again at the new precision.
      if (cur) return this.open({ volume: cur.volume, variant: cur.variant, scheme: cur.scheme }).then(() => this.d.loop.nextFrame());
    }
    this.syncUi();
    return this.d.loop.nextFrame();
  }

  setPreset(p: TransferFunctionPreset): void {
    this.tf = transferFunctionPreset(p);
    this.ensureRenderer().setTransferFunction(this.tf);
    this.preset = p;
    this.syncUi();
    this.d.loop.request();
  }

  /** A transfer function from a local PNG (File API). */
  async loadTransferFile(f: File): Promise<void> {
    try {
      const tf = await transferFunctionFromFile(f);
      this.ensureRenderer().setTransferFunction(tf);
      this.tf = tf;
      this.preset = null;
      if (this.settings?.mode === 'mip') await this.setRendering({ mode: 'tf' });
      this.syncUi();
      this.d.loop.request();
    } catch (e) {
      this.d.error(`Transfer function: ${(e as Error).message}`);
      throw e;
    }
  }

  private view() {
    const s = this.settings ?? { mode: 'tf' as const, step: 0.5, shading: true, skipping: true, earlyTermination: true, jitter: true };
    return { volume: this.active_ || this.inScene ? (this.request?.volume ?? this.shown?.volume ?? null) : null, mode: s.mode, preset: this.preset, step: s.step, importance: this.importance, scheme: this.request?.scheme ?? this.shown?.scheme ?? this.scheme, shading: s.shading, skipping: s.skipping, earlyTermination: s.earlyTermination, combined: this.inScene, visible: this.visible, bits: this.bits };
  }

  private link(): VolumeLink | null {
    const v = this.request ?? this.shown;
    if (!v || !(this.active_ || this.inScene)) return null;
    const s = this.settings!;
    return { volume: v.volume, mode: s.mode, step: s.step, importance: this.importance, scheme: v.scheme, variant: v.variant, tf: this.preset, bits: this.bits };
  }

  private syncUi(): void {
    this.controls.show(this.view());
    if (this.active_ || this.inScene) {
      this.controls.readoutStats(this.stats());
      writeVolumeToUrl(this.link());
    }
  }

  rotate(dx: number, dy: number): void {
    this.camera.rotate(dx, dy);
  }

  pan(dx: number, dy: number): void {
    this.camera.pan(dx, dy);
  }

  zoom(f: number): void {
    this.camera.zoom(f);
  }

  spin(radians: number): void {
    this.camera.spin([0, 1, 0], radians);
  }

  fit(): void {
    const box = this.renderer?.worldBounds();
    if (box) this.camera.fit(box.min, box.max, this.cssSize[0] / this.cssSize[1]);
  }
}

