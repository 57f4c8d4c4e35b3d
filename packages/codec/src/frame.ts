/**
 * Trajectory frames, two formats, plus the per-session atom table that format 2 relies on.
 *
 * ── Atom table (kind 2, format 1, version 1): static per-atom data, sent once per session ──
 *
 *   AtomTable -> Uint8Array
 *
 *    0  16  header (bytes.ts), kind=2, format=1, version=1, flags=0
 *   16   4  u32 atomCount n
 *   20   4  u32 chainCount c (<= 65536)
 *   24   4  u32 frameCount (0 = unknown / live)
 *   28   4  u32 keyInterval N (a key frame at least every N frames; 0 = every frame is a key frame)
 *   32  24  f64 × 3 bboxMin   trajectory quantization box (frames carry their own box too)
 *   56  24  f64 × 3 bboxMax
 *   80   4  u32 nameByteLength L
 *   84   L  name UTF-8; pad to 4
 *    .  4n  radii f32 × n (Å)
 *    .  4n  colors u8 × 4n (RGBA)
 *    .   n  element u8 × n; pad to 4
 *    .  2n  chainIndex u16 × n; pad to 4
 *    .      chainIds: c × { u16 byteLength, UTF-8 }; pad to 4
 *
 * ── Frame format 1 (kind 3, format 1, version 1): the thesis layout (Figure 5.2) ──
 *
 *   {Float32[] spheres, mesh} -> Uint8Array; positions quantized to the cube of the bounding box
 *
 *    0  16  header, kind=3, format=1, version=1, flags bit 0: body Snappy-compressed
 *   (flags bit 0 only) 16: u32 body length B, 20: u32 stored (compressed) length C, C bytes from 24
 *   body (byte-for-byte Figure 5.2, packed, no padding):
 *      4 × f32   bounding box: center x, y, z, longest edge E
 *      u32       sphereCount S
 *      S × 13    u16 x, y, z (quantized to [center - E/2, center + E/2] on every axis),
 *                f32 radius, u8 r, g, b
 *      u32       vertexCount V
 *      V × 17    u16 x, y, z (same cube), u8 r, g, b, f32 nx, ny (nz = +sqrt(1 - nx² - ny²))
 *      u32       triangleCount T
 *      T × 12    u32 × 3 vertex indices
 *   zero padding to a multiple of 4 bytes (byteLength includes it)
 *   The packed records are unaligned, so decoding copies (one loop over atoms and vertices).
 *
 * ── Frame format 2 (kind 3, format 2, version 1): positions only ──
 *
 *   Float32[] xyz -> Uint16[] (quantize-u16) [-> Int32[] (delta vs. reference frame)
 *   -> Uint8[] (zigzag-varint)] [-> Uint8[] (snappy)]
 *   or Float32[] xyz -> Uint16[] (quantize-u16) -> 2 × Int32[] (predict: temporal, spatial or
 *   hybrid) -> Uint32[] words (bitpack: zigzag, blocks of 2^L values) [-> Uint8[] (snappy)]
 *
 *    0  16  header, kind=3, format=2, version=1, flags=0
 *   16   4  u32 frameIndex
 *   20   4  u32 atomCount n
 *   24   4  u32 referenceFrame  (0xFFFFFFFF: key frame; else the frame the deltas are against)
 *   28   4  u32 payloadLength   bytes of the payload before the byte codec (snappy), or stored bytes
 *   32   4  u32 storedLength    bytes stored at offset 104
 *   36   1  u8 chainLength k (1..7)
 *   37   7  u8 × 7 codec ids in encode order, unused = 0 (1 quantize-u16, 2 delta, 3 zigzag-varint,
 *           4 snappy, 5 predict, 6 bitpack)
 *   44   4  u32 0 (reserved)
 *   48  24  f64 × 3 bboxMin   quantization box: v = min + q · (max - min) / 65535
 *   72  24  f64 × 3 bboxMax
 *   96   8  f64 time (ps; NaN when unknown)
 *  104   .  payload (storedLength bytes); zero padding to a multiple of 4
 *
 *   Known chains: [1] raw u16 (payload = u16 × 3n, returned as a view: no per-atom loop),
 *   [1,4] Snappy of raw u16, [1,2,3] delta + zigzag-varint, [1,2,3,4] the same Snappy-compressed,
 *   [1,5,6] predictor + block bit-packing (key or delta frame; payload layout: frame2-pack.ts),
 *   [1,5,6,4] the same Snappy-compressed.
 */
