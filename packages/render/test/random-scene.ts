import type { SceneData } from '../src/scene-renderer.ts';

/**
 * n atoms at seeded random u16 positions in the quantization box bboxMin..bboxMax, radii cycling
 * through five element radii, one identity group (materialized, as the grid renderer needs).
 */
export function randomScene(n: number, seed: number, bboxMin: [number, number, number], bboxMax: [number, number, number]): SceneData {
  let s = seed;
  const next = () => ((s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32);
  const positions = new Uint16Array(3 * n);
  for (let i = 0; i < 3 * n; i++) positions[i] = Math.floor(next() * 65536);
  const radii = new Float32Array(n);
  for (let i = 0; i < n; i++) radii[i] = [1.2, 1.55, 1.7, 1.8, 1.52][i % 5]!;
  return {
    atomCount: n, bboxMin, bboxMax, positions, radii,
    colors: new Uint8Array(4 * n), groups: [{ start: 0, count: n, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) }],
  };
}
