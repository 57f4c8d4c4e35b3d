#version 300 es
// Depth-gradient silhouettes: a pixel is on an outline when a neighbour uOutlineWidth pixels away
// (8 directions) lies farther by more than uThreshold × its own depth (relative, so the outline
// does not depend on the distance to the camera). Background counts as infinitely far, so every
// silhouette against the background is outlined, on the near side of the discontinuity.
precision highp float;

uniform highp sampler2D uNormalDepth;
uniform vec2 uTexel;
uniform float uOutlineWidth;
uniform float uThreshold;

in vec2 vUv;
out vec4 edgeOut;

float depthAt(vec2 uv) {
  float d = texture(uNormalDepth, uv).w;
  return d > 0.0 ? d : 1e6;
}

void main() {
  float d = texture(uNormalDepth, vUv).w;
  if (d <= 0.0) { edgeOut = vec4(0.0); return; }
  vec2 o = uTexel * uOutlineWidth;
  float farther = 0.0;
  farther = max(farther, depthAt(vUv + vec2(o.x, 0.0)) - d);
  farther = max(farther, depthAt(vUv - vec2(o.x, 0.0)) - d);
  farther = max(farther, depthAt(vUv + vec2(0.0, o.y)) - d);
  farther = max(farther, depthAt(vUv - vec2(0.0, o.y)) - d);
  farther = max(farther, depthAt(vUv + o) - d);
  farther = max(farther, depthAt(vUv - o) - d);
  farther = max(farther, depthAt(vUv + vec2(o.x, -o.y)) - d);
  farther = max(farther, depthAt(vUv + vec2(-o.x, o.y)) - d);
  float rel = farther / d;
  edgeOut = vec4(vec3(smoothstep(uThreshold, uThreshold * 1.5, rel)), 1.0);
}