import { ByteReader, ByteWriter, MessageKind, align4, encodeUtf8, readHeader } from './bytes.ts';
import { CodecId, boxForErrorBound, decodeDeltaVarint, temporalDelta, zigzagVarint } from './codecs.ts';
import { CodecError } from './errors.ts';
import { decodePackedPayload, encodePackedPayload, nearSteps, type PackOptions } from './frame2-pack.ts';
import type { DecodeBackend } from './frame2-wasm.ts';
import type { PredictorName } from './predict.ts';
import { boundingBox, quantizeInterleaved, quantizationStep, type Vec3 } from './quantize.ts';
import { ensureSnappy, snappyCompress, snappyUncompress } from './snappy.ts';

// ---------------------------------------------------------------------------------------------
// atom table

export interface AtomTable {
  name: string;
  atomCount: number;
  frameCount: number;
  keyInterval: number;
  bboxMin: Vec3;
  bboxMax: Vec3;
  radii: Float32Array;
  /** RGBA, 4 per atom */
  colors: Uint8Array;
  element: Uint8Array;
  chainIndex: Uint16Array;
  chainIds: string[];
}

export const ATOMS_FORMAT = 1;
export const ATOMS_VERSION = 1;

function need(ok: boolean, what: string): void {
  if (!ok) throw new CodecError('invalid', -1, what);
}

// AtomTable -> Uint8Array (layout above)
export function encodeAtomTable(t: AtomTable): Uint8Array {
  const n = t.atomCount;
  need(Number.isInteger(n) && n >= 0 && n <= 0xffffffff, 'atomCount is not a u32');
  need(t.radii.length === n && t.element.length === n && t.chainIndex.length === n && t.colors.length === 4 * n, 'atom table arrays do not match atomCount (colors: RGBA, 4 per atom)');
  need(t.chainIds.length <= 65536, 'more than 65536 chains');
  const name = encodeUtf8(t.name);
  const chains = t.chainIds.map(encodeUtf8);
  let size = align4(84 + name.length) + 8 * n;
  size = align4(size + n);
  size = align4(size + 2 * n);
  size = align4(size + chains.reduce((s, c) => s + 2 + c.length, 0));
  const w = new ByteWriter(size);
  w.header(MessageKind.atoms, ATOMS_FORMAT, ATOMS_VERSION, 0);
  w.u32(n);
  w.u32(chains.length);
  w.u32(t.frameCount);
  w.u32(t.keyInterval);
  for (let a = 0; a < 3; a++) w.f64(t.bboxMin[a]!);
  for (let a = 0; a < 3; a++) w.f64(t.bboxMax[a]!);
  w.u32(name.length);
  w.raw(name);
  w.pad4();
  w.array(t.radii);
  w.array(t.colors);
  w.array(t.element);
  w.pad4();
  w.array(t.chainIndex);
  w.pad4();
  for (const c of chains) {
    need(c.length <= 0xffff, 'chain id too long');
    w.u16(c.length);
    w.raw(c);
  }
  w.pad4();
  return w.finish();
}

// Uint8Array -> AtomTable (typed arrays are views into the input)
export function decodeAtomTable(bytes: ArrayBuffer | Uint8Array): AtomTable {
  const r = new ByteReader(bytes);
  readHeader(r, MessageKind.atoms, { [ATOMS_FORMAT]: ATOMS_VERSION });
  const n = r.u32('atomCount');
  const chainCount = r.u32('chainCount');
  const frameCount = r.u32('frameCount');
  const keyInterval = r.u32('keyInterval');
  const bboxMin: Vec3 = [r.f64(), r.f64(), r.f64()];
  const bboxMax: Vec3 = [r.f64(), r.f64(), r.f64()];
  const name = r.string(r.u32('nameByteLength'), 'name');
  r.pad4();
  r.checkCount(n, 11, 'per-atom sections');
  const radii = r.f32View(n, 'radii');
  const colors = r.u8View(4 * n, 'colors');
  const element = r.u8View(n, 'element');
  r.pad4();
  const chainIndex = r.u16View(n, 'chainIndex');
  r.pad4();
  if (chainCount > 65536) throw new CodecError('out-of-bounds', 20, `chainCount ${chainCount} exceeds 65536`);
  r.checkCount(chainCount, 2, 'chainIds');
  const chainIds: string[] = [];
  for (let i = 0; i < chainCount; i++) chainIds.push(r.string(r.u16('chain id length'), 'chain id'));
  r.pad4();
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the atom table');
  return { name, atomCount: n, frameCount, keyInterval, bboxMin, bboxMax, radii, colors, element, chainIndex, chainIds };
}

// ---------------------------------------------------------------------------------------------
// frame format 2

export const FRAME_VERSION = 1;
const KEY = 0xffffffff;
const F2_PAYLOAD = 104;

