/**
 * Trajectory playback on the main thread: installs the atom table and the first frame as a scene,
 * then swaps positions in frame by frame (`Viewer.updatePositions`). Flow control follows the
 * thesis (§5.2): one frame in flight at a time, and frame k+1 is requested right after the draw
 * call of frame k has been issued (no earlier than the rate allows), so the client is never
 * flooded and every frame is shown, unless real-time pace is asked for (then frames the pipeline
 * could not deliver in time are passed over). Pausing stops requests; the render loop keeps
 * drawing on demand, so rotating stays live whether playing or not.
 *
 * Wire-speed mode instead lets the worker keep a bounded window of requests in flight
 * (trajectory-window.ts): every frame is received, decoded and uploaded (double-buffered, in
 * the message handler, outside the render loop) and acknowledged, and the render loop draws the
 * newest uploaded frame at whatever rate it manages.
 */
import type { SceneData } from '@vizstream/render';
import { MainThreadMonitor } from './main-thread-monitor.ts';
import type { RenderLoop } from './render-loop.ts';
import type { TrajectoryClient } from './trajectory-client.ts';
import { nextFrame, type PaceState } from './trajectory-pacing.ts';
import { resolveTransport, type AtomsReply, type FrameReply, type OpenedReply, type StreamTransport, type StreamTransportChoice, type TrajectoryFormat } from './trajectory-protocol.ts';
import { PlaybackCounters, type PlaybackMode, type TrajectoryStats } from './trajectory-stats.ts';
import { DEFAULT_WINDOW } from './trajectory-window.ts';
import type { ColorScheme } from './view-state.ts';
import type { ViewerHost } from './viewer-host.ts';
import type { ScreenHandover } from './app.ts';

export interface TrajectoryOptions {
  trajectory: string;
  /** Topology file name instead of the server's pairing (undefined: the pairing). */
  topology?: string;
  format: TrajectoryFormat;
  delta: boolean;
  snappy: boolean;
  /** Format 2 integer stage (undefined: the server's default, varint). */
  pack?: 'varint' | 'bitpack';
  color: ColorScheme;
}

/** What the controls and the URL reflect. */
export interface PlayerView {
  options: TrajectoryOptions | null;
  name: string;
  atoms: number;
  frames: number;
  frame: number;
  playing: boolean;
  loop: boolean;
  fps: number;
  realtime: boolean;
  mode: PlaybackMode;
  /** Simulation time of the frame on screen, ps (NaN when unknown). */
  time: number;
}

export interface PlayerEvents {
  changed(v: PlayerView): void;
  /** The trajectory's scene replaced what was on screen; `drawn` settles with its first drawn frame. */
  installed(handover: ScreenHandover): void;
  /** The trajectory could not be opened (shown as `error` too). */
  openFailed(message: string): void;
  error(message: string): void;
}

interface Waiter {
  index: number;
  resolve(): void;
  reject(e: Error): void;
}

const IDENTITY = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);

export class TrajectoryPlayer {
  private options: TrajectoryOptions | null = null;
  private name = '';
  private opened: OpenedReply | null = null;
  private atoms: AtomsReply | null = null;
  private installed = false;
  private startFrame = 0;
  /** Frame on screen and its unwrapped sequence number (counts loops). */
  private shown = -1;
  private shownSeq = -1;
  private shownTime = NaN;
  /** The request in flight: index and when it was sent. */
  private inflight: { index: number; seq: number; at: number } | null = null;
  /** A frame received and not drawn yet. */
  private pending: { frame: FrameReply; seq: number; requestedAt: number } | null = null;
  /** The frame uploaded in the current tick (its draw call follows). */
  private uploading: { frame: FrameReply; requestedAt: number } | null = null;
  /** A seek asked for while another request was in flight. */
  private queuedSeek: number | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private playing = false;
  private loop = true;
  private fps = 30;
  private realtime = false;
  private lastRequestAt = 0;
  private anchorTime = 0;
  private anchorFrame = 0;
  private mode: PlaybackMode = 'every-frame';
  /** Wire speed: the worker's window is running. */
  private streaming = false;
  /** holdDraws(true): wire-speed frames keep arriving and going up, none is drawn until released. */
  private drawsHeld = false;
  /** Wire speed: stream frames received, waiting for the GPU to upload them (oldest first). */
  private streamQueue: FrameReply[] = [];
  private uploadTimer: ReturnType<typeof setTimeout> | null = null;
  /** Wire speed: when the last trajectory draw was issued (0 once seen finished), how long it ran, when it was seen done. */
  private drawIssuedAt = 0;
  private lastDrawGpuMs = 0;
  private drawDoneAt = 0;
  /** Wire speed: a frame was uploaded and not drawn yet. */
  private undrawn = false;
  private openWaiter: { resolve(): void; reject(e: Error): void } | null = null;
  private seekWaiters: Waiter[] = [];
  readonly counters = new PlaybackCounters();
  readonly monitor = new MainThreadMonitor();
  /** Wire speed: requests in flight at most. */
  window = DEFAULT_WINDOW;
  /** How wire-speed frames travel: 'auto' picks by frame size (trajectory-protocol.ts resolveTransport). */
  transport: StreamTransportChoice = 'auto';

