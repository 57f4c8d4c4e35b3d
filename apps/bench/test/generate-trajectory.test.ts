// fixtures/generate-trajectory.ts: tiny cases read back with the project's own DCD and PDB readers.
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { memoryByteSource, openDcd, parseStructure } from '../../../packages/structure/src/index.ts';
import { buildBaseSystem, defaultTrajectorySource, generateTrajectory } from '../../../fixtures/generate-trajectory.ts';
import { SyntheticMotion } from '../../../fixtures/trajectory-motion.ts';

const dir = mkdtempSync(join(tmpdir(), 'vz-gen-traj-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const helix = resolve(__dirname, '..', '..', '..', 'fixtures', 'structures', 'helix-bundle.pdb');

async function readBack(file: string) {
  const r = await openDcd(memoryByteSource(new Uint8Array(readFileSync(file))), file);
  const frames: Float32Array[] = [];
  for (let i = 0; i < r.frameCount; i++) frames.push((await r.readFrame(i)).positions.slice());
  return { r, frames };
}

function check(source: string, assembly: string, atoms: number, frames: number) {
  return async () => {
    const g = generateTrajectory(dir, { atoms, frames, source, assembly, stem: `t-${atoms}` });
    expect(g.generated).toBe(true);
    const { r, frames: got } = await readBack(g.dcd);
    expect(r.atomCount).toBe(atoms);
    expect(r.frameCount).toBe(frames);
    expect(r.info.declaredFrameCount).toBe(frames);
    expect(r.info.variant).toBe('charmm');
    expect(r.timestep).toBeCloseTo(10, 3); // 5000 steps of 2 fs per frame

    // Coordinates are the motion formula, rounded to float32 once.
    const b = buildBaseSystem(source, assembly, atoms);
    const motion = new SyntheticMotion(b.x, b.y, b.z, b.group, b.groups, 1);
    const want = new Float32Array(3 * atoms);
    let maxStep = 0, sumStep = 0;
    for (let t = 0; t < frames; t++) {
      motion.frame(t, want);
      expect(got[t]!).toEqual(want);
      if (t > 0) for (let i = 0; i < atoms; i++) {
        const d = Math.hypot(got[t]![3 * i]! - got[t - 1]![3 * i]!, got[t]![3 * i + 1]! - got[t - 1]![3 * i + 1]!, got[t]![3 * i + 2]! - got[t - 1]![3 * i + 2]!);
        maxStep = Math.max(maxStep, d);
        sumStep += d;
      }
    }
    // MD-like frame-to-frame displacement: a few tenths of an Å, never a jump.
    const meanStep = sumStep / ((frames - 1) * atoms);
    expect(meanStep).toBeGreaterThan(0.1);
    expect(meanStep).toBeLessThan(0.5);
    expect(maxStep).toBeLessThan(1.0);

    // The topology pairs with it: same atom count, frame 0's coordinates (PDB's 3 decimals).
    const s = parseStructure(new Uint8Array(readFileSync(g.pdb)), 't.pdb');
    expect(s.atomCount).toBe(atoms);
    for (let i = 0; i < atoms; i += Math.max(1, atoms >> 6)) {
      expect(Math.abs(s.x[i]! - got[0]![3 * i]!)).toBeLessThan(6e-4);
      expect(Math.abs(s.z[i]! - got[0]![3 * i + 2]!)).toBeLessThan(6e-4);
    }

    // Deterministic, and reused when complete.
    const dcd1 = readFileSync(g.dcd), pdb1 = readFileSync(g.pdb);
    expect(generateTrajectory(dir, { atoms, frames, source, assembly, stem: `t-${atoms}` }).generated).toBe(false);
    const again = generateTrajectory(dir, { atoms, frames, source, assembly, stem: `t-${atoms}`, force: true });
    expect(again.generated).toBe(true);
    expect(readFileSync(again.dcd).equals(dcd1)).toBe(true);
    expect(readFileSync(again.pdb).equals(pdb1)).toBe(true);
  };
}

describe('generate-trajectory', () => {
  it('truncates a structure (helix bundle, 300 of 848 atoms)', check(helix, '0', 300, 12));
  it('tiles a structure past its size (helix bundle ×3, 2000 atoms)', check(helix, '0', 2000, 6));
  it.skipIf(!existsSync(defaultTrajectorySource))('truncates the 3J6R assembly (100 atoms)', check(defaultTrajectorySource, '1', 100, 10));

  it('rejects bad sizes', () => {
    expect(() => generateTrajectory(dir, { atoms: 0, source: helix, assembly: '0' })).toThrow(/atoms/);
    expect(() => generateTrajectory(dir, { atoms: 10, frames: 0, source: helix, assembly: '0' })).toThrow(/frames/);
  });
});