export interface Frame2 {
  format: 2;
  frameIndex: number;
  atomCount: number;
  /** simulation time in ps, NaN when unknown */
  time: number;
  bboxMin: Vec3;
  bboxMax: Vec3;
  /** u16 × 3 per atom; a view into the message for the raw chain, otherwise freshly decoded */
  positions: Uint16Array;
  /** the frame the deltas were against, or -1 for a key frame */
  referenceFrame: number;
  /** codec chain in encode order, e.g. ['quantize-u16', 'delta', 'zigzag-varint', 'snappy'] */
  chain: string[];
  /** chain [1,5,6] only: the predictor the frame was coded with */
  predictor?: PredictorName;
}

const CHAIN_NAMES: Record<number, string> = { 1: 'quantize-u16', 2: 'delta', 3: 'zigzag-varint', 4: 'snappy', 5: 'predict', 6: 'bitpack' };

/** Integer stage of format 2: 'varint' (chains [1], [1,2,3]) or 'bitpack' (chain [1,5,6]). */
export type FramePack = 'varint' | 'bitpack';

export interface EncodeFrameOptions {
  frameIndex: number;
  /** quantization box of `positions` */
  bboxMin: ArrayLike<number>;
  bboxMax: ArrayLike<number>;
  time?: number;
  /** code against this (already quantized) frame: temporal delta + zigzag-varint */
  reference?: { frameIndex: number; positions: Uint16Array };
  /** Snappy-compress the payload (needs ensureSnappy()/setSnappy()) */
  snappy?: boolean;
  /**
   * 'bitpack': chain [1,5,6] for key and delta frames alike (the encoder picks the smallest
   * predictor; a delta frame may come out as a key frame). Default 'varint' ([1] / [1,2,3]).
   */
  pack?: FramePack;
  /** chain [1,5,6] only: force a predictor, thresholds or block size (tests, vectors) */
  packOptions?: PackOptions;
}

// Uint16[] (quantized positions) -> Uint8Array frame message (format 2)
export function encodeFrame2(positions: Uint16Array, o: EncodeFrameOptions): Uint8Array {
  need(positions.length % 3 === 0, 'positions length is not a multiple of 3');
  const n = positions.length / 3;
  const chain: number[] = [CodecId.quantizeU16];
  let payload: Uint8Array;
  let key = !o.reference;
  if (o.reference) {
    need(o.reference.positions.length === positions.length, 'reference frame has another atom count');
    need(Number.isInteger(o.reference.frameIndex) && o.reference.frameIndex >= 0 && o.reference.frameIndex < KEY, 'reference frameIndex is not a u32');
  }
  need(o.pack === undefined || o.pack === 'varint' || o.pack === 'bitpack', `unknown pack ${String(o.pack)} (varint or bitpack)`);
  if (o.pack === 'bitpack') {
    chain.push(CodecId.predict, CodecId.bitpack);
    const packed = encodePackedPayload(positions, o.reference?.positions, nearSteps(quantizationStep(o.bboxMin, o.bboxMax)), o.packOptions);
    payload = packed.payload;
    key = packed.predictor === 'spatial';
  } else if (o.reference) {
    chain.push(CodecId.delta, CodecId.zigzagVarint);
    payload = zigzagVarint.encode(temporalDelta.encode(positions, { reference: o.reference.positions }), { count: positions.length });
  } else {
    payload = new Uint8Array(positions.buffer, positions.byteOffset, positions.byteLength);
  }
  const payloadLength = payload.length;
  if (o.snappy) {
    chain.push(CodecId.snappy);
    payload = snappyCompress(payload);
  }
  const w = new ByteWriter(align4(F2_PAYLOAD + payload.length));
  w.header(MessageKind.frame, 2, FRAME_VERSION, 0);
  w.u32(o.frameIndex);
  w.u32(n);
  w.u32(key ? KEY : o.reference!.frameIndex);
  w.u32(payloadLength);
  w.u32(payload.length);
  w.u8(chain.length);
  for (let i = 0; i < 7; i++) w.u8(chain[i] ?? 0);
  w.u32(0);
  for (let a = 0; a < 3; a++) w.f64(o.bboxMin[a]!);
  for (let a = 0; a < 3; a++) w.f64(o.bboxMax[a]!);
  w.f64(o.time ?? NaN);
  w.raw(payload);
  w.pad4();
  return w.finish();
}

