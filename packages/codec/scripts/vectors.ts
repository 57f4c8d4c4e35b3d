/**
 * The byte-for-byte test vectors (pure: no Node built-ins, shared by gen-vectors.ts and the test).
 * Each vector: a JSON-able `input`, how to encode it, and the JSON-able decoded result. Snappy
 * vectors are decode-checked by other implementations (Snappy encoders may legally differ);
 * every other vector must be reproduced byte for byte.
 */
import {
  FrameEncoder,
  decodeAtomTable,
  decodeBrick,
  decodeFrame,
  decodeMesh,
  decodeMolecule,
  encodeAtomTable,
  encodeBrick1,
  encodeBrick2,
  encodeFrame1,
  encodeFrame2,
  encodeMesh,
  quantizeInterleaved,
  encodeMolecule,
  FrameDecoder,
} from '../src/index.ts';

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };

export interface VectorDef {
  name: string;
  description: string;
  /** Snappy output may differ between implementations: compare decoded values only */
  snappy: boolean;
  input: Json;
  /** encode the input; a vector may be a sequence (frames): the last message is the vector, earlier ones are its references */
  encode(input: Json): Uint8Array[];
  decode(messages: Uint8Array[]): Json;
}

export function toJson(v: unknown): Json {
  if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<number>, (x) => toJson(x) as number);
  if (Array.isArray(v)) return v.map(toJson);
  if (typeof v === 'number') return Number.isFinite(v) ? v : String(v);
  if (v === undefined) return null;
  if (v && typeof v === 'object') {
    const o: { [k: string]: Json } = {};
    for (const [k, x] of Object.entries(v)) if (x !== undefined) o[k] = toJson(x);
    return o;
  }
  return v as Json;
}

type In = Record<string, any>;
const f32 = (a: number[]) => new Float32Array(a);
const u8 = (a: number[]) => new Uint8Array(a);
const u16 = (a: number[]) => new Uint16Array(a);
const u32 = (a: number[]) => new Uint32Array(a);

const mol: In = {
  name: 'tiny Å',
  atomCount: 3,
  bboxMin: [-1.5, 0, 2],
  bboxMax: [1.5, 4, 2.5],
  positions: [0, 0, 0, 32768, 65535, 1, 65535, 12345, 65535],
  radii: [1.2, 1.7, 1.55],
  element: [1, 6, 7],
  chainIndex: [0, 1, 1],
  residueKind: [1, 2, 6],
  bFactor: [10, 20.5, 30.25],
  chainIds: ['A', 'BB'],
  groups: [{ start: 0, count: 3, operators: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0] }],
  grid: { dims: [2, 1, 1], origin: [-1.5, 0, 2], cellSize: [1.5, 4, 0.5], cells: [0, 1, 1, 2], atomIndices: [0, 1, 2] },
};

function molecule(i: In) {
  return {
    ...i,
    positions: u16(i.positions),
    radii: f32(i.radii),
    element: u8(i.element),
    chainIndex: u16(i.chainIndex),
    residueKind: u8(i.residueKind),
    bFactor: f32(i.bFactor),
    groups: i.groups.map((g: In) => ({ ...g, operators: f32(g.operators) })),
    grid: i.grid ? { ...i.grid, cells: u32(i.grid.cells), atomIndices: u32(i.grid.atomIndices) } : undefined,
  };
}

const frames: In = {
  encoder: { bboxMin: [-2, -2, -2], bboxMax: [2, 2, 2], keyInterval: 4 },
  frames: [
    [0, 0, 0, 1, 1, 1, -1.5, 0.25, 2],
    [0.01, -0.02, 0, 1.05, 0.98, 1, -1.5, 0.3, 1.9],
  ],
};

/** Two water molecules and a three-atom chain (0.5 Å steps with the 4 Å box over 65535 · 0.001 Å): near classes 1 and 2 appear. */
const water: In = {
  encoder: { bboxMin: [-2, -2, -2], bboxMax: [63.535, 63.535, 63.535], keyInterval: 4 },
  frames: [
    [0, 0, 0, 0.9, 0.3, 0, -0.3, 0.9, 0, 5, 5, 5, 5.8, 5.4, 5, 4.7, 5.9, 5.1, 10, 1, 2, 11.5, 1, 2, 12.2, 2.3, 2],
    [0.4, -0.2, 0.1, 1.1, 0.5, 0.7, 0.2, 0.8, -0.6, 4.1, 5.6, 5.3, 4.9, 6.1, 5.5, 3.6, 5.2, 5.8, 10.02, 1.01, 2.03, 11.52, 0.99, 2.01, 12.18, 2.33, 1.98],
  ],
};

