/**
 * The application controller: holds the requested view and the view on screen, and reconciles
 * them. A request (load, renderer, colour, preprocessing) first gets whatever data it needs from
 * the worker, then swaps it in; any failure leaves the previous molecule on screen and puts the
 * message in the banner. Every request yields a promise for its first finished frame
 * (`window.vizstream.loaded`).
 */
import type { RendererKind, SceneData } from '@vizstream/render';
import { moleculeUrl } from './api.ts';
import { DEFAULT_GRID_ASSIGN, type GridOptions } from './grid-options.ts';
import { ViewDeferred } from './deferred.ts';
import { StagedGridPairs } from './staged-grid-pairs.ts';
import { LoadSuperseded, type LoaderClient } from './loader-client.ts';
import type { FrameInfo, RenderLoop } from './render-loop.ts';
import { needsGrid, type AssemblyId, type ColorScheme, type Preprocess, type ViewParams } from './view-state.ts';
import type { GridSource, LoadedReply, LoadTimings, ProgressReply } from './worker-protocol.ts';
import type { ViewerHost } from './viewer-host.ts';

/** What is on screen. */
export interface Shown {
  seq: number;
  structure: string;
  assembly: AssemblyId;
  gridSource: GridSource;
  name: string;
  scene: SceneData;
  color: ColorScheme;
  expanded: boolean;
  timings: LoadTimings;
  /** From the request to the first finished frame (ms). */
  loadMs: number | null;
  gridDims: [number, number, number] | null;
}

export interface LoadOutcome {
  structure: string;
  assembly: AssemblyId;
  renderer: RendererKind;
  color: ColorScheme;
  atomsDrawn: number;
  frameMs: number;
}

/**
 * What takes the screen from the structure view (a trajectory, a volume on its own): its name and
 * its first drawn frame, which the `loaded` promise then stands for.
 */
export interface ScreenHandover {
  /** What is on screen: the trajectory's id, the volume's id. */
  structure: string;
  drawn: Promise<FrameInfo>;
}

export interface AppEvents {
  /** The view (requested or reverted) changed: update controls and URL. */
  viewChanged(v: ViewParams): void;
  progress(label: string, fraction: number | null): void;
  progressDone(): void;
  error(message: string): void;
  /** A request succeeded (clears a stale banner). */
  ok(): void;
  shownChanged(s: Shown): void;
}

interface Inflight {
  key: string;
  seq: number;
  promise: Promise<LoadedReply>;
  startedAt: number;
}

export class App {
  /** The requested view. */
  readonly view: ViewParams;
  shown: Shown | null = null;
  private gen = 0;
  private inflight: Inflight | null = null;
  private deferred = new ViewDeferred<LoadOutcome>();
  private lastErrorMessage: string | null = null;
  /** Camera string to apply once the requested data is on screen (from a link). */
  private pendingCamera: string | null = null;
  /** The request during which a warning was shown (its success must not hide the banner). */
  private warnedGen = 0;
  /** Grid density and assignment, server and worker builds alike (grid-options.ts). */
  gridOptions: GridOptions = { density: undefined, assign: DEFAULT_GRID_ASSIGN };
  /** Client-side grids' sphere pairs, uploaded while the worker finishes the grid. */
  private readonly pairs = new StagedGridPairs();

  constructor(
    initial: ViewParams,
    private readonly host: ViewerHost,
    private readonly loader: LoaderClient,
    private readonly loop: RenderLoop,
    private readonly events: AppEvents,
  ) {
    this.view = { ...initial };
  }

  get loaded(): Promise<LoadOutcome> {
    return this.deferred.promise;
  }

  get loading(): boolean {
    return !this.deferred.settled;
  }

  lastError(): string | null {
    return this.lastErrorMessage;
  }

  /** Record and show an error that did not come from a request (e.g. invalid input). */
  reportError(message: string): void {
    this.lastErrorMessage = message;
    this.events.error(message);
  }

  load(structure: string, assembly: AssemblyId = this.view.assembly, camera: string | null = null): Promise<LoadOutcome> {
    return this.request({ structure, assembly }, camera);
  }

  setAssembly(assembly: AssemblyId): Promise<LoadOutcome> {
    return this.request({ assembly });
  }

  setRenderer(renderer: RendererKind): Promise<LoadOutcome> {
    return this.request({ renderer });
  }

  setColor(color: ColorScheme): Promise<LoadOutcome> {
    return this.request({ color });
  }

  setPreprocess(pre: Preprocess): Promise<LoadOutcome> {
    return this.request({ pre });
  }

