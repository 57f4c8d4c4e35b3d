// Polygon baseline fragment shader: per-fragment Blinn-Phong, the same lighting as the ray-cast spheres.
#include "lighting.glsl"

uniform vec3 uLightDir;     // view space, towards the light
uniform float uPerspective; // 1 perspective, 0 orthographic

in vec3 vNormal;
in vec3 vViewPos;
in vec3 vColor;

out highp vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = uPerspective > 0.5 ? normalize(-vViewPos) : vec3(0.0, 0.0, 1.0);
  fragColor = vec4(blinnPhong(vColor, n, v, uLightDir), 1.0);
}
