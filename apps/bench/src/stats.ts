import type { Figure } from './suite.ts';

export function figure(values: number[], unit: string): Figure {
  const v = values.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (v.length === 0) return { median: NaN, min: NaN, max: NaN, n: 0, values: [], unit };
  const mid = v.length >> 1;
  const median = v.length % 2 ? v[mid]! : (v[mid - 1]! + v[mid]!) / 2;
  return { median, min: v[0]!, max: v[v.length - 1]!, n: v.length, values, unit };
}

/**
 * The run whose `key` is the median of the runs' (the lower middle one for an even count): a
 * whole measured run stands for the repetitions, so its other fields stay consistent with it.
 */
export function medianBy<T>(runs: T[], key: (r: T) => number): T {
  if (runs.length === 0) throw new Error('medianBy: no runs');
  const sorted = [...runs].sort((a, b) => key(a) - key(b));
  return sorted[(sorted.length - 1) >> 1]!;
}

export function isFigure(c: unknown): c is Figure {
  return typeof c === 'object' && c !== null && 'median' in c && 'values' in c;
}

export function fmt(x: number | null | undefined, digits = 1): string {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const a = Math.abs(x);
  if (a >= 100000) return Math.round(x).toLocaleString('en-US');
  return x.toFixed(digits);
}

export function bytesText(n: number | null | undefined): string {
  if (n === null || n === undefined || !Number.isFinite(n)) return '–';
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} kB`;
  return `${(n / 1024 / 1024).toFixed(n < 100 * 1024 * 1024 ? 2 : 1)} MB`;
}