  constructor(
    private readonly host: ViewerHost,
    private readonly loopRender: RenderLoop,
    private readonly client: TrajectoryClient,
    private readonly events: PlayerEvents,
  ) {}

  /** A trajectory is open (or opening). */
  get active(): boolean {
    return this.options !== null;
  }

  get current(): TrajectoryOptions | null {
    return this.options ? { ...this.options } : null;
  }

  view(): PlayerView {
    return {
      options: this.current,
      name: this.name,
      atoms: this.atoms?.atomCount ?? this.opened?.atoms ?? 0,
      frames: this.frames,
      frame: this.shown,
      playing: this.playing,
      loop: this.loop,
      fps: this.fps,
      realtime: this.realtime,
      mode: this.mode,
      time: this.shownTime,
    };
  }

  stats(now = performance.now()): TrajectoryStats {
    const c = this.counters;
    return {
      frame: this.shown,
      frames: this.frames,
      playing: this.playing,
      mode: this.mode,
      window: this.mode === 'wire-speed' ? this.window : 1,
      transport: this.mode === 'wire-speed' ? this.streamTransport : 'websocket',
      deliveredFps: c.deliveredFps(now),
      drawnFps: c.drawnFps(now),
      bytesPerFrame: c.mean('bytes'),
      msPerFrame: c.mean('latencyMs'),
      decodeMs: c.mean('decodeMs'),
      framesReceived: c.worker.framesReceived,
      framesDecoded: c.worker.framesDecoded,
      framesUploaded: c.framesUploaded,
      framesDrawn: c.framesDrawn,
      bytesReceived: c.worker.bytesReceived,
      longestTaskMs: this.monitor.longestTaskMs,
      longestFrameWorkMs: this.monitor.longestOwnMs,
      framesSkipped: c.framesSkipped,
      chain: c.chain,
      zeroCopy: c.zeroCopy,
      drawsHeld: this.drawsHeld,
    };
  }

  /**
   * Diagnostic: while held, wire-speed playback goes on (frames received, decoded, uploaded and
   * acknowledged) but no new frame is drawn, so a benchmark can measure the transport pipeline
   * apart from the rasterizer (a CPU rasterizer's multi-second draws hold the GPU process, and
   * with it every upload, for their whole length). Releasing draws the newest frame. No effect on
   * every-frame playback, which draws each frame before it asks for the next.
   */
  holdDraws(on: boolean): void {
    this.drawsHeld = on;
    if (!on) this.loopRender.request();
  }

  private get frames(): number {
    return this.opened?.frames ?? this.atoms?.frameCount ?? 0;
  }

  /** Opens a trajectory and resolves once `startFrame` is drawn. Closes the one open before. */
  open(o: TrajectoryOptions, startFrame = 0): Promise<void> {
    this.close('replaced by another trajectory');
    this.options = { ...o };
    this.startFrame = Math.max(0, Math.floor(startFrame));
    this.counters.reset();
    this.client.open({
      trajectory: o.trajectory,
      ...(o.topology !== undefined ? { topology: o.topology } : {}),
      format: o.format,
      codec: { delta: o.delta, snappy: o.snappy, ...(o.pack !== undefined ? { pack: o.pack } : {}) },
      color: o.color,
    });
    this.emit();
    return new Promise<void>((resolve, reject) => {
      this.openWaiter = { resolve, reject };
    });
  }

