/**
 * WebGL2 textures of the uniform grid, read with texelFetch and integer addresses. Two layouts:
 *
 * packed (the default): every non-empty cell's atom list is copied into a sphere list of its own,
 * padded to an even length, two spheres per texel, so that the inner loop of the shader reads two
 * spheres with one fetch and no indirection (texel fetches dominate the cost on software
 * rasterizers such as SwiftShader):
 *   cells     3D RG32UI (nx, ny, nz): non-empty cell: first texel of its pairs in `spheres`, atom count
 *   spheres   2D RGBA32UI, width 2^shift: two spheres per texel, each in two words:
 *             (qx | qy << 16, qz | qr << 16) with the scene's u16 quantized position q (the shader
 *             dequantizes exactly as dequantizeAtoms does, relative to the grid origin) and the
 *             radius quantized to 16 bits of the largest radius (error ≤ maxRadius / 131070)
 *   atomList  2D R32UI, width 2^shift: the atom index of every (padded) sphere-list entry, read
 *             once per pixel for the colour of the nearest hit
 *
 * indirect (fallback when the padded list needs more rows than MAX_TEXTURE_SIZE):
 *   cells     3D RG32UI: start into the atom list, count
 *   atomList  2D R32UI, width 2^shift: grid.atomIndices (gridArrays)
 *   spheres   2D RGBA32F, width 2^shift: per atom, xyz relative to the grid origin + radius
 *
 * Both: for an empty cell (count 0) the start field holds its empty-space distances, eight 4-bit
 * codes, one per ray-direction octant (bits 4o .. 4o + 3 for octant o = (dx < 0) | (dy < 0) << 1 |
 * (dz < 0) << 2; code c stands for OCTANT_CODE_DISTANCES[c] in empty-space-wasm.ts: 0 .. 7, then
 * 8, 12, 16, 24, 32, 48, 64, 96 cells, rounded down): the edge of an empty cube of cells that
 * starts at the cell and grows in the octant's direction, so the shader skips empty regions
 * without another fetch. The textures are first made with the chessboard distance in all eight
 * (@vizstream/grid emptySpaceDistance, ~45 ms on 173³ cells: no delay to the first frame worth
 * speaking of); upgradeToOctantDistances later writes the directional distances
 * (emptySpaceOctantDistance, ~120 ms), which are larger near the molecule's surface.
 *   colors    2D RGBA8, width 2^shift, per atom
 * Index i lives at texel (i & (width - 1), i >> shift).
 */
import { emptySpaceDistanceFast, octantDistanceCodes, replicatedCode } from './empty-space-wasm.ts';
import { gridArrays } from './grid-arrays.ts';
import { checkPlacedPairs, packCells, pairCount, sphereWords, validatePrepacked, type PlacedPairs, type PrepackedGrid } from './packed-grid.ts';
import type { GridData, SceneData } from './scene-renderer.ts';

export interface GridTextures {
  cells: WebGLTexture;
  atomList: WebGLTexture;
  spheres: WebGLTexture;
  colors: WebGLTexture;
  /** Layout of `spheres` (see the file comment). */
  packed: boolean;
  /** packed: radius = stored u16 × radiusScale. */
  radiusScale: number;
  /** The cell texture's words (kept until upgradeToOctantDistances has run; then null). */
  cellWords: Uint32Array | null;
  /** Whether the empty cells hold the octant distances yet (otherwise the chessboard distance). */
  octantDistances: boolean;
  /** Whether `spheres` and `atomList` are staged textures taken over (stagePairs). */
  pairsAhead: boolean;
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

function rowCount(count: number, shift: number): number {
  return Math.max(1, Math.ceil(count / (1 << shift)));
}

/** Height of a 2D texture of `count` texels at width 2^shift; throws past MAX_TEXTURE_SIZE. */
function rowsFor(gl: WebGL2RenderingContext, count: number, shift: number, what: string): number {
  const rows = rowCount(count, shift);
  const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  if (rows > max) throw new Error(`grid renderer: ${what} needs a ${1 << shift}×${rows} texture, above MAX_TEXTURE_SIZE ${max}`);
  return rows;
}

/** Fill `count` texels row by row from row `row0` of the bound 2D texture (the tail of the last row stays as it is). */
function subRows(gl: WebGL2RenderingContext, w: number, row0: number, format: number, type: number, data: ArrayBufferView, comps: number, count: number): void {
  const full = Math.floor(count / w);
  const typed = data as unknown as Uint8Array; // any typed array; subarray keeps the element type
  if (full > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, row0, w, full, format, type, typed.subarray(0, full * w * comps));
  const rest = count - full * w;
  if (rest > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, row0 + full, rest, 1, format, type, typed.subarray(full * w * comps, count * comps));
}

/** Allocate width × rows and fill `count` texels row by row (the tail of the last row stays undefined). */
function upload2D(
  gl: WebGL2RenderingContext, tex: WebGLTexture, shift: number, rows: number,
  internal: number, format: number, type: number, data: ArrayBufferView, comps: number, count: number,
): void {
  const w = 1 << shift;
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internal, w, rows);
  subRows(gl, w, 0, format, type, data, comps, count);
}

