#version 300 es
// Ray casting through a uniform grid (Amanatides-Woo traversal) with ray-sphere tests in each
// non-empty cell. A hit is accepted only when its t lies in the current cell's t-range (a sphere
// reaching into later cells must not hide a nearer sphere there); the first cell with an accepted
// hit ends the ray. Lighting as the impostor renderer (world space here, view space there).
//
// Empty-space skipping: an empty cell (count 0) carries in its start field the chessboard
// distance k to the nearest non-empty cell, so the (2k-1)^3 cells centred on it are all empty
// and the ray jumps straight to where it leaves that cube (then the DDA restarts there).
//
// Everything is in grid-local coordinates (world minus the grid origin), so the numbers stay
// small and float rounding low however far the structure lies from the world origin.
// Defines: PERSPECTIVE (otherwise orthographic), PACKED_SPHERES (per-cell sphere lists, two
// spheres per texel; otherwise per-atom spheres indexed through the atom list), TEX_SHIFT (log2
// width of the 2D textures, uint literal), DEFERRED (G-buffer outputs, gbuffer.glsl; the normal
// turned into view space by uViewRotation).
precision highp float;
precision highp int;
precision highp usampler3D;
precision highp usampler2D;

#include "lighting.glsl"
#include "gbuffer.glsl"

uniform highp usampler3D uCells;    // RG32UI: start into the atom list, count (empty: distance, 0)
uniform highp usampler2D uAtomList; // R32UI: atom index per sphere-list entry (PACKED_SPHERES) or atom-list entry
#ifdef PACKED_SPHERES
uniform highp usampler2D uSpheres;  // RGBA32UI: two spheres (qx | qy << 16, qz | qr << 16) per texel
uniform vec3 uQuantOffset;          // grid-local position = uQuantOffset + q * uQuantScale
uniform vec3 uQuantScale;
uniform float uRadiusScale;         // radius = qr * uRadiusScale
#else
uniform highp sampler2D uSpheres;   // RGBA32F: grid-local xyz, radius, per atom
#endif
uniform lowp sampler2D uColors;     // RGBA8
uniform ivec3 uDims;
uniform vec3 uCellSize;
uniform vec3 uInvCellSize;
uniform int uMaxSteps;
uniform vec3 uEye;           // grid-local
uniform vec3 uForward;       // world (= grid-local) viewing direction (orthographic rays)
uniform float uNear;
uniform mat4 uViewProj;      // grid-local to clip
uniform vec3 uLightDirWorld; // towards the light

#ifdef DEFERRED
uniform mat3 uViewRotation;  // world to view
#endif

in vec3 vLocal;

ivec2 texAddr(uint i) {
  return ivec2(int(i & ((1u << TEX_SHIFT) - 1u)), int(i >> TEX_SHIFT));
}

// Near root of the ray o + t·d with the sphere s (xyz, radius), or -1.0 on a miss; as
// raySphere (ray-sphere.glsl) but without branches, which cost more than arithmetic on SwiftShader.
float hitT(vec3 o, vec3 d, vec4 s) {
  vec3 oc = s.xyz - o;
  float tc = dot(oc, d);
  vec3 perp = oc - tc * d;
  float h2 = s.w * s.w - dot(perp, perp);
  return mix(-1.0, tc - sqrt(max(h2, 0.0)), h2 >= 0.0);
}

uint select(uint a, uint b, bool takeB) {
  return a ^ ((a ^ b) & (0u - uint(takeB)));
}

// The axis of the smallest component (x on ties, then y), as the DDA steps.
bvec3 firstAxis(vec3 t) {
  bool x = t.x <= min(t.y, t.z);
  bool y = all(bvec2(!x, t.y <= t.z));
  return bvec3(x, y, !any(bvec2(x, y)));
}

bool outside(ivec3 cell) {
  return any(greaterThanEqual(uvec3(cell), uvec3(uDims)));
}

#ifdef PACKED_SPHERES
// hitT for a packed sphere (two words, see unpackSphere), with qo = uQuantOffset - o precomputed
// per ray: the centre relative to the ray origin is q·scale + qo, one multiply-add per axis, and
// the 16-bit fields convert through int (cheaper than uint on SwiftShader). The loop's hot path:
// with the per-ray DDA constants below, ~10 % of a million-atom frame against unpackSphere + hitT.
float hitPacked(uvec2 w, vec3 qo, vec3 d) {
  ivec2 iw = ivec2(w & uvec2(0xffffu));
  vec3 oc = vec3(float(iw.x), float(int(w.x >> 16)), float(iw.y)) * uQuantScale + qo;
  float r = float(int(w.y >> 16)) * uRadiusScale;
  float tc = dot(oc, d);
  vec3 perp = oc - tc * d; // not |oc|² - tc²: both are ~distance², their difference loses the radius
  float h2 = r * r - dot(perp, perp);
  return mix(-1.0, tc - sqrt(max(h2, 0.0)), h2 >= 0.0);
}

vec4 unpackSphere(uvec2 w) {
  vec3 q = vec3(uvec3(w.x & 0xffffu, w.x >> 16, w.y & 0xffffu));
  return vec4(uQuantOffset + q * uQuantScale, float(w.y >> 16) * uRadiusScale);
}
#endif