  /** Reopen with other options at the frame on screen, keeping play state. */
  reopen(change: Partial<Omit<TrajectoryOptions, 'trajectory'>>): Promise<void> {
    if (!this.options) return Promise.reject(new Error('no trajectory is open'));
    const wasPlaying = this.playing;
    const at = Math.max(0, this.shown);
    const p = this.open({ ...this.options, ...change }, at);
    return p.then(() => {
      if (wasPlaying) this.play();
    });
  }

  close(reason = 'closed'): void {
    this.stopTimer();
    if (this.options) this.client.close();
    this.options = null;
    this.opened = null;
    this.atoms = null;
    this.installed = false;
    this.name = '';
    this.shown = -1;
    this.shownSeq = -1;
    this.shownTime = NaN;
    this.inflight = null;
    this.pending = null;
    this.uploading = null;
    this.queuedSeek = null;
    this.playing = false;
    this.streaming = false;
    this.streamQueue = [];
    if (this.uploadTimer !== null) clearTimeout(this.uploadTimer);
    this.uploadTimer = null;
    this.drawIssuedAt = 0;
    this.undrawn = false;
    this.monitor.stop();
    const err = new Error(`trajectory ${reason}`);
    this.openWaiter?.reject(err);
    this.openWaiter = null;
    for (const w of this.seekWaiters.splice(0)) w.reject(err);
    this.emit();
  }

  play(): void {
    if (!this.options) return;
    if (!this.loop && this.shown >= this.frames - 1 && this.frames > 0) {
      // At the end without looping: start over.
      void this.seek(0).then(() => this.play(), () => undefined);
      return;
    }
    this.playing = true;
    this.resetClock();
    this.monitor.start();
    this.emit();
    this.scheduleNext();
  }

  pause(): void {
    this.playing = false;
    this.stopTimer();
    this.stopStream();
    this.monitor.stop();
    this.emit();
  }

  setLoop(on: boolean): void {
    this.loop = on;
    this.emit();
    this.restreamIfRunning();
  }

  /**
   * every-frame or wire-speed (with `window` frames in flight at most, over `transport`); playing
   * goes on in the new mode.
   */
  setMode(mode: PlaybackMode, window: number = this.window, transport: StreamTransportChoice = this.transport): void {
    if (mode === this.mode && window === this.window && transport === this.transport) return;
    const wasPlaying = this.playing;
    if (wasPlaying) this.pause();
    this.mode = mode;
    this.window = window;
    this.transport = transport;
    this.emit();
    if (wasPlaying) this.play();
  }

  /** The transport wire-speed frames use for this trajectory. */
  private get streamTransport(): StreamTransport {
    return resolveTransport(this.transport, this.atoms?.atomCount ?? this.opened?.atoms ?? 0);
  }

  get playbackMode(): PlaybackMode {
    return this.mode;
  }

  setRate(fps: number, realtime: boolean): void {
    this.fps = Number.isFinite(fps) && fps > 0 ? Math.min(fps, 1000) : 0;
    this.realtime = realtime;
    this.resetClock();
    this.client.rate(this.fps, this.realtime);
    this.emit();
    if (this.streaming) this.restreamIfRunning();
    else if (this.playing) {
      this.stopTimer();
      this.scheduleNext();
    }
  }

  /** One frame forward (+1) or back (-1); pauses. */
  step(delta: number): Promise<void> {
    this.pause();
    const n = this.frames;
    if (n <= 0 || this.shown < 0) return Promise.resolve();
    let k = this.shown + delta;
    if (k < 0) k = this.loop ? n - 1 : 0;
    if (k >= n) k = this.loop ? 0 : n - 1;
    return this.seek(k);
  }

  /** Show frame k (clamped to the trajectory); resolves once it is drawn. Playing continues from there. */
  seek(k: number): Promise<void> {
    if (!this.options) return Promise.reject(new Error('no trajectory is open'));
    if (!this.installed) return Promise.reject(new Error('the trajectory is still opening'));
    const n = this.frames;
    const index = Math.max(0, Math.min(n - 1, Math.floor(k)));
    if (!Number.isFinite(index)) return Promise.reject(new Error(`frame ${String(k)} is not a number`));
    const p = new Promise<void>((resolve, reject) => this.seekWaiters.push({ index, resolve, reject }));
    this.stopTimer();
    // Wire speed: the window stops; frames still in flight are dropped, the seek answer is shown.
    this.stopStream();
    if (index === this.shown && !this.inflight && !this.pending) {
      this.settleSeeks(index);
      return p;
    }
    if (this.inflight) this.queuedSeek = index;
    else this.request(index, this.shownSeq - this.shown + index);
    return p;
  }