/**
 * xyz + radius per atom, dequantized from the u16 positions: world coordinates minus `origin`
 * (default none; the grid renderer passes the grid origin).
 */
export function dequantizeAtoms(scene: SceneData, origin: readonly [number, number, number] = [0, 0, 0]): Float32Array {
  const n = scene.atomCount;
  const out = new Float32Array(4 * n);
  const q = scene.positions;
  const [bx, by, bz] = scene.bboxMin;
  const sx = (scene.bboxMax[0] - bx) / 65535, sy = (scene.bboxMax[1] - by) / 65535, sz = (scene.bboxMax[2] - bz) / 65535;
  const mx = bx - origin[0], my = by - origin[1], mz = bz - origin[2];
  for (let i = 0; i < n; i++) {
    out[4 * i] = mx + q[3 * i]! * sx;
    out[4 * i + 1] = my + q[3 * i + 1]! * sy;
    out[4 * i + 2] = mz + q[3 * i + 2]! * sz;
    out[4 * i + 3] = scene.radii[i]!;
  }
  return out;
}

/** grid.cells with each empty cell's start replaced by its chessboard distance codes (the indirect layout). */
export function cellsWithDistances(grid: GridData): Uint32Array {
  const [nx, ny, nz] = grid.dims;
  const n = nx * ny * nz;
  const { cells } = gridArrays(grid);
  const dist = emptySpaceDistanceFast(grid.dims, cells);
  const out = cells.slice(0, 2 * n);
  for (let c = 0; c < n; c++) if (out[2 * c + 1] === 0) out[2 * c] = replicatedCode(dist[c]!);
  return out;
}

/** Number of texels (sphere pairs) of the packed layout: Σ over non-empty cells of ⌈count / 2⌉. */
export function packedPairCount(grid: GridData): number {
  return pairCount(gridArrays(grid).cells, grid.dims[0] * grid.dims[1] * grid.dims[2]);
}

export interface PackedSpheres {
  /** 2 per cell: non-empty: first pair (texel) in `spheres`, count; empty: distance codes (chessboard), 0. */
  cells: Uint32Array;
  /** 4 words per pair (two spheres of two words each). */
  spheres: Uint32Array;
  /** Atom index per entry (2 per pair; a padding entry holds 0). */
  atomList: Uint32Array;
  pairs: number;
  /** Radius = stored u16 × radiusScale. */
  radiusScale: number;
}

/** The packed layout's data (see the file comment), all of it on this thread. */
export function packSpheres(scene: SceneData, grid: GridData, pairs = packedPairCount(grid)): PackedSpheres {
  const nCells = grid.dims[0] * grid.dims[1] * grid.dims[2];
  const { words, radiusScale } = sphereWords(scene.positions, scene.radii);
  const plain = gridArrays(grid);
  const p = packCells(plain.cells, plain.atomIndices, nCells, words, pairs);
  const dist = emptySpaceDistanceFast(grid.dims, plain.cells);
  const cells = p.cells;
  for (let c = 0; c < nCells; c++) if (cells[2 * c + 1] === 0) cells[2 * c] = replicatedCode(dist[c]!);
  return { cells, spheres: p.spheres, atomList: p.atomList, pairs, radiusScale };
}

/**
 * The sphere-pair textures (`spheres`, `atomList`) of a prepacked grid, uploaded ahead of the
 * rest (stagePairs): while a worker still writes the cells' empty-space codes, the page fills
 * these. A later createGridTextures of a grid whose slabs lie exactly at these bases, on the same
 * context and texture width, takes them over (`adopted`); otherwise releaseStagedPairs frees them.
 */
export interface StagedPairs {
  readonly gl: WebGL2RenderingContext;
  readonly shift: number;
  readonly spheres: WebGLTexture;
  readonly atomList: WebGLTexture;
  /** pairBase, pairs of each slab, z order. */
  readonly layout: readonly (readonly [number, number])[];
  /** True once a grid's textures own them (releaseStagedPairs then leaves them alone). */
  adopted: boolean;
  released: boolean;
}

