/**
 * When to draw the next refinement frame while a volume streams in.
 *
 * Each arriving brick makes the image out of date. Redrawing after every brick is fine on a GPU
 * whose frame takes a millisecond or two. On a slow renderer (a software rasterizer, an old
 * laptop GPU) back-to-back refinement frames keep the machine busy with pictures nobody has time
 * to look at. The brick worker then decodes more slowly, and the load takes longer than the link
 * needs. Measured on the 512³ volume over emulated Wi-Fi, with SwiftShader on 2 cores: the
 * worker's CPU time per load doubles (2.4 s → 5.0 s) and the load takes 1.3× bytes ÷ rate
 * instead of 1.2×.
 *
 * The pacer keeps refinement frames to at most `duty` of the renderer's time. A frame's cost is
 * the time from its draw call to the GPU fence signalling it (brick uploads issued before it
 * included). The next refinement frame waits until cost × (1 / duty − 1) after that frame
 * finished. Frames the user asks for (rotation, settings) do not go through the pacer.
 * Pure: the caller passes the clock.
 */

/** Share of the renderer's time refinement frames may take while bricks stream. */
export const REFINEMENT_DUTY = 0.25;

export class RefinementPacer {
  private drawnAt: number | null = null;
  private finishedAt: number | null = null;

  constructor(readonly duty: number = REFINEMENT_DUTY) {
    if (!(duty > 0 && duty <= 1)) throw new Error(`refinement duty must be in (0, 1], got ${duty}`);
  }

  /** A frame was submitted at `at` (any frame: an interaction frame costs the renderer too). */
  drawn(at: number): void {
    this.drawnAt = at;
    this.finishedAt = null;
  }

  /** The GPU was seen idle at `at` after the last frame (the first such sighting counts). */
  finished(at: number): void {
    if (this.drawnAt !== null && this.finishedAt === null) this.finishedAt = Math.max(at, this.drawnAt);
  }

  /** The last frame is submitted and not yet seen finished. */
  get waiting(): boolean {
    return this.drawnAt !== null && this.finishedAt === null;
  }

  /** Cost of the last finished frame, ms (null: none measured yet). */
  get lastCostMs(): number | null {
    return this.drawnAt !== null && this.finishedAt !== null ? this.finishedAt - this.drawnAt : null;
  }

  /**
   * Earliest time for the next refinement frame: now when no frame was measured, null while the
   * last frame is still on the GPU (ask again once it has finished).
   */
  nextAt(now: number): number | null {
    if (this.drawnAt === null) return now;
    if (this.finishedAt === null) return null;
    const cost = this.finishedAt - this.drawnAt;
    return Math.max(now, this.finishedAt + cost * (1 / this.duty - 1));
  }

  reset(): void {
    this.drawnAt = null;
    this.finishedAt = null;
  }
}
