/**
 * The pure half of the volume renderer: coarse never overwrites fine under shuffled arrival
 * (both residency schemes, checked voxel by voxel against the finest level that has arrived),
 * upsampling, the share at full resolution, and occupancy ranges that bound every reachable sample.
 */
import { describe, expect, it } from 'vitest';
import { BrickResidency, LevelMap, NOT_RESIDENT, OccupancyGrid, brickBox, makeLayout, rangeOpacityTable, totalBricks, transferFunctionFromRow, transferFunctionPreset, upsampleBrick, TF_PRESETS, type Box, type VolumeLayout } from '../src/volume/core.ts';

function prng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Independent random voxels per level (not averages), so data from a wrong level is detected. */
function randomLevels(layout: VolumeLayout, rnd: () => number): Uint8Array[] {
  return layout.levels.map((l) => Uint8Array.from({ length: l.dims[0] * l.dims[1] * l.dims[2] }, () => Math.floor(rnd() * 256)));
}

function extract(layout: VolumeLayout, levels: Uint8Array[], level: number, b: Box): Uint8Array {
  const d = layout.levels[level]!.dims;
  const out = new Uint8Array(b.size[0] * b.size[1] * b.size[2]);
  let k = 0;
  for (let z = 0; z < b.size[2]; z++)
    for (let y = 0; y < b.size[1]; y++)
      for (let x = 0; x < b.size[0]; x++) out[k++] = levels[level]![b.min[0] + x + d[0] * (b.min[1] + y + d[1] * (b.min[2] + z))]!;
  return out;
}

function allBricks(layout: VolumeLayout): { level: number; brick: [number, number, number] }[] {
  const out: { level: number; brick: [number, number, number] }[] = [];
  layout.levels.forEach((l, level) => {
    for (let z = 0; z < l.bricks[2]; z++) for (let y = 0; y < l.bricks[1]; y++) for (let x = 0; x < l.bricks[0]; x++) out.push({ level, brick: [x, y, z] });
  });
  return out;
}

function shuffle<T>(a: T[], rnd: () => number): T[] {
  for (let i = a.length - 1; i > 0; i--) {
    const j = Math.floor(rnd() * (i + 1));
    [a[i], a[j]] = [a[j]!, a[i]!];
  }
  return a;
}

function writeBox(target: Uint8Array, dims: readonly number[], box: Box, data: Uint8Array, channels = 1): void {
  let k = 0;
  for (let z = 0; z < box.size[2]; z++)
    for (let y = 0; y < box.size[1]; y++)
      for (let x = 0; x < box.size[0]; x++) {
        const i = box.min[0] + x + dims[0]! * (box.min[1] + y + dims[1]! * (box.min[2] + z));
        for (let c = 0; c < channels; c++) target[channels * i + c] = data[k++]!;
      }
}

describe('layout', () => {
  it('halves with ceil down to one brick, like the server', () => {
    const l = makeLayout([256, 256, 133], 64);
    expect(l.levels.map((v) => v.dims)).toEqual([[256, 256, 133], [128, 128, 67], [64, 64, 34]]);
    expect(l.levels.map((v) => v.bricks)).toEqual([[4, 4, 3], [2, 2, 2], [1, 1, 1]]);
    expect(totalBricks(l)).toBe(48 + 8 + 1);
    expect(brickBox(l, 0, [3, 3, 2])).toEqual({ min: [192, 192, 128], size: [64, 64, 5] });
    expect(brickBox(l, 1, [2, 0, 0])).toBeNull();
  });
});

