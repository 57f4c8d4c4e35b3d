#version 300 es
// Ray casting through a uniform grid (Amanatides-Woo traversal) with ray-sphere tests in each
// non-empty cell. The ray keeps the nearest hit t of every sphere it has tested (after its start)
// and ends in the first cell whose exit lies at or beyond that t: any sphere hit nearer has its
// hit point in a cell already visited, and is listed there. With packed spheres the loop keeps
// the pair (texel) that gave the nearest t, and the sphere is told apart within that pair
// afterwards (the same two tests, so the same t): on SwiftShader one select per pair costs less
// than testing the best cell's pairs again (3J6R assembly 1, one page, frames alternating: a
// median of ~0.87 of the frame time of doing that). The indirect layout keeps only t per cell
// and finds the sphere again among the entries of the cell that gave it. Lighting as the impostor
// renderer (world space here, view space there).
//
// Empty-space skipping: an empty cell (count 0) carries in its start field eight 4-bit codes, one
// per octant of the ray direction (grid-textures.ts): the edge k of a cube of empty cells that
// starts at this cell and grows the way the ray goes, so the ray jumps straight to where it
// leaves that cube (then the DDA restarts there). The same jump serves the direction-free
// chessboard distance the textures start with.
//
// Rays are clipped to the atoms' bounding sphere (grid-bounding-sphere.ts) as well as to the box:
// a pixel whose ray misses it discards at once, and the walk starts where the ray enters it.
//
// Everything is in grid-local coordinates (world minus the grid origin), so the numbers stay
// small and float rounding low however far the structure lies from the world origin.
// Defines: PERSPECTIVE (otherwise orthographic), PACKED_SPHERES (per-cell sphere lists, two
// spheres per texel; otherwise per-atom spheres indexed through the atom list), TEX_SHIFT (log2
// width of the 2D textures, uint literal), DEFERRED (G-buffer outputs, gbuffer.glsl; the normal
// turned into view space by uViewRotation), NO_DEPTH (no gl_FragDepth: nothing after this pass
// reads the depth, and the renderer draws with the depth test off).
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
uniform vec4 uBound;         // grid-local centre and radius of a sphere holding every atom

#ifdef DEFERRED
uniform mat3 uViewRotation;  // world to view
#endif

in vec3 vLocal;

ivec2 texAddr(uint i) {
  return ivec2(int(i & ((1u << TEX_SHIFT) - 1u)), int(i >> TEX_SHIFT));
}

