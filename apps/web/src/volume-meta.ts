/**
 * The documents of a bricked volume variant as the client reads them (docs/wire-format.md
 * "Volumes": meta.json, importance.json), validated before anything is allocated, and the
 * client-side brick order for an importance measure (the server's list is sorted by entropy; it
 * carries every measure, so another order is a re-sort: the coarsest brick first, then the
 * measure descending, ties coarser level first, then level-by-level brick order).
 */
import { makeLayout, type VolumeLayout } from '@vizstream/render/volume-core';

export type ImportanceMeasure = 'entropy' | 'variance' | 'gradient';
export const IMPORTANCE_MEASURES: readonly ImportanceMeasure[] = ['entropy', 'variance', 'gradient'];

export function isImportanceMeasure(s: unknown): s is ImportanceMeasure {
  return typeof s === 'string' && (IMPORTANCE_MEASURES as readonly string[]).includes(s);
}

export interface VolumeMetaDoc {
  name: string;
  version: string;
  variant: string;
  dims: [number, number, number];
  dtype: string;
  valueRange: [number, number];
  spacing: [number, number, number];
  origin: [number, number, number];
  /** Row-major 3 × 4 voxel index → world (non-orthogonal cells); absent in older packs: origin + index · spacing. */
  voxelToWorld: number[] | null;
  brickSize: number;
  levelCount: number;
  brickCount: number;
  levels: { level: number; dims: [number, number, number]; bricks: [number, number, number] }[];
  encoding: { format: 1 | 2; dataType: string; snappy: boolean; normalization?: { bits: number; range: [number, number] } };
  brickUrl: string;
}

export interface BrickRef {
  level: number;
  brick: [number, number, number];
  importance: number;
}

function vec3(v: unknown, what: string, positive: boolean): [number, number, number] {
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x) && (!positive || x > 0))) throw new Error(`meta.json: ${what} must be 3 ${positive ? 'positive ' : ''}numbers`);
  return [v[0], v[1], v[2]];
}

function affine(v: unknown): number[] | null {
  if (v === undefined) return null;
  if (!Array.isArray(v) || v.length !== 12 || !v.every((x) => typeof x === 'number' && Number.isFinite(x))) throw new Error('meta.json: voxelToWorld must be 12 numbers (row-major 3 × 4)');
  const det = v[0] * (v[5] * v[10] - v[6] * v[9]) - v[1] * (v[4] * v[10] - v[6] * v[8]) + v[2] * (v[4] * v[9] - v[5] * v[8]);
  if (!(Math.abs(det) > 1e-12)) throw new Error('meta.json: voxelToWorld is singular');
  return v as number[];
}

/** Checks a parsed meta.json and returns it with its layout (which must match the levels it lists). */
export function parseMeta(j: unknown): { meta: VolumeMetaDoc; layout: VolumeLayout } {
  if (!j || typeof j !== 'object') throw new Error('meta.json is not an object');
  const m = j as Record<string, unknown>;
  if (m.format !== 'vizstream-volume') throw new Error(`meta.json: format "${String(m.format)}" is not vizstream-volume`);
  const dims = vec3(m.dims, 'dims', true);
  if (!dims.every((d) => Number.isInteger(d) && d <= 16384)) throw new Error(`meta.json: dims ${dims.join('x')} are not integers ≤ 16384`);
  const brickSize = Number(m.brickSize);
  const enc = m.encoding as VolumeMetaDoc['encoding'] | undefined;
  if (!enc || (enc.format !== 1 && enc.format !== 2)) throw new Error('meta.json: encoding.format must be 1 or 2');
  if (typeof m.brickUrl !== 'string' || !m.brickUrl.includes('{level}')) throw new Error('meta.json: brickUrl template missing');
  const layout = makeLayout(dims, brickSize);
  const levels = m.levels as VolumeMetaDoc['levels'];
  if (!Array.isArray(levels) || levels.length !== layout.levels.length) throw new Error(`meta.json: ${Array.isArray(levels) ? levels.length : 'no'} levels, the layout has ${layout.levels.length}`);
  levels.forEach((l, i) => {
    const want = layout.levels[i]!;
    if (String(l.dims) !== String(want.dims) || String(l.bricks) !== String(want.bricks)) throw new Error(`meta.json: level ${i} is ${String(l.dims)} in ${String(l.bricks)} bricks, expected ${want.dims.join(',')} in ${want.bricks.join(',')}`);
  });
  const range = m.valueRange as [number, number];
  const meta: VolumeMetaDoc = {
    name: String(m.name ?? ''),
    version: String(m.version ?? ''),
    variant: String(m.variant ?? ''),
    dims,
    dtype: String(m.dtype),
    valueRange: Array.isArray(range) && range.length === 2 ? [Number(range[0]), Number(range[1])] : [0, 255],
    spacing: vec3(m.spacing, 'spacing', true),
    origin: vec3(m.origin, 'origin', false),
    voxelToWorld: affine(m.voxelToWorld),
    brickSize,
    levelCount: layout.levels.length,
    brickCount: Number(m.brickCount),
    levels,
    encoding: enc,
    brickUrl: m.brickUrl,
  };
  return { meta, layout };
}

