/**
 * `vizstream bricks <pack|info> FILE ...`:
 *
 *   bricks pack FILE --out DIR [--brick 32|64|128|256|512] [--encoding thesis|u8|u16|native] [--snappy]
 *                    [--dims XxYxZ --type uint8|int8|uint16|int16|float32 --endian little|big --spacing SX,SY,SZ] [--json]
 *   bricks info FILE [--brick 64] [--dims ... --type ... --endian ...] [--json]
 *   bricks FILE [--brick 64] [--encoding ...] [--importance entropy|variance|gradient] [--json]   (bricks-summary.ts)
 *
 * `pack` writes the variant's static layout (pack.ts of @vizstream/volume): DIR/meta.json,
 * DIR/importance.json, DIR/bricks/<level>/<x>_<y>_<z>.bin — byte for byte what the server answers
 * below /api/volumes/<id>/<variant>/. DIR must be absent, empty, or a previous pack (it is replaced).
 * `info` prints dims, levels, bricks and the read / pyramid / importance times.
 */
import { existsSync, promises as fs } from 'node:fs';
import path from 'node:path';
import { ensureSnappy } from '@vizstream/codec';
import { BRICK_ENCODINGS, BRICK_SIZES, isDType, packEntries, variantName, VolumeError, type BrickEncoding, type RawOptions, type Variant, type Vec3 } from '@vizstream/volume';
import { UsageError, exactlyOnePositional, parseArgs, type ParsedArgs } from '../cli/args.ts';
import { CliError } from '../cli/load.ts';
import { BuiltVolume } from './built-volume.ts';
import { loadVolumeFile } from './load-volume.ts';
import { VOLUME_DEFAULTS } from './volume-config.ts';

const FLAGS = { out: 'string', brick: 'string', encoding: 'string', snappy: 'boolean', dims: 'string', type: 'string', endian: 'string', spacing: 'string', json: 'boolean' } as const;

export function rawOptions(args: ParsedArgs): RawOptions | undefined {
  const o: RawOptions = {};
  const dims = args.strings.get('dims');
  if (dims !== undefined) {
    const m = /^(\d+)x(\d+)x(\d+)$/.exec(dims);
    if (m === null) throw new UsageError(`option --dims must be XxYxZ, got "${dims}"`);
    o.dims = [Number(m[1]), Number(m[2]), Number(m[3])] as Vec3;
  }
  const type = args.strings.get('type');
  if (type !== undefined) {
    if (!isDType(type)) throw new UsageError(`option --type must be uint8, int8, uint16, int16 or float32, got "${type}"`);
    o.dtype = type;
  }
  const endian = args.strings.get('endian');
  if (endian !== undefined) {
    if (endian !== 'little' && endian !== 'big') throw new UsageError(`option --endian must be little or big, got "${endian}"`);
    o.endian = endian;
  }
  const spacing = args.strings.get('spacing');
  if (spacing !== undefined) {
    const s = spacing.split(',').map(Number);
    if (s.length !== 3 || s.some((x) => !(x > 0) || !Number.isFinite(x))) throw new UsageError(`option --spacing must be SX,SY,SZ (positive numbers), got "${spacing}"`);
    o.spacing = s as Vec3;
  }
  return Object.keys(o).length > 0 ? o : undefined;
}

export function variantOf(args: ParsedArgs): Variant {
  const size = Number(args.strings.get('brick') ?? 64);
  if (!BRICK_SIZES.includes(size)) throw new UsageError(`option --brick must be one of ${BRICK_SIZES.join(', ')}, got "${args.strings.get('brick')}"`);
  const encoding = args.strings.get('encoding') ?? 'thesis';
  if (!(BRICK_ENCODINGS as readonly string[]).includes(encoding)) throw new UsageError(`option --encoding must be one of ${BRICK_ENCODINGS.join(', ')}, got "${encoding}"`);
  return { brickSize: size, encoding: encoding as BrickEncoding, snappy: args.booleans.has('snappy') };
}

