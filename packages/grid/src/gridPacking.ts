/**
 * GPU layouts for the uniform grid on WebGL 1.0, which has neither 3D textures, integer textures
 * nor texelFetch: every array becomes a 2D texture read with NEAREST filtering at the centre of
 * a texel whose address is translated from a linear index in the fragment shader.
 *
 * Texture shapes. `texture2DLayout(count, maxWidth)` picks width = a power of two (so that the
 * division in the shader, index / width, is exact in float arithmetic) close to √count, and
 * height = ceil(count / width). Texel t lies at column t mod width, row floor(t / width); the
 * unused tail of the last row is zero.
 *
 * Address translation (GLSL ES 1.00, highp float, mirrored by `texelCoord` below):
 *     row = floor((t + 0.5) / width);   col = t - row * width;
 *     uv  = (vec2(col, row) + 0.5) / vec2(width, height);
 * The +0.5 keeps floor() away from an integer boundary. All indices, starts and counts travel as
 * float32 and are exact integers only below 2^24 (FLOAT_EXACT_LIMIT): the packers refuse larger
 * values with an error instead of drawing garbage.
 *
 * Byte layout of each texture (Float32 RGBA: 16 bytes per texel, little-endian IEEE 754 float32,
 * byte offset = 16 × t within the upload buffer; colours: 4 bytes per texel):
 *
 *   cells     RGBA32F, 2 cells per texel. Texel t holds cells 2t and 2t+1:
 *             bytes 0–3 R = start(2t)      bytes 4–7   G = count(2t)
 *             bytes 8–11 B = start(2t+1)   bytes 12–15 A = count(2t+1)
 *             Cell c = ix + nx·(iy + ny·iz); shader: t = floor(c / 2), use .rg if c is even, .ba if odd.
 *   atomList  RGBA32F, 4 atom indices per texel. Entry e (index into atomIndices) is component
 *             e mod 4 (R, G, B, A = bytes 0–3, 4–7, 8–11, 12–15) of texel floor(e / 4);
 *             shader: dot(texel, vec4(equal(vec4(e - 4t), vec4(0, 1, 2, 3)))).
 *   atoms     RGBA32F, 1 atom per texel: bytes 0–3 R = x, 4–7 G = y, 8–11 B = z (world, Å),
 *             12–15 A = radius (Å). Texel t = atom index.
 *   colors    RGBA8 (UNSIGNED_BYTE), 1 atom per texel: byte 0 R, 1 G, 2 B, 3 A (0–255). Texel t
 *             = atom index. The scene's colour array has exactly this layout, so setColors only
 *             pads it to the texture size; a float texture would quadruple memory for nothing.
 */

/** Largest integer n such that every integer in [0, n] is exact in float32 (the shader's arithmetic). */
export const FLOAT_EXACT_LIMIT = 1 << 24;

export interface Texture2DLayout {
  width: number;
  height: number;
  /** Number of texels in use (the rest of the last row is padding). */
  count: number;
}

export interface PackedTexture<T extends Float32Array | Uint8Array> extends Texture2DLayout {
  /** width × height × 4 components, ready for texImage2D. */
  data: T;
}

export class GridPackingError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'GridPackingError';
  }
}

function floorPow2(v: number): number {
  let p = 1;
  while (p * 2 <= v) p *= 2;
  return p;
}

/**
 * Shape of a 2D texture holding `count` texels: power-of-two width ≤ maxWidth close to √count,
 * height = ceil(count / width) ≤ maxHeight (default maxWidth). Throws if it cannot fit.
 */
export function texture2DLayout(count: number, maxWidth: number, maxHeight: number = maxWidth): Texture2DLayout {
  if (!Number.isInteger(count) || count < 0) {
    throw new GridPackingError(`texture2DLayout: count must be an integer ≥ 0, got ${count}`);
  }
  if (!(maxWidth >= 1) || !(maxHeight >= 1)) {
    throw new GridPackingError(`texture2DLayout: maximum size must be ≥ 1, got ${maxWidth}×${maxHeight}`);
  }
  const widthCap = floorPow2(Math.floor(maxWidth));
  let width = 1;
  const side = Math.ceil(Math.sqrt(Math.max(count, 1)));
  while (width < side && width < widthCap) width *= 2;
  const height = Math.max(1, Math.ceil(count / width));
  if (height > Math.floor(maxHeight)) {
    throw new GridPackingError(
      `texture2DLayout: ${count} texels do not fit a ${widthCap}×${Math.floor(maxHeight)} texture`,
    );
  }
  return { width, height, count };
}

/** JS twin of the GLSL address translation: texture coordinates (u, v) of the centre of texel t. */
export function texelCoord(t: number, layout: Texture2DLayout): [number, number] {
  const row = Math.floor((t + 0.5) / layout.width);
  const col = t - row * layout.width;
  return [(col + 0.5) / layout.width, (row + 0.5) / layout.height];
}

