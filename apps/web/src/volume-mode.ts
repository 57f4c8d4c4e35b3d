/**
 * Volume mode (`/?volume=ID`): a VolumeRenderer on its own canvas inside the viewport (the
 * molecule canvas is hidden meanwhile), an orbit camera, the brick-fetch worker, the panel and
 * the address bar. The image is drawn as soon as the first (coarsest) brick is uploaded and
 * refines as bricks arrive; the camera stays live throughout. A failing request (HTTP error, a
 * brick that does not decode) puts its message in the banner and leaves the image on screen.
 */
import { OrbitCamera, VolumeRenderer, transferFunctionPreset, type ResidencyScheme, type TransferFunctionPreset, type VolumeRenderSettings } from '@vizstream/render';
import { ViewDeferred as Deferred } from './deferred.ts';
import type { FrameInfo, RenderLoop } from './render-loop.ts';
import { listVolumes, variantBase } from './volume-api.ts';
import { VolumeClient } from './volume-client.ts';
import { VolumeControls } from './volume-controls.ts';
import { isImportanceMeasure, type ImportanceMeasure, type VolumeMetaDoc } from './volume-meta.ts';
import type { VolumeBrickReply, VolumeMetaReply } from './volume-protocol.ts';
import type { VolumeStats } from './volume-stats.ts';
import { transferFunctionFromFile } from './volume-tf-file.ts';
import { DEFAULT_VARIANT, isVariant, readVolumeFromUrl, writeVolumeToUrl, type VolumeLink } from './volume-url.ts';

export interface VolumeModeDeps {
  container: HTMLElement;
  loop: RenderLoop;
  error(message: string): void;
  ok(): void;
  /** The volume took over the viewport (leave structure / trajectory state). */
  entered(): void;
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
}

export interface RenderingChange {
  mode?: 'mip' | 'tf';
  step?: number;
  importance?: ImportanceMeasure;
  shading?: boolean;
  skipping?: boolean;
  earlyTermination?: boolean;
  jitter?: boolean;
}

interface Request {
  seq: number;
  volume: string;
  variant: string;
  scheme: ResidencyScheme;
  startedAt: number;
  meta: VolumeMetaReply | null;
  first: Deferred<void>;
  done: Deferred<void>;
  received: number;
}

export class VolumeMode {
  readonly camera = new OrbitCamera();
  readonly controls: VolumeControls;
  private readonly client: VolumeClient;
  private renderer: VolumeRenderer | null = null;
  private request: Request | null = null;
  /** The request whose data is on screen. */
  private shown: Request | null = null;
  private active_ = false;
  private importance: ImportanceMeasure = 'entropy';
  private preset: TransferFunctionPreset | null = 'grey';
  private settings: VolumeRenderSettings | null = null;
  private stats_: Omit<VolumeStats, 'mode' | 'step' | 'importance' | 'scheme'> = VolumeMode.emptyStats();
  private scheme: ResidencyScheme = 'thesis';
  private firstPending = false;
  private lastReadout = 0;
  private readonly observer: ResizeObserver;
  private cssSize: [number, number] = [1, 1];

