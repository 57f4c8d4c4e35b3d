/** Error banner, progress bar, status line and timing table. */
import { byId, formatBytes, formatCount, formatMs } from './dom.ts';

export class Banner {
  private readonly el = byId('banner');
  private readonly text = byId('banner-text');

  constructor() {
    byId('banner-close').addEventListener('click', () => this.hide());
  }

  show(message: string): void {
    this.text.textContent = message;
    this.el.hidden = false;
  }

  hide(): void {
    this.el.hidden = true;
    this.text.textContent = '';
  }

  get message(): string | null {
    return this.el.hidden ? null : this.text.textContent;
  }
}

export class ProgressBar {
  private readonly el = byId('progress');
  private readonly label = byId('progress-label');
  private readonly fill = byId('progress-fill');

  /** fraction in [0, 1], or null for an indeterminate phase. */
  set(label: string, fraction: number | null): void {
    this.el.hidden = false;
    this.label.textContent = label;
    this.el.classList.toggle('indeterminate', fraction === null);
    if (fraction !== null) this.fill.style.width = `${Math.max(0, Math.min(1, fraction)) * 100}%`;
  }

  hide(): void {
    this.el.hidden = true;
    this.fill.style.width = '0';
  }

  /** Label for a byte transfer. */
  static bytes(verb: string, loaded: number, total: number | null): string {
    return total ? `${verb} ${formatBytes(loaded)} / ${formatBytes(total)}` : `${verb} ${formatBytes(loaded)}`;
  }
}

export interface StatusInfo {
  name: string;
  atomsDrawn: number;
  atomCount: number;
  renderer: string;
  fps: number | null;
  frameMs: number | null;
}

export class StatusLine {
  private readonly el = byId('status');

  set(s: StatusInfo): void {
    const parts = [
      `<b>${escapeHtml(s.name)}</b>`,
      `${formatCount(s.atomsDrawn)} atoms drawn` + (s.atomsDrawn !== s.atomCount ? ` (${formatCount(s.atomCount)} in message)` : ''),
      s.renderer,
    ];
    if (s.frameMs !== null) parts.push(`frame ${formatMs(s.frameMs)}`);
    if (s.fps !== null && s.fps > 0) parts.push(`${s.fps.toFixed(1)} fps`);
    this.el.innerHTML = parts.join(' · ');
  }

  text(message: string): void {
    this.el.textContent = message;
  }
}

export interface TimingRows {
  [label: string]: string;
}

export class TimingTable {
  private readonly el = byId('timings');

  set(rows: TimingRows): void {
    const frag = document.createDocumentFragment();
    for (const [k, v] of Object.entries(rows)) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      frag.append(dt, dd);
    }
    this.el.replaceChildren(frag);
  }
}

export { formatBytes, formatMs };

function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}