describe('coarse never overwrites fine', () => {
  const layout = makeLayout([37, 20, 9], 8);
  const rnd = prng(7);
  const levels = randomLevels(layout, rnd);
  const [nx, ny, nz] = layout.dims;

  for (let trial = 0; trial < 12; trial++) {
    it(`shuffled arrival #${trial}: every voxel holds the finest level that arrived (thesis and mip)`, () => {
      const order = shuffle(allBricks(layout), rnd);
      const thesis = new BrickResidency(layout, 'thesis', 4);
      const mip = new BrickResidency(layout, 'mip', 4);
      const full = new Uint8Array(nx * ny * nz);
      const mipLevels = layout.levels.map((l) => new Uint8Array(l.dims[0] * l.dims[1] * l.dims[2]));
      const cells = layout.levels[0]!.bricks;
      const indirection = new Uint8Array(cells[0] * cells[1] * cells[2]).fill(NOT_RESIDENT);
      // finest[i]: the finest level that has arrived covering level-0 voxel i (reference, brute force).
      const finest = new Uint8Array(nx * ny * nz).fill(NOT_RESIDENT);
      for (const { level, brick } of order) {
        const box = brickBox(layout, level, brick)!;
        const data = extract(layout, levels, level, box);
        const pt = thesis.ingest(level, brick, data);
        const pm = mip.ingest(level, brick, data);
        expect(pm.claimed).toBe(pt.claimed);
        for (const f of pt.full) writeBox(full, layout.dims, f.box, f.data);
        if (pm.mip) writeBox(mipLevels[level]!, layout.levels[level]!.dims, pm.mip.box, pm.mip.data);
        if (pm.residency) writeBox(indirection, cells, pm.residency.box, pm.residency.data);
        const f = 2 ** level;
        for (let z = box.min[2] * f; z < Math.min(nz, (box.min[2] + box.size[2]) * f); z++)
          for (let y = box.min[1] * f; y < Math.min(ny, (box.min[1] + box.size[1]) * f); y++)
            for (let x = box.min[0] * f; x < Math.min(nx, (box.min[0] + box.size[0]) * f); x++) {
              const i = x + nx * (y + ny * z);
              if (finest[i]! > level) finest[i] = level;
            }
        let fullVoxels = 0;
        for (let z = 0; z < nz; z++)
          for (let y = 0; y < ny; y++)
            for (let x = 0; x < nx; x++) {
              const i = x + nx * (y + ny * z);
              const l = finest[i]!;
              if (l === 0) fullVoxels++;
              const ld = layout.levels[l === NOT_RESIDENT ? 0 : l]!.dims;
              const want = l === NOT_RESIDENT ? 0 : levels[l]![(x >> l) + ld[0] * ((y >> l) + ld[1] * (z >> l))]!;
              if (full[i] !== want) throw new Error(`thesis: voxel ${x},${y},${z} = ${full[i]}, want ${want} (level ${l}) after brick ${level}/${brick.join('_')}`);
              const cell = indirection[(x >> 3) + cells[0] * ((y >> 3) + cells[1] * (z >> 3))]!;
              if (cell !== l) throw new Error(`mip: indirection at ${x},${y},${z} = ${cell}, want ${l}`);
              if (l !== NOT_RESIDENT) {
                const got = mipLevels[l]![(x >> l) + ld[0] * ((y >> l) + ld[1] * (z >> l))]!;
                if (got !== want) throw new Error(`mip: voxel ${x},${y},${z} samples ${got} at level ${l}, want ${want}`);
              }
            }
        expect(pt.fullResolutionFraction).toBeCloseTo(fullVoxels / (nx * ny * nz), 12);
      }
      expect(full).toEqual(levels[0]);
      expect(thesis.map.fullResolutionFraction).toBe(1);
    });
  }

  it('a coarse brick arriving after all finer data provides nothing and uploads nothing', () => {
    const r = new BrickResidency(layout, 'thesis', 4);
    for (const { level, brick } of allBricks(layout).filter((b) => b.level === 0)) r.ingest(level, brick, extract(layout, levels, level, brickBox(layout, level, brick)!));
    const top = layout.levels.length - 1;
    const p = r.ingest(top, [0, 0, 0], extract(layout, levels, top, brickBox(layout, top, [0, 0, 0])!));
    expect(p.claimed).toBe(0);
    expect(p.full).toEqual([]);
    expect(p.occupancy).toBeNull();
  });

  it('the coarsest brick alone covers everything (first image) with nothing at full resolution', () => {
    const m = new LevelMap(layout);
    const top = layout.levels.length - 1;
    const c = m.claim(top, [0, 0, 0]);
    expect(c.claimed).toBe(c.covered);
    expect(c.covered).toBe(m.levels.length);
    expect(m.covered).toBe(true);
    expect(m.fullResolutionFraction).toBe(0);
  });

  it('rejects bricks outside the layout and data of the wrong size', () => {
    const r = new BrickResidency(layout, 'mip', 4);
    expect(() => r.ingest(9, [0, 0, 0], new Uint8Array(1))).toThrow(/outside the layout/);
    expect(() => r.ingest(0, [0, 0, 0], new Uint8Array(3))).toThrow(/expected 8x8x8/);
  });
});