  constructor(private readonly d: VolumeModeDeps) {
    this.client = new VolumeClient({
      meta: (r) => this.onMeta(r),
      brick: (r) => this.onBrick(r),
      done: () => this.onDone(),
      error: (m) => this.onError(m),
    });
    this.controls = new VolumeControls({
      select: (id) => {
        if (id) void this.open({ volume: id }).catch(() => undefined);
        else if (this.active_) {
          this.exit();
          d.left();
        }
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
    });
    this.observer = new ResizeObserver(() => {
      if (this.active_) this.applySize();
    });
    this.observer.observe(d.container);
  }

  private static emptyStats(): VolumeMode['stats_'] {
    return { volume: null, variant: null, bricksLoaded: 0, bricksTotal: 0, bytesReceived: 0, firstImageMs: null, firstBrickMs: null, refinementMs: null, fullResolutionFraction: 0, bricksRedundant: 0, frameMs: 0, dims: null, levels: 0, loading: false, error: null };
  }

  get active(): boolean {
    return this.active_;
  }

  /** The volume named by the page's link, if any. */
  linked(): VolumeLink | null {
    return readVolumeFromUrl();
  }

  async refreshList(): Promise<void> {
    this.controls.setEntries(await listVolumes(), this.request?.volume ?? this.shown?.volume ?? null);
  }

  private ensureRenderer(): VolumeRenderer {
    if (this.renderer) return this.renderer;
    const r = new VolumeRenderer();
    r.canvas.dataset.testid = 'volume-canvas';
    r.canvas.style.display = 'none';
    r.canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      this.d.error('WebGL context lost (volume renderer)');
    });
    this.d.container.appendChild(r.canvas);
    r.setTransferFunction(transferFunctionPreset(this.preset ?? 'grey'));
    this.settings = { ...r.settings };
    this.renderer = r;
    return r;
  }

  private enter(): void {
    if (this.active_) return;
    const r = this.ensureRenderer();
    for (const c of Array.from(this.d.container.querySelectorAll('canvas'))) if (c !== r.canvas) c.style.visibility = 'hidden';
    r.canvas.style.display = 'block';
    this.d.container.classList.add('volume-view');
    this.active_ = true;
    this.applySize();
    this.d.entered();
  }

  /** Leave volume mode: stop fetching, hide the volume canvas, show the molecule canvas again. */
  exit(): void {
    if (!this.active_) return;
    this.active_ = false;
    this.client.close();
    if (this.request && this.request !== this.shown) this.request.first.reject(new Error('volume view closed'));
    this.request = null;
    if (this.renderer) this.renderer.canvas.style.display = 'none';
    for (const c of Array.from(this.d.container.querySelectorAll('canvas'))) c.style.visibility = '';
    this.d.container.classList.remove('volume-view');
    this.controls.show(this.view());
    this.controls.readoutStats(null);
    writeVolumeToUrl(null);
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
    this.enter();
    const r = this.ensureRenderer();
    try {
      const s: Partial<VolumeRenderSettings> = {};
      if (o.mode !== undefined) s.mode = o.mode;
      if (o.step !== undefined) s.step = o.step;
      r.setSettings(s);
      this.settings = { ...r.settings };
    } catch (e) {
      return Promise.reject(e as Error);
    }
    if (o.scheme) this.scheme = o.scheme;
    if (o.importance) this.importance = o.importance;
    if (this.request && this.request !== this.shown) this.request.first.reject(new Error('superseded by another volume request'));
    const startedAt = performance.now();
    const seq = this.client.open({ base: variantBase(o.volume, variant), scheme: this.scheme, measure: this.importance, holdAfter: o.holdAfter ?? null });
    const req: Request = { seq, volume: o.volume, variant, scheme: this.scheme, startedAt, meta: null, first: new Deferred<void>(), done: new Deferred<void>(), received: 0 };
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
  }

  private onBrick(b: VolumeBrickReply): void {
    const req = this.request;
    if (!req || req.seq !== b.seq || !req.meta) return;
    const r = this.ensureRenderer();
    if (this.shown !== req) {
      // The first brick of a new request: the new volume replaces the old image now.
      const meta: VolumeMetaDoc = req.meta.meta;
      const sameVolume = this.shown?.volume === req.volume;
      try {
        const layout = { dims: meta.dims, brickSize: meta.brickSize, levels: meta.levels.map((l) => ({ dims: l.dims, bricks: l.bricks })) };
        r.setVolume({ layout, scheme: req.scheme, placement: { spacing: meta.spacing, origin: meta.origin }, occupancyCell: req.meta.occupancyCell });
      } catch (e) {
        this.onError((e as Error).message);
        return;
      }
      this.shown = req;
      this.stats_ = { ...VolumeMode.emptyStats(), volume: req.volume, variant: req.variant, bricksTotal: req.meta.bricksTotal, dims: meta.dims, levels: meta.levels.length, loading: true, firstBrickMs: performance.now() - req.startedAt };
      if (!sameVolume) {
        const box = r.worldBounds()!;
        this.camera.fit(box.min, box.max, this.cssSize[0] / this.cssSize[1]);
      }
      this.firstPending = true;
      this.d.ok();
      writeVolumeToUrl(this.link());
    }
    try {
      r.apply(b.plan);
    } catch (e) {
      this.onError(`brick ${b.plan.level}/${b.plan.brick.join('_')}: ${(e as Error).message}`);
      return;
    }
    const s = this.stats_;
    s.bricksLoaded = b.delivered;
    s.bytesReceived += b.bytes;
    s.fullResolutionFraction = b.plan.fullResolutionFraction;
    if (b.plan.claimed === 0) s.bricksRedundant++;
    this.d.loop.request();
  }

  private onDone(): void {
    const req = this.request;
    if (!req || this.shown !== req) return;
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
    this.client.close();
    // The image on screen stays; the request is over.
    this.request = null;
    this.syncUi();
    this.d.loop.request();
  }

  /** Render loop: draw the volume (null before any brick). */
  draw(sync: boolean): FrameInfo | null {
    const r = this.renderer;
    if (!r || !this.active_) return null;
    const [w, h] = [r.canvas.width, r.canvas.height];
    const view = this.camera.viewState(w, h);
    const res = r.draw(view);
    if (sync || this.firstPending) r.readPixel(0, 0);
    const frameMs = res.frameMs;
    this.stats_.frameMs = frameMs;
    if (this.firstPending && res.drawn && this.shown) {
      this.firstPending = false;
      this.stats_.firstImageMs = performance.now() - this.shown.startedAt;
      this.shown.first.resolve();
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
    return { ...this.stats_, mode: s?.mode ?? 'tf', step: s?.step ?? 0.5, importance: this.importance, scheme: this.shown?.scheme ?? this.scheme };
  }

  /** Rendering settings; resolves once a frame with them is drawn. */
  setRendering(c: RenderingChange): Promise<FrameInfo> {
    const r = this.ensureRenderer();
    if (c.importance !== undefined) {
      if (!isImportanceMeasure(c.importance)) return Promise.reject(new Error(`unknown importance measure "${String(c.importance)}" (entropy, variance or gradient)`));
      this.importance = c.importance;
      this.client.measure(c.importance);
    }
    const s: Partial<VolumeRenderSettings> = {};
    for (const k of ['mode', 'step', 'shading', 'skipping', 'earlyTermination', 'jitter'] as const) if (c[k] !== undefined) (s as Record<string, unknown>)[k] = c[k];
    try {
      r.setSettings(s);
    } catch (e) {
      return Promise.reject(e as Error);
    }
    this.settings = { ...r.settings };
    this.syncUi();
    return this.d.loop.nextFrame();
  }

  setPreset(p: TransferFunctionPreset): void {
    this.ensureRenderer().setTransferFunction(transferFunctionPreset(p));
    this.preset = p;
    this.syncUi();
    this.d.loop.request();
  }

  /** A transfer function from a local PNG (File API). */
  async loadTransferFile(f: File): Promise<void> {
    try {
      const tf = await transferFunctionFromFile(f);
      this.ensureRenderer().setTransferFunction(tf);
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
    return { volume: this.active_ ? (this.request?.volume ?? this.shown?.volume ?? null) : null, mode: s.mode, preset: this.preset, step: s.step, importance: this.importance, scheme: this.request?.scheme ?? this.shown?.scheme ?? this.scheme, shading: s.shading, skipping: s.skipping, earlyTermination: s.earlyTermination };
  }

  private link(): VolumeLink | null {
    const v = this.request ?? this.shown;
    if (!v || !this.active_) return null;
    const s = this.settings!;
    return { volume: v.volume, mode: s.mode, step: s.step, importance: this.importance, scheme: v.scheme, variant: v.variant, tf: this.preset };
  }

  private syncUi(): void {
    this.controls.show(this.view());
    if (this.active_) {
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
