#version 300 es
// One direction of the separable Gaussian blur of the AO term (run twice: x, then y). Background
// pixels (depth 0) neither receive nor contribute, so creases do not bleed onto the background.
// Defines: BLUR_MAX_RADIUS; BLUR_FIXED_RADIUS for the per-radius program variant (see ssao.frag).
precision highp float;

uniform lowp sampler2D uSource;
uniform highp sampler2D uNormalDepth;
uniform vec2 uStep;     // one texel along the blur direction
uniform int uRadius;    // taps each side
uniform float uSigma;

in vec2 vUv;
out vec4 blurOut;

void main() {
  float centreDepth = texture(uNormalDepth, vUv).w;
  if (centreDepth <= 0.0) { blurOut = vec4(1.0); return; }
  float sum = texture(uSource, vUv).r;
  float wsum = 1.0;
#ifdef BLUR_FIXED_RADIUS
  for (int i = 1; i <= BLUR_FIXED_RADIUS; ++i) {
#else
  for (int i = 1; i <= BLUR_MAX_RADIUS; ++i) {
    if (i > uRadius) break;
#endif
    float w = exp(-float(i * i) / (2.0 * uSigma * uSigma));
    for (int s = -1; s <= 1; s += 2) {
      vec2 uv = vUv + float(s * i) * uStep;
      float d = textureLod(uNormalDepth, uv, 0.0).w;
      float k = d > 0.0 ? w : 0.0;
      sum += k * textureLod(uSource, uv, 0.0).r;
      wsum += k;
    }
  }
  blurOut = vec4(vec3(sum / wsum), 1.0);
}