void main() {
#ifdef PERSPECTIVE
  vec3 o = uEye;
  vec3 d = normalize(vLocal - uEye);
#else
  vec3 d = uForward;
  vec3 o = vLocal - d * (dot(vLocal - uEye, d) - uNear); // on the near plane
#endif
  // Avoid infinities for axis-parallel rays.
  vec3 dSafe = mix(d, vec3(1e-12), lessThan(abs(d), vec3(1e-12)));
  vec3 inv = 1.0 / dSafe;
  vec3 boxMax = vec3(uDims) * uCellSize;
  vec3 ta = -o * inv;
  vec3 tb = (boxMax - o) * inv;
  vec3 tn = min(ta, tb);
  vec3 tf = max(ta, tb);
  float tEnter = max(max(tn.x, tn.y), max(tn.z, 0.0));
  float tExit = min(min(tf.x, tf.y), tf.z);
#ifdef PERSPECTIVE
  float tCell = max(tEnter, uNear / max(dot(d, uForward), 1e-6)); // hits before the near plane are clipped
#else
  float tCell = tEnter;
#endif
  if (tCell >= tExit) discard;

  // Per ray: the cell of the point at t is floor(oCell + dCell * t), and a cell's exit t per axis
  // is vec3(cell) * faceScale + faceBias: one multiply-add per axis in the loop.
  vec3 oCell = o * uInvCellSize;
  vec3 dCell = d * uInvCellSize;
  ivec3 cell = clamp(ivec3(floor(oCell + dCell * tCell)), ivec3(0), uDims - 1);
  ivec3 stp = ivec3(greaterThanEqual(dSafe, vec3(0.0))) * 2 - 1;
  vec3 upper = vec3(greaterThan(stp, ivec3(0))); // 1 where the ray leaves a cell through its upper face
  vec3 faceScale = uCellSize * inv;
  vec3 faceBias = (upper * uCellSize - o) * inv;

  float bestT = 1e30;
#ifdef PACKED_SPHERES
  vec3 qo = uQuantOffset - o;
#endif
  uint bestEntry = 0u; // PACKED_SPHERES: sphere-list entry; otherwise atom index
  for (int i = 0; i < uMaxSteps; ++i) {
    uvec2 sc = texelFetch(uCells, cell, 0).rg;
    // The ray leaves the cube of cells cell - k .. cell + k at tJump: k = 0 for a non-empty
    // cell (the cell itself: one DDA step), k = distance - 1 for an empty one (all empty).
    int k = sc.y == 0u ? max(int(sc.x) - 1, 0) : 0;
    vec3 tFace = vec3(cell + stp * k) * faceScale + faceBias;
    float tJump = min(min(tFace.x, tFace.y), tFace.z);
    if (sc.y > 0u) {
      float tEnd = min(tJump, tExit);
#ifdef PACKED_SPHERES
      // sc.x: first texel of this cell's sphere pairs; the second sphere of the last pair is
      // padding when the count is odd.
      uint pairs = (sc.y + 1u) >> 1;
      for (uint j = 0u; j < pairs; ++j) {
        uint e = sc.x + j;
        uvec4 w = texelFetch(uSpheres, texAddr(e), 0);
        float t0 = hitPacked(w.xy, qo, d);
        float t1 = hitPacked(w.zw, qo, d);
        bool take0 = all(bvec3(t0 >= tCell, t0 <= tEnd, t0 < bestT));
        bestT = mix(bestT, t0, take0);
        bestEntry = select(bestEntry, 2u * e, take0);
        bool take1 = all(bvec4(t1 >= tCell, t1 <= tEnd, t1 < bestT, 2u * j + 1u < sc.y));
        bestT = mix(bestT, t1, take1);
        bestEntry = select(bestEntry, 2u * e + 1u, take1);
      }
#else
      for (uint j = 0u; j < sc.y; ++j) {
        uint a = texelFetch(uAtomList, texAddr(sc.x + j), 0).r;
        float t = hitT(o, d, texelFetch(uSpheres, texAddr(a), 0));
        bool take = all(bvec3(t >= tCell, t <= tEnd, t < bestT));
        bestT = mix(bestT, t, take);
        bestEntry = select(bestEntry, a, take);
      }
#endif
    }
    ivec3 next = clamp(ivec3(floor(oCell + dCell * tJump)), cell - k, cell + k);
    cell = next + ivec3(firstAxis(tFace)) * (cell + stp * (k + 1) - next);
    // Done: a hit in this cell, or the ray leaves the grid.
    if (any(bvec3(bestT < 1e29, tJump >= tExit, outside(cell)))) break;
    tCell = tJump;
  }
  if (bestT >= 1e29) discard;

#ifdef PACKED_SPHERES
  uvec4 w = texelFetch(uSpheres, texAddr(bestEntry >> 1), 0);
  vec4 best = unpackSphere((bestEntry & 1u) == 0u ? w.xy : w.zw);
  uint bestAtom = texelFetch(uAtomList, texAddr(bestEntry), 0).r; // entry -> atom
#else
  vec4 best = texelFetch(uSpheres, texAddr(bestEntry), 0);
  uint bestAtom = bestEntry;
#endif
  vec3 p = o + bestT * d;
  vec3 n = (p - best.xyz) / best.w;
  vec3 base = texelFetch(uColors, texAddr(bestAtom), 0).rgb;
#ifdef DEFERRED
  writeGBuffer(base, uViewRotation * n, dot(p - uEye, uForward));
#else
  fragColor = vec4(blinnPhong(base, n, -d, uLightDirWorld), 1.0);
#endif
  vec4 clip = uViewProj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
