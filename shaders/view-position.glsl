// View-space position of a G-buffer pixel from its linear depth (uProjection: the frame's
// projection; PERSPECTIVE or orthographic), and the inverse: uv of a view-space point.
vec3 viewPosition(vec2 uv, float depth) {
  vec2 ndc = uv * 2.0 - 1.0;
#ifdef PERSPECTIVE
  vec2 dir = (ndc + vec2(uProjection[2][0], uProjection[2][1])) / vec2(uProjection[0][0], uProjection[1][1]);
  return vec3(dir * depth, -depth);
#else
  return vec3((ndc - vec2(uProjection[3][0], uProjection[3][1])) / vec2(uProjection[0][0], uProjection[1][1]), -depth);
#endif
}

vec2 projectToUv(vec3 p) {
  vec4 clip = uProjection * vec4(p, 1.0);
  return clip.xy / clip.w * 0.5 + 0.5;
}
