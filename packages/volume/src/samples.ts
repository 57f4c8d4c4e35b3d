/**
 * Decoding stored samples into typed arrays: any of the file types, either endianness, from any
 * byte offset. The output is always a fresh array (never a view into the file), so the file's
 * bytes can be released.
 */
import { allocate, VolumeError, type VolumeData, type VolumeDType } from './model.ts';

/** Stored sample types of the readers; float64 and int32/uint32 become float32. */
export type StoredType = VolumeDType | 'float64' | 'int32' | 'uint32';

export const STORED_SIZE: Record<StoredType, number> = { uint8: 1, int8: 1, uint16: 2, int16: 2, float32: 4, float64: 8, int32: 4, uint32: 4 };

/** The model type a stored type is read into. */
export function modelType(t: StoredType): VolumeDType {
  return t === 'float64' || t === 'int32' || t === 'uint32' ? 'float32' : t;
}

/** Decodes `count` samples of type `type` at `offset`; the caller has checked the length. */
export function decodeSamples(file: string, bytes: Uint8Array, offset: number, count: number, type: StoredType, littleEndian: boolean): VolumeData {
  const size = STORED_SIZE[type];
  if (offset < 0 || offset + count * size > bytes.length) {
    throw new VolumeError(file, `data needs ${count * size} bytes at offset ${offset}, file has ${Math.max(0, bytes.length - offset)}`);
  }
  const out = allocate(modelType(type), count);
  if (size === 1) {
    (out as Uint8Array | Int8Array).set(type === 'int8' ? new Int8Array(bytes.buffer, bytes.byteOffset + offset, count) : bytes.subarray(offset, offset + count));
    return out;
  }
  const dv = new DataView(bytes.buffer, bytes.byteOffset + offset, count * size);
  const le = littleEndian;
  switch (type) {
    case 'uint16':
      for (let i = 0; i < count; i++) out[i] = dv.getUint16(2 * i, le);
      break;
    case 'int16':
      for (let i = 0; i < count; i++) out[i] = dv.getInt16(2 * i, le);
      break;
    case 'float32':
      for (let i = 0; i < count; i++) out[i] = dv.getFloat32(4 * i, le);
      break;
    case 'float64':
      for (let i = 0; i < count; i++) out[i] = dv.getFloat64(8 * i, le);
      break;
    case 'int32':
      for (let i = 0; i < count; i++) out[i] = dv.getInt32(4 * i, le);
      break;
    case 'uint32':
      for (let i = 0; i < count; i++) out[i] = dv.getUint32(4 * i, le);
      break;
    default:
      throw new VolumeError(file, `unsupported sample type ${type}`);
  }
  return out;
}
