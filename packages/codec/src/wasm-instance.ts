/**
 * Instantiating the package's WebAssembly kernels (frame2-wasm.ts, positions-wasm.ts) from the
 * base64 bytes that scripts/gen-wasm.ts generates: synchronously (each module is under the 4 KB
 * that Chromium allows a synchronous compile on the main thread; workers and Node have no such
 * limit), with no fetch and no build step, in browsers and Node alike.
 */

/** The parts of the WebAssembly JS API used here (the package type-checks without DOM or Node types). */
export interface WasmMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}
interface WasmApi {
  Module: new (bytes: Uint8Array) => object;
  Instance: new (module: object, imports: object) => { exports: unknown };
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** Base64 (padded) -> bytes. */
export function base64Bytes(s: string): Uint8Array {
  const pad = s.endsWith('==') ? 2 : s.endsWith('=') ? 1 : 0;
  const out = new Uint8Array((s.length / 4) * 3 - pad);
  let o = 0;
  for (let i = 0; i < s.length; i += 4) {
    const v = (B64.indexOf(s[i]!) << 18) | (B64.indexOf(s[i + 1]!) << 12) | ((B64.indexOf(s[i + 2]!) & 63) << 6) | (B64.indexOf(s[i + 3]!) & 63);
    if (o < out.length) out[o++] = v >>> 16;
    if (o < out.length) out[o++] = (v >>> 8) & 255;
    if (o < out.length) out[o++] = v & 255;
  }
  return out;
}

/**
 * The exports of the module in `base64`, or null where there is no WebAssembly. Throws where
 * WebAssembly exists but cannot compile the module (no SIMD); callers treat that as null too.
 */
function instantiateWasm<T>(base64: string): T | null {
  const wa = (globalThis as unknown as { WebAssembly?: WasmApi }).WebAssembly;
  if (!wa) return null;
  return new wa.Instance(new wa.Module(base64Bytes(base64)), {}).exports as T;
}

/**
 * A getter of one kernel, instantiated on its first call: `wrap` of the module's exports, or null
 * where WebAssembly (or its SIMD) is unavailable, decided once.
 */
export function lazyKernel<X, K>(base64: string, wrap: (exports: X) => K): () => K | null {
  let kernel: K | null | undefined;
  return () => {
    if (kernel !== undefined) return kernel;
    kernel = null;
    try {
      const x = instantiateWasm<X>(base64);
      if (x) kernel = wrap(x);
    } catch {
      kernel = null;
    }
    return kernel;
  };
}