  // ---------------------------------------------------------------------------------------------
  // worker replies

  onOpened(r: OpenedReply): void {
    this.opened = r;
    // Only once the session exists: after a failed open the error reply stays the one shown.
    this.client.rate(this.fps, this.realtime);
    this.maybeRequestFirst();
    this.emit();
  }

  onAtoms(r: AtomsReply): void {
    this.atoms = r;
    this.name = r.name || this.options?.trajectory || '';
    this.maybeRequestFirst();
  }

  onFrame(f: FrameReply): void {
    if (!this.options) return;
    this.counters.received(f.chain, f.view, f.totals);
    if (f.stream) {
      this.onStreamFrame(f);
      return;
    }
    const asked = this.inflight;
    this.inflight = null;
    const requestedAt = asked?.at ?? performance.now();
    const seq = asked && asked.index === f.index ? asked.seq : this.shownSeq - this.shown + f.index;
    if (!this.installed) {
      this.install(f, requestedAt);
      return;
    }
    if (this.queuedSeek !== null) {
      // The user jumped elsewhere meanwhile: this frame is stale.
      const k = this.queuedSeek;
      this.queuedSeek = null;
      this.request(k, this.shownSeq - this.shown + k);
      return;
    }
    this.pending = { frame: f, seq, requestedAt };
    if (this.seekWaiters.some((w) => w.index === f.index)) {
      // A synced draw: the seek promise resolves once the GPU has finished this frame.
      void this.loopRender.nextFrame().catch(() => undefined);
    } else {
      this.loopRender.request();
    }
  }

  onError(message: string): void {
    if (this.openWaiter) {
      const w = this.openWaiter;
      this.openWaiter = null;
      w.reject(new Error(message));
      this.close('failed to open');
      this.events.openFailed(message);
    } else if (this.inflight) {
      // The request failed: nothing will answer it, and the seeks waiting for it fail too.
      this.inflight = null;
      this.queuedSeek = null;
      this.pause();
      for (const w of this.seekWaiters.splice(0)) w.reject(new Error(message));
    } else if (this.streaming) {
      // The worker stops its window when a stream request fails.
      this.streaming = false;
      this.pumpUploads(); // drops what waits
      this.pause();
    }
    this.events.error(message);
  }

  onClosed(reason: string): void {
    if (!this.options) return;
    const wasOpening = this.openWaiter !== null;
    this.close(reason);
    const message = wasOpening ? `Could not open the trajectory: ${reason}` : `Trajectory stream ended: ${reason}`;
    if (wasOpening) this.events.openFailed(message);
    this.events.error(message);
  }

  // ---------------------------------------------------------------------------------------------
  // render loop hooks

  /** Before the draw call: upload the frame that arrived, if any. */
  beforeDraw(): void {
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    try {
      this.host.updatePositions(p.frame.positions, p.frame.bboxMin, p.frame.bboxMax);
    } catch (e) {
      this.pause();
      this.events.error((e as Error).message);
      return;
    }
    this.shown = p.frame.index;
    this.shownSeq = p.seq;
    this.shownTime = p.frame.time;
    this.uploading = { frame: p.frame, requestedAt: p.requestedAt };
  }

  /** Right after the draw call was issued: count the frame and ask for the next one. */
  afterDraw(): void {
    if (this.streaming) this.drawIssuedAt = performance.now();
    if (this.undrawn) {
      this.undrawn = false;
      this.counters.drawnOnce(performance.now());
      this.emit();
    }
    const u = this.uploading;
    if (!u) return;
    this.uploading = null;
    this.counters.drawn(performance.now(), u.requestedAt, u.frame.bytes, u.frame.decodeMs);
    this.emit();
    if (this.seekWaiters.some((w) => w.index === u.frame.index)) {
      // This draw was synced (onFrame asked the loop for a finished frame): the frame is on screen.
      this.resetClock();
      this.settleSeeks(u.frame.index);
    } else if (this.playing) {
      this.scheduleNext();
    }
  }

  // ---------------------------------------------------------------------------------------------

  private maybeRequestFirst(): void {
    if (!this.opened || !this.atoms || this.installed || this.inflight) return;
    const n = this.frames;
    if (n <= 0) {
      this.onError('The trajectory has no frames');
      return;
    }
    this.startFrame = Math.min(this.startFrame, n - 1);
    this.request(this.startFrame, this.startFrame);
  }