/** Allocates both pair textures for pairs 0 .. span and fills each part at its base; false when they do not fit. */
function uploadPairs(gl: WebGL2RenderingContext, t: { atomList: WebGLTexture; spheres: WebGLTexture }, parts: readonly PlacedPairs[], shift: number): boolean {
  const last = parts[parts.length - 1];
  const span = last ? last.pairBase + last.pairs : 0;
  const maxRows = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  if (rowCount(2 * span, shift) > maxRows) return false;
  const w = 1 << shift;
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.bindTexture(gl.TEXTURE_2D, t.atomList);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R32UI, w, rowCount(2 * span, shift));
  for (const s of parts) subRows(gl, w, (2 * s.pairBase) / w, gl.RED_INTEGER, gl.UNSIGNED_INT, s.atomList, 1, 2 * s.pairs);
  gl.bindTexture(gl.TEXTURE_2D, t.spheres);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32UI, w, rowCount(span, shift));
  for (const s of parts) subRows(gl, w, s.pairBase / w, gl.RGBA_INTEGER, gl.UNSIGNED_INT, s.spheres, 4, s.pairs);
  return true;
}

/**
 * Uploads the sphere pairs of a grid's slabs (placedPairs of packed-grid.ts, bases multiples of
 * PAIR_BASE_ALIGN) ahead of its cells and flushes; null when they would not fit (the grid then
 * uploads as usual). Checks the parts' bases and lengths first (checkPlacedPairs).
 */
export function stagePairs(gl: WebGL2RenderingContext, parts: readonly PlacedPairs[], shift: number): StagedPairs | null {
  let end = 0;
  parts.forEach((s, i) => { end = checkPlacedPairs(s, end, `grid renderer: staged pairs of slab ${i}`); });
  const t = { atomList: newTexture(gl, gl.TEXTURE_2D), spheres: newTexture(gl, gl.TEXTURE_2D) };
  if (!uploadPairs(gl, t, parts, shift)) {
    gl.deleteTexture(t.atomList);
    gl.deleteTexture(t.spheres);
    gl.bindTexture(gl.TEXTURE_2D, null);
    return null;
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.flush(); // submit the uploads now (a 1×1 draw reading these textures first, to make ANGLE copy them into their images at once, measured no faster)
  return { gl, shift, ...t, layout: parts.map((s) => [s.pairBase, s.pairs] as const), adopted: false, released: false };
}

/** Frees staged pair textures that no grid took over (a no-op once adopted or released). */
export function releaseStagedPairs(s: StagedPairs): void {
  if (s.adopted || s.released) return;
  s.released = true;
  if (!s.gl.isContextLost()) {
    s.gl.deleteTexture(s.spheres);
    s.gl.deleteTexture(s.atomList);
  }
}

/** Whether `s` holds exactly the pairs of `p`'s slabs, for this context and width. */
function stagedFits(s: StagedPairs | undefined, p: PrepackedGrid, gl: WebGL2RenderingContext, shift: number): s is StagedPairs {
  if (!s || s.adopted || s.released || s.gl !== gl || s.shift !== shift || s.layout.length !== p.slabs.length) return false;
  return p.slabs.every((slab, i) => s.layout[i]![0] === slab.pairBase && s.layout[i]![1] === slab.pairs);
}

/** Uploads a prepacked grid's slabs side by side (packed-grid.ts); false when its pairs do not fit the textures. */
function uploadPrepacked(gl: WebGL2RenderingContext, t: { cells: WebGLTexture; atomList: WebGLTexture; spheres: WebGLTexture }, p: PrepackedGrid, dims: readonly [number, number, number], shift: number, pairsStaged: boolean): boolean {
  const [nx, ny, nz] = dims;
  if (!pairsStaged && !uploadPairs(gl, t, p.slabs, shift)) return false;
  gl.bindTexture(gl.TEXTURE_3D, t.cells);
  gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RG32UI, nx, ny, nz);
  for (const s of p.slabs) gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, s.k0, nx, ny, s.k1 - s.k0, gl.RG_INTEGER, gl.UNSIGNED_INT, s.cells);
  return true;
}

