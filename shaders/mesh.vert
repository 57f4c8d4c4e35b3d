#version 300 es
// Triangle meshes in the 16-byte vertex of the mesh message (packages/codec mesh.ts): u16
// positions normalized to the quantization box, RGBA8 colour, octahedral snorm16 normal. The
// vertex block is the buffer as it came off the wire; everything is decoded here.
precision highp float;

layout(location = 0) in vec3 aPosition; // [0, 1] of the box
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec2 aNormal;   // octahedral, [-1, 1]

uniform vec3 uBboxMin;
uniform vec3 uBboxExtent;
uniform mat4 uModelView;  // world to view
uniform mat4 uProjection;

out vec3 vViewPos;
out vec3 vNormal;
out vec3 vColor;

vec3 octDecode(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}

void main() {
  vec4 p = uModelView * vec4(uBboxMin + aPosition * uBboxExtent, 1.0);
  vViewPos = p.xyz;
  vNormal = mat3(uModelView) * octDecode(max(aNormal, vec2(-1.0)));
  vColor = aColor.rgb;
  gl_Position = uProjection * p;
}