function decodeFrame2(r: ByteReader, reference: Uint16Array | undefined, out: Uint16Array | undefined, backend: DecodeBackend | undefined): Frame2 {
  const frameIndex = r.u32('frameIndex');
  const n = r.u32('atomCount');
  const ref = r.u32('referenceFrame');
  const payloadLength = r.u32('payloadLength');
  const storedLength = r.u32('storedLength');
  const k = r.u8('chainLength');
  const ids: number[] = [];
  for (let i = 0; i < 7; i++) ids.push(r.u8('codec id'));
  r.u32('reserved');
  const bboxMin: Vec3 = [r.f64(), r.f64(), r.f64()];
  const bboxMax: Vec3 = [r.f64(), r.f64(), r.f64()];
  const time = r.f64('time');
  const chain = ids.slice(0, Math.min(k, 7));
  for (let i = 0; i < chain.length; i++) {
    if (!(chain[i]! in CHAIN_NAMES)) throw new CodecError('unknown-codec', 37 + i, `codec id ${chain[i]} is not known`);
  }
  const key = chain.join(',');
  const snappy = chain[chain.length - 1] === CodecId.snappy;
  const delta = key === '1,2,3' || key === '1,2,3,4';
  const packed = key === '1,5,6' || key === '1,5,6,4';
  if (!(key === '1' || key === '1,4' || delta || packed)) throw new CodecError('unknown-codec', 36, `codec chain [${key}] is not known`);
  if (!packed && delta === (ref === KEY)) throw new CodecError('invalid', 24, delta ? 'delta frame without a reference frame index' : 'key frame with a reference frame index');
  const storedAt = r.offset;
  const stored = r.rawView(storedLength, 'payload');
  r.pad4();
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes in the frame');
  // the payload has an exact (raw) or bounded (varint: <= 3 bytes per value) size: check before decoding
  const values = 3 * n;
  if (!Number.isSafeInteger(values)) throw new CodecError('out-of-bounds', 20, 'atomCount overflow');
  // bitpack: header + class map + 2 stream headers, then at most 26 bits per value (17-bit low part, or 8 + 17 bits of exception, plus block headers)
  const packedMax = 4 + 4 * Math.ceil(n / 16) + 24 + 4 * values;
  if (packed ? payloadLength < 28 || payloadLength > packedMax : delta ? payloadLength < values || payloadLength > 3 * values : payloadLength !== 2 * values) {
    throw new CodecError('out-of-bounds', 28, `payloadLength ${payloadLength} does not fit ${n} atoms`);
  }
  if (!snappy && storedLength !== payloadLength) throw new CodecError('invalid', 32, 'storedLength != payloadLength without a byte codec');
  const payload = snappy ? snappyUncompress(stored, payloadLength, storedAt) : stored;
  let positions: Uint16Array;
  let predictor: PredictorName | undefined;
  if (packed) {
    const d = decodePackedPayload(payload, n, ref === KEY, reference, storedAt, frameIndex, ref, out && out.length === values ? { out, backend } : { backend });
    positions = d.positions;
    predictor = d.predictor;
  } else if (delta) {
    if (!reference) throw new CodecError('missing-reference', 24, `frame ${frameIndex} is coded against frame ${ref}: decode from its key frame`);
    if (reference.length !== values) throw new CodecError('invalid', 20, `reference has ${reference.length / 3} atoms, frame ${n}`);
    positions = decodeDeltaVarint(payload, reference);
  } else {
    positions = payload.byteOffset % 2 === 0 ? new Uint16Array(payload.buffer, payload.byteOffset, values) : new Uint16Array(payload.slice().buffer);
  }
  const f: Frame2 = { format: 2, frameIndex, atomCount: n, time, bboxMin, bboxMax, positions, referenceFrame: ref === KEY ? -1 : ref, chain: chain.map((c) => CHAIN_NAMES[c]!) };
  if (predictor !== undefined) f.predictor = predictor;
  return f;
}

// ---------------------------------------------------------------------------------------------
// frame format 1 (thesis)

export interface ThesisMesh {
  /** Float32 xyz per vertex (encode) / Uint16 quantized xyz per vertex (decode) */
  positions: Float32Array;
  /** RGB, 3 per vertex */
  colors: Uint8Array;
  /** Float32 xyz per vertex (only x and y are sent) */
  normals: Float32Array;
  /** u32 × 3 per triangle */
  indices: Uint32Array;
}

export interface ThesisFrameInput {
  /** Float32 xyz per sphere */
  positions: Float32Array;
  radii: Float32Array;
  /** RGB, 3 per sphere */
  colors: Uint8Array;
  mesh?: ThesisMesh;
}

export interface Frame1 {
  format: 1;
  /** bounding box as sent: center and longest edge */
  center: Vec3;
  longestEdge: number;
  /** the quantization cube [center - E/2, center + E/2] */
  bboxMin: Vec3;
  bboxMax: Vec3;
  atomCount: number;
  positions: Uint16Array;
  radii: Float32Array;
  colors: Uint8Array;
  vertexCount: number;
  vertexPositions: Uint16Array;
  vertexColors: Uint8Array;
  /** xyz per vertex, z reconstructed (>= 0) */
  normals: Float32Array;
  /** 3 per triangle */
  indices: Uint32Array;
}

