/** Unit quaternions as [x, y, z, w] tuples. */
import type { Vec3 } from './vec3.ts';

export type Quat = [number, number, number, number];

export const QUAT_IDENTITY: Readonly<Quat> = [0, 0, 0, 1];

export function quatFromAxisAngle(axis: ArrayLike<number>, radians: number): Quat {
  const l = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  if (l === 0) return [0, 0, 0, 1];
  const s = Math.sin(radians / 2) / l;
  return [axis[0]! * s, axis[1]! * s, axis[2]! * s, Math.cos(radians / 2)];
}

/** a ⊗ b: rotation b applied first, then a. */
export function quatMultiply(a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  const [ax, ay, az, aw] = [a[0]!, a[1]!, a[2]!, a[3]!];
  const [bx, by, bz, bw] = [b[0]!, b[1]!, b[2]!, b[3]!];
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export function quatNormalize(q: ArrayLike<number>): Quat {
  const l = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  return l > 0 ? [q[0]! / l, q[1]! / l, q[2]! / l, q[3]! / l] : [0, 0, 0, 1];
}

/** Rotation matrix of a (normalized) quaternion as 3 column vectors [x axis, y axis, z axis]. */
export function quatToBasis(q: ArrayLike<number>): [Vec3, Vec3, Vec3] {
  const [x, y, z, w] = quatNormalize(q);
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)],
    [2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)],
    [2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)],
  ];
}

export function quatRotate(q: ArrayLike<number>, v: ArrayLike<number>): Vec3 {
  const [bx, by, bz] = quatToBasis(q);
  return [
    bx[0] * v[0]! + by[0] * v[1]! + bz[0] * v[2]!,
    bx[1] * v[0]! + by[1] * v[1]! + bz[1] * v[2]!,
    bx[2] * v[0]! + by[2] * v[1]! + bz[2] * v[2]!,
  ];
}
