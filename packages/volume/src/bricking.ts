/**
 * Bricks: each level is cut into cubic bricks of S³ voxels (S a power of two, 4…512; the server
 * offers 32, 64, 128, 256, 512). Edge bricks are CLIPPED, not padded: brick (bx, by, bz) of level l holds
 * exactly the level-l voxels
 *
 *     [bx·S, min((bx+1)·S, nx)) × [by·S, min((by+1)·S, ny)) × [bz·S, min((bz+1)·S, nz))
 *
 * (x fastest), so every voxel of every level is in exactly one brick and no byte is padding.
 * In level-0 voxels the brick covers [bx·S·2^l, min((bx+1)·S·2^l, n0)) per axis.
 * The layout uses levels 0 … L where L is the first level whose dims all fit in one brick
 * (the coarsest level, one brick). Level 0 = full resolution.
 */
import { allocate, dtypeOf, VolumeError, type Vec3, type VolumeData } from './model.ts';
import type { Pyramid } from './pyramid.ts';

export interface LevelLayout {
  level: number;
  dims: Vec3;
  /** Bricks along x, y, z: ceil(dims / S). */
  bricks: Vec3;
  /** Index of this level's first brick in the global brick order (level 0 first). */
  firstBrick: number;
}

export interface BrickLayout {
  brickSize: number;
  levels: LevelLayout[];
  brickCount: number;
}

export interface BrickRegion {
  level: number;
  brick: Vec3;
  /** First voxel (level voxels). */
  min: Vec3;
  /** Voxels along x, y, z (S, or less at the far edges). */
  size: Vec3;
}

export function isBrickSize(s: number): boolean {
  return Number.isInteger(s) && s >= 4 && s <= 512 && (s & (s - 1)) === 0;
}

export function brickLayout(pyramid: Pyramid, brickSize: number): BrickLayout {
  if (!isBrickSize(brickSize)) throw new VolumeError(pyramid.volume.name, `brick size ${brickSize} must be a power of two in [4, 512]`);
  const levels: LevelLayout[] = [];
  let first = 0;
  for (const l of pyramid.levels) {
    const bricks = l.dims.map((d) => Math.ceil(d / brickSize)) as Vec3;
    levels.push({ level: l.level, dims: l.dims, bricks, firstBrick: first });
    first += bricks[0] * bricks[1] * bricks[2];
    if (bricks[0] === 1 && bricks[1] === 1 && bricks[2] === 1) break;
  }
  return { brickSize, levels, brickCount: first };
}

/** The voxel region of a brick, or null when the level or index is outside the layout. */
export function brickRegion(layout: BrickLayout, level: number, brick: readonly number[]): BrickRegion | null {
  const l = layout.levels[level];
  if (l === undefined || brick.length !== 3) return null;
  const S = layout.brickSize;
  const min: Vec3 = [0, 0, 0];
  const size: Vec3 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const b = brick[a]!;
    if (!Number.isInteger(b) || b < 0 || b >= l.bricks[a]!) return null;
    min[a] = b * S;
    size[a] = Math.min(S, l.dims[a]! - b * S);
  }
  return { level, brick: [brick[0]!, brick[1]!, brick[2]!], min, size };
}

/** Brick position in the global order: level by level (finest first), x fastest within a level. */
export function brickOrdinal(layout: BrickLayout, r: { level: number; brick: readonly number[] }): number {
  const l = layout.levels[r.level]!;
  return l.firstBrick + r.brick[0]! + l.bricks[0] * (r.brick[1]! + l.bricks[1] * r.brick[2]!);
}

/** Copies a brick's voxels (x fastest) out of its level. */
export function extractBrick(pyramid: Pyramid, r: BrickRegion): VolumeData {
  const lv = pyramid.levels[r.level]!;
  const [nx, ny] = lv.dims;
  const [sx, sy, sz] = r.size;
  const out = allocate(dtypeOf(lv.data), sx * sy * sz);
  let o = 0;
  for (let z = 0; z < sz; z++) {
    for (let y = 0; y < sy; y++) {
      const from = r.min[0] + nx * (r.min[1] + y + ny * (r.min[2] + z));
      out.set(lv.data.subarray(from, from + sx), o);
      o += sx;
    }
  }
  return out;
}

/** Every brick of the layout, level 0 first, x fastest within a level. */
export function* allBricks(layout: BrickLayout): Generator<BrickRegion> {
  for (const l of layout.levels) {
    for (let z = 0; z < l.bricks[2]; z++) for (let y = 0; y < l.bricks[1]; y++) for (let x = 0; x < l.bricks[0]; x++) yield brickRegion(layout, l.level, [x, y, z])!;
  }
}
