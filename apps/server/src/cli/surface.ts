/**
 * `vizstream surface FILE [--select "ligand"] [--spacing 0.5] [--iso C] [--sigma 0.5]
 *  [--color element|chain|residue|bfactor] [--index auto|u16|u32|none] [--max-cells N] [--out FILE] [--json]`
 *
 * `--json` prints exactly `{vertices, triangles, bytes, bbox: {min, max}, ms}` (ms: selection +
 * surface + encoding, without reading and parsing the file). A bad selection is a usage error
 * (exit 2) naming the position and what was expected; an empty one exits 1.
 */
import { writeFile } from 'node:fs/promises';
import { SelectionError, maskToIndices, parseSelection, selectionMask, type ColorScheme, type SelectionNode } from '@vizstream/structure';
import { DEFAULT_MAX_CELLS, moleculeSurface, type MeshIndexMode } from '@vizstream/surface';
import { oneLine } from '../http-error.ts';
import { UsageError, exactlyOnePositional, numberFlag, parseArgs } from './args.ts';
import { CliError, loadStructureFile } from './load.ts';

const COLORS: readonly string[] = ['element', 'chain', 'residue', 'bfactor'];
const INDEX: readonly string[] = ['auto', 'u16', 'u32', 'none'];

export async function surfaceCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(
    argv,
    { json: 'boolean', select: 'string', spacing: 'string', iso: 'string', sigma: 'string', color: 'string', index: 'string', 'max-cells': 'string', out: 'string' },
    'surface',
  );
  const file = exactlyOnePositional(args, 'a structure FILE', 'surface');
  const select = (args.strings.get('select') ?? 'all').trim() || 'all';
  let selection: SelectionNode;
  try {
    selection = parseSelection(select);
  } catch (err) {
    if (err instanceof SelectionError) throw new UsageError(err.message);
    throw err;
  }
  const spacing = numberFlag(args, 'spacing', 0.5, { min: 0.1, max: 5 });
  const iso = args.strings.has('iso') ? numberFlag(args, 'iso', 0, { min: Number.MIN_VALUE, max: 10 }) : undefined;
  const sigma = args.strings.has('sigma') ? numberFlag(args, 'sigma', 0.5, { min: 0.1, max: 2 }) : undefined;
  const maxCells = numberFlag(args, 'max-cells', DEFAULT_MAX_CELLS, { min: 1000, max: 1_000_000_000, integer: true });
  const color = args.strings.get('color') ?? 'element';
  if (!COLORS.includes(color)) throw new UsageError(`option --color must be one of ${COLORS.join(', ')}, got "${color}"`);
  const index = args.strings.get('index') ?? 'auto';
  if (!INDEX.includes(index)) throw new UsageError(`option --index must be one of ${INDEX.join(', ')}, got "${index}"`);

  const s = await loadStructureFile(file);
  const t0 = performance.now();
  const indices = maskToIndices(selectionMask(s, selection));
  if (indices.length === 0) throw new CliError(`${file}: selection "${select}" matched no atoms (of ${s.atomCount})`);
  let surface;
  try {
    surface = moleculeSurface(s, indices, { spacing, iso, sigmaScale: sigma, color: color as ColorScheme, index: index as MeshIndexMode, maxCells });
  } catch (err) {
    throw new CliError(`${file}: selection "${select}": ${oneLine((err as Error).message)}`);
  }
  const ms = performance.now() - t0;
  const out = args.strings.get('out');
  if (out !== undefined) {
    try {
      await writeFile(out, surface.bytes);
    } catch (err) {
      throw new CliError(`${out}: cannot write (${(err as NodeJS.ErrnoException).code ?? (err as Error).message})`);
    }
  }
  const result = {
    vertices: surface.vertices,
    triangles: surface.triangles,
    bytes: surface.bytes.byteLength,
    bbox: { min: surface.bboxMin, max: surface.bboxMax },
    ms: Math.round(ms * 100) / 100,
  };
  if (args.booleans.has('json')) {
    write(JSON.stringify(result) + '\n');
    return;
  }
  const t = surface.timings;
  const f = (v: number) => v.toFixed(3);
  write(
    [
      `${file}: surface of "${select}" (${surface.atoms} atoms, spacing ${spacing} Å, iso ${f(surface.mesh.iso)}, colour ${color})`,
      `  grid        ${surface.mesh.grid.dims.join(' x ')}`,
      `  vertices    ${result.vertices}`,
      `  triangles   ${result.triangles}`,
      `  bytes       ${result.bytes} (${surface.indexType === 'none' ? 'drawArrays' : `${surface.indexType} indices`})`,
      `  bbox        [${result.bbox.min.map(f).join(', ')}] .. [${result.bbox.max.map(f).join(', ')}]`,
      `  time        ${result.ms.toFixed(1)} ms (density ${t.densityMs.toFixed(1)}, marching cubes ${t.marchMs.toFixed(1)}, colours ${(t.nearestMs + t.colorMs).toFixed(1)}, encode ${t.encodeMs.toFixed(1)})`,
      ...(out !== undefined ? [`  written     ${out}`] : []),
    ].join('\n') + '\n',
  );
}
