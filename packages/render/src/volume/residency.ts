/**
 * What one arriving brick changes on the GPU, for either residency scheme. Pure (runs in the
 * fetch worker): the level map decides which cells the brick provides, then
 *
 *  - 'thesis' (one full-resolution texture): the brick is upsampled (upsample.ts) into level-0
 *    boxes — the whole footprint when it provides every cell it covers, else one box per run of
 *    provided cells, so finer data already uploaded is never overwritten;
 *  - 'mip' (no upsampling): the brick goes as is into mip level l at (b·S); the indirection
 *    texture (the level map's values over the covered cells) says where level l is the finest.
 *
 * Both update the occupancy grid of the provided region.
 */
import { brickBox, type Box, type Vec3i, type VolumeLayout } from './layout.ts';
import { LevelMap } from './level-map.ts';
import { OccupancyGrid } from './occupancy.ts';
import { upsampleBrick, type VoxelArray } from './upsample.ts';

export type ResidencyScheme = 'thesis' | 'mip';
export const RESIDENCY_SCHEMES: readonly ResidencyScheme[] = ['thesis', 'mip'];

export interface BoxData<T extends VoxelArray = Uint8Array> {
  box: Box;
  data: T;
}

export interface UploadPlan {
  level: number;
  brick: Vec3i;
  /** Level-0 brick cells the brick covers / provides (0: finer data is already everywhere). */
  covered: number;
  claimed: number;
  /** 'thesis': level-0 boxes of upsampled voxels (u8, or u16 on the 16-bit path; x fastest). */
  full: BoxData<VoxelArray>[];
  /** 'mip': the brick's voxels for mip level `level` (box in level voxels); null when it provides nothing. */
  mip: BoxData<VoxelArray> | null;
  /** Indirection texture update: finest resident level per cell (cell units); null when unchanged. */
  residency: BoxData | null;
  /** Occupancy texture update (RG8 per cell, occupancy-cell units); null when unchanged. */
  occupancy: BoxData | null;
  fullResolutionFraction: number;
}

function unionBox(a: Box | null, b: Box): Box {
  if (!a) return { min: [...b.min], size: [...b.size] };
  const min = a.min.map((v, i) => Math.min(v, b.min[i]!)) as Vec3i;
  const max = a.min.map((v, i) => Math.max(v + a.size[i]!, b.min[i]! + b.size[i]!)) as Vec3i;
  return { min, size: [max[0] - min[0], max[1] - min[1], max[2] - min[2]] };
}

export class BrickResidency {
  readonly map: LevelMap;
  readonly occupancy: OccupancyGrid;

  constructor(
    readonly layout: VolumeLayout,
    readonly scheme: ResidencyScheme,
    occupancyCell?: number,
  ) {
    this.map = new LevelMap(layout);
    this.occupancy = new OccupancyGrid(layout, occupancyCell);
  }

  /** Level-0 voxels of a box of cells (clipped to the volume). */
  private cellsToVoxels(cells: Box): Box {
    const S = this.layout.brickSize;
    const d = this.layout.dims;
    const min = cells.min.map((c) => c * S) as Vec3i;
    const size = cells.min.map((c, a) => Math.min((c + cells.size[a]!) * S, d[a]!) - c * S) as Vec3i;
    return { min, size };
  }

  /** `data`: u8 voxels, or u16 voxels (0 … 65535 over the value range) for 16-bit textures. */
  ingest(level: number, brick: readonly number[], data: VoxelArray): UploadPlan {
    const box = brickBox(this.layout, level, brick);
    if (!box) throw new Error(`brick ${brick.join('_')} of level ${level} is outside the layout`);
    if (data.length !== box.size[0] * box.size[1] * box.size[2]) throw new Error(`brick ${level}/${brick.join('_')}: ${data.length} voxels, expected ${box.size.join('x')}`);
    const claim = this.map.claim(level, brick);
    const plan: UploadPlan = {
      level,
      brick: [brick[0]!, brick[1]!, brick[2]!],
      covered: claim.covered,
      claimed: claim.claimed,
      full: [],
      mip: null,
      residency: null,
      occupancy: null,
      fullResolutionFraction: this.map.fullResolutionFraction,
    };
    if (claim.claimed === 0) return plan;
    const regions = claim.claimed === claim.covered ? [this.cellsToVoxels(claim.cover)] : claim.runs.map((r) => this.cellsToVoxels(r));
    let occ: Box | null = null;
    for (const r of regions) {
      if (this.scheme === 'thesis') plan.full.push({ box: r, data: upsampleBrick(data, box, level, r) });
      occ = unionBox(occ, this.occupancy.update(data, box, level, r));
    }
    if (this.scheme === 'mip') {
      plan.mip = { box, data };
      plan.residency = { box: claim.cover, data: this.map.extract(claim.cover) };
    }
    if (occ) plan.occupancy = { box: occ, data: this.occupancy.texels(occ) };
    return plan;
  }
}
