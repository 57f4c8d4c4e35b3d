#version 300 es
// One sphere per atom, as either
//  * a quad (default): an instanced 4-vertex triangle strip (corner from gl_VertexID) spanning the
//    tight screen-space bounding box of the projected sphere, or
//  * a point sprite (define POINTS): one vertex per atom, no instancing, a square point covering
//    that box (SwiftShader pays ~10 µs per instance, so points are ~100× cheaper there).
// Under perspective the bounds come from the two tangent lines through the eye in the view-space
// xz and yz planes: exact for the projected ellipse, not a loose billboard.
// Defines: PERSPECTIVE (otherwise orthographic), POINTS.
precision highp float;
precision highp int;

layout(location = 0) in vec3 aPosition; // u16 normalized to [0, 1] inside the quantization box
layout(location = 1) in float aRadius;
layout(location = 2) in vec4 aColor;    // u8 normalized RGBA

uniform vec3 uBboxMin;
uniform vec3 uBboxExtent;   // bboxMax - bboxMin
uniform mat4 uModelView;    // view · operator
uniform mat4 uProjection;
uniform float uNear;
uniform vec2 uViewport;     // drawing-buffer size in pixels
uniform float uMaxPointSize;

flat out vec3 vCenter;      // view space
flat out float vRadius;
flat out vec3 vColor;

// Range of a / -z over the circle of radius r centred at (a, z), seen from the origin (z < 0).
vec2 tangentRange(float a, float z, float r) {
  float t = sqrt(max(a * a + z * z - r * r, 0.0));
  vec2 v1 = vec2(a * t - z * r, a * r + z * t);
  vec2 v2 = vec2(a * t + z * r, z * t - a * r);
  float k1 = v1.x / -v1.y;
  float k2 = v2.x / -v2.y;
  return vec2(min(k1, k2), max(k1, k2));
}

void cull() {
  gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // outside the clip volume: no fragments
  gl_PointSize = 1.0;
}

void main() {
  vec3 c = (uModelView * vec4(uBboxMin + aPosition * uBboxExtent, 1.0)).xyz;
  float r = aRadius;
  vCenter = c;
  vRadius = r;
  vColor = aColor.rgb;
  if (r <= 0.0 || c.z - r > -uNear) {
    cull(); // wholly before the near plane
    return;
  }
  vec2 lo = vec2(-1.0);
  vec2 hi = vec2(1.0);
  float zFront = min(c.z + r, -uNear);
#ifdef PERSPECTIVE
  if (c.z + r < -uNear) {
    vec2 scale = vec2(uProjection[0][0], uProjection[1][1]);
    vec2 offset = vec2(uProjection[2][0], uProjection[2][1]);
    vec2 kx = tangentRange(c.x, c.z, r);
    vec2 ky = tangentRange(c.y, c.z, r);
    lo = vec2(kx.x, ky.x) * scale - offset;
    hi = vec2(kx.y, ky.y) * scale - offset;
  } else {
    // The sphere crosses the near plane: cover the viewport, unless it lies wholly outside one
    // of the four side planes of the frustum (spheres beside the eye).
    float sx = uProjection[0][0], ox = uProjection[2][0], sy = uProjection[1][1], oy = uProjection[2][1];
    vec3 nl = vec3(sx, 0.0, ox - 1.0), nr = vec3(-sx, 0.0, -ox - 1.0);
    vec3 nb = vec3(0.0, sy, oy - 1.0), nt = vec3(0.0, -sy, -oy - 1.0);
    if (dot(nl, c) < -r * length(nl) || dot(nr, c) < -r * length(nr) || dot(nb, c) < -r * length(nb) || dot(nt, c) < -r * length(nt)) {
      cull();
      return;
    }
  }
  float zNdc = (uProjection[2][2] * zFront + uProjection[3][2]) / -zFront;
#else
  vec2 scale = vec2(uProjection[0][0], uProjection[1][1]);
  vec2 offset = vec2(uProjection[3][0], uProjection[3][1]);
  lo = (c.xy - r) * scale + offset;
  hi = (c.xy + r) * scale + offset;
  float zNdc = uProjection[2][2] * zFront + uProjection[3][2];
#endif
  // The primitive sits at the sphere's front point (gl_FragDepth replaces it per fragment).
  zNdc = clamp(zNdc, -1.0, 1.0);
  if (any(lessThan(hi, vec2(-1.0))) || any(greaterThan(lo, vec2(1.0)))) {
    cull(); // off screen
    return;
  }
#ifdef POINTS
  // Points are clipped by their centre, so keep the centre on screen and grow the square to
  // still cover the whole box.
  vec2 centre = clamp(0.5 * (lo + hi), vec2(-1.0), vec2(1.0));
  vec2 halfPx = max(hi - centre, centre - lo) * 0.5 * uViewport;
  gl_PointSize = min(2.0 * max(halfPx.x, halfPx.y) + 1.0, uMaxPointSize); // +1: a pixel of margin for rounding
  gl_Position = vec4(centre, zNdc, 1.0);
#else
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(mix(lo, hi, corner), zNdc, 1.0);
#endif
}