/** importance.json → every brick of the layout once, in the order for `measure`. */
export function brickOrder(j: unknown, layout: VolumeLayout, measure: ImportanceMeasure): BrickRef[] {
  if (!j || typeof j !== 'object') throw new Error('importance.json is not an object');
  const doc = j as { columns?: unknown; bricks?: unknown };
  if (!Array.isArray(doc.columns) || !Array.isArray(doc.bricks)) throw new Error('importance.json: columns and bricks must be lists');
  const col = doc.columns.indexOf(measure);
  if (col < 4) throw new Error(`importance.json has no "${measure}" column`);
  const top = layout.levels.length - 1;
  const seen = new Set<string>();
  const ordinal = (r: BrickRef) => {
    let o = 0;
    for (let l = 0; l < r.level; l++) o += layout.levels[l]!.bricks.reduce((a, b) => a * b, 1);
    const b = layout.levels[r.level]!.bricks;
    return o + r.brick[0] + b[0] * (r.brick[1] + b[1] * r.brick[2]);
  };
  const out: BrickRef[] = [];
  for (const row of doc.bricks as unknown[]) {
    if (!Array.isArray(row) || row.length < doc.columns.length) throw new Error('importance.json: short row');
    const [level, x, y, z] = row as number[];
    const l = layout.levels[level!];
    if (!l || !(x! >= 0 && x! < l.bricks[0] && y! >= 0 && y! < l.bricks[1] && z! >= 0 && z! < l.bricks[2])) throw new Error(`importance.json: brick ${row.slice(0, 4).join(',')} is outside the layout`);
    const key = `${level}/${x}_${y}_${z}`;
    if (seen.has(key)) throw new Error(`importance.json lists brick ${key} twice`);
    seen.add(key);
    out.push({ level: level!, brick: [x!, y!, z!], importance: Number(row[col]) });
  }
  let total = 0;
  for (const l of layout.levels) total += l.bricks[0] * l.bricks[1] * l.bricks[2];
  if (out.length !== total) throw new Error(`importance.json lists ${out.length} bricks, the layout has ${total}`);
  return out.sort((a, b) => {
    if ((a.level === top) !== (b.level === top)) return a.level === top ? -1 : 1;
    const d = b.importance - a.importance;
    if (d !== 0 && !Number.isNaN(d)) return d;
    if (a.level !== b.level) return b.level - a.level;
    return ordinal(a) - ordinal(b);
  });
}

export function brickUrl(meta: VolumeMetaDoc, base: string, level: number, brick: readonly number[]): string {
  const rel = meta.brickUrl.replace('{level}', String(level)).replace('{x}', String(brick[0])).replace('{y}', String(brick[1])).replace('{z}', String(brick[2]));
  return new URL(rel, base).href;
}
