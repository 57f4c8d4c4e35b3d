import { describe, expect, it } from 'vitest';
import { boxInstanceBounds, distanceToInstanceBox } from '../src/instance-bounds.ts';
import type { SceneData } from '../src/scene-renderer.ts';

/** A scene of `n` atoms spread over the quantization box, one group with the given 3×4 row-major operators. */
function scene(n: number, bboxMin: [number, number, number], bboxMax: [number, number, number], operators: number[]): SceneData {
  const positions = new Uint16Array(3 * n);
  let seed = 7;
  for (let i = 0; i < positions.length; i++) {
    seed = (seed * 1103515245 + 12345) >>> 0;
    positions[i] = seed % 65536;
  }
  positions.set([0, 0, 0, 65535, 65535, 65535], 0); // two atoms on opposite corners
  return { atomCount: n, bboxMin, bboxMax, positions, radii: new Float32Array(n).fill(1.5), colors: new Uint8Array(4 * n), groups: [{ start: 0, count: n, operators: new Float32Array(operators) }] };
}

function worldCentres(s: SceneData, op: number): number[][] {
  const m = s.groups[0]!.operators.subarray(12 * op, 12 * op + 12);
  const out: number[][] = [];
  for (let i = 0; i < s.atomCount; i++) {
    const p = [0, 1, 2].map((a) => s.bboxMin[a]! + (s.positions[3 * i + a]! / 65535) * (s.bboxMax[a]! - s.bboxMin[a]!));
    out.push([0, 1, 2].map((r) => m[4 * r]! * p[0]! + m[4 * r + 1]! * p[1]! + m[4 * r + 2]! * p[2]! + m[4 * r + 3]!));
  }
  return out;
}

describe('boxInstanceBounds boxes', () => {
  const c = Math.cos(0.7), sn = Math.sin(0.7);
  const ops = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, /* rotation about z + shift */ c, -sn, 0, 40, sn, c, 0, -25, 0, 0, 1, 300];
  const s = scene(500, [-50, -20, -10], [70, 20, 10], ops);
  const b = boxInstanceBounds(s, 1.5);

  it('holds every atom centre of every instance', () => {
    expect(b.boxes).toBeDefined();
    for (let k = 0; k < 2; k++) {
      for (const p of worldCentres(s, k)) {
        for (let a = 0; a < 3; a++) {
          expect(p[a]!).toBeGreaterThanOrEqual(b.boxes![6 * k + a]! - 1e-3);
          expect(p[a]!).toBeLessThanOrEqual(b.boxes![6 * k + 3 + a]! + 1e-3);
        }
      }
    }
    // the identity instance's box is the quantization box itself
    expect(Array.from(b.boxes!.subarray(0, 6))).toEqual([-50, -20, -10, 70, 20, 10]);
  });

  it('distance to the box is a lower bound on the distance to the nearest atom centre, and tighter than the sphere', () => {
    const eyes = [[0, 0, 200], [400, -300, 50], [40, -25, 300], [10, 5, 0]];
    for (const eye of eyes) {
      for (let k = 0; k < 2; k++) {
        const nearest = Math.min(...worldCentres(s, k).map((p) => Math.hypot(p[0]! - eye[0]!, p[1]! - eye[1]!, p[2]! - eye[2]!)));
        expect(distanceToInstanceBox(b.boxes!, k, eye)).toBeLessThanOrEqual(nearest + 1e-3);
      }
    }
    // a flat box seen face-on: the sphere bound says "nearly touching", the box says 190 Å away
    const eye = [10, 0, 200];
    const sphere = Math.hypot(b.spheres[0]! - eye[0]!, b.spheres[1]! - eye[1]!, b.spheres[2]! - eye[2]!) - b.spheres[3]!;
    expect(distanceToInstanceBox(b.boxes!, 0, eye)).toBeCloseTo(190, 3);
    expect(sphere).toBeLessThan(150);
    // inside the box: 0
    expect(distanceToInstanceBox(b.boxes!, 0, [0, 0, 0])).toBe(0);
  });
});
