/**
 * GPU storage of a streamed volume, for both residency schemes. 3D data is x fastest
 * (UNPACK_ALIGNMENT 1), immutable storage (texStorage3D), zero-initialized by WebGL. uVolume
 * holds u8 voxels in R8, or — on the 16-bit path (voxel-format.ts) — u16 voxels in R16 / R32F /
 * R16F; the formats below say R8 for the 8-bit path.
 *
 *  thesis  uVolume      R8, dims = level-0 dims, 1 level, LINEAR; coarse bricks arrive upsampled.
 *  mip     uVolume      R8, base = level-0 dims rounded up to a multiple of 2^L (L = coarsest
 *                       level), L+1 mip levels; mip l holds pyramid level l at texel (brick·S)
 *                       (mip l has base/2^l ≥ ceil(dims/2^l) texels, so every level fits and
 *                       p / base addresses level-0 voxel p on every level); LINEAR_MIPMAP_NEAREST.
 *          uResidency   R8UI, one texel per level-0 brick region: finest resident level, 255 = none.
 *          uSlab0…3     only when level 0 exceeds SLAB_BUDGET in one texture (1024³ u8): level 0 in
 *                       z slabs of whole bricks plus one apron plane per inner edge (planSlabs),
 *                       LINEAR; uVolume then starts at level 1 (mip l−1 = level l, base halved).
 *                       Each slab's storage is allocated by the first level-0 brick that reaches it
 *                       (a 1×1×1 placeholder is bound until then; the indirection texture never
 *                       sends a sample there): the coarse levels of a 1024³ volume stream in
 *                       ~146 MB instead of 1.1 GB, and a load stopped early never holds level 0.
 *  preview      (PreviewTextures, before either) uVolume = the coarsest brick alone, its level's
 *               dims, 1 level, LINEAR, addressed like mip level L (p / (dims_L · 2^L)); uOccupancy
 *               one texel (0, 255): nothing skipped. The first image is drawn from it, so no
 *               full-size texture is allocated before the first image.
 *  both    uOccupancy   RG8, one texel per occupancy cell: (min, max), see occupancy.ts.
 *          uRangeOpacity R8, 256 × 256: max TF alpha over [min, max], see occupancy.ts.
 *          uTransfer    RGBA8, 256 × 1, LINEAR: the transfer function.
 */
import type { Box, Vec3i, VolumeLayout } from './layout.ts';
import { NOT_RESIDENT } from './level-map.ts';
import type { ResidencyScheme } from './residency.ts';
import type { VoxelArray } from './upsample.ts';
import { u16ToUnitFloat, voxelFormat, type VoxelFormat, type VoxelFormatName } from './voxel-format.ts';

export const UNIT = { volume: 0, transfer: 1, residency: 2, occupancy: 3, rangeOpacity: 4, depth: 5, slab0: 6 } as const;

/** Level-0 slabs of the mip scheme at most (texture units slab0 … slab0 + MAX_SLABS − 1). */
export const MAX_SLABS = 4;
/**
 * Largest single 3D texture the mip scheme allocates (bytes). Larger levels 0 go into z slabs:
 * SwiftShader, for one, loses the context on a 1 GiB texture but holds two of 513 MiB.
 */
export const SLAB_BUDGET = 512 * 2 ** 20;

/**
 * One z slab of level 0: texture planes [start, start + size) of the level-0 volume; it is
 * sampled for z in [core0, core1) and holds one apron plane beyond each inner core edge, so
 * LINEAR filtering across a slab boundary reads the same voxels as one texture would.
 */
export interface Slab {
  start: number;
  size: number;
  core0: number;
  core1: number;
}

/**
 * Level-0 slabs for a volume whose level 0 exceeds `budget` bytes in one texture (empty when it
 * fits): cores of a whole number of bricks, as few as the budget allows. Pure.
 */
export function planSlabs(dims: readonly number[], brickSize: number, bytesPerVoxel: number, budget = SLAB_BUDGET): Slab[] {
  const plane = dims[0]! * dims[1]! * bytesPerVoxel;
  if (plane * dims[2]! <= budget) return [];
  const bricksPerSlab = Math.floor((budget / plane - 2) / brickSize);
  if (bricksPerSlab < 1) throw new Error(`volume ${dims.join('x')}: one ${brickSize}-voxel layer of bricks exceeds the ${budget >> 20} MiB texture budget`);
  const depth = bricksPerSlab * brickSize;
  const slabs: Slab[] = [];
  for (let z = 0; z < dims[2]!; z += depth) {
    const core0 = z, core1 = Math.min(dims[2]!, z + depth);
    const start = Math.max(0, core0 - 1), end = Math.min(dims[2]!, core1 + 1);
    slabs.push({ start, size: end - start, core0, core1 });
  }
  if (slabs.length > MAX_SLABS) throw new Error(`volume ${dims.join('x')} needs ${slabs.length} level-0 slabs of ${budget >> 20} MiB, at most ${MAX_SLABS} fit`);
  return slabs;
}