  private install(f: FrameReply, requestedAt: number): void {
    const a = this.atoms!;
    if (f.positions.length < 3 * a.atomCount) {
      this.onError(`Frame ${f.index} has ${f.positions.length / 3} atoms, the atom table ${a.atomCount}`);
      return;
    }
    const scene: SceneData = {
      atomCount: a.atomCount,
      bboxMin: f.bboxMin,
      bboxMax: f.bboxMax,
      positions: f.positions,
      radii: a.radii,
      colors: a.colors,
      groups: [{ start: 0, count: a.atomCount, operators: IDENTITY }],
    };
    try {
      this.host.ensure();
      // The grid ray casters index static atoms: trajectories play on the impostor renderer.
      if (!this.host.canUpdatePositions) this.host.setRenderer('impostor');
      this.host.setScene(scene);
    } catch (e) {
      this.onError(`Cannot show the trajectory: ${(e as Error).message}`);
      return;
    }
    this.installed = true;
    this.shown = f.index;
    this.shownSeq = f.index;
    this.shownTime = f.time;
    this.host.fit();
    const drawn = this.loopRender.nextFrame();
    this.events.installed({ structure: this.options!.trajectory, drawn }); // install follows open(), which set options
    this.counters.drawn(performance.now(), requestedAt, f.bytes, f.decodeMs);
    const w = this.openWaiter;
    this.openWaiter = null;
    void drawn.then(
      () => {
        w?.resolve();
        this.emit();
        if (this.playing) this.scheduleNext();
      },
      (e: Error) => w?.reject(e),
    );
    this.emit();
  }

  private request(index: number, seq: number): void {
    const now = performance.now();
    this.inflight = { index, seq, at: now };
    this.lastRequestAt = now;
    this.client.requestFrame(index);
  }

  /**
   * Wire speed: a frame the worker's window asked for. It waits in `streamQueue` until the GPU
   * has finished the last draw (the renderer's fence, polled without blocking), is then uploaded
   * (a ring of position buffers: never one a pending draw reads) and acknowledged, so the window
   * moves on; the render loop draws whichever frame is newest when the GPU is free again. Nothing
   * on the main thread waits for the GPU: on a CPU rasterizer an upload behind a 1 M-sphere draw
   * used to block for the whole draw.
   */
  private onStreamFrame(f: FrameReply): void {
    if (!this.streaming || !this.installed) {
      // stopped (pause, seek, mode): in flight, dropped
      this.client.uploaded(f.index);
      return;
    }
    this.streamQueue.push(f);
    this.pumpUploads();
  }

  /**
   * Uploads queued stream frames while the GPU is idle; polls again shortly while some wait. The
   * renderer's idle test also waits for the last upload's copy, so frames go up one per poll
   * rather than back to back in one task (which blocked the main thread once the transfer ring was full).
   */
  private pumpUploads(): void {
    if (this.uploadTimer !== null) clearTimeout(this.uploadTimer);
    this.uploadTimer = null;
    while (this.streamQueue.length > 0) {
      if (!this.streaming || !this.installed) {
        for (const f of this.streamQueue.splice(0)) this.client.uploaded(f.index);
        return;
      }
      if (!this.gpuFree()) break;
      this.uploadStreamFrame(this.streamQueue.shift()!);
    }
    if (this.streamQueue.length > 0) this.uploadTimer = setTimeout(() => this.pumpUploads(), 2);
  }

  /** GPU idle (last draw finished); notes when a draw was first seen finished (its duration). */
  private gpuFree(): boolean {
    if (!this.host.gpuIdle) return false;
    if (this.drawIssuedAt > 0) {
      this.lastDrawGpuMs = performance.now() - this.drawIssuedAt;
      this.drawIssuedAt = 0;
      this.drawDoneAt = performance.now();
    }
    return true;
  }

