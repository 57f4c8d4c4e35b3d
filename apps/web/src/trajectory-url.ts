/**
 * The trajectory part of the address bar: `trajectory` (server id), `frame` (frame on screen)
 * and `tformat` (wire format 1 or 2). Other parameters of the page are kept as they are; writes
 * are debounced like the view's (url-state.ts).
 */
import { DebouncedUrlWriter } from './url-writer.ts';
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

/** The trajectory part of the address bar, debounced (see url-writer.ts). */
export class TrajectoryUrlSync extends DebouncedUrlWriter<TrajectoryLink | null> {
  constructor(delayMs = 250) {
    super((link) => trajectoryToSearch(link), (link) => (link ? { ...link } : null), delayMs);
  }
}
