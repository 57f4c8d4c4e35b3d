/**
 * The molecule message: one static structure (or materialized assembly) as sent by the server's
 * `GET /api/structures/:id` and consumed by the renderer.
 *
 *   MoleculeMessage (typed arrays + strings) -> Uint8Array (kind 1, format 1, version 1)
 *
 * Byte layout, little-endian, every section starting on a 4-byte boundary (padding bytes are 0):
 *
 *   offset size  field
 *    0     16    common header (bytes.ts): 'VZSM', kind=1, format=1, version=1, flags, byteLength
 *                flags bit 0: grid section present; other bits 0
 *   16      4    u32 atomCount            n
 *   20      4    u32 chainCount           c (<= 65536, chainIndex is u16)
 *   24      4    u32 groupCount           g
 *   28      4    u32 nameByteLength       L
 *   32     24    f64 × 3 bboxMin          quantization box (Å)
 *   56     24    f64 × 3 bboxMax
 *   80      L    name, UTF-8; pad to 4
 *    .     6n    positions  u16 × 3n, interleaved xyz quantized to the box (quantize.ts); pad to 4
 *    .     4n    radii      f32 × n (Å)
 *    .     4n    bFactor    f32 × n
 *    .     2n    chainIndex u16 × n; pad to 4
 *    .      n    element    u8 × n (atomic number)
 *    .      n    residueKind u8 × n; pad to 4
 *    .           chainIds: c × { u16 byteLength, UTF-8 bytes }; pad to 4
 *    .           groups: g × { u32 start, u32 count, u32 operatorCount k, f32 × 12k operators (row-major 3×4) }
 *    .           grid (flags bit 0):
 *                  u32 × 3 dims (nx, ny, nz), u32 atomIndexCount m,
 *                  f64 × 3 origin, f64 × 3 cellSize,
 *                  u32 × 2·nx·ny·nz cells (start, count per cell, x fastest),
 *                  u32 × m atomIndices
 *    end = byteLength (no trailing bytes)
 *
 * decodeMolecule returns typed-array views into the input buffer (zero copy). If the caller's
 * Uint8Array starts at a byteOffset that is not a multiple of 4 the message is copied once first.
 * The views alias the input: do not reuse the buffer while the message is in use.
 */
import { ByteReader, ByteWriter, MessageKind, align4, encodeUtf8, readHeader } from './bytes.ts';
import { CodecError } from './errors.ts';
import type { Vec3 } from './quantize.ts';

export interface MoleculeGroup {
  start: number;
  count: number;
  /** 12 floats per operator, row-major 3×4 */
  operators: Float32Array;
}

export interface MoleculeGrid {
  dims: [number, number, number];
  origin: [number, number, number];
  cellSize: [number, number, number];
  /** 2 per cell: start, count (into atomIndices) */
  cells: Uint32Array;
  atomIndices: Uint32Array;
}

export interface MoleculeMessage {
  name: string;
  atomCount: number;
  /** quantization box (Å) */
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
  /** 3 per atom, u16 quantized to the box */
  positions: Uint16Array;
  /** van der Waals radius, Å */
  radii: Float32Array;
  /** atomic number */
  element: Uint8Array;
  /** index into chainIds */
  chainIndex: Uint16Array;
  /** see structure/color.ts */
  residueKind: Uint8Array;
  bFactor: Float32Array;
  chainIds: string[];
  /** atoms [start, start+count) drawn once per operator (12 floats each, row-major 3x4) */
  groups: MoleculeGroup[];
  grid?: MoleculeGrid;
}

export const MOLECULE_FORMAT = 1;
export const MOLECULE_VERSION = 1;
const FLAG_GRID = 1;
const FIXED_BYTES = 80;

function check(ok: boolean, what: string): void {
  if (!ok) throw new CodecError('invalid', -1, `encodeMolecule: ${what}`);
}

