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
    // Per axis, the level-l voxels (brick-relative, inclusive) a sample in each cell can touch:
    // a 1-voxel margin, clipped to the brick. The reach of a cell is a product of the three
    // intervals, so the min / max over it is taken one axis at a time (x, then y, then z): about
    // one read per voxel instead of (C + 2)³ per cell.
    const reach = (a: number): Int32Array => {
      const n = c1[a]! - c0[a]!;
      const out = new Int32Array(2 * n);
      for (let k = 0; k < n; k++) {
        const c = c0[a]! + k;
        const v0 = (c * C) >> level;
        const v1 = (Math.min(c * C + C, this.layout.dims[a]!) - 1) >> level;
        out[2 * k] = Math.max(v0 - 1, brick.min[a]!) - brick.min[a]!;
        out[2 * k + 1] = Math.min(v1 + 1, brick.min[a]! + brick.size[a]! - 1) - brick.min[a]!;
      }
      return out;
    };
    const rx = reach(0), ry = reach(1), rz = reach(2);
    const nx = rx.length / 2, ny = ry.length / 2, nz = rz.length / 2;
    // Rows of the brick that some cell reaches (y, z), then cells along x: min/max per (cell x, y, z).
    const yLo = ny > 0 ? ry[0]! : 0, yHi = ny > 0 ? ry[2 * ny - 1]! : -1;
    const zLo = nz > 0 ? rz[0]! : 0, zHi = nz > 0 ? rz[2 * nz - 1]! : -1;
    const rows = (yHi - yLo + 1) * (zHi - zLo + 1);
    if (nx === 0 || rows <= 0) return this.changed(c0, c1);
    const ax = new Uint16Array(2 * nx * rows); // [cell x][row]: min, max
    const ry1 = yHi - yLo + 1;
    for (let z = zLo; z <= zHi; z++)
      for (let y = yLo; y <= yHi; y++) {
        const row = bx * (y + by * z);
        const r = 2 * (y - yLo + ry1 * (z - zLo));
        for (let k = 0; k < nx; k++) {
          let mn = 65535;
          let mx = 0;
          const end = row + rx[2 * k + 1]!;
          for (let i = row + rx[2 * k]!; i <= end; i++) {
            const v = data[i]!;
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
          }
          const i = r + 2 * rows * k;
          ax[i] = mn;
          ax[i + 1] = mx;
        }
      }
    // Then along y (per cell x, cell y, z) and along z (per cell).
    const rz1 = zHi - zLo + 1;
    const axy = new Uint16Array(2 * nx * ny * rz1);
    for (let k = 0; k < nx; k++)
      for (let j = 0; j < ny; j++)
        for (let z = 0; z < rz1; z++) {
          let mn = 65535;
          let mx = 0;
          for (let y = ry[2 * j]! - yLo; y <= ry[2 * j + 1]! - yLo; y++) {
            const i = 2 * (y + ry1 * z + rows * k);
            if (ax[i]! < mn) mn = ax[i]!;
            if (ax[i + 1]! > mx) mx = ax[i + 1]!;
          }
          const o = 2 * (z + rz1 * (j + ny * k));
          axy[o] = mn;
          axy[o + 1] = mx;
        }
    for (let k = 0; k < nx; k++)
      for (let j = 0; j < ny; j++)
        for (let l = 0; l < nz; l++) {
          let mn = 65535;
          let mx = 0;
          for (let z = rz[2 * l]! - zLo; z <= rz[2 * l + 1]! - zLo; z++) {
            const i = 2 * (z + rz1 * (j + ny * k));
            if (axy[i]! < mn) mn = axy[i]!;
            if (axy[i + 1]! > mx) mx = axy[i + 1]!;
          }
          const i = 2 * (c0[0] + k + gx * (c0[1] + j + gy * (c0[2] + l)));
          this.raw[i] = wide ? Math.floor(mn / 257) : Math.min(mn, 255);
          this.raw[i + 1] = wide ? Math.ceil(mx / 257) : mx;
        }
    return this.changed(c0, c1);
  }

  /** The box of cells whose texture value may change when the raw ranges of [c0, c1) do. */
  private changed(c0: Vec3i, c1: Vec3i): Box {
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

  /**
   * Texture values (RG8, x fastest) of a box of cells: the union over each cell's 3×3×3
   * neighbourhood. An empty cell's raw (255, 0) is neutral for min and max, so the union is three
   * 3-tap passes (x, then y, then z) over the box grown by one cell; a cell with nothing resident
   * stays empty even if a neighbour has data (it is never sampled).
   */
  texels(box: Box): Uint8Array {
    const [gx, gy] = this.cells;
    // The box grown by one cell per side, clipped to the grid.
    const lo = box.min.map((v) => Math.max(0, v - 1)) as Vec3i;
    const hi = box.min.map((v, a) => Math.min(this.cells[a]!, v + box.size[a]! + 1)) as Vec3i;
    const [ex, ey, ez] = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
    const n = ex * ey * ez;
    const a = new Uint8Array(2 * n);
    const b = new Uint8Array(2 * n);
    // Copy the grown box's raw ranges.
    for (let z = 0; z < ez; z++)
      for (let y = 0; y < ey; y++) {
        const src = 2 * (lo[0] + gx * (lo[1] + y + gy * (lo[2] + z)));
        a.set(this.raw.subarray(src, src + 2 * ex), 2 * ex * (y + ey * z));
      }
    // One 3-tap min/max pass along axis `axis` from `src` into `dst` (strides in cells).
    const pass = (src: Uint8Array, dst: Uint8Array, len: number, stride: number) => {
      for (let i = 0; i < n; i++) {
        const c = Math.floor(i / stride) % len;
        let mn = src[2 * i]!;
        let mx = src[2 * i + 1]!;
        if (c > 0) {
          const j = 2 * (i - stride);
          if (src[j]! < mn) mn = src[j]!;
          if (src[j + 1]! > mx) mx = src[j + 1]!;
        }
        if (c < len - 1) {
          const j = 2 * (i + stride);
          if (src[j]! < mn) mn = src[j]!;
          if (src[j + 1]! > mx) mx = src[j + 1]!;
        }
        dst[2 * i] = mn;
        dst[2 * i + 1] = mx;
      }
    };
    pass(a, b, ex, 1);
    pass(b, a, ey, ex);
    pass(a, b, ez, ex * ey);
    const out = new Uint8Array(2 * box.size[0] * box.size[1] * box.size[2]);
    let k = 0;
    for (let z = box.min[2]; z < box.min[2] + box.size[2]; z++)
      for (let y = box.min[1]; y < box.min[1] + box.size[1]; y++)
        for (let x = box.min[0]; x < box.min[0] + box.size[0]; x++) {
          const own = 2 * (x + gx * (y + gy * z));
          if (this.raw[own]! > this.raw[own + 1]!) {
            out[k++] = 255;
            out[k++] = 0;
            continue;
          }
          const i = 2 * (x - lo[0] + ex * (y - lo[1] + ey * (z - lo[2])));
          out[k++] = b[i]!;
          out[k++] = b[i + 1]!;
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
