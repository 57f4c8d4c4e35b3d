/** fixtures/volume-generators.ts: raw names, slab-wise files equal to the direct fields, caching. */
import { mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { assemblyAtoms, ensureVolume, volumeFileName } from '../../../fixtures/volume-generators.ts';
import { AtomDensity, rawLayoutFromName, readRaw, turbulentValue } from '../../../packages/volume/src/index.ts';

const dir = mkdtempSync(join(tmpdir(), 'vz-volgen-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const helix = join(import.meta.dirname, '..', '..', '..', 'fixtures', 'structures', 'helix-bundle.pdb');

describe('volume generators', () => {
  it('turbulent: a raw file by the naming convention, equal to the field, generated once', () => {
    const r = ensureVolume(dir, { kind: 'turbulent', dims: [20, 12, 9], seed: 4 });
    expect(r.generated).toBe(true);
    expect(r.file.endsWith('turbulent_s4_20x12x9_uint8.raw')).toBe(true);
    expect(rawLayoutFromName(r.file)).toEqual({ dims: [20, 12, 9], dtype: 'uint8', endian: 'little' });
    const v = readRaw(new Uint8Array(readFileSync(r.file)), r.file);
    for (const [x, y, z] of [[0, 0, 0], [19, 11, 8], [7, 3, 5]] as const) {
      expect(v.data[x + 20 * (y + 12 * z)]).toBe(Math.round(255 * turbulentValue({ dims: [20, 12, 9], seed: 4 }, x, y, z)));
    }
    const mtime = statSync(r.file).mtimeMs;
    const again = ensureVolume(dir, { kind: 'turbulent', dims: [20, 12, 9], seed: 4 });
    expect(again.generated).toBe(false);
    expect(statSync(r.file).mtimeMs).toBe(mtime);
  });

  it('molecule: the Gaussian density of a structure, fitted to the dims', () => {
    const req = { kind: 'molecule' as const, dims: [24, 24, 24] as [number, number, number], structure: helix, assembly: '0' };
    expect(volumeFileName(req)).toBe('helix-bundle_a0_density_24x24x24_uint8.raw');
    const r = ensureVolume(dir, req);
    expect(r.atoms).toBe(848);
    const v = readRaw(new Uint8Array(readFileSync(r.file)), r.file);
    const d = new AtomDensity(assemblyAtoms(helix, '0'), { dims: [24, 24, 24] });
    expect(d.grid.voxel).toBeCloseTo(r.voxel!, 9);
    let nonzero = 0;
    for (let i = 0; i < v.data.length; i += 37) {
      const x = i % 24, y = Math.floor(i / 24) % 24, z = Math.floor(i / 576);
      expect(Math.abs(v.data[i]! - 255 * d.value(x, y, z))).toBeLessThanOrEqual(0.5 + 1e-6);
      if (v.data[i]) nonzero++;
    }
    expect(nonzero).toBeGreaterThan(10);
    expect(v.data[0]).toBe(0);
  });
});