/** MoleculeMessage -> Uint8Array (layout above). */
export function encodeMolecule(m: MoleculeMessage): Uint8Array {
  const n = m.atomCount;
  check(Number.isInteger(n) && n >= 0 && n <= 0xffffffff, `atomCount ${n} is not a u32`);
  check(m.positions.length === 3 * n, `positions has ${m.positions.length} values, expected ${3 * n}`);
  check(m.radii.length === n, 'radii length != atomCount');
  check(m.bFactor.length === n, 'bFactor length != atomCount');
  check(m.chainIndex.length === n, 'chainIndex length != atomCount');
  check(m.element.length === n, 'element length != atomCount');
  check(m.residueKind.length === n, 'residueKind length != atomCount');
  check(m.chainIds.length <= 65536, 'more than 65536 chains');
  const name = encodeUtf8(m.name);
  const chainBytes = m.chainIds.map(encodeUtf8);
  for (const c of chainBytes) check(c.length <= 0xffff, 'chain id longer than 65535 bytes');

  let size = align4(FIXED_BYTES + name.length);
  size = align4(size + 6 * n);
  size += 8 * n;
  size = align4(size + 2 * n);
  size = align4(size + 2 * n);
  let chainsSize = 0;
  for (const c of chainBytes) chainsSize += 2 + c.length;
  size = align4(size + chainsSize);
  for (const g of m.groups) {
    check(g.operators.length % 12 === 0, 'group operators length is not a multiple of 12');
    check(Number.isInteger(g.start) && Number.isInteger(g.count) && g.start >= 0 && g.count >= 0 && g.start + g.count <= n, `group [${g.start}, +${g.count}) outside the atoms`);
    size += 12 + 4 * g.operators.length;
  }
  const grid = m.grid;
  if (grid) {
    const cellCount = grid.dims[0] * grid.dims[1] * grid.dims[2];
    check(grid.dims.every((d) => Number.isInteger(d) && d >= 0 && d <= 0xffffffff), 'grid dims are not u32');
    check(grid.cells.length === 2 * cellCount, `grid cells has ${grid.cells.length} values, expected ${2 * cellCount}`);
    size += 16 + 48 + 4 * grid.cells.length + 4 * grid.atomIndices.length;
  }
  check(size <= 0xffffffff, 'message exceeds 4 GiB');

  const w = new ByteWriter(size);
  w.header(MessageKind.molecule, MOLECULE_FORMAT, MOLECULE_VERSION, grid ? FLAG_GRID : 0);
  w.u32(n);
  w.u32(m.chainIds.length);
  w.u32(m.groups.length);
  w.u32(name.length);
  for (let a = 0; a < 3; a++) w.f64(m.bboxMin[a]!);
  for (let a = 0; a < 3; a++) w.f64(m.bboxMax[a]!);
  w.raw(name);
  w.pad4();
  w.array(m.positions);
  w.pad4();
  w.array(m.radii);
  w.array(m.bFactor);
  w.array(m.chainIndex);
  w.pad4();
  w.array(m.element);
  w.array(m.residueKind);
  w.pad4();
  for (const c of chainBytes) {
    w.u16(c.length);
    w.raw(c);
  }
  w.pad4();
  for (const g of m.groups) {
    w.u32(g.start);
    w.u32(g.count);
    w.u32(g.operators.length / 12);
    w.array(g.operators);
  }
  if (grid) {
    for (let a = 0; a < 3; a++) w.u32(grid.dims[a]!);
    w.u32(grid.atomIndices.length);
    for (let a = 0; a < 3; a++) w.f64(grid.origin[a]!);
    for (let a = 0; a < 3; a++) w.f64(grid.cellSize[a]!);
    w.array(grid.cells);
    w.array(grid.atomIndices);
  }
  return w.finish();
}

/** Uint8Array -> MoleculeMessage, typed arrays are views into `bytes` (see the layout above). */
export function decodeMolecule(bytes: ArrayBuffer | Uint8Array): MoleculeMessage {
  const r = new ByteReader(bytes);
  const h = readHeader(r, MessageKind.molecule, { [MOLECULE_FORMAT]: MOLECULE_VERSION });
  if (h.flags & ~FLAG_GRID) throw new CodecError('unknown-codec', 8, `unknown molecule flags 0x${h.flags.toString(16)}`);
  const n = r.u32('atomCount');
  const chainCount = r.u32('chainCount');
  const groupCount = r.u32('groupCount');
  const nameBytes = r.u32('nameByteLength');
  const bboxMin: Vec3 = [r.f64('bboxMin'), r.f64('bboxMin'), r.f64('bboxMin')];
  const bboxMax: Vec3 = [r.f64('bboxMax'), r.f64('bboxMax'), r.f64('bboxMax')];
  const name = r.string(nameBytes, 'name');
  r.pad4();
  // 18 bytes per atom at least: reject a huge atomCount before creating any view
  r.checkCount(n, 18, 'per-atom sections');
  const positions = r.u16View(3 * n, 'positions');
  r.pad4();
  const radii = r.f32View(n, 'radii');
  const bFactor = r.f32View(n, 'bFactor');
  const chainIndex = r.u16View(n, 'chainIndex');
  r.pad4();
  const element = r.u8View(n, 'element');
  const residueKind = r.u8View(n, 'residueKind');
  r.pad4();
  if (chainCount > 65536) throw new CodecError('out-of-bounds', 20, `chainCount ${chainCount} exceeds 65536`);
  r.checkCount(chainCount, 2, 'chainIds');
  const chainIds: string[] = [];
  for (let i = 0; i < chainCount; i++) chainIds.push(r.string(r.u16('chain id length'), 'chain id'));
  r.pad4();
  r.checkCount(groupCount, 12, 'groups');
  const groups: MoleculeGroup[] = [];
  for (let i = 0; i < groupCount; i++) {
    const at = r.offset;
    const start = r.u32('group start');
    const count = r.u32('group count');
    const k = r.u32('group operator count');
    if (start + count > n) throw new CodecError('out-of-bounds', at, `group [${start}, +${count}) outside ${n} atoms`);
    groups.push({ start, count, operators: r.f32View(12 * k, 'group operators') });
  }
  const msg: MoleculeMessage = { name, atomCount: n, bboxMin, bboxMax, positions, radii, element, chainIndex, residueKind, bFactor, chainIds, groups };
  if (h.flags & FLAG_GRID) {
    const dims: Vec3 = [r.u32('grid dims'), r.u32('grid dims'), r.u32('grid dims')];
    const m = r.u32('grid atomIndexCount');
    const origin: Vec3 = [r.f64('grid origin'), r.f64('grid origin'), r.f64('grid origin')];
    const cellSize: Vec3 = [r.f64('grid cellSize'), r.f64('grid cellSize'), r.f64('grid cellSize')];
    const cellCount = dims[0] * dims[1] * dims[2];
    const cells = r.u32View(2 * cellCount, 'grid cells');
    const atomIndices = r.u32View(m, 'grid atomIndices');
    msg.grid = { dims, origin, cellSize, cells, atomIndices };
  }
  if (r.offset !== r.end) throw new CodecError('invalid', r.offset, `${r.end - r.offset} trailing bytes in the molecule message`);
  return msg;
}
