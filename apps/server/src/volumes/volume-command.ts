/**
 * `vizstream volume FILE [--dims XxYxZ --type T --endian E --spacing SX,SY,SZ] [--json]`: what a
 * volume file holds after reading —
 *
 *   { format, dims: [x,y,z], dtype, spacing: [x,y,z], origin: [x,y,z], min, max, mean[, voxelToWorld] }
 *
 * voxelToWorld (only for a non-orthogonal crystallographic cell, e.g. 3pqr's γ = 120°): row-major
 * 3 × 4, world = R · (i, j, k) + t for voxel index (i, j, k), the map's sheared placement;
 * spacing / origin then give the axis-aligned approximation.
 * dims are x fastest as stored after reading (MRC: columns, rows, sections mapped to x, y, z by
 * MAPC/MAPR/MAPS); min/max/mean over the finite samples.
 */
import { existsSync } from 'node:fs';
import path from 'node:path';
import { VolumeError, volumeAffine, type Volume } from '@vizstream/volume';
import { exactlyOnePositional, parseArgs, type ParsedArgs } from '../cli/args.ts';
import { CliError } from '../cli/load.ts';
import { rawOptions } from './bricks-command.ts';
import { loadVolumeFile } from './load-volume.ts';
import { VOLUME_DEFAULTS } from './volume-config.ts';

const FLAGS = { dims: 'string', type: 'string', endian: 'string', spacing: 'string', json: 'boolean' } as const;

export function sampleStats(data: ArrayLike<number>): { min: number; max: number; mean: number } {
  let min = Infinity;
  let max = -Infinity;
  let sum = 0;
  let n = 0;
  for (let i = 0; i < data.length; i++) {
    const v = data[i]!;
    if (!Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
    sum += v;
    n++;
  }
  return n === 0 ? { min: 0, max: 0, mean: 0 } : { min, max, mean: sum / n };
}

async function read(file: string, args: ParsedArgs): Promise<Volume> {
  if (!existsSync(file)) throw new CliError(`${file}: cannot read (no such file)`);
  try {
    return (await loadVolumeFile(path.resolve(file), { maxVoxels: VOLUME_DEFAULTS.maxVolumeVoxels, maxFileBytes: VOLUME_DEFAULTS.maxVolumeFileBytes, raw: rawOptions(args) })).volume;
  } catch (err) {
    if (err instanceof VolumeError) throw new CliError(`${file}: ${err.what}`);
    throw err;
  }
}

const sig = (v: number) => Number(v.toPrecision(7));

export async function volumeCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, FLAGS, 'volume');
  const file = exactlyOnePositional(args, 'a volume FILE', 'volume');
  const vol = await read(file, args);
  const st = sampleStats(vol.data);
  const out = { format: vol.format, dims: vol.dims, dtype: vol.dtype, spacing: vol.spacing.map(sig), origin: vol.origin.map(sig), min: sig(st.min), max: sig(st.max), mean: sig(st.mean), ...(vol.voxelToWorld ? { voxelToWorld: volumeAffine(vol).map(sig) } : {}) };
  if (args.booleans.has('json')) {
    write(JSON.stringify(out) + '\n');
    return;
  }
  write(`${file}: ${out.format}, ${out.dims.join('x')} ${out.dtype}, spacing ${out.spacing.join(' x ')}, origin (${out.origin.join(', ')})${out.voxelToWorld ? `\n  non-orthogonal cell: voxelToWorld [${out.voxelToWorld.join(', ')}]` : ''}\n  values min ${out.min}, max ${out.max}, mean ${out.mean}\n`);
}
