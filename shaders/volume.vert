#version 300 es
// Volume ray marching, pass 1 of 1: the back faces of the volume's box (so the eye may be inside).
// The box is [0, dims] in level-0 voxel space; uVoxelToClip = projection · view · voxelToWorld.
precision highp float;

layout(location = 0) in vec3 aCorner; // unit cube corner, [0, 1]^3

uniform vec3 uDims;
uniform mat4 uVoxelToClip;

out vec3 vVoxel;

void main() {
  vVoxel = aCorner * uDims;
  gl_Position = uVoxelToClip * vec4(vVoxel, 1.0);
}
