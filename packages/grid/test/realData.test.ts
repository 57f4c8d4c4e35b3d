import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildGrid, castRay } from '../src/index.ts';
import { expectCoverage, expectWellFormed, rng, type Atoms } from './helpers.ts';

/*
 * Grids over real PDB files from ../shared/data/structures (skipped with a message when absent).
 * Coordinates come from a few lines of fixed-column PDB reading here, not from packages/structure,
 * so this test depends on the grid alone.
 */

const dataDir = process.env['VIZSTREAM_DATA']
  ? `${process.env['VIZSTREAM_DATA']}/structures`
  : `${process.cwd()}/../shared/data/structures`;
const files = existsSync(dataDir) ? readdirSync(dataDir).filter((f) => /\.pdb$/i.test(f)).sort() : [];
if (files.length === 0) {
  console.warn(`[grid realData] skipped: no .pdb files under ${dataDir} (set VIZSTREAM_DATA to the shared data folder)`);
}

const VDW: Record<string, number> = { H: 1.1, C: 1.7, N: 1.55, O: 1.52, S: 1.8, P: 1.8, FE: 1.94, MG: 1.73, ZN: 1.39, CL: 1.75, NA: 2.27, CA: 2.31, K: 2.75 };

/** First model's ATOM/HETATM records: columns 31–38, 39–46, 47–54; element from 77–78 or the name. */
function readPdb(text: string): Atoms {
  const xs: number[] = [], ys: number[] = [], zs: number[] = [], rs: number[] = [];
  for (const line of text.split('\n')) {
    if (line.startsWith('ENDMDL')) break;
    if (!line.startsWith('ATOM  ') && !line.startsWith('HETATM')) continue;
    xs.push(Number(line.slice(30, 38)));
    ys.push(Number(line.slice(38, 46)));
    zs.push(Number(line.slice(46, 54)));
    const element = (line.slice(76, 78).trim() || line.slice(12, 16).trim().replace(/[^A-Za-z]/g, '').slice(0, 1)).toUpperCase();
    rs.push(VDW[element] ?? 1.7);
  }
  return { x: Float32Array.from(xs), y: Float32Array.from(ys), z: Float32Array.from(zs), radii: Float32Array.from(rs) };
}

describe.skipIf(files.length === 0)('grid on real structures', () => {
  const rows: string[] = [];
  for (const file of files) {
    it(`${file}: both assignments cover every overlap; sphere ⊆ bbox`, () => {
      const atoms = readPdb(readFileSync(`${dataDir}/${file}`, 'latin1'));
      expect(atoms.x.length).toBeGreaterThan(0);
      const box = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { assign: 'bbox' });
      const sph = buildGrid(atoms.x, atoms.y, atoms.z, atoms.radii, { assign: 'sphere' });
      for (const g of [box, sph]) {
        expectWellFormed(g, atoms.x.length);
        expectCoverage(g, atoms);
        const cells = g.dims[0] * g.dims[1] * g.dims[2];
        expect(cells / atoms.x.length).toBeGreaterThan(5 * 0.7);
        expect(cells / atoms.x.length).toBeLessThan(5 * 1.4);
      }
      expect(sph.stats.references).toBeLessThan(box.stats.references);
      expect(sph.stats.nonEmpty).toBeLessThanOrEqual(box.stats.nonEmpty);

      // A few rays through the middle agree between both grids (same nearest sphere).
      const r = rng(atoms.x.length);
      const mid = [0, 1, 2].map((a) => box.origin[a]! + (box.dims[a]! * box.cellSize[a]!) / 2);
      for (let k = 0; k < 50; k++) {
        const o: [number, number, number] = [mid[0]! + (r() - 0.5) * 400, mid[1]! + (r() - 0.5) * 400, mid[2]! + 300];
        const d: [number, number, number] = [mid[0]! - o[0] + (r() - 0.5) * 30, mid[1]! - o[1] + (r() - 0.5) * 30, mid[2]! - o[2]];
        const a = castRay(box, atoms, o, d), b = castRay(sph, atoms, o, d);
        expect(a?.atom).toBe(b?.atom);
      }
      rows.push(
        `${file.padEnd(10)} ${String(atoms.x.length).padStart(7)} atoms  cells ${box.dims.join('×').padEnd(12)}` +
          ` bbox ${box.stats.buildMs.toFixed(1).padStart(6)} ms ${String(box.stats.references).padStart(8)} refs` +
          ` | sphere ${sph.stats.buildMs.toFixed(1).padStart(6)} ms ${String(sph.stats.references).padStart(8)} refs` +
          ` | max/cell ${box.stats.maxPerCell}/${sph.stats.maxPerCell}`,
      );
    });
  }
  it('report', () => {
    console.log(`grid build (density 5):\n${rows.join('\n')}`);
    expect(rows.length).toBe(files.length);
  });
});
