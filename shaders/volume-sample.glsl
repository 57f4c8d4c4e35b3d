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

float sampleVolume(vec3 p) {
#ifdef SCHEME_MIP
  ivec3 c = clamp(ivec3(floor(p / uBrickSize)), ivec3(0), uResidencyDims - 1);
  uint level = texelFetch(uResidency, c, 0).r;
  if (level == 255u) return 0.0;
  return textureLod(uVolume, p * uTexScale, float(level)).r;
#else
  return texture(uVolume, p * uTexScale).r;
#endif
}