describe('upsampleBrick', () => {
  it('duplicates each level-l voxel 2^l times per axis, offsets included', () => {
    const brick: Box = { min: [4, 2, 0], size: [3, 2, 2] };
    const data = Uint8Array.from({ length: 12 }, (_, i) => i * 10);
    const target: Box = { min: [17, 8, 1], size: [10, 8, 7] };
    const out = upsampleBrick(data, brick, 2, target);
    let k = 0;
    for (let z = 0; z < 7; z++)
      for (let y = 0; y < 8; y++)
        for (let x = 0; x < 10; x++) {
          const sx = ((17 + x) >> 2) - 4, sy = ((8 + y) >> 2) - 2, sz = ((1 + z) >> 2) - 0;
          expect(out[k++]).toBe(data[sx + 3 * (sy + 2 * sz)]);
        }
    expect(() => upsampleBrick(data, brick, 2, { min: [15, 8, 0], size: [2, 1, 1] })).toThrow(/leaves the brick/);
  });
});

describe('occupancy', () => {
  it('each cell range bounds every voxel a trilinear sample inside it can read', () => {
    const layout = makeLayout([30, 17, 11], 8);
    const rnd = prng(3);
    const levels = randomLevels(layout, rnd);
    const r = new BrickResidency(layout, 'thesis', 4);
    const [nx, ny, nz] = layout.dims;
    const full = new Uint8Array(nx * ny * nz);
    const g = r.occupancy;
    const tex = new Uint8Array(2 * g.cells[0] * g.cells[1] * g.cells[2]);
    for (const { level, brick } of shuffle(allBricks(layout), rnd)) {
      const p = r.ingest(level, brick, extract(layout, levels, level, brickBox(layout, level, brick)!));
      for (const f of p.full) writeBox(full, layout.dims, f.box, f.data);
      if (p.occupancy) writeBox(tex, g.cells, p.occupancy.box, p.occupancy.data, 2);
    }
    for (let cz = 0; cz < g.cells[2]; cz++)
      for (let cy = 0; cy < g.cells[1]; cy++)
        for (let cx = 0; cx < g.cells[0]; cx++) {
          const i = 2 * (cx + g.cells[0] * (cy + g.cells[1] * cz));
          const [mn, mx] = [tex[i]!, tex[i + 1]!];
          // Voxels within one voxel of the cell (the trilinear footprint of its samples).
          for (let z = Math.max(0, cz * 4 - 1); z < Math.min(nz, cz * 4 + 5); z++)
            for (let y = Math.max(0, cy * 4 - 1); y < Math.min(ny, cy * 4 + 5); y++)
              for (let x = Math.max(0, cx * 4 - 1); x < Math.min(nx, cx * 4 + 5); x++) {
                const v = full[x + nx * (y + ny * z)]!;
                if (v < mn || v > mx) throw new Error(`cell ${cx},${cy},${cz} range [${mn}, ${mx}] misses ${v} at ${x},${y},${z}`);
              }
        }
  });

  it('cells with nothing resident are empty (min > max)', () => {
    const layout = makeLayout([16, 16, 16], 8);
    const g = new OccupancyGrid(layout, 4);
    expect(g.rawRange([1, 1, 1])).toEqual([255, 0]);
    expect(Array.from(g.texels({ min: [0, 0, 0], size: [1, 1, 1] }))).toEqual([255, 0]);
    expect(() => new OccupancyGrid(layout, 3)).toThrow(/must divide/);
  });

  it('rangeOpacityTable: max alpha over [min, max], 0 for min > max', () => {
    const tf = new Uint8Array(1024);
    tf[4 * 100 + 3] = 9;
    tf[4 * 200 + 3] = 50;
    const t = rangeOpacityTable(tf);
    expect(t[0 + 256 * 99]).toBe(0);
    expect(t[0 + 256 * 100]).toBe(9);
    expect(t[101 + 256 * 255]).toBe(50);
    expect(t[150 + 256 * 199]).toBe(0);
    expect(t[200 + 256 * 100]).toBe(0);
  });
});

describe('transfer functions', () => {
  it('presets are 256 RGBA entries, transparent at 0 and visible somewhere', () => {
    for (const p of TF_PRESETS) {
      const tf = transferFunctionPreset(p);
      expect(tf.length).toBe(1024);
      expect(tf[3]).toBe(0);
      expect(Math.max(...Array.from({ length: 256 }, (_, i) => tf[4 * i + 3]!))).toBeGreaterThan(100);
    }
  });

  it('a PNG row is resampled linearly to 256 entries', () => {
    const row = new Uint8Array([0, 0, 0, 0, 255, 128, 0, 200]);
    const tf = transferFunctionFromRow(row, 2);
    expect(Array.from(tf.subarray(0, 4))).toEqual([0, 0, 0, 0]);
    expect(Array.from(tf.subarray(1020))).toEqual([255, 128, 0, 200]);
    expect(tf[4 * 128]).toBe(Math.round(255 * (128 / 255)));
    expect(() => transferFunctionFromRow(row, 1)).toThrow(/at least 2 pixels/);
  });
});
