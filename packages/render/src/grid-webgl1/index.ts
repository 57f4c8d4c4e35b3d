export { GridWebGL1Renderer, gridLoopBounds } from './grid-webgl1-renderer.ts';
export type { GridWebGL1Options, GridLoopBounds } from './grid-webgl1-renderer.ts';