/** The thesis bounding box of spheres and vertices: center and longest edge, and its cube. */
export function thesisBox(...points: Float32Array[]): { center: Vec3; longestEdge: number; bboxMin: Vec3; bboxMax: Vec3 } {
  const lo: Vec3 = [Infinity, Infinity, Infinity];
  const hi: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const p of points) {
    for (let i = 0; i < p.length; i += 3) {
      for (let a = 0; a < 3; a++) {
        const v = p[i + a]!;
        if (v < lo[a]!) lo[a] = v;
        if (v > hi[a]!) hi[a] = v;
      }
    }
  }
  if (!(lo[0] <= hi[0])) return { center: [0, 0, 0], longestEdge: 0, bboxMin: [0, 0, 0], bboxMax: [0, 0, 0] };
  // center and edge are sent as f32: compute the cube from the rounded values so both sides agree
  const center: Vec3 = [Math.fround((lo[0] + hi[0]) / 2), Math.fround((lo[1] + hi[1]) / 2), Math.fround((lo[2] + hi[2]) / 2)];
  let e = 0;
  for (let a = 0; a < 3; a++) e = Math.max(e, hi[a]! - center[a]!, center[a]! - lo[a]!);
  // longest edge, rounded up in f32 so the cube still contains every point
  let longestEdge = Math.fround(2 * e);
  if (longestEdge < 2 * e) longestEdge = Math.fround(longestEdge * (1 + 2 ** -23));
  return { center, longestEdge, ...cube(center, longestEdge) };
}

function cube(center: Vec3, e: number): { bboxMin: Vec3; bboxMax: Vec3 } {
  return {
    bboxMin: [center[0] - e / 2, center[1] - e / 2, center[2] - e / 2],
    bboxMax: [center[0] + e / 2, center[1] + e / 2, center[2] + e / 2],
  };
}

// {Float32[] spheres, mesh} -> Uint8Array (thesis Figure 5.2 body; u16 positions in the bounding cube)
export function encodeFrame1(f: ThesisFrameInput, opts: { snappy?: boolean } = {}): Uint8Array {
  const S = f.radii.length;
  need(f.positions.length === 3 * S && f.colors.length === 3 * S, 'sphere arrays do not match (positions xyz, colors RGB)');
  const m = f.mesh;
  const V = m ? m.positions.length / 3 : 0;
  const T = m ? m.indices.length / 3 : 0;
  if (m) {
    need(Number.isInteger(V) && m.colors.length === 3 * V && m.normals.length === 3 * V, 'mesh arrays do not match (positions xyz, colors RGB, normals xyz)');
    need(Number.isInteger(T), 'mesh indices are not a multiple of 3');
    for (let i = 0; i < m.indices.length; i++) need(m.indices[i]! < V, `mesh index ${m.indices[i]} >= vertexCount ${V}`);
  }
  const box = thesisBox(f.positions, ...(m ? [m.positions] : []));
  const bodyLength = 16 + 4 + 13 * S + 4 + 17 * V + 4 + 12 * T;
  const body = new Uint8Array(bodyLength);
  const v = new DataView(body.buffer);
  let o = 0;
  for (let a = 0; a < 3; a++, o += 4) v.setFloat32(o, box.center[a]!, true);
  v.setFloat32(o, box.longestEdge, true);
  o += 4;
  v.setUint32(o, S, true);
  o += 4;
  const qs = quantizeInterleaved(f.positions, box.bboxMin, box.bboxMax);
  for (let i = 0; i < S; i++, o += 13) {
    v.setUint16(o, qs[3 * i]!, true);
    v.setUint16(o + 2, qs[3 * i + 1]!, true);
    v.setUint16(o + 4, qs[3 * i + 2]!, true);
    v.setFloat32(o + 6, f.radii[i]!, true);
    body[o + 10] = f.colors[3 * i]!;
    body[o + 11] = f.colors[3 * i + 1]!;
    body[o + 12] = f.colors[3 * i + 2]!;
  }
  v.setUint32(o, V, true);
  o += 4;
  if (m) {
    const qv = quantizeInterleaved(m.positions, box.bboxMin, box.bboxMax);
    for (let i = 0; i < V; i++, o += 17) {
      v.setUint16(o, qv[3 * i]!, true);
      v.setUint16(o + 2, qv[3 * i + 1]!, true);
      v.setUint16(o + 4, qv[3 * i + 2]!, true);
      body[o + 6] = m.colors[3 * i]!;
      body[o + 7] = m.colors[3 * i + 1]!;
      body[o + 8] = m.colors[3 * i + 2]!;
      v.setFloat32(o + 9, m.normals[3 * i]!, true);
      v.setFloat32(o + 13, m.normals[3 * i + 1]!, true);
    }
  }
  v.setUint32(o, T, true);
  o += 4;
  if (m) for (let i = 0; i < m.indices.length; i++, o += 4) v.setUint32(o, m.indices[i]!, true);
  let stored: Uint8Array = body;
  if (opts.snappy) stored = snappyCompress(body);
  const start = opts.snappy ? 24 : 16;
  const w = new ByteWriter(align4(start + stored.length));
  w.header(MessageKind.frame, 1, FRAME_VERSION, opts.snappy ? 1 : 0);
  if (opts.snappy) {
    w.u32(bodyLength);
    w.u32(stored.length);
  }
  w.raw(stored);
  w.pad4();
  return w.finish();
}

