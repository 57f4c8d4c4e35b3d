#version 300 es
// Volume ray marching in one pass (thesis §6.2.5 plus the future work of chapter 6): rays from
// the eye through the box, entry/exit by slab intersection, a jittered start, MIP or a 1D
// transfer function with opacity correction, optional gradient shading, early ray termination,
// empty-space skipping from the occupancy grid, and a depth input (opaque geometry drawn before
// stops the rays). Defines: MODE_MIP, SCHEME_MIP, PERSPECTIVE, SHADING, JITTER, SKIP, EARLY_EXIT,
// DEPTH_INPUT. Output: premultiplied RGBA (blend ONE, ONE_MINUS_SRC_ALPHA).
precision highp float;
precision highp int;

#include "volume-sample.glsl"
#include "volume-skip.glsl"

in vec3 vVoxel;

uniform vec3 uDims;
uniform vec3 uEyeVoxel;     // perspective: eye in voxel space
uniform vec3 uViewDirVoxel; // orthographic: view direction in voxel space (normalized)
uniform float uStep;        // sample spacing, level-0 voxels
uniform float uJitter;      // JITTER amplitude: 1, or 0 for the first image (whole-voxel steps of the coarsest brick)
#ifdef SCHEME_MIP
uniform float uStepLevelCap; // coarse regions: step at most uStep · 2^cap (the coarsest level)
#endif
uniform highp sampler2D uTransfer; // 256 × 1 RGBA8
uniform vec2 uViewport;
#ifdef SHADING
uniform mat3 uBoxToWorld3;  // linear part of box → world (sheared cells, anisotropic spacing)
uniform mat3 uGradToWorld;  // its inverse transpose: voxel-space gradients → world normals
#endif
#ifdef DEPTH_INPUT
uniform highp sampler2D uDepth;  // depth of opaque geometry, same size as the viewport
uniform mat4 uClipToVoxel;
#endif

out vec4 fragColor;

const int MAX_STEPS = 16384;

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

vec4 transfer(float v) {
  return texture(uTransfer, vec2(v * (255.0 / 256.0) + 0.5 / 256.0, 0.5));
}

vec3 gradientAt(vec3 p) {
  return vec3(
    sampleVolume(p + vec3(1.0, 0.0, 0.0)) - sampleVolume(p - vec3(1.0, 0.0, 0.0)),
    sampleVolume(p + vec3(0.0, 1.0, 0.0)) - sampleVolume(p - vec3(0.0, 1.0, 0.0)),
    sampleVolume(p + vec3(0.0, 0.0, 1.0)) - sampleVolume(p - vec3(0.0, 0.0, 1.0)));
}

void main() {
#ifdef PERSPECTIVE
  vec3 ro = uEyeVoxel;
  vec3 dir = normalize(vVoxel - uEyeVoxel);
#else
  vec3 dir = uViewDirVoxel;
  vec3 ro = vVoxel - dir * (2.0 * length(uDims));
#endif
  vec3 invDir = 1.0 / dir; // ±inf on axis-parallel rays: the slab test still works
  vec3 t1 = (vec3(0.0) - ro) * invDir;
  vec3 t2 = (uDims - ro) * invDir;
  vec3 tmin3 = min(t1, t2);
  vec3 tmax3 = max(t1, t2);
  float tNear = max(max(tmin3.x, tmin3.y), max(tmin3.z, 0.0));
  float tFar = min(tmax3.x, min(tmax3.y, tmax3.z));
#ifdef DEPTH_INPUT
  float d = texelFetch(uDepth, ivec2(gl_FragCoord.xy), 0).r;
  if (d < 1.0) {
    vec4 hit = uClipToVoxel * vec4(vec3(gl_FragCoord.xy / uViewport, d) * 2.0 - 1.0, 1.0);
    tFar = min(tFar, dot(hit.xyz / hit.w - ro, dir));
  }
#endif
  if (tFar <= tNear) discard;

  float t0 = tNear;
#ifdef SHADING
  vec3 dirWorld = normalize(uBoxToWorld3 * dir);
#endif
#ifdef JITTER
  t0 += uStep * uJitter * hash12(gl_FragCoord.xy);
#endif
  // Opacity correction: the transfer function's alpha is per voxel of path length (the step).
  vec4 acc = vec4(0.0);
  float mipMax = 0.0;
  ivec3 lastCell = ivec3(-1);
  bool empty = false;
  float t = t0;
  for (int i = 0; i < MAX_STEPS; i++) {
    if (t > tFar) break;
    vec3 p = ro + t * dir;
#ifdef SKIP
    ivec3 cell = ivec3(floor(p / uCellSize));
    if (cell != lastCell) {
      lastCell = cell;
      empty = cellEmpty(cell, mipMax);
    }
    if (empty) {
      // Jump to the first step of the jittered sequence beyond the cell.
      float tn = t0 + ceil((cellExit(cell, ro, invDir) - t0) / uStep) * uStep;
      t = max(tn, t + uStep);
      lastCell = ivec3(-1);
      continue;
    }
#endif
#ifdef SCHEME_MIP
    // No upsampling: a region resident at level l holds voxels 2^l level-0 voxels wide, so it is
    // sampled 2^l times as far apart (not beyond the region's end): a frame while bricks stream
    // in costs what its resident data needs, not what the full volume would (a coarse frame of a
    // 1024³ volume marched at the level-0 step takes seconds on a software rasterizer). Fully
    // refined, every region is level 0 and the step is uStep everywhere.
    uint level = residentLevel(p);
    float v = sampleResident(p, level);
    float dt = uStep;
    if (level > 0u) {
      float coarse = uStep * exp2(min(float(level), uStepLevelCap));
      dt = max(uStep, min(coarse, regionExit(p, ro, invDir) - t + 0.01));
    }
#else
    float v = sampleVolume(p);
    float dt = uStep;
#endif
#ifdef MODE_MIP
    if (v > mipMax) {
      mipMax = v;
      // A new maximum may make the current cell skippable for the rest of the ray.
      lastCell = ivec3(-1);
#ifdef EARLY_EXIT
      if (mipMax >= 1.0) break;
#endif
    }
#else
    vec4 c = transfer(v);
    if (c.a > 0.0) {
      float a = 1.0 - pow(1.0 - min(c.a, 0.999), dt);
      vec3 rgb = c.rgb;
#ifdef SHADING
      vec3 g = gradientAt(p);
      float gl = length(g);
      if (gl > 1e-4) {
        vec3 n = normalize(uGradToWorld * -g);
        float diffuse = abs(dot(n, -dirWorld));
        rgb *= 0.3 + 0.7 * diffuse;
      }
#endif
      acc.rgb += (1.0 - acc.a) * a * rgb;
      acc.a += (1.0 - acc.a) * a;
#ifdef EARLY_EXIT
      if (acc.a >= 0.99) break;
#endif
    }
#endif
    t += dt;
  }
#ifdef MODE_MIP
  fragColor = vec4(vec3(mipMax), mipMax);
#else
  fragColor = acc;
#endif
}
