// Grid ray caster, WebGL 1.0 (GLSL ES 1.00), after Mwalongo et al. 2014.
//
// Per fragment: a ray through the pixel, clipped to the grid box and the near plane, walks the
// uniform grid cell by cell (Amanatides & Woo). The atoms listed in a cell are intersected with
// the ray; a hit counts only if it lies within the cell's own t-range (a sphere listed here may be
// hit first in a later cell, behind a sphere listed only there). The first cell with a hit ends
// the walk; a ray leaving the box without a hit is discarded. Blinn-Phong shading, depth written
// with EXT_frag_depth when available.
//
// Data (no 3D/integer textures, no texelFetch in WebGL 1.0): four 2D textures read with NEAREST
// filtering at texel centres; see packages/grid/src/gridPacking.ts for the byte layouts.
//   uCells     RGBA32F, two cells per texel: (start, count) of cell 2t in .rg, of cell 2t+1 in .ba
//   uAtomList  RGBA32F, four atom indices per texel (entry e in component e mod 4 of texel e / 4)
//   uAtoms     RGBA32F, (x, y, z, radius) per atom, world space
//   uColors    RGBA8, colour per atom
// All indices are floats holding exact integers (< 2^24); texture widths are powers of two, so
// the divisions in texAddr are exact.
//
// Defines (GLSL ES 1.00 loops need constant bounds; both loops `break` early):
//   MAX_STEPS     cells a ray can visit: nx + ny + nz
//   MAX_PER_CELL  largest atom count of a cell
//   PERSPECTIVE   perspective projection (otherwise orthographic)
//   FRAG_DEPTH    EXT_frag_depth is available
#ifdef FRAG_DEPTH
#extension GL_EXT_frag_depth : enable
#endif
precision highp float;

#include "lighting.glsl"
#include "ray-sphere.glsl"

uniform sampler2D uCells;
uniform sampler2D uAtomList;
uniform sampler2D uAtoms;
uniform sampler2D uColors;
uniform vec2 uCellsSize;     // texture sizes in texels (width, height)
uniform vec2 uAtomListSize;
uniform vec2 uAtomsSize;
uniform vec2 uColorsSize;

uniform vec3 uGridOrigin;
uniform vec3 uCellSize;
uniform vec3 uDims;          // nx, ny, nz as floats

uniform mat4 uView;
uniform mat4 uProjection;
uniform vec3 uEye;           // camera position, world
uniform vec3 uForward;       // camera viewing direction, world, normalized
uniform float uNear;
uniform vec3 uLightDir;      // view space, towards the light

varying vec3 vWorld;

// Address translation: linear texel index → texture coordinate of the texel centre.
vec2 texAddr(float index, vec2 size) {
  float row = floor((index + 0.5) / size.x);
  float col = index - row * size.x;
  return (vec2(col, row) + 0.5) / size;
}

// (start, count) of cell `id` = ix + nx (iy + ny iz).
vec2 cellRange(float id) {
  float texel = floor(id * 0.5);
  vec4 c = texture2D(uCells, texAddr(texel, uCellsSize));
  return id - 2.0 * texel < 0.5 ? c.rg : c.ba;
}

// Atom index stored at position `entry` of the concatenated atom list.
float atomListEntry(float entry) {
  float texel = floor(entry * 0.25);
  vec4 v = texture2D(uAtomList, texAddr(texel, uAtomListSize));
  return dot(v, vec4(equal(vec4(entry - 4.0 * texel), vec4(0.0, 1.0, 2.0, 3.0))));
}