/** Key frame (spatial) then the second frame with a forced predictor and threshold (steps of 0.001 Å). */
function packedSeq(i: In, predictor: 'temporal' | 'hybrid'): Uint8Array[] {
  const e = i.encoder;
  const q = i.frames.map((f: number[]) => quantizeInterleaved(f32(f), e.bboxMin, e.bboxMax));
  const box = { bboxMin: e.bboxMin, bboxMax: e.bboxMax };
  const key = encodeFrame2(q[0], { frameIndex: 0, time: 0, ...box, pack: 'bitpack', packOptions: { near: [i.near], log2Block: 5 } });
  if (q.length === 1) return [key];
  return [key, encodeFrame2(q[1], { frameIndex: 1, time: 2, ...box, pack: 'bitpack', reference: { frameIndex: 0, positions: q[0] }, packOptions: { predictor, near: [i.near], log2Block: 5 } })];
}

function frameSeq(i: In, extra: In): Uint8Array[] {
  const enc = new FrameEncoder({ ...i.encoder, ...extra });
  return i.frames.map((f: number[], k: number) => enc.encode(f32(f), k, k * 2));
}
function decodeSeq(ms: Uint8Array[]): Json {
  const dec = new FrameDecoder();
  let last: unknown;
  for (const m of ms) last = dec.decode(m);
  return toJson(last);
}

const spheres: In = {
  positions: [0, 0, 0, 10, 5, 2, -3, 4, 8],
  radii: [1.5, 1.7, 2],
  colors: [255, 0, 0, 0, 255, 0, 0, 0, 255],
  mesh: { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], colors: [1, 2, 3, 4, 5, 6, 7, 8, 9], normals: [0, 0, 1, 0.6, 0, 0.8, 0, 0.6, 0.8], indices: [0, 1, 2] },
};
const thesisInput = (i: In) => ({ positions: f32(i.positions), radii: f32(i.radii), colors: u8(i.colors), mesh: { positions: f32(i.mesh.positions), colors: u8(i.mesh.colors), normals: f32(i.mesh.normals), indices: u32(i.mesh.indices) } });

const meshIn: In = { positions: [0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 4], colors: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120], normals: [0, 0, 1, 1, 0, 0, 0, -1, 0, 0.48, -0.6, -0.64], indices: [0, 1, 2, 0, 2, 3] };
const meshInput = (i: In, indexed: boolean) => ({ positions: f32(i.positions), colors: u8(i.colors), normals: f32(i.normals), indices: indexed ? u16(i.indices) : undefined });

const voxels = Array.from({ length: 4 * 4 * 4 }, (_, k) => (k * 37) & 255);

