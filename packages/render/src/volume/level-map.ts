/**
 * The rule that a coarse brick never overwrites finer data (thesis §6.2.4, Figure 6.3), as a
 * level map: one u8 per level-0 brick region ("cell"), the finest level resident there (255 =
 * nothing yet). It is the flattened octree of the thesis with availability already propagated:
 * a level-l brick (bx, by, bz) covers the cells [b·2^l, min((b+1)·2^l, cells)) per axis, and
 * `claim` hands it exactly the cells whose resident level is coarser than l — in any arrival
 * order. The same map is the indirection texture of the no-upsampling scheme and gives the share
 * of the volume at full resolution.
 *
 * Byte layout of `levels` (also uploaded as the R8UI indirection texture): cells x fastest,
 * index cx + cellsX·(cy + cellsY·cz), value = finest resident level, 255 = none.
 */
import type { Box, Vec3i, VolumeLayout } from './layout.ts';

export const NOT_RESIDENT = 255;

export interface Claim {
  /** Runs of claimed cells along x, in cell units (size[1] = size[2] = 1). */
  runs: Box[];
  /** Cells the brick covers; claimed ≤ covered (0 when finer data is already everywhere). */
  covered: number;
  claimed: number;
  /** The covered cells as one box (cell units). */
  cover: Box;
}

export class LevelMap {
  readonly cells: Vec3i;
  readonly levels: Uint8Array;
  private readonly cellVoxels: Float64Array;
  private readonly total: number;
  private fullVoxels = 0;
  private residentCells = 0;

  constructor(readonly layout: VolumeLayout) {
    this.cells = [...layout.levels[0]!.bricks];
    const [cx, cy, cz] = this.cells;
    this.levels = new Uint8Array(cx * cy * cz).fill(NOT_RESIDENT);
    this.cellVoxels = new Float64Array(cx * cy * cz);
    const S = layout.brickSize;
    const d = layout.dims;
    for (let z = 0; z < cz; z++)
      for (let y = 0; y < cy; y++)
        for (let x = 0; x < cx; x++) this.cellVoxels[x + cx * (y + cy * z)] = Math.min(S, d[0] - x * S) * Math.min(S, d[1] - y * S) * Math.min(S, d[2] - z * S);
    this.total = d[0] * d[1] * d[2];
  }

  /** The cells a level-l brick covers (cell units). */
  cover(level: number, brick: readonly number[]): Box {
    const f = 2 ** level;
    const min: Vec3i = [0, 0, 0];
    const size: Vec3i = [0, 0, 0];
    for (let a = 0; a < 3; a++) {
      min[a] = brick[a]! * f;
      size[a] = Math.max(0, Math.min(min[a]! + f, this.cells[a]!) - min[a]!);
    }
    return { min, size };
  }

  /** Records a brick's arrival; returns the cells it now provides (those held coarser or not at all). */
  claim(level: number, brick: readonly number[]): Claim {
    if (!Number.isInteger(level) || level < 0 || level >= this.layout.levels.length) throw new Error(`level ${level} is outside 0..${this.layout.levels.length - 1}`);
    const cover = this.cover(level, brick);
    const [cx, cy] = this.cells;
    const runs: Box[] = [];
    let claimed = 0;
    for (let z = cover.min[2]; z < cover.min[2] + cover.size[2]; z++)
      for (let y = cover.min[1]; y < cover.min[1] + cover.size[1]; y++) {
        let runStart = -1;
        const flush = (end: number) => {
          if (runStart >= 0) runs.push({ min: [runStart, y, z], size: [end - runStart, 1, 1] });
          runStart = -1;
        };
        for (let x = cover.min[0]; x < cover.min[0] + cover.size[0]; x++) {
          const i = x + cx * (y + cy * z);
          const cur = this.levels[i]!;
          if (cur > level) {
            if (cur === NOT_RESIDENT) this.residentCells++;
            if (level === 0) this.fullVoxels += this.cellVoxels[i]!;
            this.levels[i] = level;
            claimed++;
            if (runStart < 0) runStart = x;
          } else flush(x);
        }
        flush(cover.min[0] + cover.size[0]);
      }
    return { runs, covered: cover.size[0] * cover.size[1] * cover.size[2], claimed, cover };
  }

  finest(cell: readonly number[]): number {
    const [cx, cy] = this.cells;
    return this.levels[cell[0]! + cx * (cell[1]! + cy * cell[2]!)]!;
  }

  /** Share of the level-0 voxels whose resident data is level 0. */
  get fullResolutionFraction(): number {
    return this.fullVoxels / this.total;
  }

  /** True once every cell holds something. */
  get covered(): boolean {
    return this.residentCells === this.levels.length;
  }

  /** The map's values in a box of cells (x fastest), e.g. for the indirection texture. */
  extract(box: Box): Uint8Array {
    const out = new Uint8Array(box.size[0] * box.size[1] * box.size[2]);
    const [cx, cy] = this.cells;
    let k = 0;
    for (let z = 0; z < box.size[2]; z++)
      for (let y = 0; y < box.size[1]; y++) {
        const row = box.min[0] + cx * (box.min[1] + y + cy * (box.min[2] + z));
        out.set(this.levels.subarray(row, row + box.size[0]), k);
        k += box.size[0];
      }
    return out;
  }
}