/** The part of a level-0 box (x fastest data) each slab takes: z range in slab planes and the data's plane range. Pure. */
export function slabParts(slabs: readonly Slab[], box: Box): { slab: number; z: number; planes: [number, number] }[] {
  const out: { slab: number; z: number; planes: [number, number] }[] = [];
  const z0 = box.min[2], z1 = box.min[2] + box.size[2];
  slabs.forEach((s, i) => {
    const a = Math.max(z0, s.start), b = Math.min(z1, s.start + s.size);
    if (a < b) out.push({ slab: i, z: a - s.start, planes: [a - z0, b - z0] });
  });
  return out;
}

/** The WebGL state a lost context or a failed allocation leaves, as a clear error. */
export function checkContext(gl: WebGL2RenderingContext, what: string): void {
  if (gl.isContextLost()) throw new Error(`WebGL context lost (${what}): reload the page or open the volume again`);
}

function checkAllocation(gl: WebGL2RenderingContext, what: string): void {
  const e = gl.getError();
  if (e === gl.OUT_OF_MEMORY) throw new Error(`${what}: the GPU is out of memory`);
  checkContext(gl, what);
}

/** The first image's textures: the single coarsest brick, sampled like the thesis scheme's texture. */
export class PreviewTextures {
  readonly volume: WebGLTexture;
  readonly occupancy: WebGLTexture;
  /** 1 / (dims_L · 2^L) per axis: level-0 voxel space → the brick's texture coordinates. */
  readonly texScale: [number, number, number];
  readonly voxel: VoxelFormat;
  readonly bytes: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly layout: VolumeLayout,
    readonly level: number,
    data: VoxelArray,
    format: VoxelFormatName = 'r8',
  ) {
    checkContext(gl, 'volume preview');
    const l = layout.levels[level];
    if (!l || l.bricks.some((b) => b !== 1)) throw new Error(`preview: level ${level} is not a single brick`);
    const dims = l.dims;
    if (data.length !== dims[0] * dims[1] * dims[2]) throw new Error(`preview: ${data.length} voxels, level ${level} is ${dims.join('x')}`);
    this.voxel = voxelFormat(gl, format);
    const v = this.voxel;
    const wide = data instanceof Uint16Array;
    if (wide !== (v.bits === 16)) throw new Error(`preview texture is ${v.name}: it takes ${v.bits === 16 ? 'u16' : 'u8'} voxels, got ${wide ? 'u16' : 'u8'}`);
    const f = 2 ** level;
    this.texScale = [1 / (dims[0] * f), 1 / (dims[1] * f), 1 / (dims[2] * f)];
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    this.volume = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.volume);
    gl.bindTexture(gl.TEXTURE_3D, this.volume);
    gl.texStorage3D(gl.TEXTURE_3D, 1, v.internal, ...dims);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_3D, w, gl.CLAMP_TO_EDGE);
    gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, ...dims, v.format, v.type, v.float ? u16ToUnitFloat(data as Uint16Array) : data);
    this.occupancy = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.occupancy);
    gl.bindTexture(gl.TEXTURE_3D, this.occupancy);
    gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RG8, 1, 1, 1);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, gl.RG, gl.UNSIGNED_BYTE, new Uint8Array([0, 255]));
    this.bytes = v.bytes * dims[0] * dims[1] * dims[2] + 2;
    // No getError here: a synchronous round trip to the GPU process on the way to the first image.
  }

  bind(): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + UNIT.volume);
    gl.bindTexture(gl.TEXTURE_3D, this.volume);
    gl.activeTexture(gl.TEXTURE0 + UNIT.occupancy);
    gl.bindTexture(gl.TEXTURE_3D, this.occupancy);
  }

  dispose(): void {
    this.gl.deleteTexture(this.volume);
    this.gl.deleteTexture(this.occupancy);
  }
}

