/**
 * VolumeRenderer (WebGL2): ray marching of a bricked, progressively resident volume in one pass
 * over the back faces of its box (shaders/volume.{vert,frag}), with either residency scheme
 * (volume-textures.ts) fed by UploadPlans (residency.ts) as bricks arrive.
 *
 * It draws into its own canvas, or — given `gl` — into a context it shares with other renderers:
 * `draw(view, { clear: false, depth })` then composites over what is already in the framebuffer
 * and stops each ray at the depth of opaque geometry drawn first (a DEPTH_COMPONENT texture of
 * the viewport's size). A combined molecule + volume scene builds it on `Viewer.overlayContext`
 * and draws it as the Viewer's SceneOverlay (lighting/lit-frame.ts hands it the depth texture).
 */
import volumeVert from '../../../../shaders/volume.vert?raw';
import volumeFrag from '../../../../shaders/volume.frag?raw';
import type { ViewState } from '../scene-renderer.ts';
import { ProgramCache, type ProgramInfo } from '../shader-source.ts';
import { createCanvas, createWebGL2Context, DEFAULT_BACKGROUND, type RendererOptions } from '../gl-context.ts';
import { mat4Multiply } from '../math/mat4.ts';
import { mat4Invert, transformDirection, transformPoint, voxelToWorldMatrix } from './affine.ts';
import type { Vec3i, VolumeLayout } from './layout.ts';
import { occupancyCellSize, rangeOpacityTable } from './occupancy.ts';
import type { ResidencyScheme, UploadPlan } from './residency.ts';
import { transferFunctionPreset } from './transfer-function.ts';
import { previewScale } from './preview-scale.ts';
import { checkContext, PreviewTextures, UNIT, VolumeTextures } from './volume-textures.ts';
import type { VoxelArray } from './upsample.ts';
import { chooseVoxelFormat, voxelCaps, type VoxelFormatName, type VoxelPrecision } from './voxel-format.ts';

const WHO = 'volume renderer';

export type VolumeMode = 'mip' | 'tf';

export interface VolumeRenderSettings {
  mode: VolumeMode;
  /** Sample spacing in level-0 voxels (0.05 … 8). */
  step: number;
  shading: boolean;
  jitter: boolean;
  /** Empty-space skipping from the occupancy grid. */
  skipping: boolean;
  earlyTermination: boolean;
}

export const DEFAULT_VOLUME_SETTINGS: VolumeRenderSettings = { mode: 'tf', step: 0.5, shading: true, jitter: true, skipping: true, earlyTermination: true };

export interface VolumePlacement {
  /** World units per voxel along x, y, z. */
  spacing: [number, number, number];
  /** World position of voxel (0, 0, 0)'s centre. */
  origin: [number, number, number];
  /** Optional column-major voxel → world matrix (e.g. a non-orthogonal crystallographic cell); replaces spacing/origin. */
  voxelToWorld?: ArrayLike<number>;
}

export interface VolumeSetup {
  layout: VolumeLayout;
  scheme: ResidencyScheme;
  placement: VolumePlacement;
  /** Occupancy cell edge (level-0 voxels); default occupancyCellSize(layout). Must match the residency's. */
  occupancyCell?: number;
  /** Voxel precision of the uploads (default 8): 16 takes u16 voxels (see `voxelFormatFor`). */
  bits?: VoxelPrecision;
  /** Mip scheme: largest single 3D texture in bytes (default SLAB_BUDGET); a larger level 0 goes into z slabs. */
  maxTextureBytes?: number;
}

export interface VolumeDrawOptions {
  /** Clear to the background first (default true). */
  clear?: boolean;
  /** Depth texture of opaque geometry already drawn (same size as the viewport). */
  depth?: WebGLTexture | null;
}

export interface VolumeDrawResult {
  frameMs: number;
  drawn: boolean;
}