  /** Apply a change to the requested view and reconcile. `camera` applies after the data is in. */
  request(change: Partial<Omit<ViewParams, 'camera'>>, camera: string | null = null): Promise<LoadOutcome> {
    Object.assign(this.view, change);
    this.events.viewChanged({ ...this.view });
    const gen = ++this.gen;
    const d = new ViewDeferred<LoadOutcome>();
    this.deferred.follow(d);
    this.deferred = d;
    const started = performance.now();
    if (camera !== null) this.pendingCamera = camera;
    void this.reconcile(gen, started).then(
      (outcome) => {
        if (gen !== this.gen) return;
        this.events.progressDone();
        if (outcome) {
          d.resolve(outcome);
          if (this.warnedGen !== gen) this.events.ok();
        }
      },
      (e: unknown) => {
        if (gen !== this.gen) return;
        const msg = e instanceof Error ? e.message : String(e);
        this.fail(msg);
        d.reject(new Error(msg));
      },
    );
    return d.promise;
  }

  private fail(message: string): void {
    this.events.progressDone();
    this.lastErrorMessage = message;
    this.pendingCamera = null;
    // The requested view falls back to what is on screen.
    if (this.shown) {
      this.view.structure = this.shown.structure;
      this.view.assembly = this.shown.assembly;
      this.view.color = this.shown.color;
      this.view.renderer = this.host.kind ?? this.view.renderer;
      if (this.shown.gridSource !== 'none') this.view.pre = this.shown.gridSource;
      this.loader.commit(this.shown.seq);
    }
    this.events.viewChanged({ ...this.view });
    this.events.error(message);
  }

  private gridSourceFor(v: ViewParams): GridSource {
    return needsGrid(v.renderer) ? v.pre : 'none';
  }

  private dataKey(structure: string, assembly: string, grid: GridSource): string {
    return `${structure}\n${assembly}\n${grid}`;
  }

  /** True when the scene on screen serves the view without new data. */
  private dataFits(v: ViewParams): boolean {
    const s = this.shown;
    if (!s || s.structure !== v.structure || s.assembly !== v.assembly) return false;
    const want = this.gridSourceFor(v);
    if (want === 'none') return true;
    return !!s.scene.grid && s.gridSource === want;
  }

  private onProgress(p: ProgressReply): void {
    switch (p.phase) {
      case 'download': {
        const mb = (n: number) => (n / 1024 / 1024).toFixed(n < 10 * 1024 * 1024 ? 2 : 1);
        const label = p.total ? `Downloading ${mb(p.loaded)} / ${mb(p.total)} MiB` : `Downloading ${mb(p.loaded)} MiB`;
        this.events.progress(label, p.total ? p.loaded / p.total : null);
        break;
      }
      case 'decode':
        this.events.progress('Decoding…', 1);
        break;
      case 'grid':
        this.events.progress('Building grid in the worker…', null);
        break;
      case 'color':
        this.events.progress('Colouring…', 1);
        break;
    }
  }

  private async reconcile(gen: number, started: number): Promise<LoadOutcome | null> {
    const v = this.view;
    if (!v.structure) throw new Error('No structure to show: the server lists none and none was requested');
    let fresh = false;
    let moved = false;
    let loadStarted = started;

    if (this.dataFits(v) && this.inflight) {
      // Back to what is on screen: the pending load is no longer wanted.
      this.loader.cancel(this.inflight.seq);
      this.pairs.drop(this.inflight.seq);
      this.inflight = null;
    }
    if (!this.dataFits(v)) {
      const grid = this.gridSourceFor(v);
      const key = this.dataKey(v.structure, v.assembly, grid);
      if (!this.inflight || this.inflight.key !== key) {
        this.events.progress('Requesting…', null);
        const { density, assign } = this.gridOptions;
        const url = moleculeUrl(v.structure, v.assembly, grid === 'server', grid === 'server' ? density : undefined, grid === 'server' ? assign : undefined);
        const { seq, promise } = this.loader.load(
          { url, color: v.color, grid, ...(density !== undefined ? { density } : {}), assign },
          (p) => {
            if (this.inflight?.seq === seq) this.onProgress(p);
          },
          (p) => {
            if (this.inflight?.seq === seq) this.pairs.receive(p, (parts) => this.host.stageGridPairs(parts));
          },
        );
        this.pairs.dropAllBut(seq);
        this.inflight = { key, seq, promise, startedAt: started };
      }
      const inflight = this.inflight;
      let reply: LoadedReply;
      try {
        reply = await inflight.promise;
      } catch (e) {
        this.pairs.drop(inflight.seq);
        if (this.inflight === inflight) this.inflight = null;
        if (e instanceof LoadSuperseded || gen !== this.gen) return null;
        throw e;
      }
      if (this.inflight === inflight) this.inflight = null;
      if (gen !== this.gen) return null; // a newer reconcile installs this reply (and its pairs) or drops it
      this.events.progress('Uploading to the GPU…', 1);
      const prev = this.shown;
      try {
        this.pairs.attach(reply);
        this.install(reply, v, grid);
      } finally {
        this.pairs.drop(reply.seq); // the grid took the textures over, or nobody will
      }
      moved = !prev || prev.structure !== v.structure || prev.assembly !== v.assembly;
      loadStarted = inflight.startedAt;
      fresh = true;
    }

    const shown = this.shown!;
    // Renderer: swap if it differs (the Viewer re-uploads the scene into the new one).
    if (this.host.kind !== v.renderer) this.host.setRenderer(v.renderer);

    // Colours: one worker pass, no refetch.
    if (shown.color !== v.color) {
      this.events.progress('Colouring…', null);
      const wanted = v.color;
      const c = await this.loader.recolor(shown.seq, wanted);
      if (gen !== this.gen) return null;
      if (this.shown !== shown) return null;
      this.host.setColors(c.colors);
      shown.scene = { ...shown.scene, colors: c.colors };
      shown.color = wanted;
    }

    // Camera: one given with the request (a link) wins; a new molecule is framed; else it stays.
    const camera = this.pendingCamera;
    this.pendingCamera = null;
    if (camera !== null) {
      try {
        this.host.setCamera(camera);
      } catch (e) {
        this.host.fit();
        this.warnedGen = gen;
        this.reportError(`Camera in the link ignored: ${(e as Error).message}`);
      }
    } else if (moved) {
      this.host.fit();
    }
    this.view.camera = this.host.cameraString();

    const frame: FrameInfo = await this.loop.nextFrame();
    if (gen !== this.gen) return null;
    if (fresh) shown.loadMs = performance.now() - loadStarted;
    this.events.viewChanged({ ...this.view });
    this.events.shownChanged(shown);
    return {
      structure: shown.structure,
      assembly: shown.assembly,
      renderer: this.host.kind ?? v.renderer,
      color: shown.color,
      atomsDrawn: frame.atomsDrawn,
      frameMs: frame.frameMs,
    };
  }

