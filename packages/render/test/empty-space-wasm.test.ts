import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildGrid, emptySpaceDistance, emptySpaceOctantDistance } from '@vizstream/grid';
import {
  chamferKernelAvailable, emptySpaceDistanceFast, OCTANT_CODE_DISTANCES, octantCode, octantDistanceCodes, octantDistanceCodesOfSlabs, replicatedCodes,
} from '../src/empty-space-wasm.ts';

function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => ((s = (s * 1664525 + 1013904223) >>> 0) / 4294967296);
}

function randomCells(dims: [number, number, number], fill: number, seed: number): Uint32Array {
  const next = rng(seed);
  const n = dims[0] * dims[1] * dims[2];
  const cells = new Uint32Array(2 * n);
  for (let c = 0; c < n; c++) cells[2 * c + 1] = next() < fill ? 1 + Math.floor(next() * 3) : 0;
  return cells;
}

describe('emptySpaceDistanceFast (WebAssembly chamfer)', () => {
  it('runs the WebAssembly kernel here (Node has SIMD)', () => {
    expect(chamferKernelAvailable()).toBe(true);
  });

  it('equals the JavaScript transform on random grids, shapes and caps', () => {
    // nx from the kernel's minimum (16) up, odd sizes so the last chunk overlaps the one before.
    const shapes: [number, number, number][] = [[16, 1, 1], [16, 5, 3], [17, 2, 9], [31, 7, 4], [33, 33, 33], [64, 3, 40], [100, 21, 2]];
    let seed = 1;
    for (const dims of shapes) {
      for (const fill of [0, 0.001, 0.01, 0.1, 0.6, 1]) {
        for (const cap of [1, 2, 5, 254, 255]) {
          const cells = randomCells(dims, fill, seed++);
          const fast = emptySpaceDistanceFast(dims, cells, cap);
          const js = emptySpaceDistance(dims, cells, cap);
          expect(fast).toBeInstanceOf(Uint8Array);
          let first = -1;
          for (let c = 0; c < js.length && first < 0; c++) if (fast[c] !== js[c]) first = c;
          expect(first, `${dims.join('x')} fill ${fill} cap ${cap}: first difference at cell ${first}`).toBe(-1);
        }
      }
    }
  });

  it('equals it on a real grid (spheres in a box, density 20)', () => {
    const next = rng(9);
    const n = 3000;
    const x = new Float32Array(n), y = new Float32Array(n), z = new Float32Array(n), r = new Float32Array(n);
    for (let i = 0; i < n; i++) { x[i] = next() * 60; y[i] = next() * 25; z[i] = next() * 40; r[i] = 1 + next(); }
    const g = buildGrid(x, y, z, r, { density: 20 });
    expect(g.dims[0]).toBeGreaterThanOrEqual(16);
    expect(Array.from(emptySpaceDistanceFast(g.dims, g.cells))).toEqual(Array.from(emptySpaceDistance(g.dims, g.cells)));
  });

  it('falls back to JavaScript where the kernel does not apply, with the same results and errors', () => {
    const narrow: [number, number, number] = [15, 6, 6];
    const cells = randomCells(narrow, 0.05, 4);
    expect(Array.from(emptySpaceDistanceFast(narrow, cells))).toEqual(Array.from(emptySpaceDistance(narrow, cells)));
    const wide: [number, number, number] = [20, 4, 4];
    const wideCells = randomCells(wide, 0.01, 5);
    const big = emptySpaceDistanceFast(wide, wideCells, 1000);
    expect(big).toBeInstanceOf(Uint16Array);
    expect(Array.from(big)).toEqual(Array.from(emptySpaceDistance(wide, wideCells, 1000)));
    expect(Array.from(emptySpaceDistanceFast(wide, wideCells, 255, true))).toEqual(Array.from(emptySpaceDistance(wide, wideCells)));
    expect(() => emptySpaceDistanceFast([0, 1, 1], new Uint32Array(0))).toThrow(RangeError);
    expect(() => emptySpaceDistanceFast([20, 2, 2], new Uint32Array(10))).toThrow(RangeError);
  });

  it('the committed kernel is what scripts/gen-wasm.ts writes from the .wat file', async () => {
    const { generateWasmModule, WASM_MODULES } = await import('../scripts/gen-wasm.ts');
    expect(readFileSync(new URL('../src/chamfer-wasm-bytes.ts', import.meta.url), 'utf8')).toBe(await generateWasmModule(WASM_MODULES.chamfer));
  });
});

