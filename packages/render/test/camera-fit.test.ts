import { describe, expect, it } from 'vitest';
import { OrbitCamera } from '../src/camera.ts';
import { boxFitPoints, fitPoints, fitPointSets, sceneFitPoints, scenePointSets, worldPointSet } from '../src/camera-fit.ts';
import { mat4Multiply } from '../src/math/mat4.ts';
import type { SceneData } from '../src/scene-renderer.ts';

const W = 400, H = 300;

function ndc(cam: OrbitCamera, p: ArrayLike<number>): [number, number] {
  const v = cam.viewState(W, H);
  const m = mat4Multiply(v.projection, v.view);
  const x = m[0]! * p[0]! + m[4]! * p[1]! + m[8]! * p[2]! + m[12]!;
  const y = m[1]! * p[0]! + m[5]! * p[1]! + m[9]! * p[2]! + m[13]!;
  const w = m[3]! * p[0]! + m[7]! * p[1]! + m[11]! * p[2]! + m[15]!;
  return [x / w, y / w];
}

/** A rod of points along x (60 Å long, 4 Å thick): the case a bounding-sphere fit wastes most. */
function rod(): Float32Array {
  const out: number[] = [];
  for (let i = 0; i <= 60; i++) for (const [dy, dz] of [[0, 0], [2, 0], [0, 2], [-2, -2]]) out.push(i - 30 + 5, dy + 1, dz - 3);
  return new Float32Array(out);
}

describe('fitPoints', () => {
  for (const perspective of [true, false]) {
    it(`${perspective ? 'perspective' : 'orthographic'}: every sphere inside the canvas, the long side nearly touching it, centred`, () => {
      const cam = new OrbitCamera();
      cam.perspective = perspective;
      cam.spin([0.2, 0.1, 1], 0.3);
      const xyz = rod();
      expect(fitPoints(cam, { xyz, radius: 1.5 }, W / H)).toBe(true);
      let maxX = 0, maxY = 0, sx = 0, sy = 0;
      let minX = Infinity, minXv = 0;
      for (let i = 0; i < xyz.length; i += 3) {
        const [x, y] = ndc(cam, xyz.subarray(i, i + 3));
        expect(Math.abs(x)).toBeLessThan(1);
        expect(Math.abs(y)).toBeLessThan(1);
        maxX = Math.max(maxX, Math.abs(x));
        maxY = Math.max(maxY, Math.abs(y));
        sx += x; sy += y;
        if (x < minX) { minX = x; minXv = x; }
      }
      expect(Math.max(maxX, maxY), 'tight: the widest point reaches most of the way to the edge').toBeGreaterThan(0.8);
      expect(minXv).toBeLessThan(-0.6);
      // A bounding-sphere fit of the same box leaves the rod much smaller on screen.
      const loose = new OrbitCamera();
      loose.perspective = perspective;
      loose.rotation = [...cam.rotation];
      loose.fit([-25, -1, -5], [35, 3, -1], W / H);
      let looseMax = 0;
      for (let i = 0; i < xyz.length; i += 3) { const [x, y] = ndc(loose, xyz.subarray(i, i + 3)); looseMax = Math.max(looseMax, Math.abs(x), Math.abs(y)); }
      expect(looseMax).toBeLessThan(Math.max(maxX, maxY));
      expect(Math.abs(sx / (xyz.length / 3))).toBeLessThan(0.2);
      expect(Math.abs(sy / (xyz.length / 3))).toBeLessThan(0.2);
    });
  }

  it('keeps the rotation and leaves the camera alone without points', () => {
    const cam = new OrbitCamera();
    cam.spin([1, 0, 0], 0.5);
    const before = cam.toString();
    expect(fitPoints(cam, { xyz: new Float32Array(0), radius: 1 }, 1)).toBe(false);
    expect(cam.toString()).toBe(before);
    const rot = [...cam.rotation];
    fitPoints(cam, boxFitPoints([0, 0, 0], [10, 20, 30]), 1);
    expect(cam.rotation).toEqual(rot);
  });
});

