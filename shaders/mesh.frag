#version 300 es
// Mesh surface: forward Blinn-Phong or the G-buffer (DEFERRED), with the normal turned towards
// the eye (surfaces are seen from both sides). Defines: PERSPECTIVE, DEFERRED.
precision highp float;

#include "lighting.glsl"
#include "gbuffer.glsl"

uniform vec3 uLightDir; // view space

in vec3 vViewPos;
in vec3 vNormal;
in vec3 vColor;

void main() {
#ifdef PERSPECTIVE
  vec3 v = -normalize(vViewPos);
#else
  vec3 v = vec3(0.0, 0.0, 1.0);
#endif
  vec3 n = normalize(vNormal);
  if (dot(n, v) < 0.0) n = -n;
#ifdef DEFERRED
  writeGBuffer(vColor, n, -vViewPos.z);
#else
  fragColor = vec4(blinnPhong(vColor, n, v, uLightDir), 1.0);
#endif
}
