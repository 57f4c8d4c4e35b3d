/**
 * The published layout of a bricked volume variant — the same relative paths under an HTTP base
 * (`/api/volumes/<id>/<variant>/`) and in a static pack directory, so a client works against
 * either by resolving these paths against its base URL:
 *
 *   meta.json                               volumeMeta() as JSON (2-space indent, trailing \n)
 *   importance.json                         importanceDoc() as JSON (compact, trailing \n)
 *   head.bin                                meta.json + the coarsest brick in one volume head message
 *   bricks/<level>/<bx>_<by>_<bz>.bin       one brick message (encode.ts); level 0 = full resolution
 *
 * meta.json's `brickUrl` is the template `bricks/{level}/{x}_{y}_{z}.bin?v=<version>`: static servers
 * ignore the query, the vizstream server checks it and then answers `immutable`. `version` is the
 * caller's content hash of the source file, so the documents depend only on the file's bytes and
 * the variant — never on paths, times or the machine.
 */
import { encodeVolumeHead } from '@vizstream/codec';
import { allBricks, brickLayout, type BrickLayout } from './bricking.ts';
import { checkEncodable, encodeBrickRegion, encodingInfo, type EncodingInfo } from './encode.ts';
import { IMPORTANCE_MEASURES, sortByImportance, type BrickImportance, type ImportanceMeasure } from './importance.ts';
import { volumeAffine } from './cell.ts';
import type { Affine3x4, Vec3, VolumeDType } from './model.ts';
import type { Pyramid } from './pyramid.ts';
import { variantName, type Variant } from './variant.ts';

export const PACK_FORMAT = 'vizstream-volume';
export const PACK_VERSION = 1;

export function brickPath(level: number, brick: readonly number[]): string {
  return `bricks/${level}/${brick[0]}_${brick[1]}_${brick[2]}.bin`;
}

export interface VolumeMeta {
  format: typeof PACK_FORMAT;
  formatVersion: number;
  name: string;
  /** Content hash of the source file (hex), also in brickUrl. */
  version: string;
  variant: string;
  dims: Vec3;
  dtype: VolumeDType;
  valueRange: [number, number];
  spacing: Vec3;
  origin: Vec3;
  /**
   * Level-0 voxel index → world (row-major 3 × 4, world = R · (i, j, k) + t, the voxel's centre):
   * the sheared cell of a non-orthogonal crystallographic map, otherwise origin + index · spacing.
   */
  voxelToWorld: Affine3x4;
  brickSize: number;
  edge: 'clipped';
  levelCount: number;
  brickCount: number;
  /** Level 0 = full resolution; the last level is one brick. voxelSize = spacing · 2^level. */
  levels: { level: number; dims: Vec3; bricks: Vec3; voxelSize: Vec3 }[];
  encoding: EncodingInfo;
  /** Voxels in all levels / voxels in level 0. */
  overhead: number;
  brickUrl: string;
  importanceUrl: string;
}

export function volumeMeta(pyramid: Pyramid, layout: BrickLayout, variant: Variant, version: string): VolumeMeta {
  const vol = pyramid.volume;
  let voxels = 0;
  for (const l of layout.levels) voxels += l.dims[0] * l.dims[1] * l.dims[2];
  return {
    format: PACK_FORMAT,
    formatVersion: PACK_VERSION,
    name: vol.name,
    version,
    variant: variantName(variant),
    dims: vol.dims,
    dtype: vol.dtype,
    valueRange: vol.valueRange,
    spacing: vol.spacing,
    origin: vol.origin,
    voxelToWorld: volumeAffine(vol),
    brickSize: layout.brickSize,
    edge: 'clipped',
    levelCount: layout.levels.length,
    brickCount: layout.brickCount,
    levels: layout.levels.map((l) => ({
      level: l.level,
      dims: l.dims,
      bricks: l.bricks,
      voxelSize: vol.spacing.map((s) => s * 2 ** l.level) as Vec3,
    })),
    encoding: encodingInfo(pyramid, variant),
    overhead: voxels / vol.data.length,
    brickUrl: `bricks/{level}/{x}_{y}_{z}.bin?v=${version}`,
    importanceUrl: 'importance.json',
  };
}

export function metaJson(meta: VolumeMeta): string {
  return JSON.stringify(meta, null, 2) + '\n';
}

export interface ImportanceDoc {
  version: string;
  brickSize: number;
  /** The measure the list is sorted by (most important first, coarsest brick always first). */
  measure: ImportanceMeasure;
  columns: ['level', 'x', 'y', 'z', ...ImportanceMeasure[]];
  bricks: number[][];
}

const sig = (v: number) => (Number.isFinite(v) ? Number(v.toPrecision(6)) : 0);

export function importanceDoc(layout: BrickLayout, measures: readonly BrickImportance[], version: string, measure: ImportanceMeasure = 'entropy'): ImportanceDoc {
  const sorted = sortByImportance(layout, measures, measure);
  return {
    version,
    brickSize: layout.brickSize,
    measure,
    columns: ['level', 'x', 'y', 'z', ...IMPORTANCE_MEASURES],
    bricks: sorted.map((b) => [b.level, b.brick[0], b.brick[1], b.brick[2], ...IMPORTANCE_MEASURES.map((m) => sig(b[m]))]),
  };
}

export function importanceJson(doc: ImportanceDoc): string {
  return JSON.stringify(doc) + '\n';
}

export interface PackEntry {
  path: string;
  /** JSON documents are strings (write them as UTF-8), bricks bytes. */
  body: string | Uint8Array;
}

/** Every file of a pack: meta.json, importance.json, head.bin, then the bricks level by level. */
export function* packEntries(pyramid: Pyramid, variant: Variant, version: string, measures: readonly BrickImportance[], layout: BrickLayout = brickLayout(pyramid, variant.brickSize)): Generator<PackEntry> {
  checkEncodable(pyramid, layout, variant);
  const meta = metaJson(volumeMeta(pyramid, layout, variant, version));
  yield { path: 'meta.json', body: meta };
  yield { path: 'importance.json', body: importanceJson(importanceDoc(layout, measures, version)) };
  const info = encodingInfo(pyramid, variant);
  const regions = [...allBricks(layout)];
  const coarsest = regions[regions.length - 1]!;
  yield { path: 'head.bin', body: encodeVolumeHead(meta, encodeBrickRegion(pyramid, coarsest, variant, info)) };
  for (const r of regions) yield { path: brickPath(r.level, r.brick), body: encodeBrickRegion(pyramid, r, variant, info) };
}
