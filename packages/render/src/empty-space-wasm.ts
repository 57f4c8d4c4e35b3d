/**
 * Empty-space distances of the grid renderer (@vizstream/grid emptySpaceDistance, exact chessboard
 * distances) with the WebAssembly SIMD chamfer of wasm/chamfer-distance.wat where it can run: the
 * same numbers, ~10× sooner (a 173³-cell grid of a million-atom assembly: ~330 ms in JavaScript,
 * time the page spends before its first frame). The JavaScript transform serves distances capped
 * above 255, grids narrower than 16 cells and engines without WebAssembly SIMD.
 *
 * Memory: one WebAssembly.Memory per thread, grown to the padded grid, (nx + 2)(ny + 2)(nz + 2)
 * bytes with 255 on the border (see the .wat file).
 */
import { lazyKernel } from '@vizstream/codec';
import { DEFAULT_MAX_EMPTY_DISTANCE, emptySpaceDistance, emptySpaceOctantDistance } from '@vizstream/grid';
import { CHAMFER_WASM_BASE64 } from './chamfer-wasm-bytes.ts';

interface Exports {
  memory: { readonly buffer: ArrayBuffer; grow(pages: number): number };
  chamfer(base: number, nx: number, ny: number, nz: number): void;
  octant(base: number, nx: number, ny: number, nz: number, sx: number, sy: number, sz: number): void;
  codes(base: number, outBase: number, nx: number, ny: number, nz: number, shift: number): void;
}

const chamferKernel = lazyKernel<Exports, Exports>(CHAMFER_WASM_BASE64, (x) => x);

/** Where the WebAssembly kernel is used (otherwise emptySpaceDistance runs in JavaScript). */
export function chamferKernelAvailable(): boolean {
  return chamferKernel() !== null;
}

/**
 * As emptySpaceDistance (same result, same errors), through the WebAssembly kernel when it can run;
 * `js` forces the JavaScript transform.
 */
export function emptySpaceDistanceFast(
  dims: readonly [number, number, number],
  cells: Uint32Array,
  maxDistance: number = DEFAULT_MAX_EMPTY_DISTANCE,
  js = false,
): Uint8Array | Uint16Array {
  const [nx, ny, nz] = dims;
  const cap = Math.max(1, Math.min(65535, Math.floor(maxDistance)));
  const k = js ? null : chamferKernel();
  const valid = [nx, ny, nz].every((v) => Number.isInteger(v) && v >= 1) && cells.length >= 2 * nx * ny * nz;
  if (k === null || !valid || cap > 255 || nx < 16) return emptySpaceDistance(dims, cells, maxDistance);

  const padded = (nx + 2) * (ny + 2) * (nz + 2);
  const mem = paddedOccupancy(k, dims, [{ k0: 0, k1: nz, cells }], cap, 0, padded);
  k.chamfer(0, nx, ny, nz); // grows no memory: `mem` stays valid
  const out = new Uint8Array(nx * ny * nz);
  const px = nx + 2, py = ny + 2;
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      const dst = px * (y + 1 + py * (z + 1)) + 1;
      out.set(mem.subarray(dst, dst + nx), nx * (y + ny * z));
    }
  }
  return out;
}

/** Grows the kernel's memory to `bytes` and returns its bytes (valid until the next growth). */
function kernelBytes(k: Exports, bytes: number): Uint8Array {
  const have = k.memory.buffer.byteLength;
  if (bytes > have) k.memory.grow(Math.ceil((bytes - have) / 65536));
  return new Uint8Array(k.memory.buffer);
}

/** A z-slab of a grid's cells (2 u32 per cell, the count second), z cells k0 ≤ iz < k1. */
export interface CellSlab {
  k0: number;
  k1: number;
  cells: Uint32Array;
}

/** Writes the padded u8 volume of the .wat file at `at`: 255 border, 0 non-empty, cap empty. */
function paddedOccupancy(k: Exports, dims: readonly [number, number, number], slabs: readonly CellSlab[], cap: number, at: number, total: number): Uint8Array {
  const [nx, ny, nz] = dims;
  const px = nx + 2, py = ny + 2;
  const mem = kernelBytes(k, total);
  const vol = mem.subarray(at, at + px * py * (nz + 2));
  vol.fill(255);
  for (const s of slabs) {
    const cells = s.cells;
    for (let z = s.k0; z < s.k1; z++) {
      for (let y = 0; y < ny; y++) {
        const src = nx * (y + ny * (z - s.k0));
        const dst = px * (y + 1 + py * (z + 1)) + 1;
        for (let x = 0; x < nx; x++) vol[dst + x] = cells[2 * (src + x) + 1]! > 0 ? 0 : cap;
      }
    }
  }
  return mem;
}

/**
 * 4-bit codes of empty-space distances, eight per u32 (one per ray-direction octant, octant o in
 * bits 4o .. 4o + 3; octant numbering as @vizstream/grid emptySpaceOctantDistance). Code c stands
 * for the distance OCTANT_CODE_DISTANCES[c]: 0 .. 7 exactly, then 8, 12, 16, 24, 32, 48, 64, 96
 * (c < 8 ? c : (2 + (c & 1)) << ((c >> 1) - 2), as grid.frag decodes it). A distance is stored as
 * the largest code that does not exceed it, so a decoded distance never overstates the empty cube.
 */
