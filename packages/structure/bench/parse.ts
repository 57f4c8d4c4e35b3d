/**
 * Parse timings on the real files: `pnpm tsx packages/structure/bench/parse.ts [file...]`
 * (paths relative to ../shared/data/structures). Prints the median of several runs after warm-up.
 */
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { assemblyAtomCount, parseStructure } from '../src/index.ts';

const here = path.dirname(fileURLToPath(import.meta.url));
const dir = path.resolve(here, '../../../../shared/data/structures');
const files = process.argv.slice(2).length > 0 ? process.argv.slice(2) : ['4YVS.cif', '3J6R.pdb', '1M4X.pdb', '1BD2.cif.gz'];
const runs = 9;

for (const f of files) {
  const bytes = new Uint8Array(readFileSync(path.resolve(dir, f)));
  const times: number[] = [];
  let atoms = 0;
  for (let r = 0; r < runs + 2; r++) {
    const t0 = performance.now();
    const s = parseStructure(bytes, f);
    const t1 = performance.now();
    atoms = s.atomCount;
    if (r >= 2) times.push(t1 - t0);
    if (r === 0) {
      const cold = t1 - t0;
      console.log(`${f}: first (cold) parse ${cold.toFixed(1)} ms`);
    }
    if (r === runs + 1 && s.assemblies.length > 0) assemblyAtomCount(s, s.assemblies[0]!.id);
  }
  times.sort((a, b) => a - b);
  const mb = bytes.length / 1e6;
  console.log(`${f}: ${mb.toFixed(2)} MB, ${atoms} atoms, median ${times[runs >> 1]!.toFixed(1)} ms (min ${times[0]!.toFixed(1)}, max ${times[runs - 1]!.toFixed(1)})`);
}
