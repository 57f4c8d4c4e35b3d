/** Consistency checks on SceneData, shared by the renderers: fail early with a clear message. */
import type { SceneData } from './scene-renderer.ts';

export function validateScene(scene: SceneData, who: string): void {
  const n = scene.atomCount;
  if (!Number.isInteger(n) || n < 0) throw new Error(`${who}: atomCount ${n} is not a non-negative integer`);
  if (scene.positions.length < 3 * n) throw new Error(`${who}: positions has ${scene.positions.length} values, need ${3 * n} (3 per atom)`);
  if (scene.radii.length < n) throw new Error(`${who}: radii has ${scene.radii.length} values, need ${n}`);
  validateColors(scene, scene.colors, who);
  for (const [i, g] of scene.groups.entries()) {
    if (g.start < 0 || g.count < 0 || g.start + g.count > n) throw new Error(`${who}: group ${i} [${g.start}, ${g.start + g.count}) is outside the ${n} atoms`);
    if (g.operators.length % 12 !== 0) throw new Error(`${who}: group ${i} has ${g.operators.length} operator floats, not a multiple of 12`);
  }
}

/** A new frame's positions for the scene's atoms and a finite, non-inverted quantization box. */
export function validatePositions(scene: SceneData, positions: Uint16Array, bboxMin: ArrayLike<number>, bboxMax: ArrayLike<number>, who: string): void {
  if (positions.length < 3 * scene.atomCount) {
    throw new Error(`${who}: updatePositions got ${positions.length} values for ${scene.atomCount} atoms (need ${3 * scene.atomCount}, 3 per atom)`);
  }
  for (let a = 0; a < 3; a++) {
    const lo = bboxMin[a]!, hi = bboxMax[a]!;
    if (!Number.isFinite(lo) || !Number.isFinite(hi) || hi < lo) throw new Error(`${who}: quantization box axis ${a} [${lo}, ${hi}] is not a finite interval`);
  }
}

export function validateColors(scene: SceneData, colors: Uint8Array, who: string): void {
  if (colors.length < 4 * scene.atomCount) throw new Error(`${who}: colors has ${colors.length} bytes, need ${4 * scene.atomCount} (RGBA per atom)`);
}

/** Number of atoms the scene draws (each group once per operator). */
export function drawnAtomCount(scene: SceneData): number {
  let n = 0;
  for (const g of scene.groups) n += g.count * (g.operators.length / 12);
  return n;
}
