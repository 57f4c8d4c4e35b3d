/**
 * The texture format of the volume's voxels. The 8-bit path stores u8 voxels in R8. The 16-bit
 * path (CT and other 16-bit sources) keeps u16 voxels — 0 … 65535 over the volume's value range —
 * in the best format the GPU filters: normalized R16 (EXT_texture_norm16: exactly the 16 bits),
 * else R32F when float textures filter (OES_texture_float_linear: exact), else R16F (core WebGL2,
 * filterable; an 11-bit mantissa). Without any of them the 16-bit request falls back to 8 bits.
 * Every format samples to [0, 1] in the shader, so the ray marcher is the same for all.
 */

export type VoxelPrecision = 8 | 16;
export type VoxelFormatName = 'r8' | 'r16-norm' | 'r32f' | 'r16f';

export interface VoxelCaps {
  norm16: boolean;
  floatLinear: boolean;
  /** R16F filtering (core in WebGL2; false only to test the fallback). */
  halfFloat: boolean;
}

/** The format for a requested precision and the GPU's capabilities (pure). */
export function chooseVoxelFormat(precision: VoxelPrecision, caps: VoxelCaps): VoxelFormatName {
  if (precision === 8) return 'r8';
  if (caps.norm16) return 'r16-norm';
  if (caps.floatLinear) return 'r32f';
  if (caps.halfFloat) return 'r16f';
  return 'r8';
}

export interface VoxelFormat {
  name: VoxelFormatName;
  /** 8 or 16: the voxel arrays the textures take (Uint8Array or Uint16Array). */
  bits: VoxelPrecision;
  internal: number;
  format: number;
  type: number;
  /** GPU bytes per texel. */
  bytes: number;
  /** Uploaded as Float32Array in [0, 1] (the float formats). */
  float: boolean;
}

const R16_EXT = 0x822a;

export function voxelCaps(gl: WebGL2RenderingContext): VoxelCaps {
  return { norm16: gl.getExtension('EXT_texture_norm16') !== null, floatLinear: gl.getExtension('OES_texture_float_linear') !== null, halfFloat: true };
}

export function voxelFormat(gl: WebGL2RenderingContext, name: VoxelFormatName): VoxelFormat {
  switch (name) {
    case 'r8':
      return { name, bits: 8, internal: gl.R8, format: gl.RED, type: gl.UNSIGNED_BYTE, bytes: 1, float: false };
    case 'r16-norm':
      if (!gl.getExtension('EXT_texture_norm16')) throw new Error('EXT_texture_norm16 is not available');
      return { name, bits: 16, internal: R16_EXT, format: gl.RED, type: gl.UNSIGNED_SHORT, bytes: 2, float: false };
    case 'r32f':
      if (!gl.getExtension('OES_texture_float_linear')) throw new Error('OES_texture_float_linear is not available');
      return { name, bits: 16, internal: gl.R32F, format: gl.RED, type: gl.FLOAT, bytes: 4, float: true };
    case 'r16f':
      return { name, bits: 16, internal: gl.R16F, format: gl.RED, type: gl.FLOAT, bytes: 2, float: true };
  }
}

/** u16 voxels → [0, 1] floats for the float formats. */
export function u16ToUnitFloat(src: Uint16Array): Float32Array {
  const out = new Float32Array(src.length);
  for (let i = 0; i < src.length; i++) out[i] = src[i]! / 65535;
  return out;
}
