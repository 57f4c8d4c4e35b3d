/**
 * The page side of a client-side grid's early sphere pairs (worker-protocol.ts GridPairsReply):
 * they are uploaded by the grid renderer as they arrive (Viewer.stagePairs), while the worker
 * still writes the cells' empty-space codes, and put back into the scene of that load's 'loaded'
 * reply, whose grid then takes the uploaded textures over. Textures that no scene took (the load
 * failed or was superseded, the renderer changed) are freed.
 */
import { releaseStagedPairs, type PlacedPairs, type StagedPairs } from '@vizstream/render';
import type { GridPairsReply, LoadedReply } from './worker-protocol.ts';

interface Held {
  parts: PlacedPairs[];
  staged: StagedPairs | null;
}

export class StagedGridPairs {
  private readonly held = new Map<number, Held>();

  /** Keeps a load's pairs and uploads them with `stage` (null: not uploaded; the scene uploads them later). */
  receive(msg: GridPairsReply, stage: (parts: readonly PlacedPairs[]) => StagedPairs | null): void {
    this.drop(msg.seq);
    let staged: StagedPairs | null = null;
    try {
      staged = stage(msg.parts);
    } catch (e) {
      // Not fatal: the scene's own upload checks the same pairs and reports what is wrong.
      console.warn(`grid pairs not uploaded ahead: ${(e as Error).message}`);
    }
    this.held.set(msg.seq, { parts: msg.parts, staged });
  }

  /**
   * Puts the held pairs of the reply's load back into its prepacked slabs (the worker sent them
   * ahead, so the reply's are empty) and hands the uploaded textures to its grid.
   */
  attach(reply: LoadedReply): void {
    const h = this.held.get(reply.seq);
    const grid = reply.scene.grid;
    const slabs = grid?.prepacked?.slabs;
    if (!h || !grid || !slabs) return;
    if (h.parts.length !== slabs.length) throw new Error(`grid pairs: ${h.parts.length} parts sent ahead for ${slabs.length} slabs`);
    slabs.forEach((s, i) => {
      const p = h.parts[i]!;
      if (s.spheres.length === 0 && s.atomList.length === 0) {
        s.spheres = p.spheres;
        s.atomList = p.atomList;
      }
    });
    if (h.staged) grid.stagedPairs = h.staged;
  }

  /** Forgets a load's pairs, freeing their textures unless a scene took them over. */
  drop(seq: number): void {
    const h = this.held.get(seq);
    if (!h) return;
    this.held.delete(seq);
    if (h.staged) releaseStagedPairs(h.staged);
  }

  /** Forgets every load's pairs but `keep`'s. */
  dropAllBut(keep: number): void {
    for (const seq of [...this.held.keys()]) if (seq !== keep) this.drop(seq);
  }
}
