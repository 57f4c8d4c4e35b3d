/** Volume placement: the affine → box matrix of the ray marcher, and depth → ray distance. */
import { describe, expect, it } from 'vitest';
import { OrbitCamera } from '../src/camera.ts';
import { mat4Multiply } from '../src/math/mat4.ts';
import { BrickResidency, boxToWorldFromAffine, chooseVoxelFormat, depthToRayDistance, makeLayout, mat4Invert, transformPoint, u16ToUnitFloat, upsampleBrick } from '../src/volume/core.ts';

const HEX: number[] = [0.9585318, -0.4792659, 0, -73.32768, 0, 0.8301129, 0, -35.69485, 0, 0, 0.9155209, 11.90177];

describe('boxToWorldFromAffine', () => {
  it('voxel i’s centre (box u = i + ½) lands where the affine puts index i, sheared cells included', () => {
    const m = boxToWorldFromAffine(HEX);
    for (const ijk of [[0, 0, 0], [10, 0, 0], [0, 10, 0], [3, 7, 11]]) {
      const want = [0, 1, 2].map((r) => HEX[4 * r]! * ijk[0]! + HEX[4 * r + 1]! * ijk[1]! + HEX[4 * r + 2]! * ijk[2]! + HEX[4 * r + 3]!);
      const got = transformPoint(m, [ijk[0]! + 0.5, ijk[1]! + 0.5, ijk[2]! + 0.5]);
      got.forEach((v, a) => expect(v).toBeCloseTo(want[a]!, 4));
    }
  });

  it('refuses a matrix that is not 12 finite numbers', () => {
    expect(() => boxToWorldFromAffine([1, 2, 3])).toThrow(/12 finite numbers/);
    expect(() => boxToWorldFromAffine([...HEX.slice(0, 11), NaN])).toThrow(/12 finite numbers/);
  });
});

describe('depthToRayDistance', () => {
  for (const perspective of [true, false]) {
    it(`${perspective ? 'perspective' : 'orthographic'}: the window depth of a point gives its distance along the box-space ray`, () => {
      const cam = new OrbitCamera();
      cam.perspective = perspective;
      cam.fit([-80, -40, 10], [10, 20, 65], 4 / 3);
      cam.rotate(40, -25);
      const [w, h] = [640, 480];
      const view = cam.viewState(w, h);
      const boxToWorld = boxToWorldFromAffine(HEX);
      const voxelToClip = mat4Multiply(mat4Multiply(view.projection, view.view), boxToWorld);
      const clipToVoxel = mat4Invert(voxelToClip);
      const worldToBox = mat4Invert(boxToWorld);
      for (const world of [[-30, -5, 40], [-60, 10, 20], [0, -30, 60]]) {
        const target = transformPoint(worldToBox, world);
        const ndc = transformPoint(voxelToClip, target);
        const frag: [number, number] = [((ndc[0] + 1) / 2) * w, ((ndc[1] + 1) / 2) * h];
        const d = (ndc[2] + 1) / 2;
        expect(d).toBeGreaterThan(0);
        expect(d).toBeLessThan(1);
        // The ray as volume.frag builds it: from the eye (perspective) or from far behind along the view direction.
        let ro: number[];
        let dir: number[];
        if (perspective) {
          ro = transformPoint(worldToBox, view.eye);
          dir = target.map((v, a) => v - ro[a]!);
        } else {
          const fw = [-view.viewInverse[8]!, -view.viewInverse[9]!, -view.viewInverse[10]!];
          const f = [0, 1, 2].map((r) => worldToBox[r]! * fw[0]! + worldToBox[4 + r]! * fw[1]! + worldToBox[8 + r]! * fw[2]!);
          dir = f;
          ro = target.map((v, a) => v - 500 * f[a]! / Math.hypot(...f));
        }
        const len = Math.hypot(...dir);
        dir = dir.map((v) => v / len);
        const expected = target.reduce((s, v, a) => s + (v - ro[a]!) * dir[a]!, 0);
        expect(depthToRayDistance(d, frag, [w, h], clipToVoxel, ro, dir)).toBeCloseTo(expected, 1);
        // A farther depth stops the ray later; nothing drawn never stops it.
        expect(depthToRayDistance(Math.min(1 - 1e-7, d + 0.001), frag, [w, h], clipToVoxel, ro, dir)).toBeGreaterThan(expected);
      }
      expect(depthToRayDistance(1, [1, 1], [w, h], clipToVoxel, [0, 0, 0], [0, 0, 1])).toBe(Infinity);
    });
  }
});

describe('16-bit voxels', () => {
  it('chooseVoxelFormat: norm16, else filterable R32F, else R16F, else 8 bits', () => {
    const all = { norm16: true, floatLinear: true, halfFloat: true };
    expect(chooseVoxelFormat(8, all)).toBe('r8');
    expect(chooseVoxelFormat(16, all)).toBe('r16-norm');
    expect(chooseVoxelFormat(16, { ...all, norm16: false })).toBe('r32f');
    expect(chooseVoxelFormat(16, { norm16: false, floatLinear: false, halfFloat: true })).toBe('r16f');
    expect(chooseVoxelFormat(16, { norm16: false, floatLinear: false, halfFloat: false })).toBe('r8');
    expect(Array.from(u16ToUnitFloat(Uint16Array.from([0, 32768, 65535])))).toEqual([0, 32768 / 65535, 1].map((v) => Math.fround(v)));
  });

  it('residency plans carry u16 voxels; occupancy keeps the covering u8 range', () => {
    const layout = makeLayout([8, 8, 8], 8);
    const res = new BrickResidency(layout, 'thesis', 4);
    const data = new Uint16Array(512);
    for (let i = 0; i < 512; i++) data[i] = i < 256 ? 1000 : 40000;
    const plan = res.ingest(0, [0, 0, 0], data);
    expect(plan.full[0]!.data).toBeInstanceOf(Uint16Array);
    expect(Array.from(plan.full[0]!.data)).toEqual(Array.from(data));
    // z < 4 is 1000 (u8 3.89 → [3, 4]), z ≥ 4 is 40000 (155.6 → [155, 156]); the 1-voxel margin joins them.
    expect(res.occupancy.rawRange([0, 0, 0])).toEqual([3, 156]);
    expect(upsampleBrick(Uint16Array.from([7, 9]), { min: [0, 0, 0], size: [2, 1, 1] }, 1, { min: [0, 0, 0], size: [4, 1, 1] })).toEqual(Uint16Array.from([7, 7, 9, 9]));
  });
});