function decodeFrame1(r: ByteReader, flags: number): Frame1 {
  if (flags & ~1) throw new CodecError('unknown-codec', 8, `unknown frame flags 0x${flags.toString(16)}`);
  let body: Uint8Array<ArrayBufferLike>;
  let base: number; // offset of the body in the message, for error offsets
  if (flags & 1) {
    const length = r.u32('uncompressed body length');
    const storedLength = r.u32('stored body length');
    base = r.offset;
    body = snappyUncompress(r.rawView(storedLength, 'body'), length, base);
    r.pad4();
    if (r.offset !== r.end) throw new CodecError('invalid', r.offset, 'trailing bytes after the compressed body');
  } else {
    base = r.offset;
    body = r.rawView(r.end - r.offset, 'body');
  }
  const br = new ByteReader(body, 1);
  const at = (e: unknown): never => {
    if (e instanceof CodecError) throw new CodecError(e.code, e.offset + base, e.message);
    throw e;
  };
  try {
    const center: Vec3 = [br.f32('center'), br.f32('center'), br.f32('center')];
    const longestEdge = br.f32('longest edge');
    const box = cube(center, longestEdge);
    const S = br.u32('sphereCount');
    br.checkCount(S, 13, 'spheres');
    const positions = new Uint16Array(3 * S);
    const radii = new Float32Array(S);
    const colors = new Uint8Array(3 * S);
    const v = br.view;
    let o = br.offset;
    for (let i = 0; i < S; i++, o += 13) {
      positions[3 * i] = v.getUint16(o, true);
      positions[3 * i + 1] = v.getUint16(o + 2, true);
      positions[3 * i + 2] = v.getUint16(o + 4, true);
      radii[i] = v.getFloat32(o + 6, true);
      colors[3 * i] = body[o + 10]!;
      colors[3 * i + 1] = body[o + 11]!;
      colors[3 * i + 2] = body[o + 12]!;
    }
    br.offset = o;
    const V = br.u32('vertexCount');
    br.checkCount(V, 17, 'vertices');
    const vertexPositions = new Uint16Array(3 * V);
    const vertexColors = new Uint8Array(3 * V);
    const normals = new Float32Array(3 * V);
    o = br.offset;
    for (let i = 0; i < V; i++, o += 17) {
      vertexPositions[3 * i] = v.getUint16(o, true);
      vertexPositions[3 * i + 1] = v.getUint16(o + 2, true);
      vertexPositions[3 * i + 2] = v.getUint16(o + 4, true);
      vertexColors[3 * i] = body[o + 6]!;
      vertexColors[3 * i + 1] = body[o + 7]!;
      vertexColors[3 * i + 2] = body[o + 8]!;
      const nx = v.getFloat32(o + 9, true);
      const ny = v.getFloat32(o + 13, true);
      normals[3 * i] = nx;
      normals[3 * i + 1] = ny;
      normals[3 * i + 2] = Math.sqrt(Math.max(0, 1 - nx * nx - ny * ny));
    }
    br.offset = o;
    const T = br.u32('triangleCount');
    br.checkCount(T, 12, 'triangles');
    const indices = new Uint32Array(3 * T);
    o = br.offset;
    let maxIndex = -1;
    for (let i = 0; i < 3 * T; i++, o += 4) {
      const idx = v.getUint32(o, true);
      indices[i] = idx;
      if (idx > maxIndex) maxIndex = idx;
    }
    br.offset = o;
    if (maxIndex >= V) throw new CodecError('out-of-bounds', o, `vertex index ${maxIndex} >= vertexCount ${V}`);
    const rest = body.length - br.offset;
    if (rest > 3 || body.subarray(br.offset).some((b) => b !== 0)) throw new CodecError('invalid', br.offset, 'trailing bytes after the thesis frame body');
    return { format: 1, center, longestEdge, ...box, atomCount: S, positions, radii, colors, vertexCount: V, vertexPositions, vertexColors, normals, indices };
  } catch (e) {
    return at(e);
  }
}


