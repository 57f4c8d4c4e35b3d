/**
 * The trajectory part of the address bar: `trajectory` (server id), `top` (topology file name,
 * only when one was asked for), `mode` (every-frame | wire-speed), `frame` (frame on screen) and
 * `tformat` (wire format 1 or 2). Other parameters of the page are kept as they are; writes are
 * debounced like the view's (url-state.ts).
 */
import { DebouncedUrlWriter } from './url-writer.ts';
import type { TrajectoryFormat } from './trajectory-protocol.ts';
import { isPlaybackMode, PLAYBACK_MODES, type PlaybackMode } from './trajectory-stats.ts';

export interface TrajectoryLink {
  trajectory: string;
  /** Topology file name; null = the server's pairing. */
  top: string | null;
  mode: PlaybackMode;
  frame: number;
  format: TrajectoryFormat;
}

export interface ParsedTrajectoryLink {
  link: TrajectoryLink;
  /** Parameters that were not understood (their defaults were used), one line each. */
  problems: string[];
}

const KEYS = ['trajectory', 'top', 'mode', 'frame', 'tformat'] as const;

/** The trajectory a link names (null when none), with a line for each bad parameter. */
export function parseTrajectoryLink(search: string = location.search): ParsedTrajectoryLink | null {
  const q = new URLSearchParams(search);
  const id = q.get('trajectory')?.trim();
  if (!id) return null;
  const problems: string[] = [];
  const frameText = q.get('frame');
  const frame = Number(frameText ?? '0');
  const frameOk = Number.isInteger(frame) && frame >= 0;
  if (frameText !== null && !frameOk) problems.push(`frame=${frameText} is not a frame number (integer >= 0): showing frame 0`);
  const modeText = q.get('mode');
  if (modeText !== null && !isPlaybackMode(modeText)) problems.push(`mode=${modeText} is not a playback mode (${PLAYBACK_MODES.join(' or ')}): playing every frame`);
  const formatText = q.get('tformat');
  if (formatText !== null && formatText !== '1' && formatText !== '2') problems.push(`tformat=${formatText} is not a frame format (1 or 2): using format 2`);
  const top = q.get('top');
  if (top !== null && !top.trim()) problems.push('top= is empty: using the server\'s topology pairing');
  return {
    link: {
      trajectory: id,
      top: top?.trim() ? top.trim() : null,
      mode: isPlaybackMode(modeText) ? modeText : 'every-frame',
      frame: frameOk ? frame : 0,
      format: formatText === '1' ? 1 : 2,
    },
    problems,
  };
}

export function readTrajectoryFromUrl(search: string = location.search): TrajectoryLink | null {
  return parseTrajectoryLink(search)?.link ?? null;
}

/** The query string with the trajectory parameters set (null: removed). */
export function trajectoryToSearch(link: TrajectoryLink | null, base: string = location.search): string {
  const q = new URLSearchParams(base);
  for (const k of KEYS) q.delete(k);
  if (link) {
    q.set('trajectory', link.trajectory);
    if (link.top !== null) q.set('top', link.top);
    q.set('mode', link.mode);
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
