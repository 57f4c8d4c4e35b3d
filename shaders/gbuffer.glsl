// Fragment outputs shared by every surface shader (impostor, grid, mesh). With DEFERRED the
// surface goes to the G-buffer in one draw (drawBuffers): location 0 = albedo (RGBA8), location 1 =
// view-space normal xyz + linear view depth (RGBA16F; depth 0 marks the background). Without it,
// a single colour output for forward Blinn-Phong.
#ifdef DEFERRED
layout(location = 0) out vec4 gAlbedo;
layout(location = 1) out vec4 gNormalDepth;
void writeGBuffer(vec3 albedo, vec3 normalView, float viewDepth) {
  gAlbedo = vec4(albedo, 1.0);
  gNormalDepth = vec4(normalize(normalView), viewDepth);
}
#else
out vec4 fragColor;
#endif