// ---------------------------------------------------------------------------------------------
// both formats

export type FrameMessage = Frame1 | Frame2;

/**
 * Uint8Array -> Frame1 | Frame2. A delta-coded format 2 frame needs the decoded positions of
 * its reference frame (`reference`); FrameDecoder keeps that state for you.
 */
export function decodeFrame(bytes: ArrayBuffer | Uint8Array, reference?: Uint16Array, opts: DecodeFrameOptions = {}): FrameMessage {
  const r = new ByteReader(bytes);
  const h = readHeader(r, MessageKind.frame, { 1: FRAME_VERSION, 2: FRAME_VERSION });
  if (h.format === 1) return decodeFrame1(r, h.flags);
  if (h.flags !== 0) throw new CodecError('unknown-codec', 8, `unknown frame flags 0x${h.flags.toString(16)}`);
  return decodeFrame2(r, reference, opts.out, opts.backend);
}

export interface DecodeFrameOptions {
  /**
   * Chain [1,5,6] (and [1,5,6,4]): decode the positions into this array (3n u16, not overlapping
   * `reference`) instead of a fresh one; ignored by the other chains and when its length differs.
   */
  out?: Uint16Array;
  /**
   * Chain [1,5,6]: 'auto' (default, see setDecodeBackend) decodes with WebAssembly where it is
   * available (frame2-wasm.ts), else in JavaScript; 'wasm' / 'js' force one (same output, same errors).
   */
  backend?: DecodeBackend;
}

/** decodeFrame after loading Snappy when the message needs it. */
export async function decodeFrameAsync(bytes: ArrayBuffer | Uint8Array, reference?: Uint16Array): Promise<FrameMessage> {
  if (frameNeedsSnappy(bytes)) await ensureSnappy();
  return decodeFrame(bytes, reference);
}

function frameNeedsSnappy(bytes: ArrayBuffer | Uint8Array): boolean {
  const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (b.length < 44 || b[4] !== MessageKind.frame) return false;
  if (b[5] === 1) return (b[8]! & 1) === 1;
  const k = Math.min(b[36]!, 7);
  return k > 0 && b[36 + k] === CodecId.snappy;
}

/** 3n of a format 2 chain [1,5,6] frame message (0 for anything else, or when too short). */
function frameValueCount(bytes: ArrayBuffer | Uint8Array): number {
  const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (b.length < 104 || b[4] !== MessageKind.frame || b[5] !== 2 || b[36]! < 3 || b[38] !== CodecId.predict || b[39] !== CodecId.bitpack) return 0;
  const n = (b[20]! | (b[21]! << 8) | (b[22]! << 16) | (b[23]! << 24)) >>> 0;
  return n > 0 && n <= 0x15555555 ? 3 * n : 0;
}

/**
 * Stateful decoder for a stream of format 2 frames: keeps the last decoded frame as the delta
 * reference. After a seek, feed it the key frame first (at most keyInterval decodes).
 */
export class FrameDecoder {
  private last: { frameIndex: number; positions: Uint16Array } | undefined;
  /** reuse: the two position buffers chain [1,5,6] frames alternate between */
  private readonly pool: Uint16Array[] = [];
  /**
   * `reuse`: chain [1,5,6] frames are decoded into two buffers owned by the decoder, used in
   * turn (no allocation per frame): a frame's positions stay valid until the decode after the
   * next one, so copy them (or upload them) before that. Default false: a fresh array per frame.
   * `backend`: chain [1,5,6] decoder (DecodeFrameOptions.backend; default 'auto').
   */
  constructor(private readonly opts: { reuse?: boolean; backend?: DecodeBackend } = {}) {}
  decode(bytes: ArrayBuffer | Uint8Array): FrameMessage {
    const ref = this.last;
    let out: Uint16Array | undefined;
    if (this.opts.reuse) {
      const n3 = frameValueCount(bytes);
      if (n3 > 0) {
        out = this.pool.find((b) => b.length === n3 && b !== ref?.positions);
        if (!out) {
          if (this.pool.length >= 2) this.pool.length = 0;
          out = new Uint16Array(n3);
          this.pool.push(out);
        }
      }
    }
    const f = decodeFrame(bytes, ref?.positions, out ? { out, backend: this.opts.backend } : { backend: this.opts.backend });
    if (f.format === 2) {
      if (f.referenceFrame >= 0 && f.referenceFrame !== ref?.frameIndex) {
        throw new CodecError('missing-reference', 24, `frame ${f.frameIndex} is coded against frame ${f.referenceFrame}, last decoded was ${ref?.frameIndex ?? 'none'}`);
      }
      this.last = { frameIndex: f.frameIndex, positions: f.positions };
    }
    return f;
  }
  reset(): void {
    this.last = undefined;
  }
}

