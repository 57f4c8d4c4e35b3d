/**
 * Bounding boxes of what is drawn, without materializing an assembly: the box of each instance
 * group's atoms is pushed through each of its operators (exactly, as the box of the 8 transformed
 * corners), and the boxes are united.
 */

export interface Box {
  min: [number, number, number];
  max: [number, number, number];
}

export function emptyBox(): Box {
  return { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
}

export function isEmptyBox(b: Box): boolean {
  return !(b.min[0] <= b.max[0] && b.min[1] <= b.max[1] && b.min[2] <= b.max[2]);
}

/** Grows `into` to contain `b`. */
export function unionInto(into: Box, b: Box): Box {
  for (let a = 0; a < 3; a++) {
    if (b.min[a]! < into.min[a]!) into.min[a] = b.min[a]!;
    if (b.max[a]! > into.max[a]!) into.max[a] = b.max[a]!;
  }
  return into;
}

/** Box of the points (x[i], y[i], z[i]) for i in `indices` (all points when indices is omitted). */
export function boxOfPoints(x: ArrayLike<number>, y: ArrayLike<number>, z: ArrayLike<number>, indices?: ArrayLike<number>): Box {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  const n = indices === undefined ? x.length : indices.length;
  for (let k = 0; k < n; k++) {
    const i = indices === undefined ? k : indices[k]!;
    const xi = x[i]!, yi = y[i]!, zi = z[i]!;
    if (xi < x0) x0 = xi;
    if (xi > x1) x1 = xi;
    if (yi < y0) y0 = yi;
    if (yi > y1) y1 = yi;
    if (zi < z0) z0 = zi;
    if (zi > z1) z1 = zi;
  }
  return { min: [x0, y0, z0], max: [x1, y1, z1] };
}

/** Box of the points with indices [start, start + count). */
export function boxOfRange(x: ArrayLike<number>, y: ArrayLike<number>, z: ArrayLike<number>, start: number, count: number): Box {
  const b = emptyBox();
  for (let i = start; i < start + count; i++) {
    const xi = x[i]!, yi = y[i]!, zi = z[i]!;
    if (xi < b.min[0]) b.min[0] = xi;
    if (xi > b.max[0]) b.max[0] = xi;
    if (yi < b.min[1]) b.min[1] = yi;
    if (yi > b.max[1]) b.max[1] = yi;
    if (zi < b.min[2]) b.min[2] = zi;
    if (zi > b.max[2]) b.max[2] = zi;
  }
  return b;
}

/**
 * Box of `b` transformed by the row-major 3×4 operator at `operators[12*k .. 12*k+12)`:
 * for each output axis i, t_i + Σ_j min/max(R_ij·lo_j, R_ij·hi_j).
 */
export function transformBox(b: Box, operators: ArrayLike<number>, k: number): Box {
  const out = emptyBox();
  const o = 12 * k;
  for (let i = 0; i < 3; i++) {
    let lo = operators[o + 4 * i + 3]!;
    let hi = lo;
    for (let j = 0; j < 3; j++) {
      const r = operators[o + 4 * i + j]!;
      const p = r * b.min[j]!;
      const q = r * b.max[j]!;
      lo += Math.min(p, q);
      hi += Math.max(p, q);
    }
    out.min[i] = lo;
    out.max[i] = hi;
  }
  return out;
}

/** Union of `b` transformed by every operator in `operators` (12 floats each). */
export function boxUnderOperators(b: Box, operators: ArrayLike<number>): Box {
  const out = emptyBox();
  if (isEmptyBox(b)) return out;
  const count = Math.floor(operators.length / 12);
  for (let k = 0; k < count; k++) unionInto(out, transformBox(b, operators, k));
  return out;
}

export const IDENTITY_OPERATOR: readonly number[] = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];
