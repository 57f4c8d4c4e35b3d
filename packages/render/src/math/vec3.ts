/** Minimal 3-vector helpers on plain tuples (no allocation-heavy classes on the draw path). */
export type Vec3 = [number, number, number];

export function sub3(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  return [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
}

export function add3(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  return [a[0]! + b[0]!, a[1]! + b[1]!, a[2]! + b[2]!];
}

export function scale3(a: ArrayLike<number>, s: number): Vec3 {
  return [a[0]! * s, a[1]! * s, a[2]! * s];
}

export function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
}

export function length3(a: ArrayLike<number>): number {
  return Math.hypot(a[0]!, a[1]!, a[2]!);
}

export function normalize3(a: ArrayLike<number>): Vec3 {
  const l = length3(a);
  return l > 0 ? [a[0]! / l, a[1]! / l, a[2]! / l] : [0, 0, 0];
}