export interface FrameEncoderOptions {
  /** 'trajectory' (default when bboxMin/bboxMax given): one box for every frame; 'frame': each frame's own bounding box */
  box?: 'trajectory' | 'frame';
  /** trajectory data box (required for box 'trajectory') */
  bboxMin?: ArrayLike<number>;
  bboxMax?: ArrayLike<number>;
  /** requested max |error| per coordinate in Å; default: the u16 step of the box / 2 */
  errorBound?: number;
  /** a key frame every N frames (default 10); 1 = no delta coding */
  keyInterval?: number;
  /** delta-code non-key frames against the previous frame (default true) */
  delta?: boolean;
  /** Snappy-compress payloads (default false; needs ensureSnappy()/setSnappy()) */
  snappy?: boolean;
  /** integer stage: 'varint' (default; chains [1], [1,2,3]) or 'bitpack' (chain [1,5,6], key frames too) */
  pack?: FramePack;
}

/**
 * Encodes a trajectory frame by frame (format 2). A frame is delta-coded against the previous
 * one when delta is on, the previous encoded frame was frameIndex - 1 and frameIndex is not a
 * multiple of keyInterval; otherwise it is a key frame.
 */
export class FrameEncoder {
  private prev: { frameIndex: number; positions: Uint16Array } | undefined;
  /** The quantized positions of the frame before prev, reused for the next frame (the message never aliases them). */
  private spare: Uint16Array | undefined;
  private readonly o: Required<Pick<FrameEncoderOptions, 'keyInterval' | 'delta' | 'snappy' | 'pack'>> & FrameEncoderOptions;
  constructor(opts: FrameEncoderOptions = {}) {
    this.o = { keyInterval: 10, delta: true, snappy: false, pack: 'varint', ...opts };
    need(this.o.pack === 'varint' || this.o.pack === 'bitpack', `unknown pack ${String(this.o.pack)} (varint or bitpack)`);
    need(Number.isInteger(this.o.keyInterval) && this.o.keyInterval >= 1, 'keyInterval must be an integer >= 1');
    if ((this.o.box ?? 'trajectory') === 'trajectory') need(!!opts.bboxMin && !!opts.bboxMax, "box 'trajectory' needs bboxMin and bboxMax (or use box: 'frame')");
  }
  /** The quantization box used for a frame (data box, widened to the requested error bound). */
  quantizationBox(xyz: Float32Array): { bboxMin: Vec3; bboxMax: Vec3 } {
    let min: ArrayLike<number>;
    let max: ArrayLike<number>;
    if (this.o.box === 'frame' || !this.o.bboxMin || !this.o.bboxMax) {
      const b = boundingBox(xyz.filter((_, i) => i % 3 === 0), xyz.filter((_, i) => i % 3 === 1), xyz.filter((_, i) => i % 3 === 2));
      min = b.min;
      max = b.max;
    } else {
      min = this.o.bboxMin;
      max = this.o.bboxMax;
    }
    if (this.o.errorBound !== undefined) return boxForErrorBound(min, max, this.o.errorBound);
    return { bboxMin: [min[0]!, min[1]!, min[2]!], bboxMax: [max[0]!, max[1]!, max[2]!] };
  }
  // Float32[] xyz -> Uint8Array frame message
  encode(xyz: Float32Array, frameIndex: number, time?: number): Uint8Array {
    const box = this.quantizationBox(xyz);
    const spare = this.spare !== undefined && this.spare.length === xyz.length ? this.spare : undefined;
    const q = quantizeInterleaved(xyz, box.bboxMin, box.bboxMax, spare);
    const useDelta = this.o.delta && this.prev !== undefined && this.prev.frameIndex === frameIndex - 1 && frameIndex % this.o.keyInterval !== 0 && this.prev.positions.length === q.length;
    const bytes = encodeFrame2(q, { frameIndex, time, ...box, snappy: this.o.snappy, pack: this.o.pack, reference: useDelta ? this.prev : undefined });
    this.spare = this.prev?.positions;
    this.prev = { frameIndex, positions: q };
    return bytes;
  }
}

/** Max |error| per axis of a format 2 frame's positions: half the step of its quantization box. */
export function frameError(f: { bboxMin: ArrayLike<number>; bboxMax: ArrayLike<number> }): Vec3 {
  const s = quantizationStep(f.bboxMin, f.bboxMax);
  return [s[0] / 2, s[1] / 2, s[2] / 2];
}