export const vectors: VectorDef[] = [
  { name: 'molecule-grid', description: 'molecule message, 3 atoms, 2 chains, 1 group, grid', snappy: false, input: mol as Json, encode: (i) => [encodeMolecule(molecule(i as In) as never)], decode: (m) => toJson(decodeMolecule(m[0]!)) },
  { name: 'molecule-nogrid', description: 'molecule message without grid, 2 operators', snappy: false, input: { ...mol, grid: null, groups: [{ start: 1, count: 2, operators: [1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0] }] } as Json, encode: (i) => [encodeMolecule(molecule({ ...(i as In), grid: undefined }) as never)], decode: (m) => toJson(decodeMolecule(m[0]!)) },
  {
    name: 'atom-table',
    description: 'atom table (static per-atom data of a trajectory)',
    snappy: false,
    input: { name: 'ala3', atomCount: 2, frameCount: 256, keyInterval: 4, bboxMin: [-2, -2, -2], bboxMax: [2, 2, 2], radii: [1.2, 1.7], colors: [255, 255, 255, 255, 144, 144, 144, 255], element: [1, 6], chainIndex: [0, 0], chainIds: ['A'] },
    encode: (i) => { const t = i as In; return [encodeAtomTable({ ...t, radii: f32(t.radii), colors: u8(t.colors), element: u8(t.element), chainIndex: u16(t.chainIndex) } as never)]; },
    decode: (m) => toJson(decodeAtomTable(m[0]!)),
  },
  { name: 'frame1-thesis', description: 'frame format 1 (thesis Figure 5.2): 3 spheres, 3 vertices, 1 triangle', snappy: false, input: spheres as Json, encode: (i) => [encodeFrame1(thesisInput(i as In))], decode: (m) => toJson(decodeFrame(m[0]!)) },
  { name: 'frame1-thesis-snappy', description: 'frame format 1, Snappy-compressed body', snappy: true, input: spheres as Json, encode: (i) => [encodeFrame1(thesisInput(i as In), { snappy: true })], decode: (m) => toJson(decodeFrame(m[0]!)) },
  { name: 'frame2-raw', description: 'frame format 2, key frame, chain [1] (raw u16)', snappy: false, input: { ...frames, frames: [frames.frames[0]] } as Json, encode: (i) => frameSeq(i as In, {}), decode: decodeSeq },
  { name: 'frame2-delta', description: 'frame format 2: key frame then a delta frame, chain [1,2,3]; the .bin holds both messages back to back, the JSON decodes the second', snappy: false, input: frames as Json, encode: (i) => frameSeq(i as In, {}), decode: decodeSeq },
  { name: 'frame2-delta-snappy', description: 'frame format 2, key [1,4] then delta [1,2,3,4]; both messages back to back', snappy: true, input: frames as Json, encode: (i) => frameSeq(i as In, { snappy: true }), decode: decodeSeq },
  { name: 'frame2-error-bound', description: 'frame format 2, per-frame box widened to error bound 0.01 Å', snappy: false, input: { encoder: { box: 'frame', errorBound: 0.01 }, frames: [frames.frames[0]] } as Json, encode: (i) => frameSeq(i as In, {}), decode: decodeSeq },
  { name: 'frame2-bitpack-key', description: 'frame format 2, chain [1,5,6], key frame: spatial predictor, class map, 9 atoms (2 waters + 3 chain atoms), near 1600 steps, blocks of 32', snappy: false, input: { ...water, frames: [water.frames[0]], near: 1600 } as Json, encode: (i) => packedSeq(i as In, 'hybrid'), decode: decodeSeq },
  { name: 'frame2-bitpack-temporal', description: 'frame format 2, chain [1,5,6]: key frame then a delta frame with the temporal predictor; both messages back to back, the JSON decodes the second', snappy: false, input: { ...water, near: 1600 } as Json, encode: (i) => packedSeq(i as In, 'temporal'), decode: decodeSeq },
  { name: 'frame2-bitpack-hybrid', description: 'frame format 2, chain [1,5,6]: key frame then a delta frame with the hybrid predictor (classes from the reference, near 1600 steps)', snappy: false, input: { ...water, near: 1600 } as Json, encode: (i) => packedSeq(i as In, 'hybrid'), decode: decodeSeq },
  { name: 'frame2-bitpack-snappy', description: 'frame format 2, FrameEncoder pack bitpack + snappy: chains [1,5,6,4] (key, then the smallest predictor)', snappy: true, input: water as Json, encode: (i) => frameSeq(i as In, { snappy: true, pack: 'bitpack' }), decode: decodeSeq },
  { name: 'mesh-elements', description: 'mesh, 4 vertices, u16 indices (drawElements)', snappy: false, input: meshIn as Json, encode: (i) => [encodeMesh(meshInput(i as In, true))], decode: (m) => toJson(decodeMesh(m[0]!)) },
  { name: 'mesh-arrays', description: 'mesh, 4 vertices, no indices (drawArrays)', snappy: false, input: meshIn as Json, encode: (i) => [encodeMesh(meshInput(i as In, false))], decode: (m) => toJson(decodeMesh(m[0]!)) },
  { name: 'brick1-thesis', description: 'brick format 1 (thesis Figure 6.2), 4^3 u8 voxels, brick (1,2,3) level 1', snappy: false, input: { data: voxels, brick: [1, 2, 3], level: 1 }, encode: (i) => { const b = i as In; return [encodeBrick1({ data: u8(b.data), brick: b.brick, level: b.level })]; }, decode: (m) => toJson(decodeBrick(m[0]!)) },
  { name: 'brick1-thesis-snappy', description: 'brick format 1, Snappy body', snappy: true, input: { data: voxels, brick: [1, 2, 3], level: 1 }, encode: (i) => { const b = i as In; return [encodeBrick1({ data: u8(b.data), brick: b.brick, level: b.level }, { snappy: true })]; }, decode: (m) => toJson(decodeBrick(m[0]!)) },
  { name: 'brick2-f32', description: 'brick format 2, 2×2×2 f32, raw', snappy: false, input: { brick: [300, 2, 1], level: 2, dims: [2, 2, 2], data: [0, 0.5, -1, 2.25, 1e-3, 100, -7, 3.5] }, encode: (i) => { const b = i as In; return [encodeBrick2({ ...b, data: f32(b.data) } as never)]; }, decode: (m) => toJson(decodeBrick(m[0]!)) },
  { name: 'brick2-u8-snappy', description: 'brick format 2, 4^3 u8, Snappy', snappy: true, input: { brick: [0, 0, 1], level: 0, dims: [4, 4, 4], data: voxels }, encode: (i) => { const b = i as In; return [encodeBrick2({ ...b, data: u8(b.data) } as never, { snappy: true })]; }, decode: (m) => toJson(decodeBrick(m[0]!)) },
];

/** Split a .bin holding several messages back to back (each header carries its byteLength). */
export function splitMessages(bin: Uint8Array): Uint8Array[] {
  const out: Uint8Array[] = [];
  let o = 0;
  while (o < bin.length) {
    const len = new DataView(bin.buffer, bin.byteOffset + o).getUint32(12, true);
    if (len < 16 || o + len > bin.length) throw new Error('bad vector file');
    out.push(bin.slice(o, o + len));
    o += len;
  }
  return out;
}

export function concat(ms: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(ms.reduce((s, m) => s + m.length, 0));
  let o = 0;
  for (const m of ms) {
    out.set(m, o);
    o += m.length;
  }
  return out;
}