  /** Swap the new scene in; on failure the previous one is put back and the error rethrown. */
  private install(reply: LoadedReply, v: ViewParams, grid: GridSource): void {
    const prev = this.shown;
    const sceneFor = reply.scene;
    try {
      this.host.ensure(v.renderer);
      this.host.setScene(sceneFor);
    } catch (e) {
      if (prev) {
        try {
          this.host.setScene(prev.scene);
        } catch {
          /* the previous scene was accepted before; nothing better to do */
        }
      }
      this.loader.commit(prev ? prev.seq : -1);
      throw e;
    }
    this.shown = {
      seq: reply.seq,
      structure: v.structure!,
      assembly: v.assembly,
      gridSource: grid,
      name: reply.name || v.structure!,
      scene: sceneFor,
      color: reply.color,
      expanded: reply.expanded,
      timings: reply.timings,
      loadMs: null,
      gridDims: reply.grid?.dims ?? null,
    };
    this.loader.commit(reply.seq);
    this.loop.resetCounters();
  }

  /**
   * A view that was to take the screen (a trajectory link) failed before it did: `loaded`
   * rejects with `message`, unless a structure is loading or on screen (which settles it).
   */
  failUnsettled(message: string): void {
    if (this.inflight === null && this.shown === null) this.deferred.reject(new Error(message));
  }

  /**
   * Something else (a trajectory, a volume on its own) took over the viewer: forget the molecule
   * on screen and any load in flight, so the next request loads its structure again. With a
   * handover, `loaded` settles with the new view's first frame (an unsettled one waits for it, a
   * settled one is replaced); without, an unsettled `loaded` promise rejects with `reason`.
   */
  releaseScreen(reason: string, handover?: ScreenHandover): void {
    ++this.gen;
    if (this.inflight) this.loader.cancel(this.inflight.seq);
    this.inflight = null;
    this.pendingCamera = null;
    this.shown = null;
    this.loader.commit(-1);
    this.events.progressDone();
    if (!handover) {
      this.deferred.reject(new Error(reason));
      return;
    }
    // `loaded` now stands for what took the screen: it settles with that view's first frame.
    const d = this.deferred.settled ? new ViewDeferred<LoadOutcome>() : this.deferred;
    this.deferred = d;
    handover.drawn.then(
      (frame) => d.resolve({
        structure: handover.structure,
        assembly: this.view.assembly,
        renderer: this.host.kind ?? this.view.renderer,
        color: this.view.color,
        atomsDrawn: frame.atomsDrawn,
        frameMs: frame.frameMs,
      }),
      (e: Error) => d.reject(e),
    );
  }

  /**
   * A load whose structure id is not known yet (a file being uploaded): the `loaded` promise is
   * replaced now, and an upload failure is reported like a load failure.
   */
  loadAfter(getId: () => Promise<string>, assembly: AssemblyId = this.view.assembly): Promise<LoadOutcome> {
    const gen = ++this.gen;
    const d = new ViewDeferred<LoadOutcome>();
    this.deferred.follow(d);
    this.deferred = d;
    getId().then(
      (id) => {
        if (gen === this.gen) void this.load(id, assembly);
      },
      (e: unknown) => {
        if (gen !== this.gen) return;
        const msg = e instanceof Error ? e.message : String(e);
        this.fail(msg);
        d.reject(new Error(msg));
      },
    );
    return d.promise;
  }
}
