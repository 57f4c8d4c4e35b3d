#version 300 es
// Final composite of the deferred pipeline: Blinn-Phong (lighting.glsl, as the forward path) or
// toon shading (quantized diffuse, hard specular) from the G-buffer, times the blurred AO term
// (quantized in toon modes), with the silhouettes drawn over it. Background pixels get the clear
// colour. Defines: PERSPECTIVE, USE_AO, TOON, OUTLINES.
precision highp float;

#include "lighting.glsl"

uniform lowp sampler2D uAlbedo;
uniform highp sampler2D uNormalDepth;
uniform lowp sampler2D uAo;
uniform lowp sampler2D uEdges;
uniform mat4 uProjection;
uniform vec3 uLightDir;   // view space
uniform vec4 uBackground;
uniform float uColors;    // 1: albedo, 0: uniform grey (toon without colours)

#include "view-position.glsl"

in vec2 vUv;
out vec4 fragColor;

const float TOON_BANDS = 3.0;
const float AO_LEVELS = 4.0;
const float AO_POWER = 2.0; // contrast of the occlusion term

void main() {
  vec4 nd = texture(uNormalDepth, vUv);
  if (nd.w <= 0.0) { fragColor = uBackground; return; }
  vec3 base = mix(vec3(0.85), texture(uAlbedo, vUv).rgb, uColors);
  vec3 n = normalize(nd.xyz);
#ifdef PERSPECTIVE
  vec3 v = -normalize(viewPosition(vUv, nd.w));
#else
  vec3 v = vec3(0.0, 0.0, 1.0);
#endif
  float ao = 1.0;
#ifdef USE_AO
  ao = pow(texture(uAo, vUv).r, AO_POWER);
#endif
#ifdef TOON
  float diffuse = max(dot(n, uLightDir), 0.0);
  float band = min(floor(diffuse * TOON_BANDS + 0.5), TOON_BANDS) / TOON_BANDS;
  float spec = step(0.92, dot(n, normalize(uLightDir + v))) * step(0.0, diffuse);
  ao = min(floor(ao * AO_LEVELS + 0.5) / AO_LEVELS, 1.0);
  vec3 color = base * (LIGHT_AMBIENT + LIGHT_DIFFUSE * band) * ao + vec3(0.25 * spec);
#else
  vec3 color = blinnPhong(base, n, v, uLightDir) * ao;
#endif
#ifdef OUTLINES
  color = mix(color, vec3(0.0), texture(uEdges, vUv).r);
#endif
  fragColor = vec4(color, 1.0);
}
