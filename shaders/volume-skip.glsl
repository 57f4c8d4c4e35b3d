// Empty-space skipping: RG8 occupancy cells of uCellSize^3 level-0 voxels hold the (min, max) u8
// value reachable by samples inside; uRangeOpacity (R8, 256 × 256) holds the transfer
// function's largest alpha over [min, max]. min > max marks a cell with nothing resident.
uniform highp sampler3D uOccupancy;
uniform highp sampler2D uRangeOpacity;
uniform float uCellSize;
uniform ivec3 uCellDims;

// (min, max) of a cell as u8 integers.
ivec2 cellRange(ivec3 cell) {
  vec2 mm = texelFetch(uOccupancy, clamp(cell, ivec3(0), uCellDims - 1), 0).rg;
  return ivec2(mm * 255.0 + 0.5);
}

// True when a cell contributes nothing: transparent over its range (TF), or unable to raise the
// running maximum `mipMax` (MIP, value in [0, 1]).
bool cellEmpty(ivec3 cell, float mipMax) {
  ivec2 r = cellRange(cell);
  if (r.x > r.y) return true;
#ifdef MODE_MIP
  return float(r.y) / 255.0 <= mipMax;
#else
  return texelFetch(uRangeOpacity, r, 0).r == 0.0;
#endif
}

// Ray parameter where the ray leaves a cell.
float cellExit(ivec3 cell, vec3 ro, vec3 invDir) {
  vec3 lo = vec3(cell) * uCellSize;
  vec3 hi = lo + uCellSize;
  vec3 t1 = (lo - ro) * invDir;
  vec3 t2 = (hi - ro) * invDir;
  vec3 tm = max(t1, t2);
  return min(tm.x, min(tm.y, tm.z));
}
