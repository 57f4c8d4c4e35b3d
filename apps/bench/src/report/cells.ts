import { fmt, isFigure } from '../stats.ts';
import type { Cell, Column } from '../suite.ts';

/** A cell as text: figures as "median (min–max)" when they vary. */
export function cellText(c: Cell, col: Column): string {
  if (c === null || c === undefined) return '–';
  if (typeof c === 'string') return c;
  const d = col.digits ?? 1;
  if (typeof c === 'number') return fmt(c, d);
  if (isFigure(c)) {
    if (c.n === 0) return '–';
    if (c.n === 1 || c.min === c.max) return fmt(c.median, d);
    return `${fmt(c.median, d)} (${fmt(c.min, d)}–${fmt(c.max, d)})`;
  }
  return String(c);
}
