// Nearest intersection of the ray o + t·d (d normalized) with the sphere (c, r): returns t, or
// -1.0 when the ray misses. Uses the perpendicular offset of the centre from the ray rather
// than |o - c|² - r², which loses the sphere's silhouette to float cancellation far from o.
// GLSL ES 1.00 and 3.00 compatible.
float raySphere(vec3 o, vec3 d, vec3 c, float r) {
  vec3 oc = c - o;
  float tc = dot(oc, d);
  vec3 perp = oc - tc * d;
  float h2 = r * r - dot(perp, perp);
  if (h2 < 0.0) return -1.0;
  return tc - sqrt(h2);
}
