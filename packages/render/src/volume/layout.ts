/**
 * The brick layout of a streamed volume as the client sees it (from meta.json): level 0 = full
 * resolution, level l+1 = ceil(dims_l / 2) voxels per axis, bricks of S³ voxels, edge bricks
 * clipped (docs/wire-format.md "Volumes"). Pure: no DOM, no WebGL — used by the fetch worker too.
 */
export type Vec3i = [number, number, number];

export interface VolumeLayout {
  /** Level-0 voxels along x, y, z. */
  dims: Vec3i;
  /** Brick edge S (voxels at every level). */
  brickSize: number;
  /** Per level (finest first): voxels and bricks along x, y, z. */
  levels: { dims: Vec3i; bricks: Vec3i }[];
}

/** An axis-aligned box of integers: [min, min + size) per axis. */
export interface Box {
  min: Vec3i;
  size: Vec3i;
}

export function halfDims(d: Vec3i): Vec3i {
  return [Math.ceil(d[0] / 2), Math.ceil(d[1] / 2), Math.ceil(d[2] / 2)];
}

/** Levels down to the first that fits one brick, as the server builds them. */
export function makeLayout(dims: Vec3i, brickSize: number): VolumeLayout {
  if (!(Number.isInteger(brickSize) && brickSize >= 4 && (brickSize & (brickSize - 1)) === 0)) throw new Error(`brick size ${brickSize} must be a power of two ≥ 4`);
  if (!dims.every((d) => Number.isInteger(d) && d >= 1)) throw new Error(`volume dims ${dims.join('x')} must be positive integers`);
  const levels: VolumeLayout['levels'] = [];
  let d: Vec3i = [...dims];
  for (;;) {
    const bricks = d.map((n) => Math.ceil(n / brickSize)) as Vec3i;
    levels.push({ dims: d, bricks });
    if (bricks[0] === 1 && bricks[1] === 1 && bricks[2] === 1) break;
    d = halfDims(d);
  }
  return { dims: [...dims], brickSize, levels };
}

/** Level voxels of a brick (clipped at the far edges); null outside the layout. */
export function brickBox(layout: VolumeLayout, level: number, brick: readonly number[]): Box | null {
  const l = layout.levels[level];
  if (!l) return null;
  const S = layout.brickSize;
  const min: Vec3i = [0, 0, 0];
  const size: Vec3i = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const b = brick[a]!;
    if (!Number.isInteger(b) || b < 0 || b >= l.bricks[a]!) return null;
    min[a] = b * S;
    size[a] = Math.min(S, l.dims[a]! - b * S);
  }
  return { min, size };
}

export function boxVoxels(b: Box): number {
  return b.size[0] * b.size[1] * b.size[2];
}

export function totalBricks(layout: VolumeLayout): number {
  let n = 0;
  for (const l of layout.levels) n += l.bricks[0] * l.bricks[1] * l.bricks[2];
  return n;
}
