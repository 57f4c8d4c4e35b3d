import { describe, expect, it } from 'vitest';
import { OrbitCamera, CameraParseError } from '../src/camera.ts';
import { mat4Multiply, mat4TransformPoint } from '../src/math/mat4.ts';

function project(cam: OrbitCamera, p: [number, number, number], w = 400, h = 300): [number, number, number] {
  const v = cam.viewState(w, h);
  const m = mat4Multiply(v.projection, v.view);
  const x = m[0]! * p[0] + m[4]! * p[1] + m[8]! * p[2] + m[12]!;
  const y = m[1]! * p[0] + m[5]! * p[1] + m[9]! * p[2] + m[13]!;
  const z = m[2]! * p[0] + m[6]! * p[1] + m[10]! * p[2] + m[14]!;
  const ww = m[3]! * p[0] + m[7]! * p[1] + m[11]! * p[2] + m[15]!;
  return [x / ww, y / ww, z / ww];
}

describe('OrbitCamera', () => {
  it('fit puts the box centre at the screen centre and the bounding sphere inside the view', () => {
    const cam = new OrbitCamera();
    cam.spin([0.3, 1, 0.2], 0.7);
    cam.fit([-10, 0, 5], [30, 20, 9], 400 / 300);
    const c = project(cam, [10, 10, 7]);
    expect(Math.abs(c[0])).toBeLessThan(1e-5);
    expect(Math.abs(c[1])).toBeLessThan(1e-5);
    // Every box corner projects inside NDC [-1, 1] and between near and far.
    for (let k = 0; k < 8; k++) {
      const p: [number, number, number] = [k & 1 ? 30 : -10, k & 2 ? 20 : 0, k & 4 ? 9 : 5];
      const q = project(cam, p);
      for (const v of q) expect(Math.abs(v)).toBeLessThanOrEqual(1);
    }
  });

  it('view and viewInverse are inverse, eye is the camera position', () => {
    const cam = new OrbitCamera();
    cam.target = [1, 2, 3];
    cam.distance = 50;
    cam.rotate(40, -25);
    const v = cam.viewState(256, 256);
    const eyeInView = mat4TransformPoint(v.view, v.eye);
    for (const x of eyeInView) expect(Math.abs(x)).toBeLessThan(1e-4);
    const t = mat4TransformPoint(v.view, cam.target);
    expect(t[0]).toBeCloseTo(0, 4);
    expect(t[1]).toBeCloseTo(0, 4);
    expect(t[2]).toBeCloseTo(-50, 4);
    const id = mat4Multiply(v.view, v.viewInverse);
    for (let i = 0; i < 16; i++) expect(id[i]).toBeCloseTo(i % 5 === 0 ? 1 : 0, 5);
  });

  it('rotate drags the scene with the pointer', () => {
    const cam = new OrbitCamera();
    cam.distance = 20;
    const before = project(cam, [5, 0, 0]);
    cam.rotate(10, 0); // pointer moves right: a point right of the target moves towards the viewer, still right
    const right = project(cam, [0, 0, 5]);
    expect(right[0]).toBeGreaterThan(0);
    expect(before[0]).toBeGreaterThan(0);
  });

  it('pan moves the scene with the pointer and zoom changes the distance', () => {
    const cam = new OrbitCamera();
    cam.distance = 20;
    cam.viewState(100, 100);
    const a = project(cam, [0, 0, 0], 100, 100);
    cam.pan(10, 0);
    const b = project(cam, [0, 0, 0], 100, 100);
    expect(b[0]).toBeGreaterThan(a[0]);
    expect((b[0] - a[0]) * 50).toBeCloseTo(10, 3); // 10 pixels at the target's depth
    cam.zoom(2);
    expect(cam.distance).toBeCloseTo(10);
  });

  it('toString is URL-safe and round-trips exactly', () => {
    const cam = new OrbitCamera();
    cam.fit([-123.4567, 0, 1e-3], [456.789, 12, 99]);
    cam.rotate(123, 45);
    cam.pan(3, -7);
    cam.perspective = false;
    const s = cam.toString();
    expect(s).toMatch(/^[0-9a-z._-]+$/);
    expect(new URLSearchParams({ camera: s }).toString()).toBe(`camera=${s}`);
    const back = OrbitCamera.fromString(s);
    expect(back.toString()).toBe(s);
    expect(back.perspective).toBe(false);
    const v1 = cam.viewState(512, 512), v2 = back.viewState(512, 512);
    back.setSceneBounds([-123.4567, 0, 1e-3], [456.789, 12, 99]);
    for (let i = 0; i < 16; i++) expect(v2.view[i]).toBeCloseTo(v1.view[i]!, 3);
  });

  it('fromString rejects malformed strings', () => {
    expect(() => OrbitCamera.fromString('nope')).toThrow(CameraParseError);
    expect(() => OrbitCamera.fromString('c1_1_2_3_x_0_0_0_1_40_p')).toThrow(/not a number/);
    expect(() => OrbitCamera.fromString('c1_1_2_3_-5_0_0_0_1_40_p')).toThrow(/distance/);
    expect(() => OrbitCamera.fromString('c1_1_2_3_5_0_0_0_1_40_q')).toThrow(/projection/);
  });
});