describe('octant distance codes (grid renderer, eight 4-bit codes per empty cell)', () => {
  it('the WebAssembly kernel gives the JavaScript codes on random grids and shapes', () => {
    const shapes: [number, number, number][] = [[16, 1, 1], [16, 5, 3], [17, 2, 9], [31, 7, 4], [33, 33, 33], [100, 21, 2]];
    let seed = 11;
    for (const dims of shapes) {
      for (const fill of [0, 0.001, 0.01, 0.2, 1]) {
        const cells = randomCells(dims, fill, seed++);
        const fast = octantDistanceCodes(dims, cells);
        const js = octantDistanceCodes(dims, cells, true);
        let first = -1;
        for (let c = 0; c < js.length && first < 0; c++) if (fast[c] !== js[c]) first = c;
        expect(first, `${dims.join('x')} fill ${fill}: first difference at cell ${first}`).toBe(-1);
      }
    }
  });

  it('each nibble is the rounded-down code of that octant\'s distance; non-empty cells are 0', () => {
    const dims: [number, number, number] = [20, 9, 13];
    const cells = randomCells(dims, 0.005, 77);
    const codes = octantDistanceCodes(dims, cells);
    for (let o = 0; o < 8; o++) {
      const d = emptySpaceOctantDistance(dims, cells, o);
      for (let c = 0; c < d.length; c++) {
        const code = (codes[c]! >>> (4 * o)) & 15;
        if (cells[2 * c + 1]! > 0) expect(code).toBe(0);
        expect(OCTANT_CODE_DISTANCES[code]!).toBeLessThanOrEqual(d[c]!);
        if (code < 15) expect(OCTANT_CODE_DISTANCES[code + 1]!).toBeGreaterThan(d[c]!);
      }
    }
  });

  it('codes of a grid given as z-slabs are the whole grid\'s codes (both transforms)', () => {
    const dims: [number, number, number] = [18, 7, 11];
    const layer = dims[0] * dims[1];
    const cells = randomCells(dims, 0.01, 5);
    // Starts that differ from the whole grid's: only the counts may matter.
    const slab = (k0: number, k1: number) => ({ k0, k1, cells: cells.slice(2 * layer * k0, 2 * layer * k1).map((v, i) => (i & 1 ? v : 7 * i)) });
    const slabs = [slab(0, 4), slab(4, 5), slab(5, 11)];
    for (const js of [false, true]) {
      expect(Array.from(octantDistanceCodesOfSlabs(dims, slabs, js)), `js ${js}`).toEqual(Array.from(octantDistanceCodes(dims, cells, js)));
    }
    expect(() => octantDistanceCodesOfSlabs(dims, [slab(0, 4), slab(5, 11)])).toThrow(/does not continue at z cell 4/);
    expect(() => octantDistanceCodesOfSlabs(dims, [slab(0, 4)])).toThrow(/end at z cell 4/);
    expect(() => octantDistanceCodesOfSlabs(dims, [{ k0: 0, k1: 11, cells: new Uint32Array(10) }])).toThrow(RangeError);
  });

  it('the table is what grid.frag decodes, and replicated codes repeat one code eight times', () => {
    const decode = (c: number) => (c < 8 ? c : (2 + (c & 1)) << ((c >> 1) - 2));
    expect(OCTANT_CODE_DISTANCES.map((_, c) => decode(c))).toEqual([...OCTANT_CODE_DISTANCES]);
    const frag = readFileSync(new URL('../../../shaders/grid.frag', import.meta.url), 'utf8');
    expect(frag).toContain('code < 8u ? code : (2u + (code & 1u)) << ((code >> 1) - 2u)');
    for (const d of [0, 1, 7, 8, 11, 12, 95, 96, 255]) expect(OCTANT_CODE_DISTANCES[octantCode(d)]!).toBeLessThanOrEqual(d);
    const rep = replicatedCodes(Uint8Array.from([0, 1, 9, 200]));
    expect(Array.from(rep)).toEqual([0, 0x11111111, 0x88888888, 0xffffffff].map((v) => v >>> 0));
  });
});
