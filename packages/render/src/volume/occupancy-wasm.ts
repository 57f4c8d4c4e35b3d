/**
 * The occupancy grid's u8 min / max kernel (wasm/occupancy-minmax.wat): element-wise running
 * minima and maxima, 16 bytes per SIMD instruction. OccupancyGrid.update folds a brick's planes
 * and rows with it; without WebAssembly SIMD it uses its JavaScript loops instead.
 *
 * Memory: one WebAssembly.Memory shared by every grid of the thread (update is synchronous), grown
 * when a brick needs more. The caller lays out its arrays in it (byte offsets) and re-reads
 * `bytes()` after `reserve`, since growing replaces the buffer.
 */
import { lazyKernel } from '@vizstream/codec';
import { OCCUPANCY_WASM_BASE64 } from './occupancy-wasm-bytes.ts';

interface Exports {
  memory: WebAssembly.Memory;
  accumulate(aMin: number, aMax: number, dMin: number, dMax: number, n: number): void;
}

export class MinMaxKernel {
  private view: Uint8Array;

  constructor(private readonly x: Exports) {
    this.view = new Uint8Array(x.memory.buffer);
  }

  /** The memory as bytes (valid until the next `reserve` that grows it). */
  bytes(): Uint8Array {
    if (this.view.buffer !== this.x.memory.buffer) this.view = new Uint8Array(this.x.memory.buffer);
    return this.view;
  }

  /** Makes the memory at least `n` bytes long. */
  reserve(n: number): void {
    const have = this.x.memory.buffer.byteLength;
    if (n > have) this.x.memory.grow(Math.ceil((n - have) / 65536));
  }

  /** dMin[i] = min(dMin[i], aMin[i]), dMax[i] = max(dMax[i], aMax[i]) for i < n (byte offsets). */
  accumulate(aMin: number, aMax: number, dMin: number, dMax: number, n: number): void {
    this.x.accumulate(aMin, aMax, dMin, dMax, n);
  }
}

/** The kernel (instantiated on first call), or null where WebAssembly with SIMD is unavailable. */
export const minMaxKernel: () => MinMaxKernel | null = lazyKernel<Exports, MinMaxKernel>(OCCUPANCY_WASM_BASE64, (x) => new MinMaxKernel(x));