export class VolumeTextures {
  readonly volume: WebGLTexture;
  readonly residency: WebGLTexture | null = null;
  readonly occupancy: WebGLTexture;
  /** Base dims of uVolume. */
  readonly base: Vec3i;
  readonly mipLevels: number;
  /** Bytes of GPU memory allocated for the 3D textures (so far: slabs are allocated as level 0 arrives). */
  get bytes(): number {
    return this.bytes_;
  }
  readonly voxel: VoxelFormat;
  /** Mip scheme, large volumes: level 0 in z slabs (uVolume then holds levels 1 … L as mips 0 … L−1). */
  readonly slabs: Slab[] = [];
  /** Level-0 slab textures, null until a brick reaches the slab. */
  readonly slabTextures: (WebGLTexture | null)[] = [];
  /** Bound to the units of slabs not allocated yet (never sampled: see the header). */
  private placeholder: WebGLTexture | null = null;
  private bytes_ = 0;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly layout: VolumeLayout,
    readonly scheme: ResidencyScheme,
    readonly occupancyCells: Vec3i,
    format: VoxelFormatName = 'r8',
    /** Largest single texture of the mip scheme (bytes); level 0 above it goes into slabs. */
    maxTextureBytes: number = SLAB_BUDGET,
  ) {
    checkContext(gl, 'volume textures');
    this.voxel = voxelFormat(gl, format);
    const max = gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) as number | null;
    if (typeof max !== 'number' || !(max > 0)) throw new Error(`WebGL reports no 3D texture limit (${String(max)}): the context is unusable`);
    const L = layout.levels.length - 1;
    const f = 2 ** L;
    if (scheme === 'mip' && L > 0) this.slabs = planSlabs(layout.dims, layout.brickSize, this.voxel.bytes, maxTextureBytes);
    // With slabs the mip chain starts at level 1: base = level-1 dims rounded up to 2^(L-1).
    const first = this.slabs.length > 0 ? 1 : 0;
    this.base = scheme === 'mip' ? (layout.dims.map((d) => (Math.ceil(d / f) * f) >> first) as Vec3i) : [...layout.dims];
    if (this.base.some((d) => d > max)) throw new Error(`volume ${this.base.join('x')} exceeds this GPU's 3D texture limit of ${max} per axis`);
    if (this.slabs.length > 0 && (layout.dims[0] > max || layout.dims[1] > max)) throw new Error(`volume ${layout.dims.join('x')} exceeds this GPU's 3D texture limit of ${max} per axis`);
    this.mipLevels = scheme === 'mip' ? L + 1 - first : 1;
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    this.volume = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.volume);
    gl.bindTexture(gl.TEXTURE_3D, this.volume);
    gl.texStorage3D(gl.TEXTURE_3D, this.mipLevels, this.voxel.internal, ...this.base);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, scheme === 'mip' ? gl.LINEAR_MIPMAP_NEAREST : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_3D, w, gl.CLAMP_TO_EDGE);
    let bytes = 0;
    for (let l = 0; l < this.mipLevels; l++) bytes += this.voxel.bytes * Math.max(1, this.base[0] >> l) * Math.max(1, this.base[1] >> l) * Math.max(1, this.base[2] >> l);
    if (this.slabs.length > 0) {
      this.slabTextures = this.slabs.map(() => null);
      this.placeholder = gl.createTexture()!;
      gl.activeTexture(gl.TEXTURE0 + UNIT.slab0);
      gl.bindTexture(gl.TEXTURE_3D, this.placeholder);
      gl.texStorage3D(gl.TEXTURE_3D, 1, this.voxel.internal, 1, 1, 1);
      this.nearest(gl.TEXTURE_3D);
    }
    if (scheme === 'mip') {
      const cells = layout.levels[0]!.bricks;
      const tex = gl.createTexture()!;
      gl.activeTexture(gl.TEXTURE0 + UNIT.residency);
      gl.bindTexture(gl.TEXTURE_3D, tex);
      gl.texStorage3D(gl.TEXTURE_3D, 1, gl.R8UI, ...cells);
      this.nearest(gl.TEXTURE_3D);
      gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, ...cells, gl.RED_INTEGER, gl.UNSIGNED_BYTE, new Uint8Array(cells[0] * cells[1] * cells[2]).fill(NOT_RESIDENT));
      this.residency = tex;
      bytes += cells[0] * cells[1] * cells[2];
    }
    this.occupancy = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.occupancy);
    gl.bindTexture(gl.TEXTURE_3D, this.occupancy);
    gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RG8, ...occupancyCells);
    this.nearest(gl.TEXTURE_3D);
    const n = occupancyCells[0] * occupancyCells[1] * occupancyCells[2];
    const empty = new Uint8Array(2 * n);
    for (let i = 0; i < n; i++) empty[2 * i] = 255;
    gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, ...occupancyCells, gl.RG, gl.UNSIGNED_BYTE, empty);
    this.bytes_ = bytes + 2 * n;
    checkAllocation(gl, `volume textures (${this.base.join('x')})`);
  }

  /** Slab i's texture, allocated now if no brick reached it before. */
  private slabTexture(i: number): WebGLTexture {
    const have = this.slabTextures[i];
    if (have) return have;
    const gl = this.gl;
    const sl = this.slabs[i]!;
    const d = this.layout.dims;
    const t = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + UNIT.slab0 + i);
    gl.bindTexture(gl.TEXTURE_3D, t);
    gl.texStorage3D(gl.TEXTURE_3D, 1, this.voxel.internal, d[0], d[1], sl.size);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_3D, w, gl.CLAMP_TO_EDGE);
    checkAllocation(gl, `level-0 slab ${i + 1} of ${this.slabs.length} (${d[0]}x${d[1]}x${sl.size})`);
    this.slabTextures[i] = t;
    this.bytes_ += this.voxel.bytes * d[0] * d[1] * sl.size;
    return t;
  }

  private nearest(target: number): void {
    const gl = this.gl;
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(target, w, gl.CLAMP_TO_EDGE);
  }

  private sub(tex: WebGLTexture, unit: number, level: number, box: Box, format: number, data: Uint8Array): void {
    const gl = this.gl;
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_3D, tex);
    gl.texSubImage3D(gl.TEXTURE_3D, level, ...box.min, ...box.size, format, gl.UNSIGNED_BYTE, data);
  }

  private voxels(level: number, box: Box, data: VoxelArray): void {
    const v = this.voxel;
    const wide = data instanceof Uint16Array;
    if (wide !== (v.bits === 16)) throw new Error(`volume texture is ${v.name}: it takes ${v.bits === 16 ? 'u16' : 'u8'} voxels, got ${wide ? 'u16' : 'u8'}`);
    const gl = this.gl;
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    const src = v.float ? u16ToUnitFloat(data as Uint16Array) : data;
    if (this.slabs.length > 0) {
      if (level === 0) {
        const plane = box.size[0] * box.size[1];
        for (const part of slabParts(this.slabs, box)) {
          const t = this.slabTexture(part.slab);
          gl.activeTexture(gl.TEXTURE0 + UNIT.slab0 + part.slab);
          gl.bindTexture(gl.TEXTURE_3D, t);
          gl.texSubImage3D(gl.TEXTURE_3D, 0, box.min[0], box.min[1], part.z, box.size[0], box.size[1], part.planes[1] - part.planes[0], v.format, v.type, src.subarray(part.planes[0] * plane, part.planes[1] * plane));
        }
        return;
      }
      level -= 1;
    }
    gl.activeTexture(gl.TEXTURE0 + UNIT.volume);
    gl.bindTexture(gl.TEXTURE_3D, this.volume);
    gl.texSubImage3D(gl.TEXTURE_3D, level, ...box.min, ...box.size, v.format, v.type, src);
  }

  /** Thesis scheme: level-0 voxels (already upsampled). */
  uploadFull(box: Box, data: VoxelArray): void {
    if (this.scheme !== 'thesis') throw new Error('uploadFull: the mip scheme takes bricks per level');
    this.voxels(0, box, data);
  }

  /** Mip scheme: a brick's voxels into mip level `level` (box in level voxels). */
  uploadLevel(level: number, box: Box, data: VoxelArray): void {
    if (this.scheme !== 'mip') throw new Error('uploadLevel: the thesis scheme takes upsampled level-0 boxes');
    this.voxels(level, box, data);
  }

  uploadResidency(box: Box, data: Uint8Array): void {
    if (!this.residency) throw new Error('uploadResidency: no indirection texture in the thesis scheme');
    this.sub(this.residency, UNIT.residency, 0, box, this.gl.RED_INTEGER, data);
  }

  uploadOccupancy(box: Box, data: Uint8Array): void {
    this.sub(this.occupancy, UNIT.occupancy, 0, box, this.gl.RG, data);
  }

  bind(): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + UNIT.volume);
    gl.bindTexture(gl.TEXTURE_3D, this.volume);
    gl.activeTexture(gl.TEXTURE0 + UNIT.occupancy);
    gl.bindTexture(gl.TEXTURE_3D, this.occupancy);
    if (this.residency) {
      gl.activeTexture(gl.TEXTURE0 + UNIT.residency);
      gl.bindTexture(gl.TEXTURE_3D, this.residency);
    }
    this.slabTextures.forEach((t, i) => {
      gl.activeTexture(gl.TEXTURE0 + UNIT.slab0 + i);
      gl.bindTexture(gl.TEXTURE_3D, t ?? this.placeholder);
    });
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteTexture(this.volume);
    gl.deleteTexture(this.occupancy);
    if (this.residency) gl.deleteTexture(this.residency);
    for (const t of this.slabTextures) if (t) gl.deleteTexture(t);
    if (this.placeholder) gl.deleteTexture(this.placeholder);
  }
}
