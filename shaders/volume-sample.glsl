// Sampling the resident volume (u8 voxels as R8, value in [0, 1]) at a point of level-0 voxel
// space p ∈ [0, dims]^3 (voxel i's centre at i + 0.5).
//
// SCHEME_MIP (no upsampling): mip level l of uVolume holds pyramid level l; the texture's base is
// padded to a multiple of 2^L so one normalized coordinate p / base addresses every level. The
// R8UI indirection texture gives the finest resident level per level-0 brick region (255 = none).
// Otherwise (thesis scheme): one full-resolution texture, coarse bricks already upsampled.
uniform highp sampler3D uVolume;
uniform vec3 uTexScale; // 1 / texture base dims
#ifdef SCHEME_MIP
uniform highp usampler3D uResidency;
uniform float uBrickSize;
uniform ivec3 uResidencyDims;
#endif
#ifdef SLABS
// Level 0 in z slabs (volume-textures.ts planSlabs); uVolume's mip l-1 holds level l.
uniform highp sampler3D uSlab0;
uniform highp sampler3D uSlab1;
uniform highp sampler3D uSlab2;
uniform highp sampler3D uSlab3;
uniform vec4 uSlabCore1;  // end of each slab's core (level-0 z); unused slabs: +inf
uniform vec4 uSlabStart;  // first texture plane of each slab
uniform vec4 uSlabSize;   // planes of each slab texture
uniform vec2 uSlabXY;     // level-0 voxels along x and y

float sampleLevel0(vec3 p) {
  vec2 xy = p.xy / uSlabXY;
  if (p.z < uSlabCore1.x) return texture(uSlab0, vec3(xy, (p.z - uSlabStart.x) / uSlabSize.x)).r;
  if (p.z < uSlabCore1.y) return texture(uSlab1, vec3(xy, (p.z - uSlabStart.y) / uSlabSize.y)).r;
  if (p.z < uSlabCore1.z) return texture(uSlab2, vec3(xy, (p.z - uSlabStart.z) / uSlabSize.z)).r;
  return texture(uSlab3, vec3(xy, (p.z - uSlabStart.w) / uSlabSize.w)).r;
}
#endif

#ifdef SCHEME_MIP
// Finest resident level of the brick region holding p (255 = nothing resident yet).
uint residentLevel(vec3 p) {
  ivec3 c = clamp(ivec3(floor(p / uBrickSize)), ivec3(0), uResidencyDims - 1);
  return texelFetch(uResidency, c, 0).r;
}

// The value at p from a given resident level (0 where nothing is resident).
float sampleResident(vec3 p, uint level) {
  if (level == 255u) return 0.0;
#ifdef SLABS
  if (level == 0u) return sampleLevel0(p);
  return textureLod(uVolume, p * uTexScale, float(level) - 1.0).r;
#else
  return textureLod(uVolume, p * uTexScale, float(level)).r;
#endif
}

// Ray parameter where the ray leaves the brick region holding p.
float regionExit(vec3 p, vec3 ro, vec3 invDir) {
  vec3 lo = floor(p / uBrickSize) * uBrickSize;
  vec3 t1 = (lo - ro) * invDir;
  vec3 t2 = (lo + uBrickSize - ro) * invDir;
  vec3 tm = max(t1, t2);
  return min(tm.x, min(tm.y, tm.z));
}
#endif

float sampleVolume(vec3 p) {
#ifdef SCHEME_MIP
  return sampleResident(p, residentLevel(p));
#else
  return texture(uVolume, p * uTexScale).r;
#endif
}
