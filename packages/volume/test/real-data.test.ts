/**
 * The real volumes of ../shared/data/volumes (facts from its README). Skipped, with a message, when
 * the shared data is absent.
 */
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gunzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { brickLayout, buildPyramid, measureBricks, readVolume, sortByImportance } from '../src/index.ts';

const DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../../shared/data/volumes');
const HAS = existsSync(path.join(DIR, 'betaGal.mrc'));
if (!HAS) console.warn(`[packages/volume tests] shared volumes absent (${DIR}): real-file tests skipped`);

const read = (name: string) => readVolume(new Uint8Array(readFileSync(path.join(DIR, name))), name);

describe.skipIf(!HAS)('real volumes', () => {
  it('betaGal.mrc: 100³ float32 (mode 2), voxel 3.54 Å', () => {
    const v = read('betaGal.mrc');
    expect(v.dims).toEqual([100, 100, 100]);
    expect(v.dtype).toBe('float32');
    for (const s of v.spacing) expect(s).toBeCloseTo(3.54, 5);
    expect(v.valueRange[1]).toBeGreaterThan(v.valueRange[0]);
  });

  it('3pqr.ccp4.gz: NC,NR,NS = 69,100,59 with MAPC,MAPR,MAPS = 2,1,3 → 100×69×59, voxels moved accordingly', () => {
    const v = read('3pqr.ccp4.gz');
    expect(v.dims).toEqual([100, 69, 59]);
    const raw = gunzipSync(new Uint8Array(readFileSync(path.join(DIR, '3pqr.ccp4.gz'))));
    const dv = new DataView(raw.buffer, raw.byteOffset);
    expect([dv.getInt32(0, true), dv.getInt32(4, true), dv.getInt32(8, true)]).toEqual([69, 100, 59]);
    expect([dv.getInt32(64, true), dv.getInt32(68, true), dv.getInt32(72, true)]).toEqual([2, 1, 3]);
    const at = 1024 + dv.getInt32(92, true);
    let wrong = 0;
    for (const [c, r, s] of [[0, 0, 0], [68, 0, 0], [0, 99, 0], [5, 7, 58], [68, 99, 58], [33, 50, 20]] as const) {
      const stored = dv.getFloat32(at + 4 * (c + 69 * (r + 100 * s)), true);
      // columns along y, rows along x
      if (v.data[r + 100 * (c + 69 * s)] !== stored) wrong++;
    }
    expect(wrong).toBe(0);
    // origin from the start indices (ORIGIN is zero): x = NRSTART · spacing
    expect(v.origin[0]).toBeCloseTo(dv.getInt32(20, true) * v.spacing[0], 4);
    expect(v.origin[1]).toBeCloseTo(dv.getInt32(16, true) * v.spacing[1], 4);
  });

  it('esp.dx: 57×52×26, doubles read as float32', () => {
    const v = read('esp.dx');
    expect(v.dims).toEqual([57, 52, 26]);
    expect(v.dtype).toBe('float32');
    expect(v.spacing[0]).toBeCloseTo(0.257037, 6);
  });

  it('lidc2_256x256x133_uint8.raw.gz: 256×256×133 uint8 from the name', () => {
    const v = read('lidc2_256x256x133_uint8.raw.gz');
    expect(v.dims).toEqual([256, 256, 133]);
    expect(v.dtype).toBe('uint8');
  });

  it('every real volume: pyramid to one brick, importance list coarsest first, overhead near 1/7', () => {
    const rows: string[] = [];
    for (const name of ['betaGal.mrc', '3pqr.ccp4.gz', 'esp.dx', 'lidc2_256x256x133_uint8.raw.gz']) {
      const v = read(name);
      const p = buildPyramid(v, () => performance.now());
      for (const S of [32, 64, 128]) {
        const layout = brickLayout(p, S);
        const top = layout.levels[layout.levels.length - 1]!;
        expect(top.bricks).toEqual([1, 1, 1]);
        if (layout.levels.length > 1) expect(layout.levels[layout.levels.length - 2]!.bricks.some((b) => b > 1)).toBe(true);
        let voxels = 0;
        for (const l of layout.levels) voxels += l.dims[0] * l.dims[1] * l.dims[2];
        expect(voxels / v.data.length).toBeLessThan(1 + 1 / 7 + 0.05);
        const t0 = performance.now();
        const list = sortByImportance(layout, measureBricks(p, layout));
        expect(list[0]!.level).toBe(layout.levels.length - 1);
        rows.push(`${name} ${S}³: ${layout.levels.length} levels, ${layout.brickCount} bricks, pyramid ${p.buildMs.toFixed(1)} ms, importance ${(performance.now() - t0).toFixed(1)} ms`);
      }
    }
    console.log(rows.join('\n'));
  });
});
