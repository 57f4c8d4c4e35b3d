/**
 * Directional empty-space skipping: for every cell and one of the eight ray-direction octants,
 * the edge (in cells) of the largest empty cube that starts at the cell and grows in that
 * octant's direction.
 *
 *   octant o = (x < 0 ? 1 : 0) | (y < 0 ? 2 : 0) | (z < 0 ? 4 : 0), s = (±1, ±1, ±1) accordingly
 *   dist[c] = 0                       when cell c holds atoms,
 *   dist[c] = k ≥ 1                   when the k³ cells c + s·(i, j, l), 0 ≤ i, j, l < k, are all
 *                                     empty (cells beyond the grid count as empty), capped at
 *                                     maxDistance.
 *
 * A ray whose direction lies in octant o only moves towards +s, so from a point in cell c it
 * stays inside that cube until it crosses the cube's far faces: it may jump there in one step.
 * The symmetric chessboard distance (emptySpace.ts) must hold for every direction, so it is
 * limited by the nearest atoms behind the ray as well; this one is not, and near a molecule's
 * surface it is several times larger (3J6R assembly 1 at ρ = 5: 49.5 cells on average against
 * 8.7), which cuts a million-atom frame's DDA steps per hit pixel by about a fifth.
 *
 * One pass per octant, in the order that visits c + s·(i, j, l) before c (the largest-square
 * recurrence in 3D over the seven forward neighbours):
 *   dist[c] = 1 + min(dist over the 7 cells c + s·(i, j, l), (i, j, l) ∈ {0,1}³ \ {0})
 * computed row by row: with P(x) = min(dist(x, y+sy, z), dist(x, y, z+sz), dist(x, y+sy, z+sz))
 * from rows already done, dist(x) = 1 + min(P(x), P(x+sx), dist(x+sx)).
 */

/** Default cap: one byte per cell and octant. */
export const DEFAULT_MAX_OCTANT_DISTANCE = 255;

/**
 * Octant distances (see the file comment) from the grid's counts (cells[2c + 1], cell id =
 * ix + nx·(iy + ny·iz)). `out`, when given, must hold nx·ny·nz bytes and is reused.
 */
export function emptySpaceOctantDistance(
  dims: readonly [number, number, number],
  cells: Uint32Array,
  octant: number,
  maxDistance: number = DEFAULT_MAX_OCTANT_DISTANCE,
  out?: Uint8Array,
): Uint8Array {
  const [nx, ny, nz] = dims;
  if (!(Number.isInteger(nx) && Number.isInteger(ny) && Number.isInteger(nz) && nx >= 1 && ny >= 1 && nz >= 1)) {
    throw new RangeError(`emptySpaceOctantDistance: bad dims ${dims.join('×')}`);
  }
  if (!(Number.isInteger(octant) && octant >= 0 && octant < 8)) throw new RangeError(`emptySpaceOctantDistance: octant ${octant} is not 0..7`);
  const n = nx * ny * nz;
  if (cells.length < 2 * n) throw new RangeError(`emptySpaceOctantDistance: ${cells.length} cell values for ${n} cells`);
  const cap = Math.max(1, Math.min(255, Math.floor(maxDistance)));
  if (out !== undefined && out.length < n) throw new RangeError(`emptySpaceOctantDistance: out holds ${out.length} bytes, need ${n}`);
  const dist = out ?? new Uint8Array(n);
  const sx = octant & 1 ? -1 : 1, sy = octant & 2 ? -1 : 1, sz = octant & 4 ? -1 : 1;
  const rowStep = sy * nx, planeStep = sz * nx * ny;
  // P of the current row at index x + 1; indices 0 and nx + 1 (beyond the grid) hold cap.
  const p = new Uint8Array(nx + 2);
  for (let kk = 0; kk < nz; kk++) {
    const k = sz > 0 ? nz - 1 - kk : kk;
    for (let jj = 0; jj < ny; jj++) {
      const j = sy > 0 ? ny - 1 - jj : jj;
      const row = nx * (j + ny * k);
      p.fill(cap);
      if (jj > 0 && kk > 0) {
        for (let x = 0, c = row; x < nx; x++, c++) {
          const a = dist[c + rowStep]!, b = dist[c + planeStep]!, e = dist[c + rowStep + planeStep]!;
          const m = a < b ? a : b;
          p[x + 1] = m < e ? m : e;
        }
      } else if (jj > 0 || kk > 0) {
        const off = jj > 0 ? rowStep : planeStep;
        for (let x = 0, c = row; x < nx; x++, c++) p[x + 1] = dist[c + off]!;
      }
      // Scan towards -sx: dist(x) needs dist(x + sx) (beyond the grid: cap).
      let prev = cap;
      const x0 = sx > 0 ? nx - 1 : 0, dx = -sx;
      for (let xx = 0, x = x0; xx < nx; xx++, x += dx) {
        const c = row + x;
        let d = 0;
        if (cells[2 * c + 1] === 0) {
          const a = p[x + 1]!, b = p[x + sx + 1]!;
          let m = a < b ? a : b;
          if (prev < m) m = prev;
          d = m < cap ? m + 1 : cap;
        }
        dist[c] = d;
        prev = d;
      }
    }
  }
  return dist;
}