void main() {
  // The ray, and the nearest t the near plane allows.
#ifdef PERSPECTIVE
  vec3 o = uEye;
  vec3 d = normalize(vWorld - uEye);
  float tMin = uNear / max(dot(d, uForward), 1e-6);
#else
  vec3 d = uForward;
  vec3 o = vWorld - d * dot(vWorld - uEye, d); // on the plane through the eye
  float tMin = max(uNear, 0.0);
#endif

  // Clip to the grid box (slab test). A zero direction component becomes a tiny one of the same
  // kind so that every division stays finite.
  vec3 stepDir = sign(d);
  stepDir += 1.0 - abs(stepDir);                       // 0 → +1
  vec3 invD = 1.0 / (stepDir * max(abs(d), vec3(1e-12)));
  vec3 boxMax = uGridOrigin + uDims * uCellSize;
  vec3 ta = (uGridOrigin - o) * invD;
  vec3 tb = (boxMax - o) * invD;
  vec3 tNear3 = min(ta, tb);
  vec3 tFar3 = max(ta, tb);
  float tExit = min(min(tFar3.x, tFar3.y), tFar3.z);
  float tCell = max(max(max(tNear3.x, tNear3.y), tNear3.z), tMin);
  if (tCell > tExit) discard;

  // Amanatides & Woo set-up: the entry cell, the t of the next cell face per axis, the t
  // between faces.
  vec3 entry = o + d * tCell;
  vec3 cell = clamp(floor((entry - uGridOrigin) / uCellSize), vec3(0.0), uDims - 1.0);
  vec3 tNext = (uGridOrigin + (cell + max(stepDir, 0.0)) * uCellSize - o) * invD;
  vec3 tDelta = uCellSize * abs(invD);
  // Cell t-ranges widened by a millionth of a cell against rounding at cell faces.
  float eps = 1e-6 * max(max(uCellSize.x, uCellSize.y), uCellSize.z);

  float bestT = 1e30;
  float bestAtom = -1.0;
  vec4 bestSphere = vec4(0.0);
  for (int s = 0; s < MAX_STEPS; s++) {
    float tCellExit = min(min(min(tNext.x, tNext.y), tNext.z), tExit);
    vec2 span = cellRange(cell.x + uDims.x * (cell.y + uDims.y * cell.z));
    for (int k = 0; k < MAX_PER_CELL; k++) {
      if (float(k) >= span.y) break;
      float atom = atomListEntry(span.x + float(k));
      vec4 sphere = texture2D(uAtoms, texAddr(atom, uAtomsSize));
      float t = raySphere(o, d, sphere.xyz, sphere.w);
      if (t >= tCell - eps && t <= tCellExit + eps && t < bestT) {
        bestT = t;
        bestAtom = atom;
        bestSphere = sphere;
      }
    }
    if (bestAtom >= 0.0 || tCellExit >= tExit) break;   // early termination / left the box
    // Step into the neighbour across the nearest face.
    if (tNext.x <= tNext.y && tNext.x <= tNext.z) {
      cell.x += stepDir.x; tCell = tNext.x; tNext.x += tDelta.x;
      if (cell.x < 0.0 || cell.x >= uDims.x) break;
    } else if (tNext.y <= tNext.z) {
      cell.y += stepDir.y; tCell = tNext.y; tNext.y += tDelta.y;
      if (cell.y < 0.0 || cell.y >= uDims.y) break;
    } else {
      cell.z += stepDir.z; tCell = tNext.z; tNext.z += tDelta.z;
      if (cell.z < 0.0 || cell.z >= uDims.z) break;
    }
  }
  if (bestAtom < 0.0) discard;

  vec3 p = o + d * bestT;
  vec3 pView = (uView * vec4(p, 1.0)).xyz;
  vec3 nView = normalize((uView * vec4(p - bestSphere.xyz, 0.0)).xyz);
#ifdef PERSPECTIVE
  vec3 v = normalize(-pView);
#else
  vec3 v = vec3(0.0, 0.0, 1.0);
#endif
  vec3 base = texture2D(uColors, texAddr(bestAtom, uColorsSize)).rgb;
  gl_FragColor = vec4(blinnPhong(base, nView, v, uLightDir), 1.0);
#ifdef FRAG_DEPTH
  vec4 clip = uProjection * vec4(pView, 1.0);
  gl_FragDepthEXT = 0.5 * clip.z / clip.w + 0.5;
#endif
}
