/**
 * Writes the render package's WebAssembly kernels (hand-written WAT with SIMD, compiled by wabt
 * through packages/codec/scripts/gen-wasm.ts) as base64 in TS modules, so the page and its
 * workers need no build step and no fetch:
 *
 *   wasm/occupancy-minmax.wat  -> src/volume/occupancy-wasm-bytes.ts  u8 min / max of the occupancy grid
 *   wasm/chamfer-distance.wat  -> src/chamfer-wasm-bytes.ts           empty-space distances of the grid renderer
 *
 *   pnpm tsx packages/render/scripts/gen-wasm.ts
 *
 * test/volume-occupancy-update.test.ts and test/empty-space-wasm.test.ts check that the committed
 * files are what this script writes.
 */
import { fileURLToPath } from 'node:url';
import { wasmModuleText, writeWasmModules, type WasmModuleSpec } from '../../codec/scripts/gen-wasm.ts';

const PACKAGE_DIR = new URL('..', import.meta.url);

export const WASM_MODULES: Record<'occupancy' | 'chamfer', WasmModuleSpec> = {
  occupancy: { wat: 'occupancy-minmax.wat', out: 'volume/occupancy-wasm-bytes.ts', constant: 'OCCUPANCY_WASM_BASE64', what: "The occupancy grid's u8 min / max kernel" },
  chamfer: { wat: 'chamfer-distance.wat', out: 'chamfer-wasm-bytes.ts', constant: 'CHAMFER_WASM_BASE64', what: 'The chessboard distance transform kernel of the grid renderer' },
};

/** The text of the generated module of `spec` (default: the occupancy kernel). */
export function generateWasmModule(spec: WasmModuleSpec = WASM_MODULES.occupancy): Promise<string> {
  return wasmModuleText('render', PACKAGE_DIR, spec);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await writeWasmModules('render', PACKAGE_DIR, Object.values(WASM_MODULES));
}
