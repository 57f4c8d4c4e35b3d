/** Column-major 4×4 matrices in Float32Array(16) (WebGL convention: m[col * 4 + row]). */

export type Mat4 = Float32Array;

export function mat4Identity(out: Mat4 = new Float32Array(16)): Mat4 {
  out.fill(0);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

/** out = a · b (b applied first). `out` may alias neither input. */
export function mat4Multiply(a: ArrayLike<number>, b: ArrayLike<number>, out: Mat4 = new Float32Array(16)): Mat4 {
  for (let c = 0; c < 4; c++) {
    const b0 = b[c * 4]!, b1 = b[c * 4 + 1]!, b2 = b[c * 4 + 2]!, b3 = b[c * 4 + 3]!;
    for (let r = 0; r < 4; r++) {
      out[c * 4 + r] = a[r]! * b0 + a[4 + r]! * b1 + a[8 + r]! * b2 + a[12 + r]! * b3;
    }
  }
  return out;
}

/** OpenGL perspective projection (fovY in radians, depth to NDC [-1, 1]). */
export function mat4Perspective(fovY: number, aspect: number, near: number, far: number, out: Mat4 = new Float32Array(16)): Mat4 {
  const f = 1 / Math.tan(fovY / 2);
  out.fill(0);
  out[0] = f / aspect;
  out[5] = f;
  out[10] = (far + near) / (near - far);
  out[11] = -1;
  out[14] = (2 * far * near) / (near - far);
  return out;
}

export function mat4Ortho(left: number, right: number, bottom: number, top: number, near: number, far: number, out: Mat4 = new Float32Array(16)): Mat4 {
  out.fill(0);
  out[0] = 2 / (right - left);
  out[5] = 2 / (top - bottom);
  out[10] = -2 / (far - near);
  out[12] = -(right + left) / (right - left);
  out[13] = -(top + bottom) / (top - bottom);
  out[14] = -(far + near) / (far - near);
  out[15] = 1;
  return out;
}

/** Rigid transform from three orthonormal basis columns and a translation. */
export function mat4FromBasis(x: ArrayLike<number>, y: ArrayLike<number>, z: ArrayLike<number>, t: ArrayLike<number>, out: Mat4 = new Float32Array(16)): Mat4 {
  out.set([x[0]!, x[1]!, x[2]!, 0, y[0]!, y[1]!, y[2]!, 0, z[0]!, z[1]!, z[2]!, 0, t[0]!, t[1]!, t[2]!, 1]);
  return out;
}

/** Inverse of a rigid transform (rotation + translation): transpose the rotation, rotate -t. */
export function mat4InvertRigid(m: ArrayLike<number>, out: Mat4 = new Float32Array(16)): Mat4 {
  const tx = m[12]!, ty = m[13]!, tz = m[14]!;
  out.set([
    m[0]!, m[4]!, m[8]!, 0,
    m[1]!, m[5]!, m[9]!, 0,
    m[2]!, m[6]!, m[10]!, 0,
    -(m[0]! * tx + m[1]! * ty + m[2]! * tz),
    -(m[4]! * tx + m[5]! * ty + m[6]! * tz),
    -(m[8]! * tx + m[9]! * ty + m[10]! * tz),
    1,
  ]);
  return out;
}

/** A row-major 3×4 operator (12 floats at `offset`) as a column-major mat4. */
export function mat4FromOperator(ops: ArrayLike<number>, offset = 0, out: Mat4 = new Float32Array(16)): Mat4 {
  const o = offset;
  out.set([
    ops[o]!, ops[o + 4]!, ops[o + 8]!, 0,
    ops[o + 1]!, ops[o + 5]!, ops[o + 9]!, 0,
    ops[o + 2]!, ops[o + 6]!, ops[o + 10]!, 0,
    ops[o + 3]!, ops[o + 7]!, ops[o + 11]!, 1,
  ]);
  return out;
}

/** Transform a point (w = 1) by a column-major mat4, ignoring the projective row. */
export function mat4TransformPoint(m: ArrayLike<number>, p: ArrayLike<number>): [number, number, number] {
  const x = p[0]!, y = p[1]!, z = p[2]!;
  return [
    m[0]! * x + m[4]! * y + m[8]! * z + m[12]!,
    m[1]! * x + m[5]! * y + m[9]! * z + m[13]!,
    m[2]! * x + m[6]! * y + m[10]! * z + m[14]!,
  ];
}
