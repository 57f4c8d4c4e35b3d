/**
 * Query parameters of `GET /api/structures/:id/surface`, validated (400 on anything unexpected):
 *
 *   select   selection (packages/structure README, "Selections"); default "all"
 *   spacing  grid spacing in Å, [0.1, 5] (default 0.5)
 *   iso      iso level, (0, 10] (default: a lone atom's surface at its radius)
 *   sigma    Gaussian width as a fraction of the radius, [0.1, 2] (default 0.5)
 *   color    element | chain | residue | bfactor (default element)
 *   index    auto | u16 | u32 | none (none = drawArrays; default auto: u16 when it fits)
 */
import { SelectionError, parseSelection, type ColorScheme, type SelectionNode } from '@vizstream/structure';
import type { MeshIndexMode } from '@vizstream/surface';
import { HttpError } from './http-error.ts';

export interface SurfaceQuery {
  select: string;
  selection: SelectionNode;
  spacing: number;
  iso?: number;
  sigma?: number;
  color: ColorScheme;
  index: MeshIndexMode;
}

export const MAX_SELECTION_LENGTH = 2000;
const NUMBER = /^[0-9]*\.?[0-9]+(e[+-]?[0-9]+)?$/i;
const COLORS: readonly ColorScheme[] = ['element', 'chain', 'residue', 'bfactor'];
const INDEX_MODES: readonly MeshIndexMode[] = ['auto', 'u16', 'u32', 'none'];

function single(query: Record<string, unknown>, name: string): string | undefined {
  const v = query[name];
  if (v === undefined) return undefined;
  if (typeof v !== 'string') throw new HttpError(400, `parameter "${name}" given more than once`);
  return v;
}

function numberParam(query: Record<string, unknown>, name: string, lo: number, hi: number, loOpen: boolean): number | undefined {
  const raw = single(query, name);
  if (raw === undefined || raw === '') return undefined;
  const v = Number(raw);
  if (!NUMBER.test(raw) || !(loOpen ? v > lo : v >= lo) || v > hi) {
    throw new HttpError(400, `bad ${name} "${raw}": expected a number in ${loOpen ? '(' : '['}${lo}, ${hi}]`);
  }
  return v;
}

/** Parses the selection too, so a bad one is a 400 before any file is read. */
export function parseSurfaceQuery(query: Record<string, unknown>): SurfaceQuery {
  for (const name of Object.keys(query)) {
    if (!['select', 'spacing', 'iso', 'sigma', 'color', 'index'].includes(name)) throw new HttpError(400, `unknown parameter "${name}" for a surface`);
  }
  const select = (single(query, 'select') ?? '').trim() || 'all';
  if (select.length > MAX_SELECTION_LENGTH) throw new HttpError(400, `selection longer than ${MAX_SELECTION_LENGTH} characters`);
  let selection: SelectionNode;
  try {
    selection = parseSelection(select);
  } catch (err) {
    if (err instanceof SelectionError) throw new HttpError(400, err.message);
    throw err;
  }
  const spacing = numberParam(query, 'spacing', 0.1, 5, false) ?? 0.5;
  const iso = numberParam(query, 'iso', 0, 10, true);
  const sigma = numberParam(query, 'sigma', 0.1, 2, false);
  const color = (single(query, 'color') || 'element') as ColorScheme;
  if (!COLORS.includes(color)) throw new HttpError(400, `bad color "${color}": expected ${COLORS.join(', ')}`);
  const index = (single(query, 'index') || 'auto') as MeshIndexMode;
  if (!INDEX_MODES.includes(index)) throw new HttpError(400, `bad index "${index}": expected ${INDEX_MODES.join(', ')}`);
  return { select, selection, spacing, iso, sigma, color, index };
}

/** Cache key of a query (the selection in its canonical parsed form). */
export function surfaceQueryKey(q: SurfaceQuery): string {
  return `s=${JSON.stringify(q.selection)}&h=${q.spacing}&i=${q.iso ?? 'default'}&g=${q.sigma ?? 'default'}&c=${q.color}&x=${q.index}`;
}
