/**
 * Grid ray casting on WebGL 1.0, as in the thesis (Mwalongo et al. 2014): the faces of the grid's
 * bounding box are rasterized and every fragment walks its ray through the uniform grid
 * (Amanatides & Woo) in the fragment shader, intersecting the atoms listed in each cell.
 *
 * WebGL 1.0 has no 3D or integer textures and no texelFetch, so the grid (two cells per texel),
 * the atom list (four indices per texel), the atoms (x, y, z, r) and the colours are 2D textures
 * addressed by linear index (layouts in packages/grid/src/gridPacking.ts); float textures need
 * OES_texture_float (a clear Error without it). EXT_frag_depth, when present, writes the depth of
 * the hit; otherwise the box face's depth is written.
 *
 * Front faces are drawn while the eye is outside the box; from inside (or so close that the near
 * plane would cut the front faces) the back faces are drawn instead, and the shader starts each
 * ray at the near plane, so the structure stays visible when the camera flies into it.
 *
 * The scene must be materialized: one group holding all atoms with the identity operator (the
 * server expands assemblies for the grid renderers) and a `grid` built over those atoms.
 */
import vertSource from '../../../../shaders/grid-webgl1.vert?raw';
import fragSource from '../../../../shaders/grid-webgl1.frag?raw';
import {
  packAtomList,
  packAtomsQuantized,
  packCells,
  packColors,
  type PackedTexture,
} from '@vizstream/grid';
import type { DrawResult, GridData, RendererKind, SceneData, SceneRenderer, ViewState } from '../scene-renderer.ts';
import { createCanvas, DEFAULT_BACKGROUND, type RendererOptions } from '../gl-context.ts';
import { ProgramCache, type ProgramInfo } from '../shader-source.ts';
import { validateColors, validateScene } from '../scene-validate.ts';
import { gridArrays } from '../grid-arrays.ts';

const WHO = 'grid-webgl1 renderer';

/** Unit cube: corner i = (i & 1, (i >> 1) & 1, (i >> 2) & 1); triangles wound counter-clockwise seen from outside. */
const CUBE_CORNERS = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1]);
const CUBE_TRIANGLES = new Uint8Array([
  0, 4, 6, 0, 6, 2, // -x
  1, 3, 7, 1, 7, 5, // +x
  0, 1, 5, 0, 5, 4, // -y
  2, 6, 7, 2, 7, 3, // +y
  0, 2, 3, 0, 3, 1, // -z
  4, 5, 7, 4, 7, 6, // +z
]);

export interface GridWebGL1Options extends RendererOptions {}

/** Shape facts the shader needs as compile-time constants (GLSL ES 1.00 loop bounds). */
export interface GridLoopBounds {
  /** Most cells a ray can visit: nx + ny + nz (a straight line crosses at most nx + ny + nz − 2). */
  maxSteps: number;
  /** Largest atom count of a cell (at least 1). */
  maxPerCell: number;
}

/** Checks that the grid is consistent and returns the loop bounds for the shader. */
export function gridLoopBounds(grid: GridData, who = WHO): GridLoopBounds {
  const [nx, ny, nz] = grid.dims;
  for (const n of grid.dims) {
    if (!Number.isInteger(n) || n < 1) throw new Error(`${who}: grid dims ${grid.dims.join('×')} are not positive integers`);
  }
  for (const s of grid.cellSize) {
    if (!(s > 0) || !Number.isFinite(s)) throw new Error(`${who}: grid cellSize ${grid.cellSize.join(', ')} is not positive`);
  }
  const nCells = nx * ny * nz;
  const { cells, atomIndices } = gridArrays(grid);
  if (cells.length !== 2 * nCells) {
    throw new Error(`${who}: grid has ${cells.length / 2} cells, dims ${nx}×${ny}×${nz} need ${nCells}`);
  }
  let maxPerCell = 0;
  const total = atomIndices.length;
  for (let c = 0; c < nCells; c++) {
    const start = cells[2 * c]!, count = cells[2 * c + 1]!;
    if (start + count > total) throw new Error(`${who}: grid cell ${c} lists [${start}, ${start + count}) beyond the ${total} atom references`);
    if (count > maxPerCell) maxPerCell = count;
  }
  return { maxSteps: nx + ny + nz, maxPerCell: Math.max(1, maxPerCell) };
}

/** The grid renderers draw materialized atoms only: one group of all atoms, identity operator. */
function checkMaterialized(scene: SceneData): void {
  const groups = scene.groups;
  const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];
  const ok =
    groups.length === 0
      ? scene.atomCount === 0
      : groups.length === 1 &&
        groups[0]!.start === 0 &&
        groups[0]!.count === scene.atomCount &&
        groups[0]!.operators.length === 12 &&
        identity.every((v, i) => Math.abs(groups[0]!.operators[i]! - v) < 1e-6);
  if (!ok) {
    throw new Error(
      `${WHO}: the scene must have one group of all atoms with the identity operator (got ${groups.length} groups); ` +
        'request the structure with grid=1 so the server expands the assembly',
    );
  }
}

