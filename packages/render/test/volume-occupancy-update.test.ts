/**
 * OccupancyGrid.update takes the min / max over each cell's reach one axis at a time; it must give
 * exactly the ranges of the direct scan over every voxel a cell's samples can touch (the earlier
 * implementation, kept here as the reference), for every level, odd sizes and 16-bit voxels.
 */
import { describe, expect, it } from 'vitest';
import { OccupancyGrid, brickBox, makeLayout, type Box, type VolumeLayout } from '../src/volume/core.ts';
import { minMaxKernel } from '../src/volume/occupancy-wasm.ts';

function reference(layout: VolumeLayout, C: number, data: Uint8Array | Uint16Array, brick: Box, level: number, region: Box): Map<string, [number, number]> {
  const wide = data instanceof Uint16Array;
  const out = new Map<string, [number, number]>();
  const [bx, by] = brick.size;
  const c0 = region.min.map((v) => Math.floor(v / C));
  const c1 = region.min.map((v, a) => Math.ceil((v + region.size[a]!) / C));
  for (let cz = c0[2]!; cz < c1[2]!; cz++)
    for (let cy = c0[1]!; cy < c1[1]!; cy++)
      for (let cx = c0[0]!; cx < c1[0]!; cx++) {
        const cell = [cx, cy, cz];
        const lo: number[] = [], hi: number[] = [];
        for (let a = 0; a < 3; a++) {
          const v0 = (cell[a]! * C) >> level;
          const v1 = (Math.min(cell[a]! * C + C, layout.dims[a]!) - 1) >> level;
          lo[a] = Math.max(v0 - 1, brick.min[a]!) - brick.min[a]!;
          hi[a] = Math.min(v1 + 1, brick.min[a]! + brick.size[a]! - 1) - brick.min[a]!;
        }
        let mn = 65535, mx = 0;
        for (let z = lo[2]!; z <= hi[2]!; z++) for (let y = lo[1]!; y <= hi[1]!; y++) for (let x = lo[0]!; x <= hi[0]!; x++) {
          const v = data[x + bx * (y + by * z)]!;
          if (v < mn) mn = v;
          if (v > mx) mx = v;
        }
        out.set(cell.join(','), [wide ? Math.floor(mn / 257) : Math.min(mn, 255), wide ? Math.ceil(mx / 257) : mx]);
      }
  return out;
}

function rand(seed: number): () => number {
  let s = seed >>> 0;
  return () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32);
}

