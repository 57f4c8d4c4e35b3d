/**
 * Empty-space skipping (future work in the thesis): a grid of occupancy cells of C³ level-0
 * voxels (C a power of two dividing the brick size), each with the min and max u8 value of the
 * resident data that trilinear sampling inside the cell can reach. The ray marcher skips a cell
 * when the transfer function is fully transparent over [min, max] (`rangeOpacityTable`), or in
 * MIP when max cannot raise the running maximum.
 *
 * Kept per cell from the brick that provides it (the level map decides which), with a 1-voxel
 * margin of that level inside the brick; the texture value is the union over the cell and its 26
 * neighbours, which covers filter footprints reaching over brick borders.
 *
 * Texture byte layout (RG8, 3D, `cells` texels, x fastest): R = min, G = max (u8 voxel values);
 * min > max (255, 0) marks a cell with nothing resident (never sampled, always skipped).
 */
import type { Box, Vec3i, VolumeLayout } from './layout.ts';

/** Occupancy cell edge for a volume: ~64 cells along the longest axis, 4 … brick size. */
export function occupancyCellSize(layout: VolumeLayout): number {
  const longest = Math.max(...layout.dims);
  let c = 4;
  while (c < layout.brickSize && longest / c > 64) c *= 2;
  return c;
}

export class OccupancyGrid {
  readonly cells: Vec3i;
  /** Raw per-cell ranges (2 bytes per cell: min, max). */
  private readonly raw: Uint8Array;

  constructor(
    readonly layout: VolumeLayout,
    readonly cellSize: number = occupancyCellSize(layout),
  ) {
    if (layout.brickSize % cellSize !== 0) throw new Error(`occupancy cell ${cellSize} must divide the brick size ${layout.brickSize}`);
    this.cells = layout.dims.map((d) => Math.ceil(d / cellSize)) as Vec3i;
    const n = this.cells[0] * this.cells[1] * this.cells[2];
    this.raw = new Uint8Array(2 * n);
    for (let i = 0; i < n; i++) this.raw[2 * i] = 255; // (255, 0): empty
  }

  /**
   * A level-`level` brick (voxels `data` covering `brick`, level units) now provides the level-0
   * region `region` (level-0 voxels, a union of whole brick cells). Updates the raw ranges of the
   * occupancy cells inside it and returns the box of cells whose texture value may have changed.
   * 16-bit voxels (0 … 65535) are kept as the u8 range that covers them: ⌊min/257⌋ … ⌈max/257⌉.
   */
  update(data: Uint8Array | Uint16Array, brick: Box, level: number, region: Box): Box {
    const wide = data instanceof Uint16Array;
    const C = this.cellSize;
    const [gx, gy] = this.cells;
    const [bx, by] = brick.size;
    const c0 = region.min.map((v) => Math.floor(v / C)) as Vec3i;
    const c1 = region.min.map((v, a) => Math.ceil((v + region.size[a]!) / C)) as Vec3i;
    for (let cz = c0[2]; cz < c1[2]; cz++)
      for (let cy = c0[1]; cy < c1[1]; cy++)
        for (let cx = c0[0]; cx < c1[0]; cx++) {
          // Level-l voxels a sample in this cell can touch (1-voxel margin), clipped to the brick.
          const lo: number[] = [];
          const hi: number[] = [];
          const cell = [cx, cy, cz];
          for (let a = 0; a < 3; a++) {
            const v0 = (cell[a]! * C) >> level;
            const v1 = (Math.min(cell[a]! * C + C, this.layout.dims[a]!) - 1) >> level;
            lo[a] = Math.max(v0 - 1, brick.min[a]!) - brick.min[a]!;
            hi[a] = Math.min(v1 + 1, brick.min[a]! + brick.size[a]! - 1) - brick.min[a]!;
          }
          let mn = 65535;
          let mx = 0;
          for (let z = lo[2]!; z <= hi[2]!; z++)
            for (let y = lo[1]!; y <= hi[1]!; y++) {
              const row = bx * (y + by * z);
              for (let x = lo[0]!; x <= hi[0]!; x++) {
                const v = data[row + x]!;
                if (v < mn) mn = v;
                if (v > mx) mx = v;
              }
            }
          const i = 2 * (cx + gx * (cy + gy * cz));
          this.raw[i] = wide ? Math.floor(mn / 257) : Math.min(mn, 255);
          this.raw[i + 1] = wide ? Math.ceil(mx / 257) : mx;
        }
    // Texture values of the neighbours change too.
    const min = c0.map((v) => Math.max(0, v - 1)) as Vec3i;
    const max = c1.map((v, a) => Math.min(this.cells[a]!, v + 1)) as Vec3i;
    return { min, size: [max[0] - min[0], max[1] - min[1], max[2] - min[2]] };
  }

  /** Raw range of one cell: [min, max] (min > max: nothing resident). */
  rawRange(cell: readonly number[]): [number, number] {
    const i = 2 * (cell[0]! + this.cells[0] * (cell[1]! + this.cells[1] * cell[2]!));
    return [this.raw[i]!, this.raw[i + 1]!];
  }

  /** Texture values (RG8, x fastest) of a box of cells: the union over each cell's 3×3×3 neighbourhood. */
  texels(box: Box): Uint8Array {
    const out = new Uint8Array(2 * box.size[0] * box.size[1] * box.size[2]);
    const [gx, gy, gz] = this.cells;
    let k = 0;
    for (let z = box.min[2]; z < box.min[2] + box.size[2]; z++)
      for (let y = box.min[1]; y < box.min[1] + box.size[1]; y++)
        for (let x = box.min[0]; x < box.min[0] + box.size[0]; x++) {
          let mn = 255;
          let mx = 0;
          for (let dz = Math.max(0, z - 1); dz <= Math.min(gz - 1, z + 1); dz++)
            for (let dy = Math.max(0, y - 1); dy <= Math.min(gy - 1, y + 1); dy++)
              for (let dx = Math.max(0, x - 1); dx <= Math.min(gx - 1, x + 1); dx++) {
                const i = 2 * (dx + gx * (dy + gy * dz));
                const a = this.raw[i]!;
                const b = this.raw[i + 1]!;
                if (a > b) continue; // nothing resident there
                if (a < mn) mn = a;
                if (b > mx) mx = b;
              }
          // A cell with nothing resident stays empty even if a neighbour has data: it is never sampled.
          const own = 2 * (x + gx * (y + gy * z));
          if (this.raw[own]! > this.raw[own + 1]!) {
            mn = 255;
            mx = 0;
          }
          out[k++] = mn;
          out[k++] = mx;
        }
    return out;
  }
}

/**
 * Texture byte layout (R8, 2D, 256 × 256): texel (x = min, y = max) = the largest alpha (u8) of
 * the transfer function over entries min … max; 0 where min > max. One lookup tells the ray
 * marcher whether an occupancy cell is invisible under the current transfer function.
 */
export function rangeOpacityTable(tf: Uint8Array): Uint8Array {
  if (tf.length !== 1024) throw new Error(`transfer function must be 256 RGBA entries, got ${tf.length} bytes`);
  const out = new Uint8Array(256 * 256);
  for (let lo = 0; lo < 256; lo++) {
    let m = 0;
    for (let hi = lo; hi < 256; hi++) {
      const a = tf[4 * hi + 3]!;
      if (a > m) m = a;
      out[lo + 256 * hi] = m;
    }
  }
  return out;
}
