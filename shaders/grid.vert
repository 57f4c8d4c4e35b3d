#version 300 es
// Proxy geometry of the grid ray caster: the grid's bounding box (unit cube scaled to it), in
// grid-local coordinates (world minus the grid origin; uViewProj includes that translation).
// The renderer draws its back faces, so the box is covered whether the eye is outside or inside.
precision highp float;

layout(location = 0) in vec3 aCorner; // unit cube corner

uniform vec3 uBoxSize;
uniform mat4 uViewProj; // grid-local to clip

out vec3 vLocal;

void main() {
  vLocal = aCorner * uBoxSize;
  gl_Position = uViewProj * vec4(vLocal, 1.0);
  // Keep back faces past the far plane from being clipped (the depth is written per fragment).
  if (gl_Position.w > 0.0) gl_Position.z = min(gl_Position.z, gl_Position.w * 0.99999);
}
