/**
 * Grid ray casting on WebGL2 (thesis ch. 4, with WebGL2's 3D and integer textures): the back
 * faces of the grid's box are rasterized and each fragment walks the grid (Amanatides-Woo),
 * intersecting the spheres listed in each non-empty cell and jumping over empty regions with the
 * empty-space distances stored in the cell texture (grid-textures.ts). Needs `scene.grid` built over the
 * scene's atoms as stored (materialized; one identity operator).
 */
import gridVert from '../../../shaders/grid.vert?raw';
import gridFrag from '../../../shaders/grid.frag?raw';
import type { DrawOptions, DrawResult, GridData, RendererKind, SceneData, SceneRenderer, ViewState } from './scene-renderer.ts';
import { LitFrame } from './lighting/lit-frame.ts';
import { LitSphereRenderer } from './lit-sphere-renderer.ts';
import { ProgramCache } from './shader-source.ts';
import { createCanvas, createWebGL2Context, DEFAULT_BACKGROUND, type RendererOptions } from './gl-context.ts';
import { validateColors, validateScene } from './scene-validate.ts';
import { gridBoundingSphere, type BoundingSphere } from './grid-bounding-sphere.ts';
import { createGridTextures, deleteGridTextures, stagePairs, textureShift, upgradeToOctantDistances, uploadColors, type GridTextures, type StagedPairs } from './grid-textures.ts';
import type { PlacedPairs } from './packed-grid.ts';
import { mat4Multiply } from './math/mat4.ts';
import { normalize3 } from './math/vec3.ts';

const WHO = 'grid renderer';

/** Unit cube, 12 triangles, counter-clockwise seen from outside. */
function unitCube(): Float32Array {
  const faces = [
    [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], // +z
    [[1, 0, 0], [0, 0, 0], [0, 1, 0], [1, 1, 0]], // -z
    [[1, 0, 1], [1, 0, 0], [1, 1, 0], [1, 1, 1]], // +x
    [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]], // -x
    [[0, 1, 1], [1, 1, 1], [1, 1, 0], [0, 1, 0]], // +y
    [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]], // -y
  ];
  const v: number[] = [];
  for (const [a, b, c, d] of faces) v.push(...a!, ...b!, ...c!, ...a!, ...c!, ...d!);
  return new Float32Array(v);
}

function isIdentityOperator(ops: Float32Array): boolean {
  const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];
  return ops.length === 12 && id.every((v, i) => Math.abs(ops[i]! - v) < 1e-6);
}

export class GridRenderer extends LitSphereRenderer implements SceneRenderer {
  readonly kind: RendererKind = 'grid';
  readonly canvas: HTMLCanvasElement;
  protected readonly gl: WebGL2RenderingContext;
  private readonly programs: ProgramCache;
  private readonly vao: WebGLVertexArrayObject;
  private readonly cube: WebGLBuffer;
  private readonly background: [number, number, number, number];
  private readonly shift: number;
  private scene: SceneData | null = null;
  private grid: GridData | null = null;
  /** The scene's atoms' bounding sphere, grid-local (rays are clipped to it). */
  private bound: BoundingSphere = [0, 0, 0, 0];
  private textures: GridTextures | null = null;
  private upgradeTimer: ReturnType<typeof setTimeout> | null = null;
  protected readonly frame: LitFrame;

