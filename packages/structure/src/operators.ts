/** 3×4 affine operators, row-major [r00 r01 r02 t0, r10 r11 r12 t1, r20 r21 r22 t2]. */
import type { Operator } from './model.ts';

export function identityOperator(): Operator {
  return Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0);
}

/** `a ∘ b`: apply `b` first, then `a`. */
export function composeOperators(a: Operator, b: Operator): Operator {
  const o = new Float64Array(12);
  for (let r = 0; r < 3; r++) {
    const a0 = a[r * 4]!;
    const a1 = a[r * 4 + 1]!;
    const a2 = a[r * 4 + 2]!;
    for (let c = 0; c < 3; c++) o[r * 4 + c] = a0 * b[c]! + a1 * b[4 + c]! + a2 * b[8 + c]!;
    o[r * 4 + 3] = a0 * b[3]! + a1 * b[7]! + a2 * b[11]! + a[r * 4 + 3]!;
  }
  return o;
}

export function isIdentityOperator(m: ArrayLike<number>, tol = 1e-6): boolean {
  for (let i = 0; i < 12; i++) {
    const want = i === 0 || i === 5 || i === 10 ? 1 : 0;
    if (Math.abs(m[i]! - want) > tol) return false;
  }
  return true;
}
