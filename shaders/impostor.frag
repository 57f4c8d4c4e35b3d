#version 300 es
// Ray-sphere intersection per fragment of the impostor (quad or point): discard on a miss,
// shade the hit with Blinn-Phong and write its exact depth so intersecting spheres cut each
// other. The ray is rebuilt from gl_FragCoord (a point sprite has no interpolated varyings).
// With DEFERRED the hit goes to the G-buffer instead (gbuffer.glsl).
// Defines: PERSPECTIVE (otherwise orthographic), DEFERRED.
precision highp float;

#include "lighting.glsl"
#include "ray-sphere.glsl"
#include "gbuffer.glsl"

uniform mat4 uProjection;
uniform vec3 uLightDir; // view space, towards the light
uniform float uNear;
uniform vec2 uViewport;

flat in vec3 vCenter;
flat in float vRadius;
flat in vec3 vColor;

void main() {
  vec2 ndc = gl_FragCoord.xy / uViewport * 2.0 - 1.0;
#ifdef PERSPECTIVE
  vec3 o = vec3(0.0);
  vec3 d = normalize(vec3((ndc + vec2(uProjection[2][0], uProjection[2][1])) / vec2(uProjection[0][0], uProjection[1][1]), -1.0));
#else
  vec3 o = vec3((ndc - vec2(uProjection[3][0], uProjection[3][1])) / vec2(uProjection[0][0], uProjection[1][1]), -uNear);
  vec3 d = vec3(0.0, 0.0, -1.0);
#endif
  float t = raySphere(o, d, vCenter, vRadius);
  if (t < 0.0) discard;
  vec3 p = o + t * d;
  if (-p.z < uNear) discard; // clipped by the near plane
  vec3 n = (p - vCenter) / vRadius;
#ifdef DEFERRED
  writeGBuffer(vColor, n, -p.z);
#else
  fragColor = vec4(blinnPhong(vColor, n, -d, uLightDir), 1.0);
#endif
  vec4 clip = uProjection * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
