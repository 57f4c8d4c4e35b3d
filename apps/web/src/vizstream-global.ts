/**
 * `window.vizstream`: the page's API for tests and benchmarks. Everything here goes through the
 * same code paths as the controls.
 */
import type { LightingMode, LightingSettings, RendererKind } from '@vizstream/render';
import { isTransferFunctionPreset } from '@vizstream/render/volume-core';
import { decodeMesh, dequantizePositions, quantizationStep } from '@vizstream/codec';
import type { App, LoadOutcome } from './app.ts';
import type { FrameInfo, RenderLoop } from './render-loop.ts';
import { isColorScheme, isPreprocess, isRenderer, parseAssembly, type ColorScheme, type Preprocess } from './view-state.ts';
import type { ViewerHost } from './viewer-host.ts';
import type { SurfaceInfo, SurfaceMode } from './surface-mode.ts';
import type { OpenTrajectoryOptions, TrajectoryMode } from './trajectory-mode.ts';
import { isPlaybackMode, PLAYBACK_MODES, type PlaybackMode, type TrajectoryStats } from './trajectory-stats.ts';
import { MAX_WINDOW } from './trajectory-window.ts';
import { STREAM_TRANSPORTS, type StreamTransportChoice } from './trajectory-protocol.ts';
import type { OpenVolumeOptions, RenderingChange, VolumeMode } from './volume-mode.ts';
import type { VolumeStats } from './volume-stats.ts';

export interface VizstreamStats {
  /** Finished frames over the last second. */
  fps: number;
  /** Frames rendered since the current molecule was loaded. */
  frames: number;
  atomsDrawn: number;
  atomCount: number;
  renderer: RendererKind | null;
  color: ColorScheme | null;
  pre: Preprocess;
  structure: string | null;
  assembly: string | null;
  /** Last frame: draw call + GPU finish (1-pixel readPixels) when synced, else the Viewer's CPU time. */
  frameMs: number;
  /** Request to first finished frame of the current molecule. */
  loadMs: number | null;
  downloadMs: number | null;
  bytes: number | null;
  parseMs: number | null;
  preprocessMs: number | null;
  decodeMs: number | null;
  clientGridMs: number | null;
  gridSource: 'none' | 'server' | 'client' | null;
  spinning: number;
  loading: boolean;
  /** Time of each pass of the last frame (spheres, meshes, ssao, blurX, blurY, edges, composite: those that ran). */
  passMs: Record<string, number>;
  /** Lighting as set, and the mode actually drawn (phong on renderers without lighting passes). */
  lighting: LightingSettings;
  lightingMode: LightingMode;
  /** Grid renderer, last frame: empty cells skipped by chessboard distances (right after a load) or by the larger octant distances (computed after the first frame); null for other renderers. */
  gridSkip: 'chessboard' | 'octant' | null;
  /** Grid renderer: true when the scene's sphere pairs were uploaded ahead of it, while the worker still wrote the client-side grid's cells; null for other renderers. */
  gridPairsAhead: boolean | null;
}

