#version 300 es
// Ray casting through a uniform grid (Amanatides-Woo traversal) with ray-sphere tests in each
// non-empty cell. A hit is accepted only when its t lies in the current cell's t-range (a sphere
// reaching into later cells must not hide a nearer sphere there); the first cell with an accepted
// hit ends the ray. Lighting as the impostor renderer (world space here, view space there).
// Defines: PERSPECTIVE (otherwise orthographic), TEX_SHIFT (log2 width of the 2D atom textures, uint literal).
precision highp float;
precision highp int;
precision highp usampler3D;
precision highp usampler2D;

#include "lighting.glsl"
#include "ray-sphere.glsl"

uniform highp usampler3D uCells;    // RG32UI: start into the atom list, count
uniform highp usampler2D uAtomList; // R32UI: atom indices
uniform highp sampler2D uAtoms;     // RGBA32F: world xyz, radius
uniform lowp sampler2D uColors;     // RGBA8
uniform ivec3 uDims;
uniform vec3 uOrigin;
uniform vec3 uCellSize;
uniform int uMaxSteps;
uniform vec3 uEye;           // world
uniform vec3 uForward;       // world viewing direction (orthographic rays)
uniform float uNear;
uniform mat4 uViewProj;
uniform vec3 uLightDirWorld; // towards the light

in vec3 vWorld;
out vec4 fragColor;

ivec2 texAddr(uint i) {
  return ivec2(int(i & ((1u << TEX_SHIFT) - 1u)), int(i >> TEX_SHIFT));
}

void main() {
#ifdef PERSPECTIVE
  vec3 o = uEye;
  vec3 d = normalize(vWorld - uEye);
#else
  vec3 d = uForward;
  vec3 o = vWorld - d * (dot(vWorld - uEye, d) - uNear); // on the near plane
#endif
  // Avoid infinities for axis-parallel rays.
  vec3 dSafe = mix(d, vec3(1e-12), lessThan(abs(d), vec3(1e-12)));
  vec3 inv = 1.0 / dSafe;
  vec3 boxMax = uOrigin + vec3(uDims) * uCellSize;
  vec3 ta = (uOrigin - o) * inv;
  vec3 tb = (boxMax - o) * inv;
  vec3 tn = min(ta, tb);
  vec3 tf = max(ta, tb);
  float tEnter = max(max(tn.x, tn.y), max(tn.z, 0.0));
  float tExit = min(min(tf.x, tf.y), tf.z);
  if (tEnter >= tExit) discard;

  ivec3 cell = clamp(ivec3(floor((o + d * tEnter - uOrigin) / uCellSize)), ivec3(0), uDims - 1);
  ivec3 stp = ivec3(greaterThanEqual(dSafe, vec3(0.0))) * 2 - 1;
  vec3 tMax = (uOrigin + (vec3(cell) + vec3(greaterThan(vec3(stp), vec3(0.0)))) * uCellSize - o) * inv;
  vec3 tDelta = abs(uCellSize * inv);

#ifdef PERSPECTIVE
  float tCell = max(tEnter, uNear / max(dot(d, uForward), 1e-6)); // hits before the near plane are clipped
#else
  float tCell = tEnter;
#endif
  float bestT = 1e30;
  vec4 best = vec4(0.0);
  uint bestAtom = 0u;
  for (int i = 0; i < uMaxSteps; ++i) {
    float tNext = min(min(tMax.x, tMax.y), tMax.z);
    float tEnd = min(tNext, tExit);
    uvec2 sc = texelFetch(uCells, cell, 0).rg;
    for (uint j = 0u; j < sc.y; ++j) {
      uint a = texelFetch(uAtomList, texAddr(sc.x + j), 0).r;
      vec4 s = texelFetch(uAtoms, texAddr(a), 0);
      float t = raySphere(o, d, s.xyz, s.w);
      if (t >= tCell && t <= tEnd && t < bestT) {
        bestT = t;
        best = s;
        bestAtom = a;
      }
    }
    if (bestT < 1e29 || tNext >= tExit) break;
    if (tMax.x <= tMax.y && tMax.x <= tMax.z) {
      cell.x += stp.x;
      tMax.x += tDelta.x;
    } else if (tMax.y <= tMax.z) {
      cell.y += stp.y;
      tMax.y += tDelta.y;
    } else {
      cell.z += stp.z;
      tMax.z += tDelta.z;
    }
    if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, uDims))) break;
    tCell = tNext;
  }
  if (bestT >= 1e29) discard;

  vec3 p = o + bestT * d;
  vec3 n = (p - best.xyz) / best.w;
  vec3 base = texelFetch(uColors, texAddr(bestAtom), 0).rgb;
  fragColor = vec4(blinnPhong(base, n, -d, uLightDirWorld), 1.0);
  vec4 clip = uViewProj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
