/**
 * The trajectory panel: trajectory list, frame format and codec options, play / pause, step, the
 * frame slider, loop, rate and real-time pace, and the playback numbers. Like ui-controls.ts it
 * only reflects the player's state and reports the user's intent.
 */
import type { TrajectoryEntry } from './api.ts';
import { byId, formatBytes, formatCount, formatMs } from './dom.ts';
import type { PlayerView } from './trajectory-player.ts';
import type { TrajectoryFormat } from './trajectory-protocol.ts';
import { isPlaybackMode, type PlaybackMode, type TrajectoryStats } from './trajectory-stats.ts';

export interface TrajectoryHandlers {
  /** A trajectory picked ("" = none: back to structures). */
  select(id: string): void;
  codec(format: TrajectoryFormat, delta: boolean, snappy: boolean): void;
  play(): void;
  pause(): void;
  step(delta: number): void;
  seek(frame: number): void;
  loop(on: boolean): void;
  rate(fps: number, realtime: boolean): void;
  mode(m: PlaybackMode): void;
}

export class TrajectoryControls {
  private readonly select = byId<HTMLSelectElement>('trajectory-select');
  private readonly formatRadios = Array.from(document.querySelectorAll<HTMLInputElement>('input[name="tformat"]'));
  private readonly modeRadios = Array.from(document.querySelectorAll<HTMLInputElement>('input[name="tmode"]'));
  private readonly delta = byId<HTMLInputElement>('delta-check');
  private readonly snappy = byId<HTMLInputElement>('snappy-check');
  private readonly play = byId<HTMLButtonElement>('play-button');
  private readonly back = byId<HTMLButtonElement>('step-back');
  private readonly forward = byId<HTMLButtonElement>('step-forward');
  private readonly slider = byId<HTMLInputElement>('frame-slider');
  private readonly loop = byId<HTMLInputElement>('loop-check');
  private readonly realtime = byId<HTMLInputElement>('realtime-check');
  private readonly rate = byId<HTMLInputElement>('rate-input');
  private readonly readout = byId('trajectory-readout');
  private entries: TrajectoryEntry[] = [];
  private dragging = false;
  private active = false;

  constructor(h: TrajectoryHandlers) {
    this.select.addEventListener('change', () => h.select(this.select.value));
    const codec = () => h.codec(this.format(), this.delta.checked, this.snappy.checked);
    for (const r of this.formatRadios) r.addEventListener('change', () => r.checked && codec());
    this.delta.addEventListener('change', codec);
    for (const r of this.modeRadios) r.addEventListener('change', () => r.checked && isPlaybackMode(r.value) && h.mode(r.value));
    this.snappy.addEventListener('change', codec);
    this.play.addEventListener('click', () => (this.play.getAttribute('aria-pressed') === 'true' ? h.pause() : h.play()));
    this.back.addEventListener('click', () => h.step(-1));
    this.forward.addEventListener('click', () => h.step(1));
    this.slider.addEventListener('pointerdown', () => (this.dragging = true));
    window.addEventListener('pointerup', () => (this.dragging = false));
    this.slider.addEventListener('input', () => h.seek(Number(this.slider.value)));
    this.loop.addEventListener('change', () => h.loop(this.loop.checked));
    const rate = () => {
      const fps = Number(this.rate.value);
      h.rate(Number.isFinite(fps) && fps > 0 ? fps : 0, this.realtime.checked);
    };
    this.rate.addEventListener('change', rate);
    this.realtime.addEventListener('change', rate);
    window.addEventListener('keydown', (e) => {
      const t = e.target as HTMLElement | null;
      if (!this.active || e.ctrlKey || e.metaKey || e.altKey) return;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' || t.tagName === 'BUTTON')) return;
      if (e.key === ' ') {
        e.preventDefault();
        this.play.click();
      } else if (e.key === 'ArrowRight' || e.key === '.') {
        h.step(1);
      } else if (e.key === 'ArrowLeft' || e.key === ',') {
        h.step(-1);
      }
    });
    this.setEntries([]);
  }