  /**
   * Render loop gate: with a trajectory on screen a frame (and, in every-frame mode, the upload
   * before it) is drawn only once the GPU has finished the previous draw, so the main thread never
   * waits behind it; in wire-speed playback, while frames are arriving, also no sooner than that
   * draw's own duration (at most 500 ms) after it finished, so uploads keep GPU time between draws
   * (and no later than twice that, uploads pending or not, so the screen keeps up).
   */
  readyToDraw(): boolean {
    // any trajectory view: never issue a draw (or the upload before it) behind one still running
    if (!this.streaming) return !this.installed || this.host.gpuIdle;
    if (!this.gpuFree()) return false;
    if (this.drawsHeld) return false;
    // (at most 500 ms: a CPU rasterizer's multi-second draw must not hide the newest frame for as long)
    const window = Math.min(this.lastDrawGpuMs, 500);
    const sinceDraw = performance.now() - this.drawDoneAt;
    // Uploads first (pumpUploads runs them), but frames arriving back to back must not starve the
    // screen: past twice the window (+ one 60 Hz frame) the draw goes ahead and the queued frames
    // are uploaded once it has finished, so drawing keeps at least about a third of the GPU's time.
    if (this.streamQueue.length > 0) return sinceDraw >= 2 * window + 16;
    return sinceDraw >= window;
  }

  private uploadStreamFrame(f: FrameReply): void {
    const t0 = performance.now();
    try {
      try {
        this.host.updatePositions(f.positions, f.bboxMin, f.bboxMax);
      } catch (e) {
        this.pause();
        this.events.error((e as Error).message);
        return;
      }
      const n = this.frames;
      this.shownSeq += f.index >= this.shown ? f.index - this.shown : n - this.shown + f.index;
      this.shown = f.index;
      this.shownTime = f.time;
      this.undrawn = true;
      this.counters.uploaded(t0, f.requestMs, f.bytes, f.decodeMs);
      this.loopRender.request();
      if (!this.loop && f.index >= n - 1) {
        // The last frame of a non-looping trajectory: playing ends here.
        this.streaming = false;
        this.pause();
      }
    } finally {
      this.client.uploaded(f.index);
      this.monitor.note(performance.now() - t0);
    }
  }

  /** Wire speed: start the worker's window after the frame on screen. */
  private startStream(): void {
    if (!this.playing || this.streaming || !this.installed || this.inflight || this.pending || this.seekWaiters.length > 0) return;
    const n = this.frames;
    let from = this.shown + 1;
    if (from >= n) {
      if (!this.loop) {
        this.pause();
        return;
      }
      from = 0;
    }
    this.streaming = true;
    this.client.stream({ from, frames: n, loop: this.loop, window: this.window, fps: this.fps, transport: this.streamTransport });
  }

  private stopStream(): void {
    if (!this.streaming) return;
    this.streaming = false;
    this.client.stopStream();
    this.pumpUploads(); // not streaming: drops and acknowledges what waits
  }

  /** Wire speed: new rate or loop for the running window, continuing where it is (`from` -1). */
  private restreamIfRunning(): void {
    if (!this.streaming) return;
    this.client.stream({ from: -1, frames: this.frames, loop: this.loop, window: this.window, fps: this.fps, transport: this.streamTransport });
  }

  private scheduleNext(): void {
    if (this.mode === 'wire-speed') {
      this.startStream();
      return;
    }
    if (!this.playing || this.inflight || this.pending || this.timer !== null || !this.installed) return;
    const now = performance.now();
    const next = nextFrame(this.paceState(), now);
    if (!next) {
      this.pause();
      return;
    }
    const go = (): void => {
      this.timer = null;
      if (!this.playing || this.inflight || this.pending) return;
      this.counters.framesSkipped += next.skipped;
      this.request(next.index, next.seq);
    };
    const wait = next.at - now;
    if (wait <= 0.5) go();
    else this.timer = setTimeout(go, wait);
  }

  private paceState(): PaceState {
    return {
      shown: this.shown,
      frames: this.frames,
      loop: this.loop,
      fps: this.fps,
      realtime: this.realtime,
      lastRequestAt: this.lastRequestAt,
      anchorTime: this.anchorTime,
      anchorFrame: this.anchorFrame,
      shownSeq: this.shownSeq,
    };
  }

  /** Real-time clock: the frame on screen is due now. */
  private resetClock(): void {
    this.anchorTime = performance.now();
    this.anchorFrame = this.shownSeq;
  }

  /** Frame `index` is on screen: its seeks are done, and so are the earlier ones it superseded. */
  private settleSeeks(index: number): void {
    let last = -1;
    this.seekWaiters.forEach((w, i) => {
      if (w.index === index) last = i;
    });
    for (const w of this.seekWaiters.splice(0, last + 1)) w.resolve();
    if (this.playing) this.scheduleNext();
  }

  private stopTimer(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  private emit(): void {
    this.events.changed(this.view());
  }
}
