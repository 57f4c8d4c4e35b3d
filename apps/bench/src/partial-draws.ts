/**
 * A peer run whose still covers under an eighth of the median share that the successful peer runs
 * of the same dataset and repetition cover did not draw the structure: the viewers differ in how
 * tightly they fit the camera (a factor of ~2.5 between NGL and 3Dmol.js on one file), not by ten.
 * Seen on the tiled 1 M-atom system: Mol* 0.4 % of the screen against 3Dmol.js 23.6 % and NGL
 * 52.8 %, at a frame rate far above its usual one. Such a run is marked 'partial' (with the shares
 * in its message), so the fps and load figures, the ratios and the matched framing leave it out.
 */
import { figure } from './stats.ts';

export interface CoverageRun {
  status: string;
  coverage?: number | undefined;
  message?: string | undefined;
}

export const PARTIAL_DRAW_FACTOR = 8;

/** Marks the runs (of one dataset and repetition) that drew only part of the structure; returns them. */
export function markPartialDraws<T extends CoverageRun>(runs: T[]): T[] {
  const ok = runs.filter((r) => r.status === 'ok' && Number.isFinite(r.coverage));
  if (ok.length < 3) return []; // too few viewers to tell a partial draw from a loose fit
  const typical = figure(ok.map((r) => r.coverage!), '').median;
  const partial = ok.filter((r) => r.coverage! * PARTIAL_DRAW_FACTOR < typical);
  for (const r of partial) {
    r.status = 'partial';
    r.message = `drew only part of the structure: ${(r.coverage! * 100).toFixed(1)} % of the screen covered against a median ${(typical * 100).toFixed(1)} % for the peer runs`;
  }
  return partial;
}
