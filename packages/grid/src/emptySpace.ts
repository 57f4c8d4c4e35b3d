/**
 * Empty-space skipping for grid ray casting ("proximity clouds", Cohen & Sheffer 1994): for every
 * cell, the chessboard (L∞) distance in cells to the nearest non-empty cell.
 *
 *   dist[c] = 0                       when cell c holds atoms,
 *   dist[c] = k ≥ 1                   when every cell within L∞ distance k − 1 of c is empty
 *                                     (and some cell at distance k is not, or k = maxDistance).
 *
 * A ray inside an empty cell c with dist[c] = k can jump to where it leaves the cube of
 * (2k − 1)³ cells centred on c without passing any atom reference, instead of stepping through
 * those cells one by one. The renderer stores the distance in the (otherwise unused) start field
 * of empty cells, so skipping costs no extra texture fetch.
 *
 * Computed exactly with a two-pass chamfer transform over the 26-neighbourhood (unit weights give
 * the chessboard metric; Rosenfeld & Pfaltz 1966, Borgefors 1984): a forward raster pass over the
 * 13 already-visited neighbours, then a backward pass over the other 13.
 */

/** Default cap on the stored distance: skips of more than 255 cells per step gain nothing more. */
export const DEFAULT_MAX_EMPTY_DISTANCE = 255;

/**
 * Chessboard distance (in cells, capped at maxDistance ≥ 1) from each cell to the nearest cell
 * whose count (cells[2c + 1]) is non-zero; 0 for non-empty cells. Cell id = ix + nx·(iy + ny·iz).
 * A grid without any non-empty cell gets maxDistance everywhere.
 */
export function emptySpaceDistance(
  dims: readonly [number, number, number],
  cells: Uint32Array,
  maxDistance: number = DEFAULT_MAX_EMPTY_DISTANCE,
): Uint8Array | Uint16Array {
  const [nx, ny, nz] = dims;
  const n = nx * ny * nz;
  if (!(Number.isInteger(nx) && Number.isInteger(ny) && Number.isInteger(nz) && nx >= 1 && ny >= 1 && nz >= 1)) {
    throw new RangeError(`emptySpaceDistance: bad dims ${dims.join('×')}`);
  }
  if (cells.length < 2 * n) throw new RangeError(`emptySpaceDistance: ${cells.length} cell values for ${n} cells`);
  const cap = Math.max(1, Math.min(65535, Math.floor(maxDistance)));
  const dist = cap <= 255 ? new Uint8Array(n) : new Uint16Array(n);
  for (let c = 0; c < n; c++) dist[c] = cells[2 * c + 1]! > 0 ? 0 : cap;

  const sy = nx, sz = nx * ny;
  // Forward pass: neighbours that precede the cell in raster order (z-1 slab: 9, y-1 row: 3, x-1: 1).
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < ny; j++) {
      const row = j * sy + k * sz;
      for (let i = 0; i < nx; i++) {
        const c = row + i;
        let d = dist[c]!;
        if (d === 0) continue;
        const i0 = i > 0 ? -1 : 0, i1 = i < nx - 1 ? 1 : 0;
        if (i > 0) d = Math.min(d, dist[c - 1]! + 1);
        if (j > 0) {
          const b = c - sy;
          for (let di = i0; di <= i1; di++) d = Math.min(d, dist[b + di]! + 1);
        }
        if (k > 0) {
          const j0 = j > 0 ? -1 : 0, j1 = j < ny - 1 ? 1 : 0;
          for (let dj = j0; dj <= j1; dj++) {
            const b = c - sz + dj * sy;
            for (let di = i0; di <= i1; di++) d = Math.min(d, dist[b + di]! + 1);
          }
        }
        dist[c] = d;
      }
    }
  }
  // Backward pass: the mirror image.
  for (let k = nz - 1; k >= 0; k--) {
    for (let j = ny - 1; j >= 0; j--) {
      const row = j * sy + k * sz;
      for (let i = nx - 1; i >= 0; i--) {
        const c = row + i;
        let d = dist[c]!;
        if (d <= 1) continue;
        const i0 = i > 0 ? -1 : 0, i1 = i < nx - 1 ? 1 : 0;
        if (i < nx - 1) d = Math.min(d, dist[c + 1]! + 1);
        if (j < ny - 1) {
          const b = c + sy;
          for (let di = i0; di <= i1; di++) d = Math.min(d, dist[b + di]! + 1);
        }
        if (k < nz - 1) {
          const j0 = j > 0 ? -1 : 0, j1 = j < ny - 1 ? 1 : 0;
          for (let dj = j0; dj <= j1; dj++) {
            const b = c + sz + dj * sy;
            for (let di = i0; di <= i1; di++) d = Math.min(d, dist[b + di]! + 1);
          }
        }
        dist[c] = d;
      }
    }
  }
  return dist;
}