function checkExact(value: number, what: string): void {
  if (value >= FLOAT_EXACT_LIMIT) {
    throw new GridPackingError(
      `${what} ${value} reaches 2^24: float32 textures (WebGL 1.0) cannot address it exactly; use the WebGL2 grid renderer or a lower density`,
    );
  }
}

/** cells (start, count per cell) → RGBA32F, two cells per texel. */
export function packCells(cells: Uint32Array, maxSize: number): PackedTexture<Float32Array> {
  if (cells.length % 2 !== 0) throw new GridPackingError(`packCells: cells length ${cells.length} is odd`);
  const nCells = cells.length / 2;
  checkExact(nCells, 'packCells: cell count');
  const layout = texture2DLayout(Math.ceil(nCells / 2), maxSize);
  const data = new Float32Array(layout.width * layout.height * 4);
  let maxValue = 0;
  for (let i = 0; i < cells.length; i++) {
    const v = cells[i]!;
    data[i] = v;
    if (v > maxValue) maxValue = v;
  }
  checkExact(maxValue, 'packCells: start/count');
  return { ...layout, data };
}

/** atomIndices → RGBA32F, four indices per texel. */
export function packAtomList(atomIndices: Uint32Array, maxSize: number): PackedTexture<Float32Array> {
  checkExact(atomIndices.length, 'packAtomList: reference count');
  const layout = texture2DLayout(Math.ceil(atomIndices.length / 4), maxSize);
  const data = new Float32Array(layout.width * layout.height * 4);
  let maxValue = 0;
  for (let i = 0; i < atomIndices.length; i++) {
    const v = atomIndices[i]!;
    data[i] = v;
    if (v > maxValue) maxValue = v;
  }
  checkExact(maxValue, 'packAtomList: atom index');
  return { ...layout, data };
}

/** Atom centres and radii → RGBA32F (x, y, z, r), one atom per texel. */
export function packAtoms(
  x: Float32Array,
  y: Float32Array,
  z: Float32Array,
  radii: Float32Array,
  maxSize: number,
): PackedTexture<Float32Array> {
  const n = x.length;
  if (y.length !== n || z.length !== n || radii.length !== n) {
    throw new GridPackingError('packAtoms: x, y, z and radii differ in length');
  }
  checkExact(n, 'packAtoms: atom count');
  const layout = texture2DLayout(n, maxSize);
  const data = new Float32Array(layout.width * layout.height * 4);
  for (let i = 0; i < n; i++) {
    data[4 * i] = x[i]!;
    data[4 * i + 1] = y[i]!;
    data[4 * i + 2] = z[i]!;
    data[4 * i + 3] = radii[i]!;
  }
  return { ...layout, data };
}

/**
 * Quantized positions (3 × u16 per atom, position = bboxMin + q / 65535 × (bboxMax − bboxMin))
 * and radii → RGBA32F (x, y, z, r) with world coordinates, one atom per texel.
 */
export function packAtomsQuantized(
  positions: Uint16Array,
  bboxMin: readonly [number, number, number],
  bboxMax: readonly [number, number, number],
  radii: Float32Array,
  maxSize: number,
): PackedTexture<Float32Array> {
  const n = radii.length;
  if (positions.length !== 3 * n) {
    throw new GridPackingError(`packAtomsQuantized: ${positions.length} position components for ${n} atoms`);
  }
  checkExact(n, 'packAtomsQuantized: atom count');
  const layout = texture2DLayout(n, maxSize);
  const data = new Float32Array(layout.width * layout.height * 4);
  const s0 = (bboxMax[0] - bboxMin[0]) / 65535;
  const s1 = (bboxMax[1] - bboxMin[1]) / 65535;
  const s2 = (bboxMax[2] - bboxMin[2]) / 65535;
  for (let i = 0; i < n; i++) {
    data[4 * i] = bboxMin[0] + positions[3 * i]! * s0;
    data[4 * i + 1] = bboxMin[1] + positions[3 * i + 1]! * s1;
    data[4 * i + 2] = bboxMin[2] + positions[3 * i + 2]! * s2;
    data[4 * i + 3] = radii[i]!;
  }
  return { ...layout, data };
}

/**
 * RGBA colours (4 bytes per atom) → RGBA8 texture data padded to the layout. Returns the input
 * itself when it already has the padded size; writes into `out` when given and large enough.
 */
export function packColors(
  colors: Uint8Array,
  atomCount: number,
  maxSize: number,
  out?: Uint8Array,
): PackedTexture<Uint8Array> {
  if (colors.length < 4 * atomCount) {
    throw new GridPackingError(`packColors: ${colors.length} bytes for ${atomCount} atoms (need 4 per atom)`);
  }
  const layout = texture2DLayout(atomCount, maxSize);
  const size = layout.width * layout.height * 4;
  if (colors.length === size) return { ...layout, data: colors };
  const data = out && out.length === size ? out : new Uint8Array(size);
  data.set(colors.subarray(0, 4 * atomCount));
  data.fill(0, 4 * atomCount);
  return { ...layout, data };
}
