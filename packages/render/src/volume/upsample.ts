/**
 * Thesis upsampling (§6.2.3): a level-l brick is written into the full-resolution texture by
 * duplicating each voxel 2^l times per axis. Level-0 voxel (X, Y, Z) takes the level-l voxel
 * (X >> l, Y >> l, Z >> l) — the voxel whose 2×2×2-averaging footprint contains it.
 */
import type { Box } from './layout.ts';

/** Voxels as the textures take them: u8 (8-bit path) or u16 normalized to the value range (16-bit path). */
export type VoxelArray = Uint8Array | Uint16Array;

/**
 * The level-0 voxels of `target` (a box inside the brick's footprint, level-0 units) filled from
 * a level-`level` brick whose voxels `data` (x fastest) cover `brick` (level units). Out: x fastest.
 */
export function upsampleBrick<T extends VoxelArray>(data: T, brick: Box, level: number, target: Box, out: T = new (data.constructor as new (n: number) => T)(target.size[0] * target.size[1] * target.size[2])): T {
  const [bx, by, bz] = brick.size;
  if (data.length !== bx * by * bz) throw new Error(`brick data has ${data.length} voxels, its box ${bx}x${by}x${bz}`);
  const idx = (a: number): Int32Array => {
    const n = target.size[a]!;
    const r = new Int32Array(n);
    for (let i = 0; i < n; i++) {
      const v = ((target.min[a]! + i) >> level) - brick.min[a]!;
      if (v < 0 || v >= brick.size[a]!) throw new Error(`target box leaves the brick on axis ${'xyz'[a]}`);
      r[i] = v;
    }
    return r;
  };
  const ix = idx(0);
  const iy = idx(1);
  const iz = idx(2);
  const [tx, ty, tz] = target.size;
  let k = 0;
  if (level === 0) {
    // Plain copy of rows.
    for (let z = 0; z < tz; z++)
      for (let y = 0; y < ty; y++) {
        const row = ix[0]! + bx * (iy[y]! + by * iz[z]!);
        out.set(data.subarray(row, row + tx) as ArrayLike<number>, k);
        k += tx;
      }
    return out;
  }
  for (let z = 0; z < tz; z++) {
    const zo = by * iz[z]!;
    for (let y = 0; y < ty; y++) {
      const row = bx * (iy[y]! + zo);
      // Consecutive y rows with the same source row are copies of the row just written.
      if (y > 0 && iy[y] === iy[y - 1]) {
        out.copyWithin(k, k - tx, k);
        k += tx;
        continue;
      }
      for (let x = 0; x < tx; x++) out[k++] = data[row + ix[x]!]!;
    }
  }
  return out;
}
