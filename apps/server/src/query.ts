/**
 * Query parameters of `GET /api/structures/:id`, validated (400 on anything unexpected) and
 * normalized into a cache key.
 *
 *   assembly  0 | asym  -> asymmetric unit (default); any other value names an assembly id ("1")
 *   grid      0 | 1 | false | true (default 0)
 *   density   ρ = cells/atoms, number in (0, 1000] (grid only; default the grid package's, 5)
 *   assign    bbox | sphere (grid only; default bbox)
 */
import { HttpError } from './http-error.ts';

export type GridAssign = 'bbox' | 'sphere';

export interface PayloadQuery {
  /** '0' for the asymmetric unit, otherwise an assembly id. */
  assembly: string;
  grid: boolean;
  density?: number;
  assign?: GridAssign;
}

export const MAX_DENSITY = 1000;

function single(query: Record<string, unknown>, name: string): string | undefined {
  const v = query[name];
  if (v === undefined) return undefined;
  if (typeof v !== 'string') throw new HttpError(400, `parameter "${name}" given more than once`);
  return v;
}

export function parsePayloadQuery(query: Record<string, unknown>): PayloadQuery {
  const assemblyRaw = single(query, 'assembly') ?? '0';
  let assembly: string;
  if (assemblyRaw === '0' || assemblyRaw === 'asym' || assemblyRaw === '') assembly = '0';
  else if (/^[A-Za-z0-9_.-]{1,32}$/.test(assemblyRaw)) assembly = assemblyRaw;
  else throw new HttpError(400, `bad assembly "${assemblyRaw}": expected 0 (asymmetric unit) or an assembly id such as 1`);

  const gridRaw = single(query, 'grid') ?? '0';
  let grid: boolean;
  if (gridRaw === '1' || gridRaw === 'true') grid = true;
  else if (gridRaw === '0' || gridRaw === 'false' || gridRaw === '') grid = false;
  else throw new HttpError(400, `bad grid "${gridRaw}": expected 0 or 1`);

  const densityRaw = single(query, 'density');
  let density: number | undefined;
  if (densityRaw !== undefined && densityRaw !== '') {
    density = Number(densityRaw);
    if (!/^[0-9]*\.?[0-9]+(e[+-]?[0-9]+)?$/i.test(densityRaw) || !(density > 0) || density > MAX_DENSITY) {
      throw new HttpError(400, `bad density "${densityRaw}": expected a number in (0, ${MAX_DENSITY}]`);
    }
  }

  const assignRaw = single(query, 'assign');
  let assign: GridAssign | undefined;
  if (assignRaw !== undefined && assignRaw !== '') {
    if (assignRaw !== 'bbox' && assignRaw !== 'sphere') throw new HttpError(400, `bad assign "${assignRaw}": expected bbox or sphere`);
    assign = assignRaw;
  }
  return { assembly, grid, density, assign };
}

/** Cache key part of a query: density and assign only matter with a grid. */
export function queryKey(q: PayloadQuery): string {
  return q.grid ? `a=${q.assembly}&g=1&d=${q.density ?? 'default'}&s=${q.assign ?? 'default'}` : `a=${q.assembly}&g=0`;
}
