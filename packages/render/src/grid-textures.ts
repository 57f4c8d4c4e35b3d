/**
 * WebGL2 textures of the uniform grid, read with texelFetch and integer addresses:
 *   cells     3D RG32UI (nx, ny, nz): start, count
 *   atomList  2D R32UI, width 2^shift: atom indices
 *   atoms     2D RGBA32F, width 2^shift: world xyz + radius (dequantized once, here)
 *   colors    2D RGBA8, width 2^shift
 * Index i lives at texel (i & (width - 1), i >> shift).
 */
import type { GridData, SceneData } from './scene-renderer.ts';

export interface GridTextures {
  cells: WebGLTexture;
  atomList: WebGLTexture;
  atoms: WebGLTexture;
  colors: WebGLTexture;
}

/** log2 of the 2D texture width: a power of two, at most 4096 and at most MAX_TEXTURE_SIZE. */
export function textureShift(gl: WebGL2RenderingContext): number {
  const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  return Math.min(12, Math.floor(Math.log2(max)));
}

function newTexture(gl: WebGL2RenderingContext, target: number): WebGLTexture {
  const tex = gl.createTexture()!;
  gl.bindTexture(target, tex);
  gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(target, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(target, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return tex;
}

/** Height of a 2D texture of `count` texels at width 2^shift; throws past MAX_TEXTURE_SIZE. */
function rowsFor(gl: WebGL2RenderingContext, count: number, shift: number, what: string): number {
  const rows = Math.max(1, Math.ceil(count / (1 << shift)));
  const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  if (rows > max) throw new Error(`grid renderer: ${what} needs a ${1 << shift}×${rows} texture, above MAX_TEXTURE_SIZE ${max}`);
  return rows;
}

/** Allocate width × rows and fill `count` texels row by row (the tail of the last row stays undefined). */
function upload2D(
  gl: WebGL2RenderingContext, tex: WebGLTexture, shift: number, rows: number,
  internal: number, format: number, type: number, data: ArrayBufferView & ArrayLike<number>, comps: number, count: number,
): void {
  const w = 1 << shift;
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internal, w, rows);
  const full = Math.floor(count / w);
  const typed = data as unknown as Uint8Array; // any typed array; subarray keeps the element type
  if (full > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, w, full, format, type, typed.subarray(0, full * w * comps));
  const rest = count - full * w;
  if (rest > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, full, rest, 1, format, type, typed.subarray(full * w * comps, count * comps));
}

/** World-space xyz + radius per atom, dequantized from the u16 positions. */
export function dequantizeAtoms(scene: SceneData): Float32Array {
  const n = scene.atomCount;
  const out = new Float32Array(4 * n);
  const q = scene.positions;
  const [mx, my, mz] = scene.bboxMin;
  const sx = (scene.bboxMax[0] - mx) / 65535, sy = (scene.bboxMax[1] - my) / 65535, sz = (scene.bboxMax[2] - mz) / 65535;
  for (let i = 0; i < n; i++) {
    out[4 * i] = mx + q[3 * i]! * sx;
    out[4 * i + 1] = my + q[3 * i + 1]! * sy;
    out[4 * i + 2] = mz + q[3 * i + 2]! * sz;
    out[4 * i + 3] = scene.radii[i]!;
  }
  return out;
}

export function createGridTextures(gl: WebGL2RenderingContext, scene: SceneData, grid: GridData, shift: number): GridTextures {
  const [nx, ny, nz] = grid.dims;
  const max3D = gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) as number;
  if (Math.max(nx, ny, nz) > max3D) throw new Error(`grid renderer: grid ${nx}×${ny}×${nz} exceeds MAX_3D_TEXTURE_SIZE ${max3D}`);
  if (grid.cells.length < 2 * nx * ny * nz) throw new Error(`grid renderer: grid.cells has ${grid.cells.length} values, need ${2 * nx * ny * nz}`);
  const n = scene.atomCount;
  const listRows = rowsFor(gl, grid.atomIndices.length, shift, 'the atom index list');
  const atomRows = rowsFor(gl, n, shift, 'the atom data');

  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const cells = newTexture(gl, gl.TEXTURE_3D);
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE);
  gl.texImage3D(gl.TEXTURE_3D, 0, gl.RG32UI, nx, ny, nz, 0, gl.RG_INTEGER, gl.UNSIGNED_INT, grid.cells.subarray(0, 2 * nx * ny * nz));

  const atomList = newTexture(gl, gl.TEXTURE_2D);
  upload2D(gl, atomList, shift, listRows, gl.R32UI, gl.RED_INTEGER, gl.UNSIGNED_INT, grid.atomIndices, 1, grid.atomIndices.length);

  const atoms = newTexture(gl, gl.TEXTURE_2D);
  upload2D(gl, atoms, shift, atomRows, gl.RGBA32F, gl.RGBA, gl.FLOAT, dequantizeAtoms(scene), 4, n);

  const colors = newTexture(gl, gl.TEXTURE_2D);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 1 << shift, atomRows);
  const tex = { cells, atomList, atoms, colors };
  uploadColors(gl, tex, shift, scene.colors, n);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindTexture(gl.TEXTURE_3D, null);
  return tex;
}

export function uploadColors(gl: WebGL2RenderingContext, tex: GridTextures, shift: number, colors: Uint8Array, n: number): void {
  const w = 1 << shift;
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.bindTexture(gl.TEXTURE_2D, tex.colors);
  const full = Math.floor(n / w);
  if (full > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, w, full, gl.RGBA, gl.UNSIGNED_BYTE, colors.subarray(0, full * w * 4));
  const rest = n - full * w;
  if (rest > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, full, rest, 1, gl.RGBA, gl.UNSIGNED_BYTE, colors.subarray(full * w * 4, n * 4));
}

export function deleteGridTextures(gl: WebGL2RenderingContext, tex: GridTextures): void {
  for (const t of Object.values(tex)) gl.deleteTexture(t);
}
