/**
 * The trajectory part of the address bar: `trajectory` (server id), `frame` (frame on screen)
 * and `tformat` (wire format 1 or 2). Other parameters of the page are kept as they are; writes
 * are debounced like the view's (url-state.ts).
 */
import type { TrajectoryFormat } from './trajectory-protocol.ts';

export interface TrajectoryLink {
  trajectory: string;
  frame: number;
  format: TrajectoryFormat;
}

const KEYS = ['trajectory', 'frame', 'tformat'] as const;

export function readTrajectoryFromUrl(search: string = location.search): TrajectoryLink | null {
  const q = new URLSearchParams(search);
  const id = q.get('trajectory')?.trim();
  if (!id) return null;
  const frame = Number(q.get('frame') ?? '0');
  return {
    trajectory: id,
    frame: Number.isInteger(frame) && frame >= 0 ? frame : 0,
    format: q.get('tformat') === '1' ? 1 : 2,
  };
}

/** The query string with the trajectory parameters set (null: removed). */
export function trajectoryToSearch(link: TrajectoryLink | null, base: string = location.search): string {
  const q = new URLSearchParams(base);
  for (const k of KEYS) q.delete(k);
  if (link) {
    q.set('trajectory', link.trajectory);
    q.set('frame', String(link.frame));
    q.set('tformat', String(link.format));
  }
  const s = q.toString();
  return s ? `?${s}` : '';
}

export class TrajectoryUrlSync {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: { link: TrajectoryLink | null } | null = null;

  constructor(private readonly delayMs = 250) {
    window.addEventListener('pagehide', () => this.flush());
  }

  write(link: TrajectoryLink | null): void {
    this.pending = { link: link ? { ...link } : null };
    if (this.timer === null) this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  flush(): void {
    if (this.timer !== null) {
      clearTimeout(this.timer);
      this.timer = null;
    }
    if (!this.pending) return;
    const search = trajectoryToSearch(this.pending.link);
    this.pending = null;
    if (search !== location.search) history.replaceState(history.state, '', `${location.pathname}${search}${location.hash}`);
  }
}
