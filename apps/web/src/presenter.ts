/** Renders what is on screen into the status line and the timing table. */
import type { Shown } from './app.ts';
import { formatBytes, formatCount, formatMs } from './dom.ts';
import type { PlayerView } from './trajectory-player.ts';
import type { StatusLine, TimingTable } from './ui-feedback.ts';

export interface LiveNumbers {
  renderer: string;
  atomsDrawn: number;
  fps: number | null;
  frameMs: number | null;
}

export class Presenter {
  private lastStatus = 0;

  constructor(
    private readonly status: StatusLine,
    private readonly table: TimingTable,
  ) {}

  /** Status line; throttled to 4 updates a second while spinning. */
  live(shown: Shown | null, n: LiveNumbers, force = false): void {
    const now = performance.now();
    if (!force && now - this.lastStatus < 250) return;
    this.lastStatus = now;
    if (!shown) {
      this.status.text('No molecule loaded');
      return;
    }
    this.status.set({
      name: shown.name,
      atomsDrawn: n.atomsDrawn,
      atomCount: shown.scene.atomCount,
      renderer: n.renderer,
      fps: n.fps,
      frameMs: n.frameMs,
    });
  }

  /** Status line while a trajectory plays (same throttle). */
  liveTrajectory(v: PlayerView, n: LiveNumbers, force = false): void {
    const now = performance.now();
    if (!force && now - this.lastStatus < 250) return;
    this.lastStatus = now;
    const frame = v.frame >= 0 ? `frame ${formatCount(v.frame)} / ${formatCount(Math.max(0, v.frames - 1))}` : 'opening…';
    this.status.set({
      name: `${v.name || v.options?.trajectory || 'trajectory'} — ${frame}${v.playing ? ' ▶' : ''}`,
      atomsDrawn: n.atomsDrawn,
      atomCount: v.atoms,
      renderer: n.renderer,
      fps: n.fps,
      frameMs: n.frameMs,
    });
  }

  timings(shown: Shown | null, upload: { ms: number; bytes: number } | null): void {
    if (!shown) {
      this.table.set({});
      return;
    }
    const t = shown.timings;
    const rows: Record<string, string> = {};
    if (upload) rows['upload'] = `${formatMs(upload.ms)} · ${formatBytes(upload.bytes)}`;
    rows['download'] = formatMs(t.downloadMs);
    rows['bytes'] = formatBytes(t.bytes);
    rows['server parse'] = formatMs(t.parseMs);
    rows['server preproc.'] = formatMs(t.preprocessMs);
    rows['decode'] = formatMs(t.decodeMs);
    rows['client grid'] = shown.gridSource === 'client' ? formatMs(t.clientGridMs) : '—';
    if (shown.gridSource === 'none') rows['grid'] = 'not needed';
    else rows[`grid (${shown.gridSource})`] = shown.gridDims ? shown.gridDims.join('×') : 'built';
    if (shown.expanded) rows['expanded'] = `${formatCount(shown.scene.atomCount)} atoms`;
    rows['load → frame'] = formatMs(shown.loadMs);
    this.table.set(rows);
  }
}
