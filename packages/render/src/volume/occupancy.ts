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
import { minMaxKernel, type MinMaxKernel } from './occupancy-wasm.ts';

/** What the z and y passes of OccupancyGrid.update need: brick row and plane sizes, the cells' reach (brick-relative, inclusive pairs), the reached x and y ranges. */
interface Fold {
  bx: number; by: number; rz: Int32Array; ry: Int32Array; xLo: number; yLo: number; W: number; H: number; nz: number; ny: number;
}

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
  /** Reused work buffers of `update` (per-axis partial minima and maxima), grown on demand. */
  private readonly scratch: Uint16Array[] = [];

  /**
   * `kernel`: the SIMD min / max kernel for u8 voxels (default: this thread's, where WebAssembly
   * SIMD exists); null keeps every pass in JavaScript (as for 16-bit voxels).
   */
  constructor(
    readonly layout: VolumeLayout,
    readonly cellSize: number = occupancyCellSize(layout),
    private readonly kernel: MinMaxKernel | null = minMaxKernel(),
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
    // a 1-voxel margin, clipped to the brick (the intervals grow monotonically with the cell).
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
    if (nx === 0 || ny === 0 || nz === 0) return this.changed(c0, c1);
    // The brick voxels some cell reaches: x in [xLo, xLo + W), y in [yLo, yLo + H).
    const xLo = rx[0]!, yLo = ry[0]!;
    const W = rx[2 * nx - 1]! - xLo + 1, H = ry[2 * ny - 1]! - yLo + 1;
    // The reach of a cell is a product of three intervals, so its min / max is taken one axis at a
    // time: first along z, element by element over whole rows of x (long contiguous runs, the
    // bulk of the work, about 1.25 reads per voxel), then along y over the per-z-cell planes, then
    // along x over the per-(z, y)-cell rows, which are short by then. The first two passes run in
    // the SIMD kernel for u8 voxels where there is one.
    const f: Fold = { bx, by, rz, ry, xLo, yLo, W, H, nz, ny };
    const { min: yMin, max: yMax } = this.kernel && data instanceof Uint8Array ? this.foldWasm(this.kernel, data, f) : this.foldJs(data, f);
    for (let l = 0; l < nz; l++)
      for (let j = 0; j < ny; j++) {
        const row = W * (j + ny * l) - xLo;
        for (let k = 0; k < nx; k++) {
          let mn = 65535;
          let mx = 0;
          for (let x = row + rx[2 * k]!; x <= row + rx[2 * k + 1]!; x++) {
            if (yMin[x]! < mn) mn = yMin[x]!;
            if (yMax[x]! > mx) mx = yMax[x]!;
          }
          const i = 2 * (c0[0] + k + gx * (c0[1] + j + gy * (c0[2] + l)));
          this.raw[i] = wide ? Math.floor(mn / 257) : Math.min(mn, 255);
          this.raw[i + 1] = wide ? Math.ceil(mx / 257) : mx;
        }
      }
    return this.changed(c0, c1);
  }

  /** Passes z and y in JavaScript: per (z cell, y cell) the min / max over their reach, rows of W. */
  private foldJs(data: Uint8Array | Uint16Array, f: Fold): { min: Uint16Array; max: Uint16Array } {
    const { bx, by, rz, ry, xLo, yLo, W, H, nz, ny } = f;
    const plane = W * H;
    const zMin = this.scratchBuffer(0, nz * plane), zMax = this.scratchBuffer(1, nz * plane);
    for (let l = 0; l < nz; l++) {
      const o = l * plane;
      for (let z = rz[2 * l]!; z <= rz[2 * l + 1]!; z++) {
        const first = z === rz[2 * l];
        for (let y = 0; y < H; y++) {
          const src = xLo + bx * (yLo + y + by * z);
          const dst = o + W * y;
          if (first) {
            for (let x = 0; x < W; x++) {
              const v = data[src + x]!;
              zMin[dst + x] = v;
              zMax[dst + x] = v;
            }
          } else {
            for (let x = 0; x < W; x++) {
              const v = data[src + x]!;
              if (v < zMin[dst + x]!) zMin[dst + x] = v;
              if (v > zMax[dst + x]!) zMax[dst + x] = v;
            }
          }
        }
      }
    }
    const yMin = this.scratchBuffer(2, nz * ny * W), yMax = this.scratchBuffer(3, nz * ny * W);
    for (let l = 0; l < nz; l++)
      for (let j = 0; j < ny; j++) {
        const dst = W * (j + ny * l);
        for (let y = ry[2 * j]! - yLo; y <= ry[2 * j + 1]! - yLo; y++) {
          const src = l * plane + W * y;
          if (y === ry[2 * j]! - yLo) {
            for (let x = 0; x < W; x++) {
              yMin[dst + x] = zMin[src + x]!;
              yMax[dst + x] = zMax[src + x]!;
            }
          } else {
            for (let x = 0; x < W; x++) {
              if (zMin[src + x]! < yMin[dst + x]!) yMin[dst + x] = zMin[src + x]!;
              if (zMax[src + x]! > yMax[dst + x]!) yMax[dst + x] = zMax[src + x]!;
            }
          }
        }
      }
    return { min: yMin, max: yMax };
  }

  /**
   * The same two passes in the SIMD kernel (u8 voxels). Kernel memory: the brick's voxels at 0,
   * then the per-z-cell planes (min, max: nz · W · H bytes each), then the per-(z, y)-cell rows
   * (min, max: nz · ny · W bytes each). Returns views of the rows (valid until the next update).
   */
  private foldWasm(k: MinMaxKernel, data: Uint8Array, f: Fold): { min: Uint8Array; max: Uint8Array } {
    const { bx, by, rz, ry, xLo, yLo, W, H, nz, ny } = f;
    const plane = W * H;
    const rows = nz * ny * W;
    const zMin = data.length, zMax = zMin + nz * plane, yMin = zMax + nz * plane, yMax = yMin + rows;
    k.reserve(yMax + rows);
    const mem = k.bytes();
    mem.set(data, 0);
    // Along z: whole planes where the cells reach every row of x (one run of W · H bytes), else row by row.
    const runs = W === bx ? 1 : H;
    const run = W === bx ? plane : W;
    for (let l = 0; l < nz; l++) {
      const o = l * plane;
      for (let z = rz[2 * l]!; z <= rz[2 * l + 1]!; z++) {
        const first = z === rz[2 * l];
        for (let y = 0; y < runs; y++) {
          const src = xLo + bx * (yLo + y + by * z);
          const dst = o + W * y;
          if (first) {
            mem.copyWithin(zMin + dst, src, src + run);
            mem.copyWithin(zMax + dst, src, src + run);
          } else k.accumulate(src, src, zMin + dst, zMax + dst, run);
        }
      }
    }
    for (let l = 0; l < nz; l++)
      for (let j = 0; j < ny; j++) {
        const dst = W * (j + ny * l);
        for (let y = ry[2 * j]! - yLo; y <= ry[2 * j + 1]! - yLo; y++) {
          const src = l * plane + W * y;
          if (y === ry[2 * j]! - yLo) {
            mem.copyWithin(yMin + dst, zMin + src, zMin + src + W);
            mem.copyWithin(yMax + dst, zMax + src, zMax + src + W);
          } else k.accumulate(zMin + src, zMax + src, yMin + dst, yMax + dst, W);
        }
      }
    return { min: mem.subarray(yMin, yMin + rows), max: mem.subarray(yMax, yMax + rows) };
  }

  private scratchBuffer(slot: number, n: number): Uint16Array {
    const b = this.scratch[slot];
    if (b && b.length >= n) return b;
    const grown = new Uint16Array(Math.max(n, 2 * (b?.length ?? 0)));
    this.scratch[slot] = grown;
    return grown;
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