  constructor(opts: RendererOptions = {}) {
    super();
    this.canvas = createCanvas(opts);
    const gl = createWebGL2Context(this.canvas, opts, WHO);
    this.gl = gl;
    this.background = opts.background ?? DEFAULT_BACKGROUND;
    this.shift = textureShift(gl);
    this.programs = new ProgramCache(gl);
    this.frame = new LitFrame(gl, this.programs, this.background);
    this.vao = gl.createVertexArray()!;
    this.cube = gl.createBuffer()!;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.cube);
    gl.bufferData(gl.ARRAY_BUFFER, unitCube(), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 12, 0);
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    // A phong frame of spheres alone (no meshes, no overlay) writes no depth.
    this.program(true, true, false, false);
    this.program(false, true, false, false);
  }

  private program(perspective: boolean, packed: boolean, deferred: boolean, depth: boolean) {
    return this.programs.get('grid.vert', gridVert, 'grid.frag', gridFrag, {
      PERSPECTIVE: perspective,
      PACKED_SPHERES: packed,
      TEX_SHIFT: `${this.shift}u`,
      DEFERRED: deferred,
      NO_DEPTH: !depth,
    });
  }

  setScene(scene: SceneData): void {
    validateScene(scene, WHO);
    const grid = scene.grid;
    if (!grid) throw new Error(`${WHO}: the scene has no grid (load it with grid=1, or build one with @vizstream/grid's buildGrid)`);
    const instanced = scene.groups.find((g) => g.count > 0 && !isIdentityOperator(g.operators));
    if (instanced) {
      throw new Error(`${WHO}: the scene has an instanced group (${instanced.operators.length / 12} operators); the grid needs materialized atoms (one identity operator)`);
    }
    const gl = this.gl;
    const textures = createGridTextures(gl, scene, grid, this.shift); // throws before anything is replaced
    this.cancelUpgrade();
    if (this.textures) deleteGridTextures(gl, this.textures);
    this.textures = textures;
    this.scene = scene;
    this.grid = grid;
    this.bound = gridBoundingSphere(scene, grid.origin);
  }

  get pairsUploadedAhead(): boolean | undefined {
    return this.textures?.pairsAhead;
  }

  stagePairs(parts: readonly PlacedPairs[]): StagedPairs | null {
    return this.gl.isContextLost() ? null : stagePairs(this.gl, parts, this.shift);
  }

  setColors(colors: Uint8Array): void {
    if (!this.scene || !this.textures) throw new Error(`${WHO}: setColors before setScene`);
    validateColors(this.scene, colors, WHO);
    uploadColors(this.gl, this.textures, this.shift, colors, this.scene.atomCount);
    this.gl.bindTexture(this.gl.TEXTURE_2D, null);
    this.scene = { ...this.scene, colors };
  }

  draw(view: ViewState, opts: DrawOptions = {}): DrawResult {
    this.frame.begin(this.canvas.width, this.canvas.height, opts.sync ?? false);
    const result = this.drawSpheres(view);
    this.frame.end(view);
    this.scheduleUpgrade();
    return result;
  }

  /**
   * How empty cells are skipped: 'chessboard' (direction-free distances, as the textures are made)
   * until the octant distances are in the cell texture, then 'octant'. The same image either way.
   */
  get emptySpaceSkip(): 'chessboard' | 'octant' | undefined {
    return this.textures ? (this.textures.octantDistances ? 'octant' : 'chessboard') : undefined;
  }

  /**
   * After a scene's first frame, once: compute its octant distances (~120 ms for a million atoms)
   * in a task of its own, so that the first frame does not wait for them; later frames take fewer
   * DDA steps. On failure the chessboard distances stay, which are correct, only slower.
   */
  private scheduleUpgrade(): void {
    const tex = this.textures, grid = this.grid;
    if (!tex || !grid || tex.octantDistances || tex.cellWords === null || this.upgradeTimer !== null) return;
    this.upgradeTimer = setTimeout(() => {
      this.upgradeTimer = null;
      if (this.textures !== tex || this.gl.isContextLost()) return;
      try {
        upgradeToOctantDistances(this.gl, tex, grid);
      } catch (e) {
        tex.cellWords = null; // do not try again
        console.warn(`${WHO}: octant distances not computed, chessboard distances kept: ${(e as Error).message}`);
      }
    }, 0);
  }

  private cancelUpgrade(): void {
    if (this.upgradeTimer !== null) clearTimeout(this.upgradeTimer);
    this.upgradeTimer = null;
  }

  private drawSpheres(view: ViewState): DrawResult {
    const gl = this.gl;
    const scene = this.scene, grid = this.grid, tex = this.textures;
    if (!scene || !grid || !tex || scene.atomCount === 0) return { atomsDrawn: 0 };

    // Nothing reads the depth of a frame of spheres alone: the box's back faces give one fragment
    // per pixel, so the pass then runs without gl_FragDepth and without the depth test (~2 % of a
    // 3J6R assembly 1 frame).
    const depth = this.frame.depthNeeded;
    const p = this.program(view.perspective, tex.packed, this.frame.deferred, depth);
    gl.useProgram(p.program);
    if (this.frame.deferred) {
      const v = view.view;
      gl.uniformMatrix3fv(p.u('uViewRotation'), false, [v[0]!, v[1]!, v[2]!, v[4]!, v[5]!, v[6]!, v[8]!, v[9]!, v[10]!]);
    }
    const units: [string, number, WebGLTexture][] = [
      ['uCells', gl.TEXTURE_3D, tex.cells],
      ['uAtomList', gl.TEXTURE_2D, tex.atomList],
      ['uSpheres', gl.TEXTURE_2D, tex.spheres],
      ['uColors', gl.TEXTURE_2D, tex.colors],
    ];
    units.forEach(([name, target, t], i) => {
      gl.activeTexture(gl.TEXTURE0 + i);
      gl.bindTexture(target, t);
      gl.uniform1i(p.u(name), i);
    });
    const [nx, ny, nz] = grid.dims;
    const size: [number, number, number] = [nx * grid.cellSize[0], ny * grid.cellSize[1], nz * grid.cellSize[2]];
    // The shaders work in grid-local coordinates (world minus the grid origin): fold the
    // translation into the view matrix here, in double precision.
    const [gx, gy, gz] = grid.origin;
    const v = view.view;
    const viewLocal = Array.from(v);
    for (let r = 0; r < 4; r++) viewLocal[12 + r] = v[r]! * gx + v[4 + r]! * gy + v[8 + r]! * gz + v[12 + r]!;
    const viewProj = mat4Multiply(view.projection, viewLocal);
    const vi = view.viewInverse;
    const l = view.lightDirView;
    // View-to-world rotation of the light (columns of viewInverse).
    const lightWorld = normalize3([
      vi[0]! * l[0] + vi[4]! * l[1] + vi[8]! * l[2],
      vi[1]! * l[0] + vi[5]! * l[1] + vi[9]! * l[2],
      vi[2]! * l[0] + vi[6]! * l[1] + vi[10]! * l[2],
    ]);
    const [cx, cy, cz] = grid.cellSize;
    gl.uniform3fv(p.u('uBoxSize'), size);
    gl.uniformMatrix4fv(p.u('uViewProj'), false, viewProj);
    gl.uniform3i(p.u('uDims'), nx, ny, nz);
    gl.uniform3fv(p.u('uCellSize'), grid.cellSize);
    gl.uniform3f(p.u('uInvCellSize'), 1 / cx, 1 / cy, 1 / cz);
    gl.uniform1i(p.u('uMaxSteps'), nx + ny + nz + 3);
    gl.uniform3f(p.u('uEye'), view.eye[0] - gx, view.eye[1] - gy, view.eye[2] - gz);
    gl.uniform3f(p.u('uForward'), -vi[8]!, -vi[9]!, -vi[10]!);
    gl.uniform1f(p.u('uNear'), view.near);
    gl.uniform3fv(p.u('uLightDirWorld'), lightWorld);
    // Packed spheres: grid-local position = uQuantOffset + q × uQuantScale (as dequantizeAtoms).
    const b0 = scene.bboxMin, b1 = scene.bboxMax;
    gl.uniform3f(p.u('uQuantOffset'), b0[0] - gx, b0[1] - gy, b0[2] - gz);
    gl.uniform3f(p.u('uQuantScale'), (b1[0] - b0[0]) / 65535, (b1[1] - b0[1]) / 65535, (b1[2] - b0[2]) / 65535);
    gl.uniform1f(p.u('uRadiusScale'), tex.radiusScale);
    gl.uniform4fv(p.u('uBound'), this.bound);

    if (!depth) gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.FRONT);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 36);
    gl.bindVertexArray(null);
    gl.disable(gl.CULL_FACE);
    if (!depth) gl.enable(gl.DEPTH_TEST);
    return { atomsDrawn: scene.atomCount };
  }

  resize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.round(width));
    this.canvas.height = Math.max(1, Math.round(height));
  }

  dispose(): void {
    const gl = this.gl;
    this.cancelUpgrade();
    if (this.textures) deleteGridTextures(gl, this.textures);
    this.textures = null;
    this.frame.dispose();
    this.programs.dispose();
    gl.deleteVertexArray(this.vao);
    gl.deleteBuffer(this.cube);
    this.scene = null;
    this.grid = null;
  }
}
