#version 300 es
// Screen-space ambient occlusion: a hemisphere kernel (generated once on the CPU, seeded, denser
// near the centre) oriented along the G-buffer normal and rotated per pixel by a 4×4 noise
// texture; a sample is occluded when the stored surface at its screen position lies in front of
// it, weighted by a range check so distant foreground does not darken the background.
// Two program strategies (LightingSettings.aoProgram): 'loop' runs to the uniform uSamples under
// the constant bound AO_MAX_SAMPLES (one program for every count); 'variant' compiles one program
// per count with AO_FIXED_SAMPLES as the loop's constant bound (no uniform-dependent exit).
// Defines: PERSPECTIVE, AO_MAX_SAMPLES, AO_FIXED_SAMPLES (variant only).
precision highp float;

uniform highp sampler2D uNormalDepth;
uniform lowp sampler2D uNoise;
uniform mat4 uProjection;
uniform vec3 uKernel[AO_MAX_SAMPLES];
uniform int uSamples;
uniform float uRadius;
uniform vec2 uNoiseScale; // viewport / 4

#include "view-position.glsl"

in vec2 vUv;
out vec4 aoOut;

void main() {
  vec4 nd = texture(uNormalDepth, vUv);
  if (nd.w <= 0.0) { aoOut = vec4(1.0); return; }
  vec3 p = viewPosition(vUv, nd.w);
  vec3 n = normalize(nd.xyz);
  vec3 rnd = texture(uNoise, vUv * uNoiseScale).xyz * 2.0 - 1.0;
  vec3 t = normalize(rnd - n * dot(rnd, n));
  if (any(isnan(t))) t = abs(n.x) < 0.9 ? normalize(cross(n, vec3(1.0, 0.0, 0.0))) : normalize(cross(n, vec3(0.0, 1.0, 0.0)));
  mat3 tbn = mat3(t, cross(n, t), n);
  float occlusion = 0.0;
  float bias = 0.02 * uRadius;
#ifdef AO_FIXED_SAMPLES
  const int count = AO_FIXED_SAMPLES;
  for (int i = 0; i < AO_FIXED_SAMPLES; ++i) {
#else
  int count = uSamples;
  for (int i = 0; i < AO_MAX_SAMPLES; ++i) {
    if (i >= uSamples) break;
#endif
    vec3 s = p + tbn * uKernel[i] * uRadius;
    float sceneDepth = textureLod(uNormalDepth, projectToUv(s), 0.0).w;
    float sampleDepth = -s.z;
    float range = smoothstep(0.0, 1.0, uRadius / max(abs(nd.w - sceneDepth), 1e-4));
    occlusion += (sceneDepth > 0.0 && sceneDepth < sampleDepth - bias) ? range : 0.0;
  }
  aoOut = vec4(vec3(1.0 - occlusion / float(max(count, 1))), 1.0);
}
