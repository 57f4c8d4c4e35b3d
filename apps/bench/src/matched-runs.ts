/**
 * Our frame rate framed like a peer (zoomed to the share of the screen that peer's run covered)
 * only compares with that peer. Each repetition frames our view like the fastest successful peer
 * run of that repetition, and that peer can differ between repetitions: when 3Dmol.js 1x timed out
 * in one repetition of adk ×15, that repetition was framed like NGL (25.5 % covered, against
 * 19.4 % for 3Dmol.js 1x). A median over every repetition then mixed two framings and set them
 * against 3Dmol.js 1x alone. The matched figure for a peer takes the repetitions framed like it.
 */

export interface MatchedRun {
  /** The peer run it was framed like: `${peer} ${variant}` (as the report names peer rows). */
  peer: string;
  fps: number;
  coverage: number;
}

/** The matched runs of the repetitions framed like `peer`. */
export function matchedRunsFor<M extends MatchedRun>(ours: readonly { matched: M | null }[], peer: string): M[] {
  return ours.flatMap((o) => (o.matched && o.matched.peer === peer ? [o.matched] : []));
}

/** How the report names a peer run (and so `MatchedRun.peer`). */
export function peerRunName(run: { peer: string; variant: string }): string {
  return `${run.peer} ${run.variant}`;
}
