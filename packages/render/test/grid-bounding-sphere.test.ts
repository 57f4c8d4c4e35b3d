import { describe, expect, it } from 'vitest';
import { gridBoundingSphere } from '../src/grid-bounding-sphere.ts';
import { randomScene } from './random-scene.ts';

/** World position of atom i as the packed spheres dequantize it. */
function atomAt(scene: ReturnType<typeof randomScene>, i: number): [number, number, number] {
  const b0 = scene.bboxMin, b1 = scene.bboxMax;
  return [0, 1, 2].map((a) => b0[a]! + (scene.positions[3 * i + a]! * (b1[a]! - b0[a]!)) / 65535) as [number, number, number];
}

describe('gridBoundingSphere', () => {
  it('holds every atom sphere, in grid-local coordinates, whatever the grid origin', () => {
    for (const [seed, origin] of [[1, [0, 0, 0]], [2, [-40, 12.5, 300]], [3, [1000, -2000, 5]]] as const) {
      const scene = randomScene(3000, seed, [-20 + origin[0], 5 + origin[1], 100 + origin[2]], [35 + origin[0], 60 + origin[1], 130 + origin[2]]);
      const [cx, cy, cz, r] = gridBoundingSphere(scene, origin);
      let tightest = Infinity;
      for (let i = 0; i < scene.atomCount; i++) {
        const p = atomAt(scene, i);
        const d = Math.hypot(p[0] - origin[0] - cx, p[1] - origin[1] - cy, p[2] - origin[2] - cz);
        tightest = Math.min(tightest, r - (d + scene.radii[i]!));
      }
      expect(tightest).toBeGreaterThan(0);
      // Not needlessly loose: within the margin of the farthest atom surface (the atoms fill the box).
      expect(tightest).toBeLessThan(0.02 + 1e-4 * r + 0.5);
    }
  });

  it('is centred on the quantization box and reaches the farthest atom surface, not the box corner', () => {
    const scene = randomScene(2, 7, [0, 0, 0], [10, 20, 30]);
    scene.positions.set([0, 0, 0, 32768, 32768, 32768]); // one atom at the box corner, one near the middle
    scene.radii.set([1, 3]);
    const [cx, cy, cz, r] = gridBoundingSphere(scene, [0, 0, 0]);
    expect([cx, cy, cz]).toEqual([5, 10, 15]);
    const corner = Math.hypot(5, 10, 15);
    // The largest radius (3) is added to the farthest centre: the packed radii are quantized to at most it.
    expect(r).toBeGreaterThanOrEqual(corner + 3);
    expect(r).toBeLessThan(corner + 3 + 0.01 + 2e-4 * r);
  });

  it('gives a zero-size sphere (plus margin) for an empty scene', () => {
    const scene = randomScene(0, 1, [0, 0, 0], [1, 1, 1]);
    expect(gridBoundingSphere(scene, [0, 0, 0])[3]).toBeCloseTo(0.01, 6);
  });
});