export interface VizstreamApi {
  readonly loaded: Promise<LoadOutcome>;
  whenLoaded(): Promise<LoadOutcome>;
  stats(): VizstreamStats;
  spin(degreesPerSecond: number): void;
  setRenderer(kind: RendererKind): Promise<LoadOutcome>;
  setColor(scheme: ColorScheme): Promise<LoadOutcome>;
  setPreprocess(pre: Preprocess): Promise<LoadOutcome>;
  load(opts: { structure: string; assembly?: string | number }): Promise<LoadOutcome>;
  camera(): string | null;
  setCamera(text: string): Promise<FrameInfo>;
  fit(): Promise<FrameInfo>;
  /** Draw one frame now and wait for the GPU to finish it. */
  frame(): Promise<FrameInfo>;
  lastError(): string | null;
  /** The shareable URL of the current view (pending address-bar update flushed). */
  url(): string;
  /** Open a server trajectory (`GET /api/trajectories` id); resolves once frame 0 is drawn. Format 2, no delta, no Snappy unless asked. */
  openTrajectory(opts: OpenTrajectoryOptions): Promise<void>;
  /** Play the open trajectory (frame k+1 is requested once frame k's draw call is issued). */
  play(): void;
  /** Stop requesting frames. */
  pause(): void;
  /** Show frame k; resolves once it is drawn. */
  seek(frame: number): Promise<void>;
  /** Upper bound on the playback rate (0 = as fast as frames arrive); `realtime` passes over late frames. */
  setPlaybackRate(fps: number, realtime?: boolean): void;
  setLoop(on: boolean): void;
  trajectoryStats(): TrajectoryStats;
  /** Upper bound on the playback rate in fps (0 = none); keeps the real-time setting. */
  setRate(fps: number): void;
  /** 'every-frame' (frame k+1 asked for once k is drawn) or 'wire-speed' (a window of requests in flight, 1..8, default 3; newest frame drawn); playing goes on in the new mode. */
  setMode(mode: PlaybackMode, opts?: { window?: number; transport?: StreamTransportChoice }): void;
  /** The open trajectory: frame on screen, frame count, counters (received / decoded by the worker, drawn), bytes, mode, longest main-thread task... */
  trajectory(): TrajectoryStats;
  /**
   * Diagnostic (benchmarks): hold drawing during wire-speed playback, which goes on (every frame
   * received, decoded, uploaded) while the view keeps its last drawn frame; false releases it and
   * draws the newest. Measures the transport pipeline apart from the rasterizer.
   */
  holdDraws(on: boolean): void;
  /**
   * Benchmarks: decode these format 2 frame messages (in stream order) `passes` times in the
   * page's trajectory worker with its own FrameDecoder (copies are posted; `reuse` as the player
   * decodes: true; `backend` the chain [1,5,6] decoder, 'auto' as the player: WebAssembly where
   * available); resolves with the ms of each pass, the decoded bytes per pass and the decoder that ran.
   */
  decodeInWorker(messages: ArrayBuffer[], passes: number, opts?: { reuse?: boolean; backend?: 'auto' | 'wasm' | 'js' }): Promise<{ passMs: number[]; outBytesPerPass: number; frames: number; chains: string[]; backend: string }>;
  /** Tests: the trajectory frame last uploaded to the GPU (positions dequantized as the shader does, Å; `step` the u16 step per axis) and the atom radii. */
  trajectoryFrame(): TrajectoryFrameReadback;
  /** The volume on screen (`/?volume=ID`): bricks, bytes, first-image ms, share at full resolution, mode… */
  volume(): VolumeStats;
  /** Volume rendering settings (mode 'mip'|'tf', step in voxels, importance measure, and the acceleration flags); resolves once drawn. */
  setRendering(change: RenderingChange): Promise<FrameInfo>;
  /** Open a server volume (`GET /api/volumes` id); resolves once its first image is drawn. `holdAfter` (tests) stops fetching after that many bricks. */
  openVolume(opts: OpenVolumeOptions): Promise<void>;
  /** Resolves once every brick of the volume is uploaded and drawn. */
  volumeRefined(): Promise<void>;
  /** Hide (false) or show the volume of a combined molecule + volume scene, without re-streaming; resolves once drawn. */
  setVolumeVisible(visible: boolean): Promise<FrameInfo>;
  /** Close the volume (a combined scene keeps its molecule); resolves once the next frame is drawn. */
  closeVolume(): Promise<FrameInfo>;
  /** Fetch the bricks held back by `holdAfter`. */
  releaseVolume(): void;
  /** Transfer-function preset by name (grey, hot, cryo-em, ct-bone, ct-soft, rainbow); resolves once drawn. */
  setTransferPreset(name: string): Promise<FrameInfo>;
  /** Lighting mode ('phong'|'ssao'|'toon'|'toon-ssao') and parameters; resolves once the next frame is drawn. */
  setLighting(change: Partial<LightingSettings>): Promise<FrameInfo>;
  /** Triangle meshes (encoded mesh messages, packages/codec) drawn with the spheres; [] removes them; resolves once drawn. */
  setMeshes(messages: ArrayLike<number>[]): Promise<FrameInfo>;
  /** Molecular surface of a selection of the structure on screen, computed on the server; resolves once drawn. */
  showSurface(opts: { select: string }): Promise<SurfaceInfo>;
  clearSurface(): Promise<void>;
  /** The surface on screen, or null. */
  surface(): SurfaceInfo | null;
}

