/** Surfaces of real selections from ../shared/data/structures (skipped, with a message, when absent). */
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { decodeMesh } from '@vizstream/codec';
import { parseStructure, selectAtoms } from '@vizstream/structure';
import { moleculeSurface } from '../src/index.ts';
import { volumeAndArea } from './helpers.ts';

const DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../../shared/data/structures');

/** Directed edges: each once, each with its reverse (closed, consistently oriented). */
function closedAndOriented(V: number, idx: Uint32Array): boolean {
  const directed = new Set<number>();
  for (let t = 0; t < idx.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const key = idx[t + k]! * V + idx[t + ((k + 1) % 3)]!;
      if (directed.has(key)) return false;
      directed.add(key);
    }
  }
  for (const key of directed) if (!directed.has((key % V) * V + Math.floor(key / V))) return false;
  return true;
}

for (const [file, select, atoms] of [
  ['1hvr.pdb', 'ligand', 46],
  ['4E43.pdb', 'ligand', 84],
  ['3sn6.pdb', 'chain A', 0],
] as const) {
  const full = path.join(DIR, file);
  const present = existsSync(full);
  if (!present) console.warn(`${full} absent: the "${select}" surface test is skipped`);
  describe.skipIf(!present)(`${file} "${select}"`, () => {
    it('is closed, oriented outward and decodes', () => {
      const s = parseStructure(new Uint8Array(readFileSync(full)), file);
      const sel = selectAtoms(s, select);
      if (atoms > 0) expect(sel.length).toBe(atoms);
      const r = moleculeSurface(s, sel, { spacing: 0.5 });
      expect(closedAndOriented(r.mesh.positions.length / 3, r.mesh.indices)).toBe(true);
      const { volume, area } = volumeAndArea(r.mesh.positions, r.mesh.indices);
      expect(volume).toBeGreaterThan(0);
      // between the vdW volume of the atoms if they did not overlap and nothing: a sanity bound
      let vdw = 0;
      for (const i of sel) vdw += (4 / 3) * Math.PI * 1.8 ** 3 * (s.element[i] === 1 ? 0.3 : 1);
      expect(volume).toBeLessThan(vdw * 1.5);
      expect(area).toBeGreaterThan(0);
      const msg = decodeMesh(r.bytes);
      expect(msg.vertexCount).toBe(r.vertices);
      console.log(
        `${file} "${select}": ${sel.length} atoms, grid ${r.mesh.grid.dims.join('x')}, ${r.vertices} vertices, ${r.triangles} triangles, ` +
          `${r.bytes.byteLength} bytes (${r.indexType}), ${r.timings.totalMs.toFixed(0)} ms ` +
          `(density ${r.timings.densityMs.toFixed(0)}, mc ${r.timings.marchMs.toFixed(0)}, nearest ${r.timings.nearestMs.toFixed(0)}, encode ${r.timings.encodeMs.toFixed(0)}), ` +
          `volume ${volume.toFixed(0)} Å³, area ${area.toFixed(0)} Å²`,
      );
    });
  });
}