describe('OccupancyGrid.update (separable)', () => {
  it('has the SIMD kernel here (Node has WebAssembly SIMD), so the cases below test both paths', () => {
    expect(minMaxKernel()).not.toBeNull();
  });

  for (const path of ['wasm', 'js'] as const)
  for (const [dims, S, C, wide] of [[[37, 20, 29], 8, 4, false], [[64, 64, 64], 16, 8, false], [[50, 33, 17], 16, 4, true], [[130, 70, 66], 32, 8, false], [[100, 60, 40], 32, 4, false]] as const) {
    it(`matches the direct scan (${path}): ${dims.join('x')}, bricks ${S}, cells ${C}${wide ? ', u16' : ''}`, () => {
      const layout = makeLayout([...dims], S);
      const next = rand(dims[0] * 31 + S);
      const g = new OccupancyGrid(layout, C, path === 'js' ? null : minMaxKernel());
      layout.levels.forEach((lv, level) => {
        for (let z = 0; z < lv.bricks[2]; z++) for (let y = 0; y < lv.bricks[1]; y++) for (let x = 0; x < lv.bricks[0]; x++) {
          const box = brickBox(layout, level, [x, y, z])!;
          const n = box.size[0] * box.size[1] * box.size[2];
          const data = wide ? new Uint16Array(n) : new Uint8Array(n);
          for (let i = 0; i < n; i++) data[i] = Math.floor(next() * (wide ? 65536 : 256));
          // The level-0 region the brick covers (clipped), in voxels.
          const f = S << level;
          const min = [x * f, y * f, z * f] as [number, number, number];
          const region: Box = { min, size: min.map((m, a) => Math.min(m + f, dims[a]!) - m) as [number, number, number] };
          g.update(data, box, level, region);
          for (const [k, want] of reference(layout, C, data, box, level, region)) expect(g.rawRange(k.split(',').map(Number)), `level ${level} brick ${x},${y},${z} cell ${k}`).toEqual(want);
        }
      });
    });
  }

  it('texels: the union over each resident cell and its 26 neighbours (direct loop as reference)', () => {
    const layout = makeLayout([45, 38, 29], 8);
    const g = new OccupancyGrid(layout, 4);
    const next = rand(5);
    // Some bricks of level 0 and 1 resident, the rest empty.
    layout.levels.slice(0, 2).forEach((lv, level) => {
      for (let z = 0; z < lv.bricks[2]; z++) for (let y = 0; y < lv.bricks[1]; y++) for (let x = 0; x < lv.bricks[0]; x++) {
        if (next() < 0.5) continue;
        const box = brickBox(layout, level, [x, y, z])!;
        const data = new Uint8Array(box.size[0] * box.size[1] * box.size[2]).map(() => Math.floor(next() * 256));
        const f = 8 << level;
        const min = [x * f, y * f, z * f] as [number, number, number];
        g.update(data, box, level, { min, size: min.map((m, a) => Math.min(m + f, layout.dims[a]!) - m) as [number, number, number] });
      }
    });
    const [gx, gy, gz] = g.cells;
    for (const box of [{ min: [0, 0, 0], size: [gx, gy, gz] }, { min: [3, 2, 1], size: [4, 5, 3] }, { min: [gx - 1, gy - 1, gz - 1], size: [1, 1, 1] }] as Box[]) {
      const got = g.texels(box);
      let k = 0;
      for (let z = box.min[2]; z < box.min[2] + box.size[2]; z++) for (let y = box.min[1]; y < box.min[1] + box.size[1]; y++) for (let x = box.min[0]; x < box.min[0] + box.size[0]; x++) {
        let mn = 255, mx = 0;
        const [oa, ob] = g.rawRange([x, y, z]);
        if (oa <= ob) {
          for (let dz = -1; dz <= 1; dz++) for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
            const c = [x + dx, y + dy, z + dz];
            if (c.some((v, a) => v < 0 || v >= g.cells[a]!)) continue;
            const [a, b] = g.rawRange(c);
            if (a > b) continue;
            mn = Math.min(mn, a);
            mx = Math.max(mx, b);
          }
        }
        expect([got[k++], got[k++]], `cell ${x},${y},${z}`).toEqual([mn, mx]);
      }
    }
  });

  for (const path of ['wasm', 'js'] as const)
  it(`part of a brick (${path}): a region of some of its cells, as when finer data covers the rest`, () => {
    // 64³ volume, bricks of 32, cells of 4: level-0 brick (1,0,1) provides only x 32–47, y 8–31 and
    // z 36–63, so the reached rows are shorter than the brick's and start inside it.
    const layout = makeLayout([64, 64, 64], 32);
    const g = new OccupancyGrid(layout, 4, path === 'js' ? null : minMaxKernel());
    const next = rand(77);
    const box = brickBox(layout, 0, [1, 0, 1])!;
    const data = new Uint8Array(32 ** 3).map(() => Math.floor(next() * 256));
    for (const region of [{ min: [32, 8, 36], size: [16, 24, 28] }, { min: [44, 0, 32], size: [20, 4, 4] }] as Box[]) {
      g.update(data, box, 0, region);
      for (const [k, want] of reference(layout, 4, data, box, 0, region)) expect(g.rawRange(k.split(',').map(Number)), `cell ${k}`).toEqual(want);
    }
  });

  it('the committed kernel bytes are what scripts/gen-wasm.ts writes from the .wat', async () => {
    const { readFileSync } = await import('node:fs');
    const { generateWasmModule } = await import('../scripts/gen-wasm.ts');
    expect(readFileSync(new URL('../src/volume/occupancy-wasm-bytes.ts', import.meta.url), 'utf8')).toBe(await generateWasmModule());
  });
});