export class VolumeRenderer {
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  private readonly programs: ProgramCache;
  private readonly background: [number, number, number, number];
  private readonly vao: WebGLVertexArrayObject;
  private readonly cube: WebGLBuffer;
  private readonly cubeIndices: WebGLBuffer;
  private readonly transferTex: WebGLTexture;
  private readonly rangeTex: WebGLTexture;
  private textures: VolumeTextures | null = null;
  /**
   * The previous volume's textures after `setPreview`: deleted by the first `apply` (after the
   * first image), not before the preview's draw — freeing a large volume's storage (~70 ms for
   * 1.1 GB on SwiftShader) is then not on the way to the next volume's first image.
   */
  private retired: VolumeTextures | null = null;
  /** The first image's texture (the coarsest brick alone) until the full-size textures exist. */
  private preview: PreviewTextures | null = null;
  private setup: VolumeSetup | null = null;
  private voxelToWorld: Float32Array = new Float32Array(16);
  private worldToVoxel: Float32Array = new Float32Array(16);
  private occupancyCell = 8;
  private occupancyCells: Vec3i = [1, 1, 1];
  private tf: Uint8Array = transferFunctionPreset('grey');
  /** Reduced-resolution target of the first image (previewScale), kept for the next volume. */
  private previewTarget: { fb: WebGLFramebuffer; rb: WebGLRenderbuffer; width: number; height: number } | null = null;
  /** Fence after the last draw (null once the GPU has finished it). */
  private fence: WebGLSync | null = null;
  settings: VolumeRenderSettings = { ...DEFAULT_VOLUME_SETTINGS };