export const OCTANT_CODE_DISTANCES: readonly number[] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 24, 32, 48, 64, 96];

/** The code of distance d (≥ 0): the largest c with OCTANT_CODE_DISTANCES[c] ≤ d. */
export function octantCode(d: number): number {
  let c = 0;
  while (c < 15 && OCTANT_CODE_DISTANCES[c + 1]! <= d) c++;
  return c;
}

const CODE_OF = Uint8Array.from({ length: 256 }, (_, d) => octantCode(d));
const REPLICATED = Uint32Array.from(CODE_OF, (c) => Math.imul(c, 0x11111111) >>> 0);

/**
 * The same code in all eight octants, from a direction-free distance (emptySpaceDistance: an
 * empty chessboard ball of radius d - 1 holds every octant's cube of edge d). Serves until the
 * octant distances are computed (octantDistanceCodes); distances above 255 saturate.
 */
export function replicatedCode(d: number): number {
  return REPLICATED[d < 255 ? d : 255]!;
}

/** replicatedCode of every distance. */
export function replicatedCodes(dist: Uint8Array | Uint16Array): Uint32Array {
  return Uint32Array.from(dist, replicatedCode);
}

/**
 * Per cell, the codes of its eight octant distances (emptySpaceOctantDistance, cap 255; 0 for
 * non-empty cells), through the WebAssembly kernel when it can run (grids at least 16 cells wide;
 * ~8 × 5 ms on 173³ cells), otherwise in JavaScript (~0.5 s there). `js` forces JavaScript.
 */
export function octantDistanceCodes(dims: readonly [number, number, number], cells: Uint32Array, js = false): Uint32Array {
  return octantDistanceCodesOfSlabs(dims, [{ k0: 0, k1: dims[2], cells }], js);
}

/**
 * octantDistanceCodes of the grid whose cells are given as z-slabs in order (covering 0..nz, as
 * @vizstream/grid buildGridSlab or packSlab give them; only the counts are read), so a grid
 * built in slabs needs no merge first.
 */
export function octantDistanceCodesOfSlabs(dims: readonly [number, number, number], slabs: readonly CellSlab[], js = false): Uint32Array {
  const [nx, ny, nz] = dims;
  const n = nx * ny * nz;
  const layer = nx * ny;
  if (![nx, ny, nz].every((v) => Number.isInteger(v) && v >= 1)) throw new RangeError(`octant codes: grid dims ${nx}×${ny}×${nz}`);
  let kz = 0;
  for (const s of slabs) {
    if (s.k0 !== kz || s.k1 <= s.k0 || s.cells.length < 2 * layer * (s.k1 - s.k0)) {
      throw new RangeError(`octant codes: slab ${s.k0}..${s.k1} (${s.cells.length / 2} cells) does not continue at z cell ${kz} of ${nx}×${ny}×${nz}`);
    }
    kz = s.k1;
  }
  if (kz !== nz) throw new RangeError(`octant codes: the slabs end at z cell ${kz}, the grid has ${nz}`);
  const k = js ? null : chamferKernel();
  if (k === null || nx < 16) {
    const cells = slabs.length === 1 ? slabs[0]!.cells : joinedCounts(slabs, layer, n);
    const out = new Uint32Array(n);
    const d = new Uint8Array(n);
    for (let o = 0; o < 8; o++) {
      emptySpaceOctantDistance(dims, cells, o, 255, d);
      for (let c = 0; c < n; c++) out[c] = (out[c]! | (CODE_OF[d[c]!]! << (4 * o))) >>> 0;
    }
    return out;
  }
  // Memory: work volume | pristine copy | codes (u32, 4-aligned).
  const padded = (nx + 2) * (ny + 2) * (nz + 2);
  const codesAt = (2 * padded + 3) & ~3;
  const mem = paddedOccupancy(k, dims, slabs, 255, padded, codesAt + 4 * n);
  mem.fill(0, codesAt, codesAt + 4 * n);
  for (let o = 0; o < 8; o++) {
    mem.copyWithin(0, padded, 2 * padded);
    k.octant(0, nx, ny, nz, o & 1 ? -1 : 1, o & 2 ? -1 : 1, o & 4 ? -1 : 1);
    k.codes(0, codesAt, nx, ny, nz, 4 * o);
  }
  return new Uint32Array(mem.buffer.slice(codesAt, codesAt + 4 * n));
}

/** The slabs' counts in one whole-grid cells array (starts 0): the JavaScript transform's input. */
function joinedCounts(slabs: readonly CellSlab[], layer: number, n: number): Uint32Array {
  const out = new Uint32Array(2 * n);
  for (const s of slabs) {
    const at = 2 * layer * s.k0, end = 2 * layer * (s.k1 - s.k0);
    for (let i = 1; i < end; i += 2) out[at + i] = s.cells[i]!;
  }
  return out;
}
