/**
 * Resolution divisor of the first image (1, 2, 3 or 4). The first image is the coarsest brick
 * alone (64³ voxels at most); marching it at full resolution puts 12 or more pixels on each of its
 * voxels on a 1024-pixel canvas, and that frame's cost (300 ms on SwiftShader at 1024×768) was most of
 * the time to first image. Marched at a quarter of the pixels per axis it still has 4 pixels per
 * voxel across the canvas, and the upscaled image looks the same (its voxels are large and
 * trilinear-filtered). The next frames, from the full-size textures, are at full resolution.
 */
export function previewScale(width: number, height: number, previewDims: readonly number[]): number {
  const across = Math.max(...previewDims);
  return Math.max(1, Math.min(4, Math.floor(Math.max(width, height) / (4 * across))));
}
