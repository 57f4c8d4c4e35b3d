/**
 * `vizstream inspect FILE [--json]`: the structure summary; `inspect TRAJ --top TOPOLOGY [--json]`:
 * the trajectory summary ({format, atoms, frames, timeStep, box}, see ./trajectory.ts).
 */
import { summarize } from '@vizstream/structure';
import { exactlyOnePositional, parseArgs } from './args.ts';
import { loadStructureFile } from './load.ts';

/** The keys of `inspect --json`, in this order and no others. */
export const INSPECT_KEYS = ['format', 'models', 'atoms', 'chains', 'residues', 'bbox', 'assemblies'] as const;

export async function inspectCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, { json: 'boolean', top: 'string' }, 'inspect');
  const file = exactlyOnePositional(args, 'a structure FILE', 'inspect');
  const top = args.strings.get('top');
  if (top !== undefined) {
    const { inspectTrajectory } = await import('./trajectory.ts');
    await inspectTrajectory(file, top, args.booleans.has('json'), write);
    return;
  }
  const s = await loadStructureFile(file);
  const summary = summarize(s) as unknown as Record<string, unknown>;
  const out: Record<string, unknown> = {};
  for (const k of INSPECT_KEYS) out[k] = summary[k];
  out.assemblies = (summary.assemblies as { id: string; operators: number; atoms: number }[]).map((a) => ({
    id: a.id,
    operators: a.operators,
    atoms: a.atoms,
  }));
  if (args.booleans.has('json')) {
    write(JSON.stringify(out) + '\n');
    return;
  }
  const bbox = out.bbox as { min: number[]; max: number[] };
  const f = (v: number[]) => v.map((x) => x.toFixed(3)).join(' ');
  const lines = [
    `${file}`,
    `  format     ${String(out.format)}`,
    `  models     ${String(out.models)}`,
    `  atoms      ${String(out.atoms)}`,
    `  chains     ${String(out.chains)}`,
    `  residues   ${String(out.residues)}`,
    `  bbox       min ${f(bbox.min)}  max ${f(bbox.max)}`,
  ];
  const assemblies = out.assemblies as { id: string; operators: number; atoms: number }[];
  if (assemblies.length === 0) lines.push('  assemblies none');
  for (const a of assemblies) lines.push(`  assembly ${a.id}: ${a.operators} operators, ${a.atoms} atoms`);
  write(lines.join('\n') + '\n');
}
