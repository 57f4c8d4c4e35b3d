/**
 * Wires the trajectory player to the page: the worker client, the panel, the address bar and the
 * render loop hooks. While a trajectory is open the viewer shows its scene (the App's molecule is
 * released); picking a structure again leaves trajectory mode.
 */
import { listTrajectories } from './api.ts';
import type { App } from './app.ts';
import type { RenderLoop } from './render-loop.ts';
import { TrajectoryClient } from './trajectory-client.ts';
import { TrajectoryControls } from './trajectory-controls.ts';
import { TrajectoryPlayer, type PlayerView, type TrajectoryOptions } from './trajectory-player.ts';
import type { TrajectoryFormat } from './trajectory-protocol.ts';
import type { PlaybackMode } from './trajectory-stats.ts';
import { parseTrajectoryLink, TrajectoryUrlSync, type ParsedTrajectoryLink } from './trajectory-url.ts';
import type { ViewerHost } from './viewer-host.ts';

export interface TrajectoryModeDeps {
  host: ViewerHost;
  loop: RenderLoop;
  app: App;
  /** Errors go to the page's banner (through the App, so `lastError()` sees them). */
  error(message: string): void;
  /** The trajectory scene is on screen (camera from the link, status line...). */
  installed(): void;
  /** The user picked "no trajectory": show the structure again. */
  left(): void;
  /** Player state changed (frame, play/pause): refresh the status line. */
  status(v: PlayerView): void;
}

export interface OpenTrajectoryOptions {
  trajectory: string;
  /** Topology file name (`adk.psf`) instead of the server's pairing. */
  top?: string;
  /** Playback mode from now on (unchanged when absent). */
  mode?: PlaybackMode;
  format?: TrajectoryFormat;
  delta?: boolean;
  snappy?: boolean;
  /** Format 2 integer stage with delta coding: 'varint' (default) or 'bitpack' (predictor + block bit-packing, chain [1,5,6]). */
  pack?: 'varint' | 'bitpack';
}

export class TrajectoryMode {
  readonly player: TrajectoryPlayer;
  readonly controls: TrajectoryControls;
  /** The worker client (benchmarks reach the worker's decoder through it). */
  readonly client: TrajectoryClient;
  private readonly url = new TrajectoryUrlSync();
  private lastReadout = 0;

  constructor(private readonly d: TrajectoryModeDeps) {
    const client = (this.client = new TrajectoryClient({
      opened: (r) => this.player.onOpened(r),
      atoms: (r) => this.player.onAtoms(r),
      frame: (r) => this.player.onFrame(r),
      error: (m) => this.player.onError(m),
      closed: (reason) => this.player.onClosed(reason),
    }));
    this.player = new TrajectoryPlayer(d.host, d.loop, client, {
      changed: (v) => this.changed(v),
      installed: (handover) => {
        d.app.releaseScreen('a trajectory replaced the structure', handover);
        d.installed();
      },
      openFailed: (m) => d.app.failUnsettled(m),
      error: (m) => d.error(m),
    });
    this.controls = new TrajectoryControls({
      select: (id) => {
        if (!id) {
          if (this.player.active) {
            this.exit();
            d.left();
          }
          return;
        }
        void this.open({ trajectory: id, ...this.controls.codecChoice() }).catch(() => undefined);
      },
      codec: (format, delta, snappy) => {
        if (this.player.active) void this.player.reopen({ format, delta, snappy }).catch(() => undefined);
      },
      play: () => this.player.play(),
      pause: () => this.player.pause(),
      step: (delta) => void this.player.step(delta).catch(() => undefined),
      seek: (k) => void this.player.seek(k).catch(() => undefined),
      loop: (on) => this.player.setLoop(on),
      rate: (fps, realtime) => this.player.setRate(fps, realtime),
      mode: (m) => this.player.setMode(m),
    });
  }

  get active(): boolean {
    return this.player.active;
  }

  /** The trajectory named by the page's link, if any (with its parameters' problems). */
  linked(): ParsedTrajectoryLink | null {
    return parseTrajectoryLink();
  }

  async refreshList(): Promise<void> {
    this.controls.setEntries(await listTrajectories());
    this.controls.show(this.player.view());
  }

  /** Opens a trajectory; resolves once `startFrame` is drawn. */
  open(o: OpenTrajectoryOptions, startFrame = 0): Promise<void> {
    if (o.mode !== undefined) this.player.setMode(o.mode);
    const opts: TrajectoryOptions = {
      trajectory: o.trajectory,
      ...(o.top !== undefined ? { topology: o.top } : {}),
      format: o.format ?? 2,
      delta: o.delta ?? false,
      snappy: o.snappy ?? false,
      ...(o.pack !== undefined ? { pack: o.pack } : {}),
      color: this.d.app.view.color,
    };
    this.controls.setFormat(opts.format);
    return this.player.open(opts, startFrame);
  }

  /** Leave trajectory mode (a structure is being loaded). */
  exit(): void {
    if (this.player.active) this.player.close('closed');
  }

  /** Render loop: before the draw call. */
  beforeDraw(): void {
    this.player.beforeDraw();
  }

  /** Render loop: right after the draw call was issued. */
  afterDraw(): void {
    this.player.afterDraw();
    const now = performance.now();
    if (now - this.lastReadout > 250) {
      this.lastReadout = now;
      this.controls.readoutStats(this.player.view(), this.player.stats(now));
    }
  }

  private changed(v: PlayerView): void {
    this.controls.show(v);
    if (v.options && !v.playing) this.d.status(v);
    this.controls.readoutStats(v, v.options ? this.player.stats() : null);
    this.url.write(
      v.options
        ? { trajectory: v.options.trajectory, top: v.options.topology ?? null, mode: v.mode, frame: Math.max(0, v.frame), format: v.options.format }
        : null,
    );
  }

  flushUrl(): void {
    this.url.flush();
  }
}
