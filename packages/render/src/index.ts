export type { RendererKind, InstanceGroupData, GridData, SceneData, ViewState, DrawResult, DrawOptions, SceneRenderer, SceneOverlay } from './scene-renderer.ts';
export {
  LIGHTING_MODES, AO_PROGRAMS, DEFAULT_LIGHTING, AO_MAX_SAMPLES, BLUR_MAX_RADIUS, LightingError, isLightingMode, mergeLighting,
  type LightingMode, type LightingSettings, type AoProgram,
} from './lighting/lighting-settings.ts';
export { hemisphereKernel, rotationNoise, seededRandom } from './lighting/ssao-kernel.ts';
export { MeshLayer } from './mesh-layer.ts';
export { OrbitCamera, CameraParseError } from './camera.ts';
export { gridArrays } from './grid-arrays.ts';
export { fitPoints, fitPointSets, sceneFitPoints, scenePointSets, worldPointSet, boxFitPoints, FIT_MARGIN, type AffinePointSet, type FitPoints } from './camera-fit.ts';
export { Viewer, type ViewerOptions, type RenderStats } from './viewer.ts';
export { ImpostorRenderer, isSoftwareRenderer, type ImpostorOptions, type ImpostorPrimitive } from './impostor-renderer.ts';
export { GridRenderer } from './grid-renderer.ts';
export { releaseStagedPairs, type StagedPairs } from './grid-textures.ts';
export * from './grid-packing.ts';
export { PolygonRenderer, type PolygonOptions } from './polygon-renderer.ts';
export { createRenderer, registerRenderer, isRendererKind, RENDERER_KINDS, type RendererFactory } from './renderer-registry.ts';
export { type RendererOptions, DEFAULT_BACKGROUND, createWebGL2Context } from './gl-context.ts';
export { buildShaderSource, resolveIncludes, compileProgram, ProgramCache, ShaderError, type Defines, type ProgramInfo } from './shader-source.ts';
export { computeInstanceBounds, boxInstanceBounds, boxWorldBounds, maxAtomRadius, groupLocalSphere, groupLocalBox, sceneWorldBounds, type InstanceBounds } from './instance-bounds.ts';
export { frustumPlanes, sphereInFrustum } from './frustum.ts';
export { validateScene, validatePositions, drawnAtomCount } from './scene-validate.ts';
export * from './math/mat4.ts';
export * from './math/quat.ts';
export * from './math/vec3.ts';
export * from './volume/index.ts';
