/**
 * The mesh message: a triangle (or line/point) mesh with quantized vertices, derived from the
 * thesis's 17-byte vertex (Figure 5.2) but padded to a 4-byte aligned 16-byte stride and with an
 * octahedral normal, so the vertex block uploads to one WebGL buffer as is.
 *
 *   {Float32[] positions, Uint8[] colours, Float32[] normals, indices?} -> Uint8Array (kind 4, format 1, version 1)
 *
 *    0  16  header, kind=4, format=1, version=1
 *           flags bit 0: indexed (drawElements); bit 1: u32 indices (else u16)
 *   16   4  u32 vertexCount V
 *   20   4  u32 indexCount I (0 when not indexed: drawArrays(mode, 0, V))
 *   24   4  u32 mode (a GL primitive enum: 0 POINTS, 1 LINES, 4 TRIANGLES, 5 TRIANGLE_STRIP, ...)
 *   28   4  u32 vertexStride = 16
 *   32  24  f64 × 3 bboxMin   quantization box of the vertex positions
 *   56  24  f64 × 3 bboxMax
 *   80 16V  vertices, 16 bytes each:
 *             0  u16 × 3 position (quantized to the box; UNSIGNED_SHORT, normalized → [0,1] of the box)
 *             6  u16     0 (padding)
 *             8  u8 × 4  colour RGBA (UNSIGNED_BYTE, normalized)
 *            12  i16 × 2 normal, octahedral snorm16 (SHORT, normalized; codecs.ts octNormal)
 *    .       indices: u16 × I or u32 × I; pad to 4
 *
 * decodeMesh returns the vertex block and the index buffer as views into the input.
 */
import { ByteReader, ByteWriter, MessageKind, align4, readHeader } from './bytes.ts';
import { octNormal } from './codecs.ts';
import { CodecError } from './errors.ts';
import { boundingBox, dequantizePositions, quantizeInterleaved, type Vec3 } from './quantize.ts';

export const MESH_FORMAT = 1;
export const MESH_VERSION = 1;
export const MESH_VERTEX_STRIDE = 16;
/** WebGL vertexAttribPointer parameters of the 16-byte vertex. */
export const MESH_VERTEX_LAYOUT = {
  stride: 16,
  position: { offset: 0, size: 3, type: 'UNSIGNED_SHORT', normalized: true },
  color: { offset: 8, size: 4, type: 'UNSIGNED_BYTE', normalized: true },
  normal: { offset: 12, size: 2, type: 'SHORT', normalized: true },
} as const;

export const MeshMode = { points: 0, lines: 1, lineStrip: 3, triangles: 4, triangleStrip: 5, triangleFan: 6 } as const;

export interface MeshInput {
  /** Float32 xyz per vertex */
  positions: Float32Array;
  /** RGB (3 per vertex) or RGBA (4 per vertex); default opaque white */
  colors?: Uint8Array;
  /** Float32 xyz per vertex (unit length); default (0, 0, 1) */
  normals?: Float32Array;
  /** triangle (or other primitive) indices: drawElements; omitted: drawArrays */
  indices?: Uint16Array | Uint32Array;
  /** GL primitive mode, default TRIANGLES (4) */
  mode?: number;
  /** quantization box; default the bounding box of the positions */
  bboxMin?: ArrayLike<number>;
  bboxMax?: ArrayLike<number>;
}

export interface MeshMessage {
  vertexCount: number;
  mode: number;
  bboxMin: Vec3;
  bboxMax: Vec3;
  /** interleaved 16-byte vertices (MESH_VERTEX_LAYOUT), a view into the message */
  vertices: Uint8Array;
  /** undefined for drawArrays */
  indices?: Uint16Array | Uint32Array;
}

function need(ok: boolean, what: string): void {
  if (!ok) throw new CodecError('invalid', -1, `encodeMesh: ${what}`);
}