export function createGridTextures(gl: WebGL2RenderingContext, scene: SceneData, grid: GridData, shift: number): GridTextures {
  const [nx, ny, nz] = grid.dims;
  const max3D = gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) as number;
  if (Math.max(nx, ny, nz) > max3D) throw new Error(`grid renderer: grid ${nx}×${ny}×${nz} exceeds MAX_3D_TEXTURE_SIZE ${max3D}`);
  // The plain grid, merged from its slabs only when the prepacked textures cannot serve.
  const plainGrid = (): { cells: Uint32Array; atomIndices: Uint32Array } => {
    const a = gridArrays(grid);
    if (a.cells.length < 2 * nx * ny * nz) throw new Error(`grid renderer: grid.cells has ${a.cells.length} values, need ${2 * nx * ny * nz}`);
    return a;
  };
  if (!grid.prepacked) plainGrid(); // throws before any texture is made
  const n = scene.atomCount;
  const maxRows = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  const atomRows = rowsFor(gl, n, shift, 'the atom data');

  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const pre = grid.prepacked;
  if (pre) validatePrepacked(pre, grid.dims, 'grid renderer'); // throws before any texture is filled
  const staged = pre && stagedFits(grid.stagedPairs, pre, gl, shift) ? grid.stagedPairs : undefined;
  const cells = newTexture(gl, gl.TEXTURE_3D);
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE);
  const atomList = staged ? staged.atomList : newTexture(gl, gl.TEXTURE_2D);
  const spheres = staged ? staged.spheres : newTexture(gl, gl.TEXTURE_2D);
  if (staged) staged.adopted = true;
  let radiusScale = 0;
  let cellWords: Uint32Array | null;
  let octant = false;
  let packed = true;
  let pairs: number | undefined;
  const viaPrepacked = pre !== undefined && uploadPrepacked(gl, { cells, atomList, spheres }, pre, grid.dims, shift, staged !== undefined);
  if (!viaPrepacked) plainGrid(); // the layouts below pack the plain grid: merged and checked here
  if (viaPrepacked) {
    radiusScale = pre.radiusScale;
    cellWords = null; // nothing to upgrade: the worker wrote the final codes (or none will come)
    octant = pre.octant;
    grid.prepacked = undefined; // consumed: a later setScene of this scene packs here
    grid.stagedPairs = undefined;
  } else if (rowCount(2 * (pairs ??= packedPairCount(grid)), shift) <= maxRows) {
    const p = packSpheres(scene, grid, pairs);
    radiusScale = p.radiusScale;
    cellWords = p.cells;
    gl.bindTexture(gl.TEXTURE_3D, cells);
    gl.texImage3D(gl.TEXTURE_3D, 0, gl.RG32UI, nx, ny, nz, 0, gl.RG_INTEGER, gl.UNSIGNED_INT, cellWords);
    upload2D(gl, atomList, shift, rowCount(2 * pairs, shift), gl.R32UI, gl.RED_INTEGER, gl.UNSIGNED_INT, p.atomList, 1, 2 * pairs);
    upload2D(gl, spheres, shift, rowCount(pairs, shift), gl.RGBA32UI, gl.RGBA_INTEGER, gl.UNSIGNED_INT, p.spheres, 4, pairs);
  } else {
    packed = false;
    const { atomIndices } = plainGrid();
    const listRows = rowsFor(gl, atomIndices.length, shift, 'the atom index list');
    cellWords = cellsWithDistances(grid);
    gl.bindTexture(gl.TEXTURE_3D, cells);
    gl.texImage3D(gl.TEXTURE_3D, 0, gl.RG32UI, nx, ny, nz, 0, gl.RG_INTEGER, gl.UNSIGNED_INT, cellWords);
    upload2D(gl, atomList, shift, listRows, gl.R32UI, gl.RED_INTEGER, gl.UNSIGNED_INT, atomIndices, 1, atomIndices.length);
    upload2D(gl, spheres, shift, atomRows, gl.RGBA32F, gl.RGBA, gl.FLOAT, dequantizeAtoms(scene, grid.origin), 4, n);
  }

  const colors = newTexture(gl, gl.TEXTURE_2D);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 1 << shift, atomRows);
  const tex: GridTextures = { cells, atomList, spheres, colors, packed, radiusScale, cellWords, octantDistances: octant, pairsAhead: staged !== undefined };
  uploadColors(gl, tex, shift, scene.colors, n);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindTexture(gl.TEXTURE_3D, null);
  return tex;
}

/**
 * Replaces the chessboard distance codes of the empty cells by their octant distances
 * (octantDistanceCodes) and uploads the cell texture again; a no-op once done.
 */
export function upgradeToOctantDistances(gl: WebGL2RenderingContext, tex: GridTextures, grid: GridData): void {
  const words = tex.cellWords;
  if (tex.octantDistances || words === null) return;
  const [nx, ny, nz] = grid.dims;
  const codes = octantDistanceCodes(grid.dims, gridArrays(grid).cells);
  for (let c = 0; c < codes.length; c++) if (words[2 * c + 1] === 0) words[2 * c] = codes[c]!;
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.bindTexture(gl.TEXTURE_3D, tex.cells);
  gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, nx, ny, nz, gl.RG_INTEGER, gl.UNSIGNED_INT, words);
  gl.bindTexture(gl.TEXTURE_3D, null);
  tex.cellWords = null;
  tex.octantDistances = true;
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
  for (const t of [tex.cells, tex.atomList, tex.spheres, tex.colors]) gl.deleteTexture(t);
}