export async function load(file: string, args: ParsedArgs): Promise<BuiltVolume> {
  if (!existsSync(file)) throw new CliError(`${file}: cannot read (no such file)`);
  try {
    return new BuiltVolume(await loadVolumeFile(path.resolve(file), { maxVoxels: VOLUME_DEFAULTS.maxVolumeVoxels, maxFileBytes: VOLUME_DEFAULTS.maxVolumeFileBytes, raw: rawOptions(args) }));
  } catch (err) {
    if (err instanceof VolumeError) throw new CliError(`${file}: ${err.what}`);
    throw err;
  }
}

async function prepareOut(dir: string): Promise<void> {
  if (existsSync(dir)) {
    const st = await fs.stat(dir);
    if (!st.isDirectory()) throw new CliError(`--out ${dir} is not a directory`);
    const entries = await fs.readdir(dir);
    if (entries.length > 0 && !entries.includes('meta.json')) throw new CliError(`--out ${dir} is not empty and not a previous pack (no meta.json): refusing to write into it`);
    for (const e of ['meta.json', 'importance.json', 'head.bin', 'bricks']) await fs.rm(path.join(dir, e), { recursive: true, force: true });
  }
  await fs.mkdir(dir, { recursive: true });
}

export async function bricksCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const [sub, ...rest] = argv;
  if (sub === undefined) throw new UsageError('bricks needs a subcommand: pack FILE --out DIR, or info FILE (or a FILE for the brick summary)');
  if (sub !== 'pack' && sub !== 'info') {
    if (sub.startsWith('-')) throw new UsageError(`bricks needs a FILE before its options (got "${sub}")`);
    return (await import('./bricks-summary.ts')).bricksSummaryCommand(argv, write);
  }
  const args = parseArgs(rest, FLAGS, `bricks ${sub}`);
  const file = exactlyOnePositional(args, 'a volume FILE', `bricks ${sub}`);
  const v = variantOf(args);
  if (sub === 'pack' && !args.strings.has('out')) throw new UsageError('bricks pack needs --out DIR');
  const b = await load(file, args);
  const layout = b.layout(v.brickSize);
  try {
    b.check(v);
  } catch (err) {
    if (err instanceof VolumeError) throw new CliError(err.message);
    throw err;
  }
  const t0 = performance.now();
  const measures = b.measures(v.brickSize);
  const importanceMs = performance.now() - t0;
  const vol = b.pyramid.volume;
  const summary: Record<string, unknown> = {
    file,
    dims: vol.dims,
    dtype: vol.dtype,
    valueRange: vol.valueRange,
    spacing: vol.spacing,
    variant: variantName(v),
    levels: layout.levels.length,
    bricks: layout.brickCount,
    version: b.version,
    readMs: round(b.readMs),
    pyramidMs: round(b.buildMs),
    importanceMs: round(importanceMs),
  };
  if (sub === 'pack') {
    const out = path.resolve(args.strings.get('out')!);
    await prepareOut(out);
    if (v.snappy) await ensureSnappy();
    const t1 = performance.now();
    let bytes = 0;
    let files = 0;
    const dirs = new Set<string>();
    for (const e of packEntries(b.pyramid, v, b.version, measures, layout)) {
      const target = path.join(out, e.path);
      const dir = path.dirname(target);
      if (!dirs.has(dir)) {
        await fs.mkdir(dir, { recursive: true });
        dirs.add(dir);
      }
      const body = typeof e.body === 'string' ? Buffer.from(e.body, 'utf8') : e.body;
      await fs.writeFile(target, body);
      bytes += body.byteLength;
      files++;
    }
    Object.assign(summary, { out, files, bytes, packMs: round(performance.now() - t1) });
  }
  if (args.booleans.has('json')) {
    write(JSON.stringify(summary) + '\n');
    return;
  }
  const lines = [
    `${file}: ${vol.dims.join('x')} ${vol.dtype}, values [${vol.valueRange.join(', ')}], spacing ${vol.spacing.join(' x ')}`,
    `  variant ${summary.variant}: ${summary.levels} levels, ${summary.bricks} bricks (version ${b.version})`,
    `  read ${summary.readMs} ms, pyramid ${summary.pyramidMs} ms, importance ${summary.importanceMs} ms`,
  ];
  if (sub === 'pack') lines.push(`  wrote ${summary.files} files, ${summary.bytes} bytes to ${summary.out} in ${summary.packMs} ms`);
  write(lines.join('\n') + '\n');
}

function round(ms: number): number {
  return Math.round(ms * 10) / 10;
}