interface TextureSet {
  cells: WebGLTexture;
  atomList: WebGLTexture;
  atoms: WebGLTexture;
  colors: WebGLTexture;
}

interface SceneState {
  scene: SceneData;
  grid: GridData;
  bounds: GridLoopBounds;
  sizes: { cells: [number, number]; atomList: [number, number]; atoms: [number, number]; colors: [number, number] };
  boxMax: [number, number, number];
}

export class GridWebGL1Renderer implements SceneRenderer {
  readonly kind: RendererKind = 'grid-webgl1';
  readonly canvas: HTMLCanvasElement;
  private readonly gl: WebGLRenderingContext;
  private readonly programs: ProgramCache;
  private readonly fragDepth: boolean;
  private readonly maxTextureSize: number;
  private readonly background: [number, number, number, number];
  private readonly cornerBuffer: WebGLBuffer;
  private readonly indexBuffer: WebGLBuffer;
  private readonly textures: TextureSet;
  private state: SceneState | null = null;
  private colorScratch: Uint8Array | undefined;
  private readonly forward = new Float32Array(3);

  constructor(opts: GridWebGL1Options = {}) {
    this.canvas = createCanvas(opts);
    const gl = this.canvas.getContext('webgl', {
      alpha: false,
      depth: true,
      stencil: false,
      antialias: opts.antialias ?? false,
      premultipliedAlpha: true,
      preserveDrawingBuffer: opts.preserveDrawingBuffer ?? false,
      powerPreference: 'high-performance',
    });
    if (!gl) throw new Error(`${WHO}: WebGL 1.0 is not available in this browser`);
    this.gl = gl;
    if (!gl.getExtension('OES_texture_float')) {
      throw new Error(`${WHO}: the OES_texture_float extension is missing, so the grid cannot be stored in textures; use the WebGL2 grid or impostor renderer`);
    }
    this.fragDepth = gl.getExtension('EXT_frag_depth') !== null;
    const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
    if (!highp || highp.precision < 23) {
      throw new Error(`${WHO}: fragment shaders lack highp float (needed for exact texel addressing)`);
    }
    this.maxTextureSize = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    this.background = opts.background ?? DEFAULT_BACKGROUND;
    this.programs = new ProgramCache(gl);

    this.cornerBuffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.cornerBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, CUBE_CORNERS, gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.indexBuffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, CUBE_TRIANGLES, gl.STATIC_DRAW);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, null);

    const texture = (): WebGLTexture => {
      const t = gl.createTexture()!;
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      return t;
    };
    this.textures = { cells: texture(), atomList: texture(), atoms: texture(), colors: texture() };
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** True when the hit depth is written (EXT_frag_depth); otherwise the box face's depth is. */
  get writesHitDepth(): boolean {
    return this.fragDepth;
  }

  private program(perspective: boolean, bounds: GridLoopBounds): ProgramInfo {
    return this.programs.get('grid-webgl1.vert', vertSource, 'grid-webgl1.frag', fragSource, {
      MAX_STEPS: bounds.maxSteps,
      MAX_PER_CELL: bounds.maxPerCell,
      PERSPECTIVE: perspective,
      FRAG_DEPTH: this.fragDepth,
    });
  }

  private upload(texture: WebGLTexture, packed: PackedTexture<Float32Array | Uint8Array>): [number, number] {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    const type = packed.data instanceof Float32Array ? gl.FLOAT : gl.UNSIGNED_BYTE;
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, packed.width, packed.height, 0, gl.RGBA, type, packed.data);
    gl.bindTexture(gl.TEXTURE_2D, null);
    return [packed.width, packed.height];
  }

  setScene(scene: SceneData): void {
    validateScene(scene, WHO);
    const grid = scene.grid;
    if (!grid) {
      throw new Error(`${WHO}: the scene has no grid; request it with grid=1 (server) or build it with @vizstream/grid buildGrid`);
    }
    checkMaterialized(scene);
    const bounds = gridLoopBounds(grid);
    const n = scene.atomCount;
    const max = this.maxTextureSize;
    // Pack everything first, so a scene too large for this GPU throws before anything changes.
    let cells, atomList, atoms, colors;
    try {
      const plain = gridArrays(grid); // merged by gridLoopBounds above
      cells = packCells(plain.cells, max);
      atomList = packAtomList(plain.atomIndices, max);
      atoms = packAtomsQuantized(scene.positions.subarray(0, 3 * n), scene.bboxMin, scene.bboxMax, scene.radii.subarray(0, n), max);
      colors = packColors(scene.colors, n, max);
    } catch (e) {
      throw new Error(`${WHO}: ${(e as Error).message}`);
    }
    // Compile now so that shader errors surface in setScene, not in the first draw.
    this.program(true, bounds);
    this.program(false, bounds);
    const t = this.textures;
    const [nx, ny, nz] = grid.dims;
    this.state = {
      scene,
      grid,
      bounds,
      sizes: {
        cells: this.upload(t.cells, cells),
        atomList: this.upload(t.atomList, atomList),
        atoms: this.upload(t.atoms, atoms),
        colors: this.upload(t.colors, colors),
      },
      boxMax: [grid.origin[0] + nx * grid.cellSize[0], grid.origin[1] + ny * grid.cellSize[1], grid.origin[2] + nz * grid.cellSize[2]],
    };
  }

  setColors(colors: Uint8Array): void {
    const state = this.state;
    if (!state) throw new Error(`${WHO}: setColors before setScene`);
    validateColors(state.scene, colors, WHO);
    const packed = packColors(colors, state.scene.atomCount, this.maxTextureSize, this.colorScratch);
    if (packed.data !== colors) this.colorScratch = packed.data;
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, this.textures.colors);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, packed.width, packed.height, gl.RGBA, gl.UNSIGNED_BYTE, packed.data);
    gl.bindTexture(gl.TEXTURE_2D, null);
    state.scene = { ...state.scene, colors };
  }

  /**
   * Whether the front faces of the box can be drawn: the eye must be outside the box by more
   * than the near distance (×2, for fragments off the view axis), else the near plane would cut
   * holes into them and the back faces are drawn instead.
   */
  private frontFacesUsable(view: ViewState, boxMin: readonly number[], boxMax: readonly number[]): boolean {
    let d2 = 0;
    for (let a = 0; a < 3; a++) {
      const e = view.eye[a]!;
      if (e < boxMin[a]!) d2 += (boxMin[a]! - e) ** 2;
      else if (e > boxMax[a]!) d2 += (e - boxMax[a]!) ** 2;
    }
    const margin = 2 * Math.max(view.near, 0);
    return d2 > margin * margin;
  }

  draw(view: ViewState): DrawResult {
    const gl = this.gl;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(...this.background);
    gl.clearDepth(1);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    gl.disable(gl.BLEND);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const state = this.state;
    if (!state || state.scene.atomCount === 0) return { atomsDrawn: 0 };
    const { grid, sizes } = state;

    // One layer of box faces per pixel: front faces from outside, back faces from inside.
    gl.enable(gl.CULL_FACE);
    gl.frontFace(gl.CCW);
    gl.cullFace(this.frontFacesUsable(view, grid.origin, state.boxMax) ? gl.BACK : gl.FRONT);

    const p = this.program(view.perspective, state.bounds);
    gl.useProgram(p.program);
    const vi = view.viewInverse;
    const f = this.forward;
    f[0] = -vi[8]!; f[1] = -vi[9]!; f[2] = -vi[10]!;
    const fl = Math.hypot(f[0], f[1], f[2]) || 1;
    f[0] /= fl; f[1] /= fl; f[2] /= fl;
    gl.uniformMatrix4fv(p.u('uView'), false, view.view);
    gl.uniformMatrix4fv(p.u('uProjection'), false, view.projection);
    gl.uniform3fv(p.u('uEye'), view.eye);
    gl.uniform3fv(p.u('uForward'), f);
    gl.uniform1f(p.u('uNear'), view.near);
    gl.uniform3fv(p.u('uLightDir'), view.lightDirView);
    gl.uniform3fv(p.u('uBoxMin'), grid.origin);
    gl.uniform3f(p.u('uBoxSize'), state.boxMax[0] - grid.origin[0], state.boxMax[1] - grid.origin[1], state.boxMax[2] - grid.origin[2]);
    gl.uniform3fv(p.u('uGridOrigin'), grid.origin);
    gl.uniform3fv(p.u('uCellSize'), grid.cellSize);
    gl.uniform3fv(p.u('uDims'), grid.dims);
    const t = this.textures;
    const bind = (unit: number, texture: WebGLTexture, sampler: string, sizeName: string, size: [number, number]): void => {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.uniform1i(p.u(sampler), unit);
      gl.uniform2f(p.u(sizeName), size[0], size[1]);
    };
    bind(0, t.cells, 'uCells', 'uCellsSize', sizes.cells);
    bind(1, t.atomList, 'uAtomList', 'uAtomListSize', sizes.atomList);
    bind(2, t.atoms, 'uAtoms', 'uAtomsSize', sizes.atoms);
    bind(3, t.colors, 'uColors', 'uColorsSize', sizes.colors);

    const loc = gl.getAttribLocation(p.program, 'aCorner');
    gl.bindBuffer(gl.ARRAY_BUFFER, this.cornerBuffer);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indexBuffer);
    gl.drawElements(gl.TRIANGLES, CUBE_TRIANGLES.length, gl.UNSIGNED_BYTE, 0);
    gl.disableVertexAttribArray(loc);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, null);
    gl.disable(gl.CULL_FACE);
    gl.activeTexture(gl.TEXTURE0);
    return { atomsDrawn: state.scene.atomCount };
  }

  resize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.round(width));
    this.canvas.height = Math.max(1, Math.round(height));
  }

  dispose(): void {
    const gl = this.gl;
    this.programs.dispose();
    gl.deleteBuffer(this.cornerBuffer);
    gl.deleteBuffer(this.indexBuffer);
    for (const tex of Object.values(this.textures)) gl.deleteTexture(tex);
    this.state = null;
    this.colorScratch = undefined;
  }
}
