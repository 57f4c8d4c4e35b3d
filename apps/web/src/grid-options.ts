/**
 * How the page asks for uniform grids (server-side and worker builds alike, so Table 4.1's two
 * columns compare the same grid): density ρ (cells per atom) and atom-to-cell assignment, from the
 * page's `density` and `assign` URL parameters, fixed for the page's lifetime.
 *
 * The default assignment is the exact sphere–box test ('sphere'): it lists each atom only in the
 * cells its sphere reaches, not every cell of its bounding box, so the ray caster tests fewer
 * spheres per cell (about a fifth fewer on 50 k and 1 M-atom systems at ρ = 5) for the same image.
 * `assign=bbox` gives the thesis's bounding-box assignment.
 */
export type GridAssignChoice = 'bbox' | 'sphere';

export interface GridOptions {
  /** undefined: the grid package's default (5). */
  density: number | undefined;
  assign: GridAssignChoice;
}

export const DEFAULT_GRID_ASSIGN: GridAssignChoice = 'sphere';
/** As the server and @vizstream/grid accept: (0, 1000]. */
const MAX_DENSITY = 1000;

/** Invalid values fall back to the defaults, so a hand-edited link never breaks the page. */
export function readGridOptions(search: string): GridOptions {
  const q = new URLSearchParams(search);
  const d = q.get('density');
  const density = d !== null && /^[0-9]*\.?[0-9]+$/.test(d.trim()) && Number(d) > 0 && Number(d) <= MAX_DENSITY ? Number(d) : undefined;
  const a = q.get('assign');
  return { density, assign: a === 'bbox' || a === 'sphere' ? a : DEFAULT_GRID_ASSIGN };
}