describe('sceneFitPoints', () => {
  it('applies every instance operator and subsamples evenly under the cap', () => {
    const positions = new Uint16Array([0, 0, 0, 65535, 65535, 65535, 32768, 0, 0]);
    const scene: SceneData = {
      atomCount: 3, bboxMin: [0, 0, 0], bboxMax: [10, 10, 10], positions,
      radii: new Float32Array([1, 2, 1.5]), colors: new Uint8Array(12),
      groups: [{ start: 0, count: 3, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 100, 0, 1, 0, 0, 0, 0, 1, 0]) }],
    } as SceneData;
    const all = sceneFitPoints(scene);
    expect(all.radius).toBe(2);
    expect(all.xyz.length).toBe(18);
    expect(Array.from(all.xyz.subarray(9, 12))).toEqual([100, 0, 0]); // atom 0 under the shifted operator
    expect(all.xyz[15]).toBeCloseTo(105, 3); // atom 2 (x = 5) shifted by 100
    const few = sceneFitPoints(scene, 3);
    expect(few.xyz.length / 3).toBeLessThanOrEqual(4);
    expect(few.xyz.length / 3).toBeGreaterThanOrEqual(2);
  });
});

describe('scenePointSets + fitPointSets', () => {
  function randomScene(): SceneData {
    let seed = 5;
    const next = () => ((seed = (seed * 1664525 + 1013904223) >>> 0) / 4294967296);
    const n = 500;
    const positions = Uint16Array.from({ length: 3 * n }, () => Math.floor(next() * 65536));
    const radii = Float32Array.from({ length: n }, () => 1 + next());
    const rot = (a: number, tx: number) => [Math.cos(a), -Math.sin(a), 0, tx, Math.sin(a), Math.cos(a), 0, 2 * tx, 0, 0, 1, -tx];
    return {
      atomCount: n, bboxMin: [-3, 5, 10], bboxMax: [40, 22, 31], positions, radii, colors: new Uint8Array(4 * n),
      groups: [
        { start: 0, count: 300, operators: new Float32Array([...rot(0, 0), ...rot(1.1, 30), ...rot(2.5, -12)]) },
        { start: 300, count: 200, operators: new Float32Array(rot(0.4, 7)) },
      ],
    } as SceneData;
  }

  it('frames the scene as fitPoints frames sceneFitPoints, perspective and orthographic, subsampled or not', () => {
    const scene = randomScene();
    for (const perspective of [true, false]) {
      for (const cap of [1_000_000, 400]) {
        const a = new OrbitCamera(), b = new OrbitCamera();
        for (const c of [a, b]) { c.perspective = perspective; c.spin([0.3, 1, 0.2], 0.8); }
        const pts = sceneFitPoints(scene, cap);
        const sets = scenePointSets(scene, cap);
        expect(sets.radius).toBe(pts.radius);
        expect(sets.sets.reduce((k, s) => k + Math.ceil((s.end - s.start) / s.step), 0)).toBe(pts.xyz.length / 3);
        expect(fitPoints(a, pts, W / H)).toBe(true);
        expect(fitPointSets(b, sets.sets, sets.radius, W / H)).toBe(true);
        for (let k = 0; k < 3; k++) expect(b.target[k]!).toBeCloseTo(a.target[k]!, 3);
        expect(b.distance / a.distance).toBeCloseTo(1, 5);
      }
    }
  });

  it('world points and box corners join the sets; no points leaves the camera alone', () => {
    const scene = randomScene();
    const sets = scenePointSets(scene);
    const corners = boxFitPoints([-200, 0, 0], [-190, 5, 5]);
    const a = new OrbitCamera(), b = new OrbitCamera();
    const joined = sceneFitPoints(scene);
    const xyz = new Float32Array(joined.xyz.length + corners.xyz.length);
    xyz.set(joined.xyz);
    xyz.set(corners.xyz, joined.xyz.length);
    fitPoints(a, { xyz, radius: joined.radius }, W / H);
    fitPointSets(b, [...sets.sets, worldPointSet(corners.xyz)], sets.radius, W / H);
    for (let k = 0; k < 3; k++) expect(b.target[k]!).toBeCloseTo(a.target[k]!, 3);
    expect(b.distance / a.distance).toBeCloseTo(1, 5);
    const c = new OrbitCamera();
    const before = c.toString();
    expect(fitPointSets(c, [{ ...worldPointSet(new Float32Array(0)) }], 1, 1)).toBe(false);
    expect(c.toString()).toBe(before);
  });
});
