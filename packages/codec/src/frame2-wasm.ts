/**
 * WebAssembly value decode of frame chain [1,5,6] (the kernel: wasm/frame2-decode.wat, compiled
 * into frame2-wasm-bytes.ts by scripts/gen-wasm.ts). Browser and Node alike: the module is
 * compiled synchronously from the bytes in that file on first use (2 KB, under Chromium's
 * main-thread limit of 4 KB), no fetch, no build step.
 *
 *   wasmKernel()             the kernel, or null where WebAssembly (or its SIMD) is unavailable
 *   kernel.decode(job)       streams already checked by frame2-pack.ts -> u16 positions in job.out
 *
 * The caller (decodePackedPayload) has run every structural check in JavaScript, with the same
 * errors and offsets as the JavaScript decoder (bitpackCheck, class map, stream headers); the
 * kernel only decodes, and reports the two things the values decide (a coordinate outside
 * 0..65535; a hybrid stream that ends before its classes), which the caller turns into the same
 * CodecErrors as the JavaScript path. One corrupt case that no check catches, two exceptions at
 * one index of a temporal stream, BitStream.temporal resolves its own way: the kernel reports
 * it (useJs) and the caller decodes that frame in JavaScript.
 *
 * Memory: one WebAssembly.Memory, grown when a frame needs more. Bytes 0..9215: the unpack
 * tables (written here at instantiation, layout in the .wat file); from 16384, per call, each
 * region 16-aligned and followed by slack for the kernel's wide loads and stores: stream A,
 * stream B (+32 bytes each), class map, reference (+48: the hybrid class pass reads 8 atoms at
 * a time), output (+32: each atom is stored as 4 u16), hybrid classes (n bytes + 32), unpacked
 * A and B (i32 per value + 32; hybrid: room for 3n values each, as corrupt classes may run a
 * stream pointer past its values before the kernel reports it). Each call copies the streams
 * (and the reference) in and the positions out into the caller's array.
 */
import { FRAME2_WASM_BASE64 } from './frame2-wasm-bytes.ts';
import { lazyKernel, type WasmMemory } from './wasm-instance.ts';

/** Which decoder runs chain [1,5,6]: 'auto' (WebAssembly where available), or one forced. */
export type DecodeBackend = 'auto' | 'wasm' | 'js';


interface KernelExports {
  memory: WasmMemory;
  unpack(src: number, count: number, L: number, dst: number): number;
  temporal(z: number, ref: number, out: number, count: number): number;
  spatial(za: number, zb: number, map: number, out: number, n: number): number;
  hybrid(za: number, ma: number, zb: number, mb: number, ref: number, near: number, out: number, n: number, cls: number): number;
}

/** One checked bit stream: its bytes (4w), value count and block size 2^L. */
export interface WasmStream {
  bytes: Uint8Array;
  count: number;
  L: number;
}

export interface WasmJob {
  /** predictor: 0 temporal, 1 spatial, 2 hybrid */
  predictor: number;
  n: number;
  near: number;
  a: WasmStream;
  b: WasmStream;
  /** spatial: the class map's bytes (4 · ceil(n / 16)) */
  map: Uint8Array | null;
  /** temporal / hybrid: the reference positions (3n) */
  ref: Uint16Array | undefined;
  /** receives the 3n positions */
  out: Uint16Array;
}

/** Kernel status (see the .wat file). */
export const WasmStatus = { ok: 0, outside: 1, hybridAEnds: 2, hybridBEnds: 3, /** decode this frame in JavaScript (see decode) */ useJs: 4 } as const;

const TABLES_END = 16384;
const PAD = 32;
const align16 = (v: number): number => (v + 15) & ~15;

