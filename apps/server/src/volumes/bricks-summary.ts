/**
 * `vizstream bricks FILE [--brick 32|64|128|256|512] [--encoding thesis|u8|u16|native]
 *  [--importance entropy|variance|gradient] [--dims ... --type ... --endian ... --spacing ...] [--json]`:
 * the bricked pyramid of a volume as the server would serve it —
 *
 *   { levels, dims: [[x,y,z] per level, finest first], bricks: [count per level, finest first],
 *     totalBricks, bytesRaw, bytesCompressed, buildMs, order: [{ level, x, y, z, importance }, first 10] }
 *
 * bytesRaw: all brick messages of the variant without Snappy; bytesCompressed: the same with
 * Snappy (the `-snappy` variant). buildMs: pyramid + layout + importance measures (what the server
 * does on the first request); encodeMs: encoding every brick both ways. Level 0 = full resolution.
 */
import { ensureSnappy } from '@vizstream/codec';
import { allBricks, encodeBrickRegion, encodingInfo, IMPORTANCE_MEASURES, sortByImportance, VolumeError, type ImportanceMeasure } from '@vizstream/volume';
import { UsageError, exactlyOnePositional, parseArgs } from '../cli/args.ts';
import { CliError } from '../cli/load.ts';
import { load, variantOf } from './bricks-command.ts';

const FLAGS = { brick: 'string', encoding: 'string', importance: 'string', dims: 'string', type: 'string', endian: 'string', spacing: 'string', json: 'boolean' } as const;

export async function bricksSummaryCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, FLAGS, 'bricks');
  const file = exactlyOnePositional(args, 'a volume FILE', 'bricks');
  const v = variantOf(args);
  const measure = args.strings.get('importance') ?? 'entropy';
  if (!(IMPORTANCE_MEASURES as readonly string[]).includes(measure)) throw new UsageError(`option --importance must be one of ${IMPORTANCE_MEASURES.join(', ')}, got "${measure}"`);
  const b = await load(file, args);
  const t0 = performance.now();
  const layout = b.layout(v.brickSize);
  try {
    b.check(v);
  } catch (err) {
    if (err instanceof VolumeError) throw new CliError(err.message);
    throw err;
  }
  const measures = b.measures(v.brickSize);
  const buildMs = b.buildMs + (performance.now() - t0);
  await ensureSnappy();
  const t1 = performance.now();
  const plain = encodingInfo(b.pyramid, { ...v, snappy: false });
  const snappy = encodingInfo(b.pyramid, { ...v, snappy: true });
  let bytesRaw = 0;
  let bytesCompressed = 0;
  for (const r of allBricks(layout)) {
    bytesRaw += encodeBrickRegion(b.pyramid, r, { ...v, snappy: false }, plain).byteLength;
    bytesCompressed += encodeBrickRegion(b.pyramid, r, { ...v, snappy: true }, snappy).byteLength;
  }
  const encodeMs = performance.now() - t1;
  const order = sortByImportance(layout, measures, measure as ImportanceMeasure)
    .slice(0, 10)
    .map((m) => ({ level: m.level, x: m.brick[0], y: m.brick[1], z: m.brick[2], importance: Number(m[measure as ImportanceMeasure].toPrecision(6)) }));
  const summary = {
    file,
    variant: `${v.brickSize}-${v.encoding}`,
    measure,
    levels: layout.levels.length,
    dims: layout.levels.map((l) => l.dims),
    bricks: layout.levels.map((l) => l.bricks[0] * l.bricks[1] * l.bricks[2]),
    totalBricks: layout.brickCount,
    bytesRaw,
    bytesCompressed,
    buildMs: Math.round(buildMs * 10) / 10,
    encodeMs: Math.round(encodeMs * 10) / 10,
    order,
  };
  if (args.booleans.has('json')) {
    write(JSON.stringify(summary) + '\n');
    return;
  }
  const lines = [
    `${file}: ${summary.levels} levels of ${v.brickSize}³ bricks (${summary.variant}), ${summary.totalBricks} bricks`,
    ...layout.levels.map((l, i) => `  level ${i}: ${l.dims.join('x')} voxels, ${l.bricks.join('x')} = ${summary.bricks[i]} bricks`),
    `  ${bytesRaw} bytes raw, ${bytesCompressed} with Snappy (${((100 * bytesCompressed) / Math.max(1, bytesRaw)).toFixed(1)} %); built in ${summary.buildMs} ms`,
    `  first by ${measure}: ${order.map((o) => `${o.level}/${o.x}_${o.y}_${o.z}`).join(' ')}`,
  ];
  write(lines.join('\n') + '\n');
}