  constructor(opts: RendererOptions & { gl?: WebGL2RenderingContext } = {}) {
    if (opts.gl) {
      this.gl = opts.gl;
      this.canvas = opts.gl.canvas as HTMLCanvasElement;
    } else {
      this.canvas = createCanvas(opts);
      this.gl = createWebGL2Context(this.canvas, opts, WHO);
    }
    const gl = this.gl;
    this.background = opts.background ?? DEFAULT_BACKGROUND;
    this.programs = new ProgramCache(gl);
    this.vao = gl.createVertexArray()!;
    this.cube = gl.createBuffer()!;
    this.cubeIndices = gl.createBuffer()!;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.cube);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1]), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    // 12 triangles, counter-clockwise seen from outside.
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.cubeIndices);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint16Array([0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5]), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    this.transferTex = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.transfer);
    gl.bindTexture(gl.TEXTURE_2D, this.transferTex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 256, 1);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.rangeTex = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.rangeOpacity);
    gl.bindTexture(gl.TEXTURE_2D, this.rangeTex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R8, 256, 256);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    this.setTransferFunction(this.tf);
    // Compile the variants used by default up front so shader errors surface at construction.
    for (const mode of ['tf', 'mip'] as const) for (const scheme of ['thesis', 'mip'] as const) this.program({ ...this.settings, mode }, scheme, true, false);
  }

  private program(s: VolumeRenderSettings, scheme: ResidencyScheme, perspective: boolean, depth: boolean, slabs = false): ProgramInfo {
    return this.programs.get('volume.vert', volumeVert, 'volume.frag', volumeFrag, {
      MODE_MIP: s.mode === 'mip',
      SCHEME_MIP: scheme === 'mip',
      PERSPECTIVE: perspective,
      SHADING: s.shading && s.mode === 'tf',
      JITTER: s.jitter,
      SKIP: s.skipping,
      EARLY_EXIT: s.earlyTermination,
      DEPTH_INPUT: depth,
      SLABS: slabs && scheme === 'mip',
    });
  }

  /** The volume's layout and scheme, once data for it arrives (allocates the textures; drops the previous volume). */
  setVolume(setup: VolumeSetup): void {
    this.place(setup);
    this.allocate();
  }

  /**
   * The volume's layout and scheme with only its coarsest brick (`level`, a single brick covering
   * the volume): the first image is drawn from that brick in a texture of its own size, marched
   * at a step scaled to its voxels, so the time to it does not grow with the volume. The
   * full-size textures are allocated by the first `apply` (drops the previous volume).
   */
  setPreview(setup: VolumeSetup, level: number, data: VoxelArray): void {
    const preview = new PreviewTextures(this.gl, setup.layout, level, data, this.voxelFormatFor(setup.bits ?? 8));
    if ((setup.bits ?? 8) !== preview.voxel.bits) {
      preview.dispose();
      throw new Error(`this GPU has no filterable 16-bit volume texture: open the volume with bits 8`);
    }
    this.place(setup);
    if (this.textures) {
      this.retired?.dispose();
      this.retired = this.textures;
    }
    this.textures = null;
    this.preview?.dispose();
    this.preview = preview;
  }

  private place(setup: VolumeSetup): void {
    checkContext(this.gl, WHO);
    const cell = setup.occupancyCell ?? occupancyCellSize(setup.layout);
    this.setup = setup;
    this.occupancyCell = cell;
    this.occupancyCells = setup.layout.dims.map((d) => Math.ceil(d / cell)) as Vec3i;
    const p = setup.placement;
    this.voxelToWorld = p.voxelToWorld ? Float32Array.from(p.voxelToWorld) : voxelToWorldMatrix(p.spacing, p.origin);
    this.worldToVoxel = mat4Invert(this.voxelToWorld);
  }

  /** The full-size textures of the placed volume (replacing the previous volume's). */
  private allocate(): VolumeTextures {
    const setup = this.setup!;
    this.releaseRetired();
    this.textures?.dispose();
    this.textures = null;
    const next = new VolumeTextures(this.gl, setup.layout, setup.scheme, this.occupancyCells, this.voxelFormatFor(setup.bits ?? 8), setup.maxTextureBytes);
    if ((setup.bits ?? 8) !== next.voxel.bits) {
      next.dispose();
      throw new Error(`this GPU has no filterable 16-bit volume texture: open the volume with bits 8`);
    }
    this.textures = next;
    return next;
  }

  private releaseRetired(): void {
    this.retired?.dispose();
    this.retired = null;
  }

  /** True while the image comes from the coarsest brick alone (no full-size texture yet). */
  get previewing(): boolean {
    return this.preview !== null && this.textures === null;
  }

  /** The texture format a precision gets on this GPU (16 falls back to 'r8' when nothing 16-bit filters). */
  voxelFormatFor(bits: VoxelPrecision): VoxelFormatName {
    return chooseVoxelFormat(bits, voxelCaps(this.gl));
  }

  /** Format of the current volume's voxel texture. */
  get voxelFormat(): VoxelFormatName | null {
    return (this.textures ?? this.preview)?.voxel.name ?? null;
  }

  get hasVolume(): boolean {
    return this.textures !== null || this.preview !== null;
  }

  get scheme(): ResidencyScheme | null {
    return this.setup?.scheme ?? null;
  }

  /** Level-0 slab textures of the mip scheme (0: level 0 is a mip level of one texture). */
  get slabCount(): number {
    return this.textures?.slabs.length ?? 0;
  }

  /** GPU bytes of the current volume's textures. */
  get textureBytes(): number {
    return (this.textures?.bytes ?? 0) + (this.preview?.bytes ?? 0);
  }

  /** Upload what one brick changed (UploadPlan of a BrickResidency with the same layout and scheme). */
  apply(plan: UploadPlan): void {
    if (!this.setup) throw new Error('VolumeRenderer.apply: no volume (call setVolume or setPreview first)');
    // After a preview: the full-size textures now (the first plan is the coarsest brick's, so
    // they hold what the preview showed once it is applied).
    const t = this.textures ?? this.allocate();
    for (const f of plan.full) t.uploadFull(f.box, f.data);
    if (plan.mip) t.uploadLevel(plan.level, plan.mip.box, plan.mip.data);
    if (plan.residency) t.uploadResidency(plan.residency.box, plan.residency.data);
    if (plan.occupancy) t.uploadOccupancy(plan.occupancy.box, plan.occupancy.data);
    if (this.preview) {
      this.preview.dispose();
      this.preview = null;
    }
    // Hand the uploads to the GPU now. With refinement frames paced, many bricks are uploaded
    // between two draws (the draw is what flushed before). Without this flush, 5 of 32 loads of
    // the 512³ benchmark volume under Chromium's link emulation stalled for 28–127 s at their
    // start (each response then got ~40 KB every 0.8 s); with it, 2 of 32 (SwiftShader, 2 cores).
    this.gl.flush();
  }

  /** 256 RGBA u8 entries (transfer-function.ts). */
  setTransferFunction(rgba: Uint8Array): void {
    if (rgba.length !== 1024) throw new Error(`transfer function must be 256 RGBA entries (1024 bytes), got ${rgba.length}`);
    const gl = this.gl;
    this.tf = new Uint8Array(rgba);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.activeTexture(gl.TEXTURE0 + UNIT.transfer);
    gl.bindTexture(gl.TEXTURE_2D, this.transferTex);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 256, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.tf);
    gl.activeTexture(gl.TEXTURE0 + UNIT.rangeOpacity);
    gl.bindTexture(gl.TEXTURE_2D, this.rangeTex);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 256, 256, gl.RED, gl.UNSIGNED_BYTE, rangeOpacityTable(this.tf));
  }

  get transferFunction(): Uint8Array {
    return new Uint8Array(this.tf);
  }

  setSettings(s: Partial<VolumeRenderSettings>): void {
    const next = { ...this.settings, ...s };
    if (next.mode !== 'mip' && next.mode !== 'tf') throw new Error(`volume mode must be mip or tf, got "${String(next.mode)}"`);
    if (!(next.step >= 0.05 && next.step <= 8)) throw new Error(`step must be in [0.05, 8] voxels, got ${String(next.step)}`);
    this.settings = next;
  }

  /** World-space box corners of the volume (for the camera). */
  worldBounds(): { min: [number, number, number]; max: [number, number, number] } | null {
    if (!this.setup) return null;
    const d = this.setup.layout.dims;
    const min: [number, number, number] = [Infinity, Infinity, Infinity];
    const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < 8; i++) {
      const p = transformPoint(this.voxelToWorld, [i & 1 ? d[0] : 0, i & 2 ? d[1] : 0, i & 4 ? d[2] : 0]);
      for (let a = 0; a < 3; a++) {
        min[a] = Math.min(min[a]!, p[a]!);
        max[a] = Math.max(max[a]!, p[a]!);
      }
    }
    return { min, max };
  }

  resize(width: number, height: number): void {
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
  }

  draw(view: ViewState, opts: VolumeDrawOptions = {}): VolumeDrawResult {
    const gl = this.gl;
    const t0 = performance.now();
    // The first image on its own canvas: marched at reduced resolution, then scaled up.
    const scale = !this.textures && this.preview && this.setup && !opts.depth && (opts.clear ?? true) ? previewScale(view.width, view.height, this.setup.layout.levels[this.preview.level]!.dims) : 1;
    const [vw, vh] = [Math.ceil(view.width / scale), Math.ceil(view.height / scale)];
    if (scale > 1) gl.bindFramebuffer(gl.FRAMEBUFFER, this.bindPreviewTarget(vw, vh));
    gl.viewport(0, 0, vw, vh);
    if (opts.clear ?? true) {
      gl.clearColor(...this.background);
      gl.clearDepth(1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    }
    const tex = this.textures;
    const pre = tex ? null : this.preview;
    const setup = this.setup;
    if ((!tex && !pre) || !setup) return { frameMs: performance.now() - t0, drawn: false };
    const s = this.settings;
    const depth = opts.depth ?? null;
    // The preview is one texture addressed like the thesis scheme's (no indirection).
    const slabs = !pre && tex!.slabs.length > 0;
    const prog = this.program(s, pre ? 'thesis' : setup.scheme, view.perspective, depth !== null, slabs);
    gl.useProgram(prog.program);
    const viewProj = mat4Multiply(view.projection, view.view);
    const voxelToClip = mat4Multiply(viewProj, this.voxelToWorld);
    const dims = setup.layout.dims;
    gl.uniformMatrix4fv(prog.u('uVoxelToClip'), false, voxelToClip);
    gl.uniform3f(prog.u('uDims'), ...dims);
    gl.uniform3fv(prog.u('uEyeVoxel'), transformPoint(this.worldToVoxel, view.eye));
    const fwd = transformDirection(this.worldToVoxel, [-view.viewInverse[8]!, -view.viewInverse[9]!, -view.viewInverse[10]!]);
    const fl = Math.hypot(...fwd) || 1;
    gl.uniform3f(prog.u('uViewDirVoxel'), fwd[0] / fl, fwd[1] / fl, fwd[2] / fl);
    // The preview's voxels are 2^L level-0 voxels wide: the step scales with them (at most one
    // sample per preview voxel: it is a coarse image the next brick replaces, and its cost must
    // stay that of a small volume whatever the full one's size).
    gl.uniform1f(prog.u('uStep'), pre ? Math.max(s.step, 1) * 2 ** pre.level : s.step);
    gl.uniform1f(prog.u('uJitter'), pre ? 0 : 1);
    const b = this.voxelToWorld;
    const w = this.worldToVoxel;
    gl.uniformMatrix3fv(prog.u('uBoxToWorld3'), false, [b[0]!, b[1]!, b[2]!, b[4]!, b[5]!, b[6]!, b[8]!, b[9]!, b[10]!]);
    gl.uniformMatrix3fv(prog.u('uGradToWorld'), false, [w[0]!, w[4]!, w[8]!, w[1]!, w[5]!, w[9]!, w[2]!, w[6]!, w[10]!]);
    gl.uniform2f(prog.u('uViewport'), vw, vh);
    if (pre) gl.uniform3f(prog.u('uTexScale'), ...pre.texScale);
    else {
      // With slabs uVolume's base is level 1's: level-0 p addresses it at p / (2 · base).
      const k = slabs ? 2 : 1;
      gl.uniform3f(prog.u('uTexScale'), 1 / (k * tex!.base[0]), 1 / (k * tex!.base[1]), 1 / (k * tex!.base[2]));
    }
    if (slabs) {
      const sl = tex!.slabs;
      const at = (i: number, f: (x: (typeof sl)[number]) => number, missing: number) => (sl[i] ? f(sl[i]!) : missing);
      gl.uniform4f(prog.u('uSlabCore1'), ...([0, 1, 2, 3].map((i) => (i === sl.length - 1 ? 1e30 : at(i, (x) => x.core1, 1e30))) as [number, number, number, number]));
      gl.uniform4f(prog.u('uSlabStart'), ...([0, 1, 2, 3].map((i) => at(i, (x) => x.start, 0)) as [number, number, number, number]));
      gl.uniform4f(prog.u('uSlabSize'), ...([0, 1, 2, 3].map((i) => at(i, (x) => x.size, 1)) as [number, number, number, number]));
      gl.uniform2f(prog.u('uSlabXY'), dims[0], dims[1]);
      for (let i = 0; i < 4; i++) gl.uniform1i(prog.u(`uSlab${i}`), UNIT.slab0 + Math.min(i, sl.length - 1));
    }
    gl.uniform1f(prog.u('uBrickSize'), setup.layout.brickSize);
    gl.uniform1f(prog.u('uStepLevelCap'), setup.layout.levels.length - 1);
    gl.uniform3i(prog.u('uResidencyDims'), ...setup.layout.levels[0]!.bricks);
    gl.uniform1f(prog.u('uCellSize'), pre ? Math.max(...dims) : this.occupancyCell);
    if (pre) gl.uniform3i(prog.u('uCellDims'), 1, 1, 1);
    else gl.uniform3i(prog.u('uCellDims'), ...this.occupancyCells);
    gl.uniform1i(prog.u('uVolume'), UNIT.volume);
    gl.uniform1i(prog.u('uTransfer'), UNIT.transfer);
    gl.uniform1i(prog.u('uResidency'), UNIT.residency);
    gl.uniform1i(prog.u('uOccupancy'), UNIT.occupancy);
    gl.uniform1i(prog.u('uRangeOpacity'), UNIT.rangeOpacity);
    (tex ?? pre)!.bind();
    gl.activeTexture(gl.TEXTURE0 + UNIT.transfer);
    gl.bindTexture(gl.TEXTURE_2D, this.transferTex);
    gl.activeTexture(gl.TEXTURE0 + UNIT.rangeOpacity);
    gl.bindTexture(gl.TEXTURE_2D, this.rangeTex);
    if (depth) {
      gl.activeTexture(gl.TEXTURE0 + UNIT.depth);
      gl.bindTexture(gl.TEXTURE_2D, depth);
      gl.uniform1i(prog.u('uDepth'), UNIT.depth);
      gl.uniformMatrix4fv(prog.u('uClipToVoxel'), false, mat4Invert(voxelToClip));
    }
    gl.disable(gl.DEPTH_TEST);
    gl.depthMask(false);
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.FRONT);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, 36, gl.UNSIGNED_SHORT, 0);
    gl.bindVertexArray(null);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.depthMask(true);
    gl.enable(gl.DEPTH_TEST);
    if (scale > 1) {
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.previewTarget!.fb);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.blitFramebuffer(0, 0, vw, vh, 0, 0, view.width, view.height, gl.COLOR_BUFFER_BIT, gl.LINEAR);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.viewport(0, 0, view.width, view.height);
    }
    if (this.fence) gl.deleteSync(this.fence);
    this.fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    return { frameMs: performance.now() - t0, drawn: true };
  }

  /**
   * False while the GPU is still working on the last draw. A caller that redraws on every brick
   * asks this first, so draws never queue up behind each other on a slow GPU (a software
   * rasterizer takes seconds per frame of a large volume) with the brick uploads stuck behind them.
   */
  get idle(): boolean {
    const f = this.fence;
    if (!f) return true;
    const gl = this.gl;
    if (gl.isContextLost()) return true;
    if (gl.getSyncParameter(f, gl.SYNC_STATUS) !== gl.SIGNALED) return false;
    gl.deleteSync(f);
    this.fence = null;
    return true;
  }

  /** The first image's reduced-resolution framebuffer at `width` × `height` (made or resized here). */
  private bindPreviewTarget(width: number, height: number): WebGLFramebuffer {
    const gl = this.gl;
    let t = this.previewTarget;
    if (!t) {
      t = { fb: gl.createFramebuffer()!, rb: gl.createRenderbuffer()!, width: 0, height: 0 };
      this.previewTarget = t;
    }
    if (t.width !== width || t.height !== height) {
      gl.bindRenderbuffer(gl.RENDERBUFFER, t.rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, width, height);
      gl.bindRenderbuffer(gl.RENDERBUFFER, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, t.rb);
      t.width = width;
      t.height = height;
    }
    return t.fb;
  }

  /** RGBA of one pixel of the drawing buffer, (0, 0) = top left (right after draw, in the same task). */
  readPixel(x: number, y: number): Uint8Array {
    const gl = this.gl;
    const out = new Uint8Array(4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(Math.floor(x), this.canvas.height - 1 - Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  dispose(): void {
    const gl = this.gl;
    this.releaseRetired();
    this.textures?.dispose();
    this.textures = null;
    this.preview?.dispose();
    this.preview = null;
    this.setup = null;
    if (this.fence) gl.deleteSync(this.fence);
    this.fence = null;
    if (this.previewTarget) {
      gl.deleteFramebuffer(this.previewTarget.fb);
      gl.deleteRenderbuffer(this.previewTarget.rb);
      this.previewTarget = null;
    }
    gl.deleteTexture(this.transferTex);
    gl.deleteTexture(this.rangeTex);
    gl.deleteBuffer(this.cube);
    gl.deleteBuffer(this.cubeIndices);
    gl.deleteVertexArray(this.vao);
    this.programs.dispose();
  }
}
