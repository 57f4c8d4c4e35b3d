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
import { DEFAULT_MAX_EMPTY_DISTANCE, emptySpaceDistance } from '@vizstream/grid';
import { CHAMFER_WASM_BASE64 } from './chamfer-wasm-bytes.ts';

interface Exports {
  memory: { readonly buffer: ArrayBuffer; grow(pages: number): number };
  chamfer(base: number, nx: number, ny: number, nz: number): void;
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

  const px = nx + 2, py = ny + 2;
  const padded = px * py * (nz + 2);
  const have = k.memory.buffer.byteLength;
  if (padded > have) k.memory.grow(Math.ceil((padded - have) / 65536));
  const mem = new Uint8Array(k.memory.buffer, 0, padded);
  mem.fill(255);
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      const src = nx * (y + ny * z);
      const dst = px * (y + 1 + py * (z + 1)) + 1;
      for (let x = 0; x < nx; x++) mem[dst + x] = cells[2 * (src + x) + 1]! > 0 ? 0 : cap;
    }
  }
  k.chamfer(0, nx, ny, nz); // grows no memory: `mem` stays valid
  const out = new Uint8Array(nx * ny * nz);
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      const dst = px * (y + 1 + py * (z + 1)) + 1;
      out.set(mem.subarray(dst, dst + nx), nx * (y + ny * z));
    }
  }
  return out;
}