export interface TrajectoryFrameReadback {
  frame: number;
  positions: number[];
  radii: number[];
  bboxMin: number[];
  bboxMax: number[];
  step: number[];
}

declare global {
  interface Window {
    vizstream: VizstreamApi;
  }
}

export interface GlobalDeps {
  app: App;
  host: ViewerHost;
  loop: RenderLoop;
  atomsDrawn(): number;
  spin(dps: number): void;
  cameraChanged(): void;
  flushUrl(): void;
  trajectories: TrajectoryMode;
  volumes: VolumeMode;
  /** Applies a lighting change (throws on a bad value) and updates controls and URL. */
  setLighting(change: Partial<LightingSettings>): void;
  surfaces: SurfaceMode;
}

function rejectWith(message: string): Promise<never> {
  return Promise.reject(new Error(message));
}

export function installGlobal(d: GlobalDeps): VizstreamApi {
  const { app, host, loop, trajectories } = d;
  const player = trajectories.player;
  const api: VizstreamApi = {
    get loaded() {
      return app.loaded;
    },
    whenLoaded: () => app.loaded,
    stats(): VizstreamStats {
      const s = app.shown;
      const t = s?.timings;
      return {
        fps: loop.fps(),
        frames: loop.frames,
        atomsDrawn: d.atomsDrawn(),
        atomCount: s?.scene.atomCount ?? host.scene?.atomCount ?? 0,
        renderer: host.kind,
        color: s?.color ?? null,
        pre: app.view.pre,
        structure: s?.structure ?? null,
        assembly: s?.assembly ?? null,
        frameMs: loop.lastFrameMs,
        loadMs: s?.loadMs ?? null,
        downloadMs: t?.downloadMs ?? null,
        bytes: t?.bytes ?? null,
        parseMs: t?.parseMs ?? null,
        preprocessMs: t?.preprocessMs ?? null,
        decodeMs: t?.decodeMs ?? null,
        clientGridMs: t?.clientGridMs ?? null,
        gridSource: s?.gridSource ?? null,
        spinning: loop.spinning,
        loading: app.loading,
        passMs: host.passMs,
        lighting: host.lighting,
        lightingMode: host.effectiveLightingMode,
        gridSkip: host.emptySpaceSkip,
        gridPairsAhead: host.gridPairsAhead,
      };
    },
    spin(dps: number) {
      d.spin(Number(dps) || 0);
    },
    setRenderer(kind) {
      if (!isRenderer(kind)) return rejectWith(`unknown renderer "${String(kind)}"`);
      return app.setRenderer(kind);
    },
    setColor(scheme) {
      if (!isColorScheme(scheme)) return rejectWith(`unknown colour scheme "${String(scheme)}"`);
      return app.setColor(scheme);
    },
    setPreprocess(pre) {
      if (!isPreprocess(pre)) return rejectWith(`unknown preprocessing "${String(pre)}" (server or client)`);
      return app.setPreprocess(pre);
    },
    load(opts) {
      if (!opts || typeof opts.structure !== 'string' || !opts.structure) return rejectWith('load({ structure }) needs a structure id');
      const a = parseAssembly(opts.assembly ?? app.view.assembly);
      if (!a) return rejectWith(`unknown assembly "${String(opts.assembly)}" (0 or 1)`);
      d.volumes.structureRequested();
      return app.load(opts.structure, a);
    },
    camera: () => (d.volumes.active ? d.volumes.camera.toString() : host.cameraString()),
    setCamera(text: string) {
      try {
        if (d.volumes.active) d.volumes.camera.setFromString(text);
        else host.setCamera(text);
      } catch (e) {
        return rejectWith((e as Error).message);
      }
      d.cameraChanged();
      return loop.nextFrame();
    },
    fit() {
      if (d.volumes.active) d.volumes.fit();
      else host.fit();
      d.cameraChanged();
      return loop.nextFrame();
    },
    frame: () => loop.nextFrame(),
    lastError: () => app.lastError(),
    url() {
      d.flushUrl();
      return location.href;
    },
    openTrajectory(opts) {
      if (!opts || typeof opts.trajectory !== 'string' || !opts.trajectory) return rejectWith('openTrajectory({ trajectory }) needs a trajectory id');
      if (opts.format !== undefined && opts.format !== 1 && opts.format !== 2) return rejectWith(`format must be 1 or 2, got ${String(opts.format)}`);
      if (opts.mode !== undefined && !isPlaybackMode(opts.mode)) return rejectWith(`mode must be ${PLAYBACK_MODES.join(' or ')}, got ${String(opts.mode)}`);
      if (opts.top !== undefined && (typeof opts.top !== 'string' || !opts.top.trim())) return rejectWith(`top must be a topology file name, got ${String(opts.top)}`);
      if (opts.pack !== undefined && opts.pack !== 'varint' && opts.pack !== 'bitpack') return rejectWith(`pack must be varint or bitpack, got ${String(opts.pack)}`);
      return trajectories.open(opts);
    },
    play: () => player.play(),
    pause: () => player.pause(),
    seek(frame: number) {
      if (typeof frame !== 'number' || !Number.isInteger(frame) || frame < 0) return rejectWith(`seek(frame): frame must be an integer >= 0, got ${String(frame)}`);
      return player.seek(frame);
    },
    setPlaybackRate(fps: number, realtime = false) {
      player.setRate(Number(fps), !!realtime);
    },
    setLoop: (on: boolean) => player.setLoop(!!on),
    trajectoryStats: () => player.stats(),
    setRate(fps: number) {
      const r = Number(fps);
      if (!(r >= 0) || !Number.isFinite(r)) throw new Error(`setRate(fps): fps must be a number >= 0 (0 = no bound), got ${String(fps)}`);
      player.setRate(r, player.view().realtime);
    },
    setMode(mode: PlaybackMode, opts?: { window?: number; transport?: StreamTransportChoice }) {
      if (!isPlaybackMode(mode)) throw new Error(`setMode(mode): mode must be ${PLAYBACK_MODES.join(' or ')}, got ${String(mode)}`);
      const w = opts?.window;
      if (w !== undefined && (!Number.isInteger(w) || w < 1 || w > MAX_WINDOW)) throw new Error(`setMode(mode, { window }): window must be an integer in [1, ${MAX_WINDOW}], got ${String(w)}`);
      const t = opts?.transport;
      if (t !== undefined && !STREAM_TRANSPORTS.includes(t)) throw new Error(`setMode(mode, { transport }): transport must be ${STREAM_TRANSPORTS.join(', ')}, got ${String(t)}`);
      player.setMode(mode, w, t);
    },
    trajectory: () => player.stats(),
    holdDraws(on: boolean) {
      if (typeof on !== 'boolean') throw new Error(`holdDraws(on): on must be true or false, got ${String(on)}`);
      player.holdDraws(on);
    },
    async decodeInWorker(messages: ArrayBuffer[], passes: number, opts?: { reuse?: boolean; backend?: 'auto' | 'wasm' | 'js' }) {
      if (!Array.isArray(messages) || !messages.every((m) => m instanceof ArrayBuffer)) throw new Error('decodeInWorker(messages): messages must be an array of ArrayBuffer');
      if (!(Number.isInteger(passes) && passes >= 1)) throw new Error(`decodeInWorker(messages, passes): passes must be an integer >= 1, got ${String(passes)}`);
      const backend = opts?.backend ?? 'auto';
      if (!['auto', 'wasm', 'js'].includes(backend)) throw new Error(`decodeInWorker: backend must be 'auto', 'wasm' or 'js', got ${String(backend)}`);
      const r = await trajectories.client.decodeBench(messages, passes, opts?.reuse ?? true, backend);
      if (r.error !== null) throw new Error(`decodeInWorker: ${r.error}`);
      return { passMs: r.passMs, outBytesPerPass: r.outBytesPerPass, frames: r.frames, chains: r.chains, backend: r.backend };
    },
    trajectoryFrame() {
      const scene = host.scene;
      if (!player.active || !scene || player.view().frame < 0) throw new Error('trajectoryFrame(): no trajectory frame on screen');
      const n = scene.atomCount;
      return {
        frame: player.view().frame,
        positions: Array.from(dequantizePositions(scene.positions.subarray(0, 3 * n), scene.bboxMin, scene.bboxMax)),
        radii: Array.from(scene.radii.subarray(0, n)),
        bboxMin: [...scene.bboxMin],
        bboxMax: [...scene.bboxMax],
        step: Array.from(quantizationStep(scene.bboxMin, scene.bboxMax)),
      };
    },
    volume: () => d.volumes.stats(),
    setRendering(change) {
      if (!change || typeof change !== 'object') return rejectWith('setRendering({ mode, step, importance }) needs an object');
      if (change.mode !== undefined && change.mode !== 'mip' && change.mode !== 'tf') return rejectWith(`mode must be mip or tf, got "${String(change.mode)}"`);
      return d.volumes.setRendering(change);
    },
    openVolume(opts) {
      if (!opts || typeof opts.volume !== 'string' || !opts.volume) return rejectWith('openVolume({ volume }) needs a volume id');
      return d.volumes.open(opts);
    },
    volumeRefined: () => d.volumes.whenRefined(),
    setVolumeVisible(visible) {
      if (typeof visible !== 'boolean') return rejectWith('setVolumeVisible(visible) needs true or false');
      return d.volumes.setVisible(visible);
    },
    closeVolume() {
      d.volumes.close();
      return loop.nextFrame();
    },
    releaseVolume: () => d.volumes.releaseHold(),
    setTransferPreset(name) {
      if (!isTransferFunctionPreset(name)) return rejectWith(`unknown transfer function preset "${String(name)}"`);
      d.volumes.setPreset(name);
      return loop.nextFrame();
    },
    setLighting(change) {
      if (!change || typeof change !== 'object') return rejectWith('setLighting({ mode, aoRadius, aoSamples, blur, outlineWidth, outlineThreshold, colors }) needs an object');
      try {
        d.setLighting(change);
      } catch (e) {
        return rejectWith((e as Error).message);
      }
      return loop.nextFrame();
    },
    setMeshes(messages) {
      if (!Array.isArray(messages)) return rejectWith('setMeshes(messages) needs an array of encoded mesh messages');
      try {
        host.setMeshes(messages.map((m) => decodeMesh(m instanceof Uint8Array ? m : Uint8Array.from(m))));
      } catch (e) {
        return rejectWith((e as Error).message);
      }
      return loop.nextFrame();
    },
    showSurface(opts) {
      if (!opts || typeof opts.select !== 'string') return rejectWith('showSurface({select}) needs a selection string');
      return d.surfaces.show(opts.select);
    },
    clearSurface: () => d.surfaces.clear(),
    surface: () => d.surfaces.current,
  };
  window.vizstream = api;
  return api;
}