/** Per width b (1..17) and start bit s (0..7) of a group of 8 values: swizzle and multipliers of values 0..3 and 4..7. */
function writeTables(u8: Uint8Array): void {
  const dv = new DataView(u8.buffer);
  for (let b = 1; b <= 17; b++) {
    for (let s = 0; s < 8; s++) {
      const at = (b * 8 + s) * 64;
      const off1 = (s + 4 * b) >>> 3;
      for (let h = 0; h < 2; h++) {
        for (let j = 0; j < 4; j++) {
          const bit = s + (4 * h + j) * b - 8 * (h ? off1 : 0);
          const byte = bit >>> 3;
          for (let t = 0; t < 4; t++) u8[at + 32 * h + 4 * j + t] = byte + t;
          dv.setUint32(at + 32 * h + 16 + 4 * j, 1 << (7 - (bit & 7)), true);
        }
      }
    }
  }
}

/** The instantiated kernel and its memory. */
export class WasmKernel {
  private readonly x: KernelExports;
  private u8: Uint8Array;
  private u16: Uint16Array;

  constructor(x: KernelExports) {
    this.x = x;
    this.u8 = new Uint8Array(x.memory.buffer);
    this.u16 = new Uint16Array(x.memory.buffer);
    writeTables(this.u8);
  }

  private ensure(bytes: number): void {
    const have = this.x.memory.buffer.byteLength;
    if (bytes <= have) return;
    this.x.memory.grow(Math.ceil((bytes - have) / 65536));
    this.u8 = new Uint8Array(this.x.memory.buffer);
    this.u16 = new Uint16Array(this.x.memory.buffer);
  }

  /** Decodes a checked job into job.out; returns a WasmStatus. */
  decode(j: WasmJob): number {
    const n3 = 3 * j.n;
    const hybrid = j.predictor === 2;
    // hybrid: corrupt classes may run a stream pointer up to 3n values past its start
    const roomA = hybrid ? 4 * n3 : 4 * j.a.count;
    const roomB = hybrid ? 4 * n3 : 4 * j.b.count;
    let at = TABLES_END;
    const aPtr = at;
    at = align16(at + j.a.bytes.length + PAD);
    const bPtr = at;
    at = align16(at + j.b.bytes.length + PAD);
    const mapPtr = at;
    at = align16(at + (j.map ? j.map.length : 0));
    const refPtr = at;
    at = align16(at + (j.ref ? 2 * n3 + PAD + 16 : 0));
    const outPtr = at;
    at = align16(at + 2 * n3 + PAD);
    const clsPtr = at;
    at = align16(at + (hybrid ? j.n + PAD : 0));
    const zaPtr = at;
    at = align16(at + roomA + PAD);
    const zbPtr = at;
    at = align16(at + roomB + PAD);
    this.ensure(at);
    const u8 = this.u8;
    u8.set(j.a.bytes, aPtr);
    u8.set(j.b.bytes, bPtr);
    const x = this.x;
    // temporal: two exceptions at one index (corrupt) resolve otherwise in BitStream.temporal
    if (j.a.count > 0 && x.unpack(aPtr, j.a.count, j.a.L, zaPtr) !== 0 && j.predictor === 0) return WasmStatus.useJs;
    if (j.b.count > 0) x.unpack(bPtr, j.b.count, j.b.L, zbPtr);
    let status: number;
    if (j.predictor === 1) {
      u8.set(j.map!, mapPtr);
      status = x.spatial(zaPtr, zbPtr, mapPtr, outPtr, j.n);
    } else {
      this.u16.set(j.ref!, refPtr >>> 1);
      status = j.predictor === 0 ? x.temporal(zaPtr, refPtr, outPtr, n3) : x.hybrid(zaPtr, j.a.count, zbPtr, j.b.count, refPtr, j.near, outPtr, j.n, clsPtr);
    }
    if (status === 0) j.out.set(this.u16.subarray(outPtr >>> 1, (outPtr >>> 1) + n3));
    return status;
  }
}

/** The kernel (instantiated on first call), or null where WebAssembly with SIMD is unavailable. */
export const wasmKernel: () => WasmKernel | null = lazyKernel(FRAME2_WASM_BASE64, (x: KernelExports) => new WasmKernel(x));