  setEntries(entries: TrajectoryEntry[], current: string | null = this.select.value || null): void {
    this.entries = entries;
    const sel = this.select;
    sel.replaceChildren(new Option(entries.length ? '— none (static structure) —' : 'no trajectories on the server', ''));
    if (current && !entries.some((e) => e.id === current)) sel.add(new Option(current, current));
    for (const e of entries) {
      const topo = e.topology && e.topology !== e.trajectory ? `${e.topology} + ` : '';
      sel.add(new Option(`${topo}${e.trajectory}  (${formatCount(e.atoms)} atoms, ${formatCount(e.frames)} frames)`, e.id));
    }
    sel.value = current ?? '';
  }

  /** Reflect the player. */
  show(v: PlayerView): void {
    this.active = v.options !== null;
    if (v.options) {
      if (!this.entries.some((e) => e.id === v.options!.trajectory) && !Array.from(this.select.options).some((o) => o.value === v.options!.trajectory)) {
        this.select.add(new Option(v.options.trajectory, v.options.trajectory));
      }
      this.select.value = v.options.trajectory;
      for (const r of this.formatRadios) r.checked = r.value === String(v.options.format);
      this.delta.checked = v.options.delta;
      this.snappy.checked = v.options.snappy;
    } else {
      this.select.value = '';
    }
    this.delta.disabled = this.format() === 1;
    for (const b of [this.play, this.back, this.forward, this.slider]) b.disabled = !this.active || v.frames <= 0;
    this.play.setAttribute('aria-pressed', String(v.playing));
    this.play.textContent = v.playing ? 'Pause' : 'Play';
    this.slider.max = String(Math.max(0, v.frames - 1));
    if (!this.dragging && v.frame >= 0) this.slider.value = String(v.frame);
    this.loop.checked = v.loop;
    for (const r of this.modeRadios) r.checked = r.value === v.mode;
    this.realtime.checked = v.realtime;
    if (document.activeElement !== this.rate) this.rate.value = String(v.fps);
  }

  /** Codec choices as the controls hold them (for a trajectory picked from the list). */
  codecChoice(): { format: TrajectoryFormat; delta: boolean; snappy: boolean } {
    return { format: this.format(), delta: this.delta.checked, snappy: this.snappy.checked };
  }

  setFormat(format: TrajectoryFormat): void {
    for (const r of this.formatRadios) r.checked = r.value === String(format);
  }

  readoutStats(v: PlayerView, s: TrajectoryStats | null): void {
    if (!v.options || !s) {
      this.readout.replaceChildren();
      return;
    }
    const rows: [string, string][] = [
      ['frame', s.frame >= 0 ? `${formatCount(s.frame)} / ${formatCount(Math.max(0, s.frames - 1))}` : '—'],
      ['time', Number.isFinite(v.time) ? `${v.time.toFixed(1)} ps` : '—'],
      ['mode', s.mode],
      ['delivered', `${s.deliveredFps.toFixed(1)} fps`],
      ['drawn', `${s.drawnFps.toFixed(1)} fps`],
      ['bytes/frame', s.framesReceived ? formatBytes(Math.round(s.bytesPerFrame)) : '—'],
      ['ms/frame', s.framesReceived ? formatMs(s.msPerFrame) : '—'],
      ['decode', s.framesReceived ? formatMs(s.decodeMs) : '—'],
      ['received', formatCount(s.framesReceived)],
      ['decoded', formatCount(s.framesDecoded)],
      ['frames drawn', formatCount(s.framesDrawn)],
      ['longest task', formatMs(s.longestTaskMs)],
      ['skipped', formatCount(s.framesSkipped)],
      ['codec', s.chain ? `${s.chain}${s.zeroCopy ? ' (view)' : ''}` : '—'],
    ];
    const frag = document.createDocumentFragment();
    for (const [k, val] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = val;
      dd.dataset.testid = `trajectory-${k.replace(/[^a-z]/g, '')}`;
      frag.append(dt, dd);
    }
    this.readout.replaceChildren(frag);
  }

  private format(): TrajectoryFormat {
    return this.formatRadios.find((r) => r.checked)?.value === '1' ? 1 : 2;
  }
}
