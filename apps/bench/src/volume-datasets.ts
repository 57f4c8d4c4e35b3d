/**
 * The volume suite's datasets, generated into os.tmpdir()/vizstream-bench-volumes when missing
 * (fixtures/volume-generators.ts; deterministic, never committed):
 *
 *   transfer   synthetic blobs + noise (the transfer / brick-size figures): 512³ full, 128³ quick
 *   frames     dense turbulence at 256×256×128, 256³, 512³, 1024³ (1024³ = 1 GiB, full only);
 *              quick: 128×128×64 and 256×256×128
 *   molecule   Gaussian density of 3J6R assembly 1 (1,032,840 atoms): 256³ full, 128³ quick;
 *              mostly empty space (the skipping figure); skipped when the shared data is absent
 */
import { existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ensureVolume, type VolumeRequest } from '../../../fixtures/volume-generators.ts';
import type { Vec3 } from '../../../packages/volume/src/index.ts';

export const VOLUME_CACHE = join(tmpdir(), 'vizstream-bench-volumes');

export interface VolumeDataset {
  key: string;
  label: string;
  role: 'transfer' | 'frames' | 'molecule';
  request: VolumeRequest;
  /** Server id (the file name) once generated. */
  file?: string;
  dims?: Vec3;
  note?: string;
}

const d3 = (x: number, y = x, z = y): Vec3 => [x, y, z];
const dimsText = (d: Vec3) => (d[0] === d[1] && d[1] === d[2] ? `${d[0]}³` : d.join('×'));

export function volumeDatasets(mode: 'quick' | 'full', structure: string): VolumeDataset[] {
  const transfer = mode === 'quick' ? d3(128) : d3(512);
  const frames = mode === 'quick' ? [d3(128, 128, 64), d3(256, 256, 128)] : [d3(256, 256, 128), d3(256), d3(512), d3(1024)];
  const molecule = mode === 'quick' ? d3(128) : d3(256);
  return [
    { key: `blobs-${transfer.join('x')}`, label: `blobs ${dimsText(transfer)}`, role: 'transfer', request: { kind: 'blobs', dims: transfer, seed: 1 } },
    ...frames.map((d): VolumeDataset => ({ key: `turbulent-${d.join('x')}`, label: `turbulent ${dimsText(d)}`, role: 'frames', request: { kind: 'turbulent', dims: d, seed: 1 } })),
    { key: `3J6R-${molecule.join('x')}`, label: `3J6R assembly 1 density ${dimsText(molecule)}`, role: 'molecule', request: { kind: 'molecule', dims: molecule, structure, assembly: '1' } },
  ];
}

/** Generates what is missing; returns the datasets that exist (with reasons for the others). */
export function ensureVolumes(sets: VolumeDataset[], log: (m: string) => void): { ready: VolumeDataset[]; skipped: { label: string; reason: string }[] } {
  const ready: VolumeDataset[] = [];
  const skipped: { label: string; reason: string }[] = [];
  for (const s of sets) {
    if (s.request.kind === 'molecule' && !existsSync(s.request.structure ?? '')) {
      skipped.push({ label: s.label, reason: `${s.request.structure} is absent` });
      continue;
    }
    try {
      const r = ensureVolume(VOLUME_CACHE, s.request);
      log(`${r.generated ? `generated in ${(r.ms / 1000).toFixed(1)} s` : 'reusing'} ${r.file}${r.voxel ? ` (voxel ${r.voxel.toFixed(2)} Å)` : ''}`);
      ready.push({ ...s, file: r.file.slice(r.file.lastIndexOf('/') + 1), dims: r.dims, ...(r.voxel ? { note: `${r.atoms} atoms, voxel ${r.voxel.toFixed(2)} Å` } : {}) });
    } catch (e) {
      skipped.push({ label: s.label, reason: `generation failed: ${(e as Error).message}` });
    }
  }
  return { ready, skipped };
}

export { dimsText };