// MeshInput -> Uint8Array (layout above)
export function encodeMesh(m: MeshInput): Uint8Array {
  need(m.positions.length % 3 === 0, 'positions length is not a multiple of 3');
  const V = m.positions.length / 3;
  const cw = m.colors ? m.colors.length / V : 4;
  need(!m.colors || V === 0 || cw === 3 || cw === 4, 'colors must be RGB or RGBA per vertex');
  need(!m.normals || m.normals.length === 3 * V, 'normals must be xyz per vertex');
  let min: ArrayLike<number> | undefined = m.bboxMin;
  let max: ArrayLike<number> | undefined = m.bboxMax;
  if (!min || !max) {
    const p = m.positions;
    const b = boundingBox(p.filter((_, i) => i % 3 === 0), p.filter((_, i) => i % 3 === 1), p.filter((_, i) => i % 3 === 2));
    min = b.min;
    max = b.max;
  }
  const indices = m.indices;
  const wide = !!indices && (indices instanceof Uint32Array || V > 65536);
  if (indices) for (let i = 0; i < indices.length; i++) need(indices[i]! < V, `index ${indices[i]} >= vertexCount ${V}`);
  const I = indices ? indices.length : 0;
  const w = new ByteWriter(align4(80 + 16 * V + I * (wide ? 4 : 2)));
  w.header(MessageKind.mesh, MESH_FORMAT, MESH_VERSION, (indices ? 1 : 0) | (wide ? 2 : 0));
  w.u32(V);
  w.u32(I);
  w.u32(m.mode ?? MeshMode.triangles);
  w.u32(MESH_VERTEX_STRIDE);
  for (let a = 0; a < 3; a++) w.f64(min[a]!);
  for (let a = 0; a < 3; a++) w.f64(max[a]!);
  const q = quantizeInterleaved(m.positions, min, max);
  const oct = m.normals ? octNormal.encode(m.normals) : undefined;
  const v = w.view;
  const bytes = w.bytes;
  let o = w.offset;
  for (let i = 0; i < V; i++, o += 16) {
    v.setUint16(o, q[3 * i]!, true);
    v.setUint16(o + 2, q[3 * i + 1]!, true);
    v.setUint16(o + 4, q[3 * i + 2]!, true);
    if (m.colors) {
      bytes[o + 8] = m.colors[cw * i]!;
      bytes[o + 9] = m.colors[cw * i + 1]!;
      bytes[o + 10] = m.colors[cw * i + 2]!;
      bytes[o + 11] = cw === 4 ? m.colors[cw * i + 3]! : 255;
    } else bytes.fill(255, o + 8, o + 12);
    v.setInt16(o + 12, oct ? oct[2 * i]! : 0, true);
    v.setInt16(o + 14, oct ? oct[2 * i + 1]! : 0, true);
  }
  w.offset = o;
  if (indices) {
    if (wide) for (let i = 0; i < I; i++) w.u32(indices[i]!);
    else for (let i = 0; i < I; i++) w.u16(indices[i]!);
  }
  w.pad4();
  return w.finish();
}

// Uint8Array -> MeshMessage (views into the input)
export function decodeMesh(bytes: ArrayBuffer | Uint8Array): MeshMessage {
  const r = new ByteReader(bytes);
  const h = readHeader(r, MessageKind.mesh, { [MESH_FORMAT]: MESH_VERSION });
  if (h.flags & ~3) throw new CodecError('unknown-codec', 8, `unknown mesh flags 0x${h.flags.toString(16)}`);
  const indexed = (h.flags & 1) !== 0;
  const wide = (h.flags & 2) !== 0;
  const V = r.u32('vertexCount');
  const I = r.u32('indexCount');
  const mode = r.u32('mode');
  const stride = r.u32('vertexStride');
  if (stride !== MESH_VERTEX_STRIDE) throw new CodecError('unknown-codec', 28, `vertex stride ${stride} is not known`);
  if (mode > 6) throw new CodecError('unknown-codec', 24, `primitive mode ${mode} is not known`);
  if (!indexed && I !== 0) throw new CodecError('invalid', 20, 'indexCount without the indexed flag');
  const bboxMin: Vec3 = [r.f64(), r.f64(), r.f64()];
  const bboxMax: Vec3 = [r.f64(), r.f64(), r.f64()];
  const vertices = r.u8View(r.checkCount(V, 16, 'vertices'), 'vertices');
  let indices: Uint16Array | Uint32Array | undefined;
  if (indexed) {
    indices = wide ? r.u32View(I, 'indices') : r.u16View(I, 'indices');
    let maxIndex = -1;
    for (let i = 0; i < indices.length; i++) if (indices[i]! > maxIndex) maxIndex = indices[i]!;
    if (maxIndex >= V) throw new CodecError('out-of-bounds', 80 + 16 * V, `index ${maxIndex} >= vertexCount ${V}`);
  }
  r.pad4();
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the mesh');
  return { vertexCount: V, mode, bboxMin, bboxMax, vertices, indices };
}

/** CPU-side attributes of a decoded mesh (for tests and non-WebGL consumers): Float32 xyz positions, RGBA, Float32 normals. */
export function meshAttributes(m: MeshMessage): { positions: Float32Array; colors: Uint8Array; normals: Float32Array } {
  const V = m.vertexCount;
  const q = new Uint16Array(3 * V);
  const colors = new Uint8Array(4 * V);
  const oct = new Int16Array(2 * V);
  const v = new DataView(m.vertices.buffer, m.vertices.byteOffset, m.vertices.byteLength);
  for (let i = 0, o = 0; i < V; i++, o += 16) {
    q[3 * i] = v.getUint16(o, true);
    q[3 * i + 1] = v.getUint16(o + 2, true);
    q[3 * i + 2] = v.getUint16(o + 4, true);
    colors.set(m.vertices.subarray(o + 8, o + 12), 4 * i);
    oct[2 * i] = v.getInt16(o + 12, true);
    oct[2 * i + 1] = v.getInt16(o + 14, true);
  }
  return { positions: dequantizePositions(q, m.bboxMin, m.bboxMax), colors, normals: octNormal.decode(oct) };
}
