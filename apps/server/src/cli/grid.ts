/** `vizstream grid FILE [--density 5] [--assembly 1] [--assign bbox|sphere] [--max-atoms N] [--json]`. */
import { buildGrid } from '@vizstream/grid';
import { radiusTable } from '../atom-attributes.ts';
import { oneLine } from '../http-error.ts';
import { materialize, resolveAssembly } from '../materialize.ts';
import { MAX_DENSITY } from '../query.ts';
import { UsageError, exactlyOnePositional, numberFlag, parseArgs } from './args.ts';
import { CliError, loadStructureFile } from './load.ts';

export async function gridCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(
    argv,
    { json: 'boolean', density: 'string', assembly: 'string', assign: 'string', 'max-atoms': 'string' },
    'grid',
  );
  const file = exactlyOnePositional(args, 'a structure FILE', 'grid');
  const density = numberFlag(args, 'density', 5, { min: Number.MIN_VALUE, max: MAX_DENSITY });
  const maxAtoms = numberFlag(args, 'max-atoms', 20_000_000, { min: 1, max: 500_000_000, integer: true });
  const assign = args.strings.get('assign') ?? 'bbox';
  if (assign !== 'bbox' && assign !== 'sphere') throw new UsageError(`option --assign must be bbox or sphere, got "${assign}"`);
  const assemblyRaw = args.strings.get('assembly') ?? '0';
  if (!/^[A-Za-z0-9_.-]{1,32}$/.test(assemblyRaw)) throw new UsageError(`option --assembly: bad assembly id "${assemblyRaw}"`);

  const s = await loadStructureFile(file);
  let stats;
  try {
    const assembly = resolveAssembly(s, assemblyRaw);
    const m = materialize(s, assembly, maxAtoms, '(raise it with --max-atoms N)');
    const table = radiusTable();
    const radii = new Float32Array(m.x.length);
    for (let k = 0; k < radii.length; k++) radii[k] = table[s.element[m.source === undefined ? k : m.source[k]!]!]!;
    stats = buildGrid(m.x, m.y, m.z, radii, { density, assign }).stats;
  } catch (err) {
    const message = oneLine((err as Error).message);
    throw new CliError(message.includes(file) ? message : `${file}: ${message}`);
  }
  const out = {
    cells: stats.cells,
    nonEmpty: stats.nonEmpty,
    maxPerCell: stats.maxPerCell,
    references: stats.references,
    buildMs: stats.buildMs,
  };
  if (args.booleans.has('json')) {
    write(JSON.stringify(out) + '\n');
    return;
  }
  write(
    [
      `${file}: grid ${out.cells.join(' x ')} (density ${density}, ${assign})`,
      `  non-empty cells  ${out.nonEmpty}`,
      `  max per cell     ${out.maxPerCell}`,
      `  references       ${out.references}`,
      `  build            ${out.buildMs.toFixed(1)} ms`,
    ].join('\n') + '\n',
  );
}
