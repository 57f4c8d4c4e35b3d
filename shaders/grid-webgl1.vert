// Grid ray caster, WebGL 1.0 (GLSL ES 1.00): the proxy geometry is the grid's bounding box,
// a unit cube scaled to the box. Each fragment casts a ray through the grid (grid-webgl1.frag);
// the box position of the fragment only tells which pixel it is.
precision highp float;

attribute vec3 aCorner;   // unit-cube corner, components 0 or 1

uniform vec3 uBoxMin;     // grid origin (world, Å)
uniform vec3 uBoxSize;    // dims × cellSize
uniform mat4 uView;
uniform mat4 uProjection;

varying vec3 vWorld;      // world-space point on the box face

void main() {
  vec3 world = uBoxMin + aCorner * uBoxSize;
  vWorld = world;
  gl_Position = uProjection * (uView * vec4(world, 1.0));
}
