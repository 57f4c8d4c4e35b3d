/**
 * Orbit camera: the eye sits at `distance` from `target` along the camera's +z axis; `rotation`
 * (camera-to-world, unit quaternion [x, y, z, w]) orients it. Interaction is trackball-style
 * (rotations about view-space axes, so there is no gimbal lock and no "up" constraint).
 *
 * The pose (target, distance, rotation, fov, projection kind) round-trips through a compact,
 * URL-safe string (`toString` / `fromString`): only [0-9a-z.-_] characters, which
 * URLSearchParams leaves unencoded. Numbers keep 7 significant digits, so
 * `fromString(s).toString() === s` and the restored view differs from the original by far less
 * than a pixel. The scene bounds (used only for near/far planes) are not part of the pose.
 */
import type { ViewState } from './scene-renderer.ts';
import { mat4FromBasis, mat4InvertRigid, mat4Ortho, mat4Perspective } from './math/mat4.ts';
import { quatFromAxisAngle, quatMultiply, quatNormalize, quatToBasis, type Quat } from './math/quat.ts';
import { add3, length3, normalize3, scale3, sub3, type Vec3 } from './math/vec3.ts';

const FORMAT_TAG = 'c1';
const DEFAULT_FOV = (40 * Math.PI) / 180;
/** Direction towards the light in view space: above, left of and behind the viewer. */
const DEFAULT_LIGHT: Vec3 = normalize3([-0.35, 0.5, 1.0]);

export class CameraParseError extends Error {
  constructor(text: string, what: string) {
    super(`camera string "${text.slice(0, 80)}": ${what}`);
    this.name = 'CameraParseError';
  }
}

function fmt(x: number): string {
  // 7 significant digits, no trailing zeros, no '+' (it would read as a space in a query string).
  const s = String(Number(x.toPrecision(7)));
  return s === '-0' ? '0' : s.replace('e+', 'e');
}

export class OrbitCamera {
  target: Vec3 = [0, 0, 0];
  distance = 10;
  /** Camera-to-world rotation, [x, y, z, w]. */
  rotation: Quat = [0, 0, 0, 1];
  /** Vertical field of view in radians (orthographic mode uses it to derive the view height). */
  fov = DEFAULT_FOV;
  perspective = true;
  /** Direction towards the light in view space (a headlight-like key light). */
  lightDirView: Vec3 = [...DEFAULT_LIGHT];
  /** Bounding sphere of the scene (near/far planes); set by `fit` or `setSceneBounds`. */
  sceneCenter: Vec3 = [0, 0, 0];
  sceneRadius = 0;
  /** Drawing-buffer size seen by the last `viewState` call, for pixel-based interaction. */
  viewportWidth = 512;
  viewportHeight = 512;
  /** Radians of rotation per pixel of drag is `rotateSpeed * π / viewportHeight`. */
  rotateSpeed = 1;

  setSceneBounds(bboxMin: ArrayLike<number>, bboxMax: ArrayLike<number>): void {
    this.sceneCenter = scale3(add3(bboxMin, bboxMax), 0.5);
    this.sceneRadius = length3(sub3(bboxMax, bboxMin)) / 2;
  }

  /**
   * Frame the bounding sphere of the box so it fits the canvas in both directions (`aspect` =
   * width / height; defaults to the last viewport seen). Keeps the current rotation.
   */
  fit(bboxMin: ArrayLike<number>, bboxMax: ArrayLike<number>, aspect = this.viewportWidth / this.viewportHeight): void {
    this.setSceneBounds(bboxMin, bboxMax);
    this.target = [...this.sceneCenter];
    const r = Math.max(this.sceneRadius, 1e-6);
    const halfV = this.fov / 2;
    const halfH = Math.atan(Math.tan(halfV) * aspect);
    const half = Math.min(halfV, halfH);
    // Perspective: the cone of half-angle `half` touches the sphere. Orthographic uses the same
    // distance so that its view height (distance · tan(fov/2)) frames the same sphere.
    this.distance = this.perspective ? r / Math.sin(half) : r / Math.tan(half);
  }

  /** Trackball rotation for a drag of (dx, dy) pixels (y down, as in mouse events). */
  rotate(dxPixels: number, dyPixels: number): void {
    const len = Math.hypot(dxPixels, dyPixels);
    if (len === 0) return;
    const angle = (this.rotateSpeed * Math.PI * len) / this.viewportHeight;
    // The scene turns with the pointer, so the camera turns the other way about the view-space axis.
    this.spin([dyPixels / len, dxPixels / len, 0], angle);
  }

  /** Rotate the scene by `radians` about `axis` given in view space (e.g. [0, 1, 0] = screen up), through the target. */
  spin(axis: ArrayLike<number>, radians: number): void {
    this.rotation = quatNormalize(quatMultiply(this.rotation, quatFromAxisAngle(axis, -radians)));
  }

