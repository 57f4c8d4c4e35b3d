/**
 * A small argument parser: `--flag value`, `--flag=value`, boolean `--flag`, repeatable flags,
 * positionals. Unknown flags and missing values are UsageErrors (one line, exit code 2).
 */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

export type FlagKind = 'string' | 'boolean' | 'list';

export interface ParsedArgs {
  positionals: string[];
  strings: Map<string, string>;
  booleans: Set<string>;
  lists: Map<string, string[]>;
}

export function parseArgs(argv: readonly string[], flags: Record<string, FlagKind>, command: string): ParsedArgs {
  const out: ParsedArgs = { positionals: [], strings: new Map(), booleans: new Set(), lists: new Map() };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (arg === '--') {
      out.positionals.push(...argv.slice(i + 1));
      break;
    }
    if (!arg.startsWith('--') || arg === '--') {
      if (arg.startsWith('-') && arg.length > 1) throw new UsageError(`unknown option ${arg} for ${command}`);
      out.positionals.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = eq >= 0 ? arg.slice(2, eq) : arg.slice(2);
    const kind = flags[name];
    if (kind === undefined) throw new UsageError(`unknown option --${name} for ${command}`);
    if (kind === 'boolean') {
      if (eq >= 0) throw new UsageError(`option --${name} takes no value`);
      out.booleans.add(name);
      continue;
    }
    let value: string;
    if (eq >= 0) value = arg.slice(eq + 1);
    else {
      const next = argv[i + 1];
      if (next === undefined || next.startsWith('--')) throw new UsageError(`option --${name} needs a value`);
      value = next;
      i++;
    }
    if (kind === 'list') out.lists.set(name, [...(out.lists.get(name) ?? []), value]);
    else {
      if (out.strings.has(name)) throw new UsageError(`option --${name} given twice`);
      out.strings.set(name, value);
    }
  }
  return out;
}

/** A numeric flag value within [min, max]; integer when asked. */
export function numberFlag(args: ParsedArgs, name: string, fallback: number, opts: { min: number; max: number; integer?: boolean }): number {
  const raw = args.strings.get(name);
  if (raw === undefined) return fallback;
  const v = Number(raw);
  if (raw.trim() === '' || !Number.isFinite(v) || v < opts.min || v > opts.max || (opts.integer && !Number.isInteger(v))) {
    throw new UsageError(`option --${name} must be ${opts.integer ? 'an integer' : 'a number'} in [${opts.min}, ${opts.max}], got "${raw}"`);
  }
  return v;
}

export function exactlyOnePositional(args: ParsedArgs, what: string, command: string): string {
  if (args.positionals.length === 0) throw new UsageError(`${command} needs ${what}`);
  if (args.positionals.length > 1) throw new UsageError(`${command} takes one ${what}, got ${args.positionals.length} arguments`);
  return args.positionals[0]!;
}