// Near root t of the ray o + t·d with the sphere s (xyz, radius), or 1e30 on a miss or when
// t < tStart; as raySphere (ray-sphere.glsl) but without branches: on SwiftShader both sides of
// a branch are executed for every pixel of a quad, so a branch only adds work. A grazing ray
// (h2 = 0) counts as a miss, which also makes a radius-0 padding sphere one.
float hitT(vec3 o, vec3 d, vec4 s, float tStart) {
  vec3 oc = s.xyz - o;
  float tc = dot(oc, d);
  vec3 perp = oc - tc * d;
  float h2 = s.w * s.w - dot(perp, perp);
  float t = tc - sqrt(max(h2, 0.0));
  return min(h2, t - tStart) > 0.0 ? t : 1e30;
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
float hitPacked(uvec2 w, vec3 qo, vec3 d, float tStart) {
  ivec2 iw = ivec2(w & uvec2(0xffffu));
  vec3 oc = vec3(float(iw.x), float(int(w.x >> 16)), float(iw.y)) * uQuantScale + qo;
  float r = float(int(w.y >> 16)) * uRadiusScale;
  float tc = dot(oc, d);
  vec3 perp = oc - tc * d; // not |oc|² - tc²: both are ~distance², their difference loses the radius
  float h2 = r * r - dot(perp, perp);
  float t = tc - sqrt(max(h2, 0.0));
  return min(h2, t - tStart) > 0.0 ? t : 1e30;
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
  // The bounding sphere's chord (empty when missed: h2 < 0 makes the interval empty).
  vec3 bc = uBound.xyz - o;
  float btc = dot(bc, d);
  vec3 bperp = bc - btc * d;
  float bh2 = uBound.w * uBound.w - dot(bperp, bperp);
  float bh = sqrt(max(bh2, 0.0));
  tEnter = max(tEnter, btc - bh);
  float tExit = min(min(min(tf.x, tf.y), tf.z), bh2 > 0.0 ? btc + bh : -1.0);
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

  // This ray's nibble of the empty cells' distance codes.
  uint octantShift = (uint(dSafe.x < 0.0) + 2u * uint(dSafe.y < 0.0) + 4u * uint(dSafe.z < 0.0)) * 4u;
#ifdef PACKED_SPHERES
  vec3 qo = uQuantOffset - o;
#endif
  float tStart = tCell;
  float bestT = 1e30;
#ifdef PACKED_SPHERES
  uint bestPair = 0u; // the texel of the pair that gave bestT
#else
  uint bestFirst = 0u, bestEnd = 0u; // the atom-list entries of the cell that gave bestT
#endif
  for (int i = 0; i < uMaxSteps; ++i) {
    uvec2 sc = texelFetch(uCells, cell, 0).rg;
    // The ray leaves the cube of cells cell .. cell + stp * k at tJump: k = 0 for a non-empty cell
    // (the cell itself: one DDA step), k = its decoded distance - 1 for an empty one.
    uint code = (sc.x >> octantShift) & 15u;
    uint dist = code < 8u ? code : (2u + (code & 1u)) << ((code >> 1) - 2u);
    int k = sc.y == 0u ? max(int(dist) - 1, 0) : 0;
    vec3 tFace = vec3(cell + stp * k) * faceScale + faceBias;
    float tJump = min(min(tFace.x, tFace.y), tFace.z);
#ifdef PACKED_SPHERES
    // sc.x: first texel of this cell's sphere pairs (0 of them when empty); the second sphere of the
    // last pair is padding (radius 0: never hit) when the count is odd.
    uint end = sc.x + (sc.y > 0u ? (sc.y + 1u) >> 1 : 0u);
    for (uint e = sc.x; e < end; ++e) {
      uvec4 w = texelFetch(uSpheres, texAddr(e), 0);
      float t = min(hitPacked(w.xy, qo, d, tStart), hitPacked(w.zw, qo, d, tStart));
      bestPair = select(bestPair, e, t < bestT);
      bestT = min(bestT, t);
    }
#else
    uint end = sc.x + sc.y;
    float cellT = 1e30;
    for (uint e = sc.x; e < end; ++e) {
      uint a = texelFetch(uAtomList, texAddr(e), 0).r;
      cellT = min(cellT, hitT(o, d, texelFetch(uSpheres, texAddr(a), 0), tStart));
    }
    bool nearer = cellT < bestT;
    bestT = min(bestT, cellT);
    bestFirst = select(bestFirst, sc.x, nearer);
    bestEnd = select(bestEnd, end, nearer);
#endif
    ivec3 next = clamp(ivec3(floor(oCell + dCell * tJump)), cell - k, cell + k);
    cell = next + ivec3(firstAxis(tFace)) * (cell + stp * (k + 1) - next);
    // Done: no nearer hit can follow, or the ray leaves the grid.
    if (any(bvec3(bestT <= min(tJump, tExit), tJump >= tExit, outside(cell)))) break;
  }
  if (bestT >= 1e29) discard;

#ifdef PACKED_SPHERES
  // Which sphere of the pair gave bestT (the nearer of its two, as the loop took their min).
  uvec4 w = texelFetch(uSpheres, texAddr(bestPair), 0);
  bool second = hitPacked(w.zw, qo, d, tStart) < hitPacked(w.xy, qo, d, tStart);
  uint bestEntry = 2u * bestPair + uint(second); // sphere-list entry
  vec4 best = unpackSphere(second ? w.zw : w.xy);
  uint bestAtom = texelFetch(uAtomList, texAddr(bestEntry), 0).r; // entry -> atom
#else
  // The nearest sphere among the entries that gave bestT, with its t.
  uint bestAtom = 0u;
  bestT = 1e30;
  for (uint e = bestFirst; e < bestEnd; ++e) {
    uint a = texelFetch(uAtomList, texAddr(e), 0).r;
    float t = hitT(o, d, texelFetch(uSpheres, texAddr(a), 0), tStart);
    bestAtom = select(bestAtom, a, t < bestT);
    bestT = min(bestT, t);
  }
  if (bestT >= 1e29) discard; // not reached: the same tests found it above
  vec4 best = texelFetch(uSpheres, texAddr(bestAtom), 0);
#endif
  vec3 p = o + bestT * d;
  vec3 n = (p - best.xyz) / best.w;
  vec3 base = texelFetch(uColors, texAddr(bestAtom), 0).rgb;
#ifdef DEFERRED
  writeGBuffer(base, uViewRotation * n, dot(p - uEye, uForward));
#else
  fragColor = vec4(blinnPhong(base, n, -d, uLightDirWorld), 1.0);
#endif
#ifndef NO_DEPTH
  vec4 clip = uViewProj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
#endif
}