  /** Move the target so the scene follows a drag of (dx, dy) pixels. */
  pan(dxPixels: number, dyPixels: number): void {
    const worldPerPixel = (2 * this.distance * Math.tan(this.fov / 2)) / this.viewportHeight;
    const [right, up] = quatToBasis(this.rotation);
    this.target = add3(this.target, add3(scale3(right, -dxPixels * worldPerPixel), scale3(up, dyPixels * worldPerPixel)));
  }

  /** factor > 1 moves closer (distance / factor), factor < 1 moves away. */
  zoom(factor: number): void {
    if (!(factor > 0) || !Number.isFinite(factor)) return;
    this.distance = Math.max(this.distance / factor, 1e-4);
  }

  get eye(): Vec3 {
    const [, , back] = quatToBasis(this.rotation);
    return add3(this.target, scale3(back, this.distance));
  }

  nearFar(): { near: number; far: number } {
    const r = this.sceneRadius > 0 ? this.sceneRadius * 1.02 : this.distance;
    const d = length3(sub3(this.eye, this.sceneCenter));
    const far = d + r;
    if (!this.perspective) return { near: d - r, far };
    return { near: Math.max(d - r, far * 1e-4), far };
  }

  viewState(width: number, height: number): ViewState {
    const w = Math.max(1, width);
    const h = Math.max(1, height);
    this.viewportWidth = w;
    this.viewportHeight = h;
    const [x, y, z] = quatToBasis(this.rotation);
    const eye = this.eye;
    const viewInverse = mat4FromBasis(x, y, z, eye);
    const view = mat4InvertRigid(viewInverse);
    const { near, far } = this.nearFar();
    const aspect = w / h;
    let projection: Float32Array;
    if (this.perspective) {
      projection = mat4Perspective(this.fov, aspect, near, far);
    } else {
      const halfH = this.distance * Math.tan(this.fov / 2);
      projection = mat4Ortho(-halfH * aspect, halfH * aspect, -halfH, halfH, near, far);
    }
    return {
      view,
      projection,
      viewInverse,
      eye,
      width: w,
      height: h,
      lightDirView: [...this.lightDirView],
      perspective: this.perspective,
      near,
      far,
    };
  }

  /** Copy pose, bounds and settings from another camera. */
  copy(other: OrbitCamera): this {
    this.target = [...other.target];
    this.distance = other.distance;
    this.rotation = [...other.rotation];
    this.fov = other.fov;
    this.perspective = other.perspective;
    this.lightDirView = [...other.lightDirView];
    this.sceneCenter = [...other.sceneCenter];
    this.sceneRadius = other.sceneRadius;
    this.rotateSpeed = other.rotateSpeed;
    return this;
  }

  /** Compact URL-safe pose: `c1_tx_ty_tz_distance_qx_qy_qz_qw_fovDegrees_p|o`. */
  toString(): string {
    const r = this.rotation;
    // A parsed pose is kept as written; normalizing it again could change its last digit.
    const q = Math.abs(Math.hypot(r[0], r[1], r[2], r[3]) - 1) < 1e-5 ? r : quatNormalize(r);
    const nums = [...this.target, this.distance, ...q, (this.fov * 180) / Math.PI].map(fmt);
    return [FORMAT_TAG, ...nums, this.perspective ? 'p' : 'o'].join('_');
  }

  /** Apply a pose string to this camera (scene bounds and settings are kept). Throws CameraParseError. */
  setFromString(text: string): this {
    const parts = text.trim().split('_');
    if (parts[0] !== FORMAT_TAG) throw new CameraParseError(text, `expected it to start with "${FORMAT_TAG}_"`);
    if (parts.length !== 11) throw new CameraParseError(text, `expected 11 fields, got ${parts.length}`);
    const nums = parts.slice(1, 10).map((p) => (/^-?[0-9.]+(e-?[0-9]+)?$/.test(p) ? Number(p) : NaN));
    const bad = nums.findIndex((v) => !Number.isFinite(v));
    if (bad >= 0) throw new CameraParseError(text, `field ${bad + 1} ("${parts[bad + 1]}") is not a number`);
    const proj = parts[10];
    if (proj !== 'p' && proj !== 'o') throw new CameraParseError(text, 'projection must be "p" or "o"');
    const [tx, ty, tz, d, qx, qy, qz, qw, fovDeg] = nums as [number, number, number, number, number, number, number, number, number];
    if (!(d > 0)) throw new CameraParseError(text, 'distance must be positive');
    if (!(fovDeg > 0 && fovDeg < 180)) throw new CameraParseError(text, 'fov must be in (0, 180) degrees');
    if (Math.hypot(qx, qy, qz, qw) < 1e-6) throw new CameraParseError(text, 'rotation quaternion is zero');
    this.target = [tx, ty, tz];
    this.distance = d;
    this.rotation = [qx, qy, qz, qw]; // kept as written (normalized wherever it is used), so the string round-trips
    this.fov = (fovDeg * Math.PI) / 180;
    this.perspective = proj === 'p';
    return this;
  }

  static fromString(text: string): OrbitCamera {
    return new OrbitCamera().setFromString(text);
  }
}
