import { describe, expect, it } from 'vitest';
import { decodeMesh, meshAttributes } from '@vizstream/codec';
import { cpkColor, parsePDB, selectAtoms } from '@vizstream/structure';
import { moleculeSurface } from '../src/index.ts';
import { volumeAndArea } from './helpers.ts';

const line = (het: boolean, serial: number, name: string, res: string, chain: string, seq: number, x: number, y: number, z: number, el: string) =>
  `${(het ? 'HETATM' : 'ATOM').padEnd(6)}${String(serial).padStart(5)} ${name.padEnd(4)} ${res.padStart(3)} ${chain}${String(seq).padStart(4)}    ${x.toFixed(3).padStart(8)}${y.toFixed(3).padStart(8)}${z.toFixed(3).padStart(8)}  1.00 10.00          ${el.padStart(2)}`;

const PDB = [
  line(false, 1, 'N', 'ALA', 'A', 1, 0, 0, 0, 'N'),
  line(false, 2, 'CA', 'ALA', 'A', 1, 1.46, 0, 0, 'C'),
  line(true, 3, 'O1', 'LIG', 'A', 101, 12, 0, 0, 'O'),
  line(true, 4, 'S1', 'LIG', 'A', 101, 13.8, 0, 0, 'S'),
  line(true, 5, 'O', 'HOH', 'A', 201, 30, 0, 0, 'O'),
].join('\n');

describe('moleculeSurface', () => {
  const s = parsePDB(PDB, 'hand.pdb');

  it('covers only the selected atoms, coloured by the nearest atom', () => {
    const sel = selectAtoms(s, 'ligand');
    expect(Array.from(sel)).toEqual([2, 3]);
    const r = moleculeSurface(s, sel, { spacing: 0.3, color: 'element' });
    const back = meshAttributes(decodeMesh(r.bytes));
    expect(r.atoms).toBe(2);
    expect(r.bboxMin[0]).toBeGreaterThan(10); // the protein at x ≈ 0 and the water at x = 30 are not in it
    expect(r.bboxMax[0]).toBeLessThan(16);
    const rgb = (c: number) => [(c >> 16) & 255, (c >> 8) & 255, c & 255];
    let o = 0;
    let sulfur = 0;
    for (let v = 0; v < r.vertices; v++) {
      const x = back.positions[3 * v]!;
      const c = Array.from(back.colors.subarray(4 * v, 4 * v + 3));
      if (x < 11.5) {
        expect(c).toEqual(rgb(cpkColor(8)));
        o++;
      }
      if (x > 14.5) {
        expect(c).toEqual(rgb(cpkColor(16)));
        sulfur++;
      }
    }
    expect(o).toBeGreaterThan(0);
    expect(sulfur).toBeGreaterThan(0);
    expect(volumeAndArea(r.mesh.positions, r.mesh.indices).volume).toBeGreaterThan(0);
    expect(r.triangles).toBe(r.mesh.indices.length / 3);
    expect(r.timings.totalMs).toBeGreaterThanOrEqual(r.timings.densityMs);
  });

  it('colours by chain and refuses an empty selection', () => {
    const r = moleculeSurface(s, selectAtoms(s, 'protein'), { color: 'chain' });
    expect(meshAttributes(decodeMesh(r.bytes)).colors.subarray(0, 3)).toEqual(new Uint8Array([0x1f, 0x77, 0xb4]));
    expect(() => moleculeSurface(s, new Uint32Array(0))).toThrow(/empty/);
  });
});
