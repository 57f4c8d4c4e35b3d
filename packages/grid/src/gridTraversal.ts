/**
 * Ray casting through a uniform grid (Amanatides & Woo, "A fast voxel traversal algorithm for ray
 * tracing", 1987): the JavaScript twin of the fragment shader of the grid renderers, used to test
 * the algorithm against brute force and usable for picking.
 *
 * Per cell, the atoms listed there are intersected with the ray; a hit is accepted only if its t
 * lies within the cell's own t-range [tCellEnter, tCellExit], because a sphere listed in this cell
 * may be hit first in a later cell, behind a sphere listed only there (the range is widened by a
 * millionth of a cell against rounding). The first cell with an
 * accepted hit ends the walk (early termination), the nearest accepted hit wins.
 */

export interface GridGeometry {
  dims: readonly [number, number, number];
  origin: readonly [number, number, number];
  cellSize: readonly [number, number, number];
  cells: Uint32Array;
  atomIndices: Uint32Array;
}

export interface RayHit {
  /** Atom index. */
  atom: number;
  /** Ray parameter of the hit: point = origin + t · dir. */
  t: number;
  /** Number of cells visited, including the one with the hit. */
  cellsVisited: number;
}

/**
 * Nearest entry point t ≥ tMin of the ray origin + t·dir into sphere (cx, cy, cz, r), or Infinity.
 * Only the near root counts (a ray starting inside a sphere does not hit it), like the shader.
 */
export function raySphere(
  o: readonly [number, number, number],
  d: readonly [number, number, number],
  cx: number, cy: number, cz: number, r: number,
): number {
  const px = o[0] - cx, py = o[1] - cy, pz = o[2] - cz;
  const a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const b = px * d[0] + py * d[1] + pz * d[2];
  const c = px * px + py * py + pz * pz - r * r;
  const disc = b * b - a * c;
  if (disc < 0) return Infinity;
  return (-b - Math.sqrt(disc)) / a;
}

/** Slab test: [tEnter, tExit] of the ray inside the box lo..hi, or null when it misses. */
export function rayBox(
  o: readonly [number, number, number],
  d: readonly [number, number, number],
  lo: readonly [number, number, number],
  hi: readonly [number, number, number],
): [number, number] | null {
  let tEnter = -Infinity, tExit = Infinity;
  for (let a = 0; a < 3; a++) {
    if (d[a] === 0) {
      if (o[a]! < lo[a]! || o[a]! > hi[a]!) return null;
      continue;
    }
    const t1 = (lo[a]! - o[a]!) / d[a]!, t2 = (hi[a]! - o[a]!) / d[a]!;
    tEnter = Math.max(tEnter, Math.min(t1, t2));
    tExit = Math.min(tExit, Math.max(t1, t2));
  }
  return tEnter <= tExit ? [tEnter, tExit] : null;
}

/**
 * Cast the ray origin + t·dir (t in [tMin, tMax]) through the grid; returns the nearest sphere
 * hit, or null. `atoms` are the sphere centres and radii the grid was built from.
 */
export function castRay(
  grid: GridGeometry,
  atoms: { x: ArrayLike<number>; y: ArrayLike<number>; z: ArrayLike<number>; radii: ArrayLike<number> },
  origin: readonly [number, number, number],
  dir: readonly [number, number, number],
  tMin = 0,
  tMax = Infinity,
): RayHit | null {
  const [nx, ny, nz] = grid.dims;
  const g = grid.origin, s = grid.cellSize;
  const hi: [number, number, number] = [g[0] + nx * s[0], g[1] + ny * s[1], g[2] + nz * s[2]];
  const span = rayBox(origin, dir, g, hi);
  if (!span) return null;
  let tCell = Math.max(span[0], tMin);
  const tEnd = Math.min(span[1], tMax);
  if (tCell > tEnd) return null;

  const dims = [nx, ny, nz];
  const cell = [0, 0, 0], step = [0, 0, 0], tNext = [0, 0, 0], tDelta = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const p = origin[a]! + dir[a]! * tCell;
    cell[a] = Math.min(dims[a]! - 1, Math.max(0, Math.floor((p - g[a]!) / s[a]!)));
    if (dir[a]! > 0) {
      step[a] = 1;
      tNext[a] = (g[a]! + (cell[a]! + 1) * s[a]! - origin[a]!) / dir[a]!;
      tDelta[a] = s[a]! / dir[a]!;
    } else if (dir[a]! < 0) {
      step[a] = -1;
      tNext[a] = (g[a]! + cell[a]! * s[a]! - origin[a]!) / dir[a]!;
      tDelta[a] = -s[a]! / dir[a]!;
    } else {
      tNext[a] = Infinity;
      tDelta[a] = Infinity;
    }
  }

  // Cell t-ranges are widened by a millionth of a cell: a sphere tangent to the face the ray
  // enters through (the grid box is exactly the union of the spheres' boxes) is still accepted.
  const eps = (1e-6 * Math.max(s[0], s[1], s[2])) / Math.hypot(dir[0], dir[1], dir[2]);
  const { x, y, z, radii } = atoms;
  let visited = 0;
  for (;;) {
    visited++;
    const axis = tNext[0]! <= tNext[1]! && tNext[0]! <= tNext[2]! ? 0 : tNext[1]! <= tNext[2]! ? 1 : 2;
    const tCellExit = Math.min(tNext[axis]!, tEnd);
    const id = cell[0]! + nx * (cell[1]! + ny * cell[2]!);
    const start = grid.cells[2 * id]!, count = grid.cells[2 * id + 1]!;
    let best = Infinity, bestAtom = -1;
    for (let k = 0; k < count; k++) {
      const atom = grid.atomIndices[start + k]!;
      const t = raySphere(origin, dir, x[atom]!, y[atom]!, z[atom]!, radii[atom]!);
      if (t >= tCell - eps && t <= tCellExit + eps && t < best) {
        best = t;
        bestAtom = atom;
      }
    }
    if (bestAtom >= 0) return { atom: bestAtom, t: best, cellsVisited: visited };
    if (tNext[axis]! > tEnd) return null;
    cell[axis] = cell[axis]! + step[axis]!;
    if (cell[axis]! < 0 || cell[axis]! >= dims[axis]!) return null;
    tCell = tNext[axis]!;
    tNext[axis] = tNext[axis]! + tDelta[axis]!;
  }
}
