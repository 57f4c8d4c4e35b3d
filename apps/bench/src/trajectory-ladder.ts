/**
 * The size ladder of the thesis's Tables 5.2–5.4, as synthetic trajectories written by
 * fixtures/generate-trajectory.ts into a cache outside the repository (os.tmpdir() unless
 * VIZSTREAM_BENCH_TRAJECTORY_CACHE is set), one directory per size so a server given one size's
 * directory as its data root lists (and parses) only that size. Regenerated only when missing.
 */
import { existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { defaultTrajectorySource, generateTrajectory, type GeneratedTrajectory } from '../../../fixtures/generate-trajectory.ts';

export interface LadderSize { key: string; atoms: number; frames: number }

export const LADDER: LadderSize[] = [
  { key: '100', atoms: 100, frames: 100 },
  { key: '6.6k', atoms: 6_600, frames: 100 },
  { key: '39k', atoms: 39_000, frames: 100 },
  { key: '214k', atoms: 214_000, frames: 60 },
  { key: '959k', atoms: 959_000, frames: 40 },
  { key: '1.36M', atoms: 1_360_000, frames: 40 },
];

export const QUICK_LADDER = ['100', '6.6k', '39k'];

/** The sizes of a run: VIZSTREAM_BENCH_TRAJECTORY_SIZES=KEY,... (e.g. 214k,959k) overrides the mode's set. */
export function ladderSizes(quick: boolean): LadderSize[] {
  const env = process.env.VIZSTREAM_BENCH_TRAJECTORY_SIZES?.split(',').map((k) => k.trim()).filter(Boolean);
  if (env?.length) {
    const unknown = env.filter((k) => !LADDER.some((s) => s.key === k));
    if (unknown.length) throw new Error(`VIZSTREAM_BENCH_TRAJECTORY_SIZES: unknown size ${unknown.join(', ')} (known: ${LADDER.map((s) => s.key).join(', ')})`);
    return LADDER.filter((s) => env.includes(s.key));
  }
  return LADDER.filter((s) => !quick || QUICK_LADDER.includes(s.key));
}
/** The ~1 M-atom case of the wire-speed target (full run). */
export const WIRE_SPEED_KEY = '959k';

export const trajectoryCache = resolve(process.env.VIZSTREAM_BENCH_TRAJECTORY_CACHE ?? join(tmpdir(), 'vizstream-bench-trajectories'));

/** The source structure: 3J6R assembly 1 from the shared data, else the shipped helix bundle (asymmetric unit, tiled). */
export function ladderSource(repoRoot: string): { file: string; assembly: string; label: string } {
  if (existsSync(defaultTrajectorySource)) return { file: defaultTrajectorySource, assembly: '1', label: '3J6R assembly 1 (60 BIOMT operators on 17,214 atoms)' };
  return { file: join(repoRoot, 'fixtures', 'structures', 'helix-bundle.pdb'), assembly: '0', label: 'helix-bundle.pdb (848 atoms, tiled; 3J6R is absent)' };
}

/** The cache directory of one ladder size made from `source`. */
export function ladderDir(size: LadderSize, source: { file: string; assembly: string }): string {
  const tag = source.assembly === '1' && source.file === defaultTrajectorySource ? '' : '-helix';
  return join(trajectoryCache, `synthetic-${size.atoms}-f${size.frames}${tag}`);
}

export function ensureLadderSize(size: LadderSize, source: { file: string; assembly: string }, log: (m: string) => void): GeneratedTrajectory & { dir: string } {
  const dir = ladderDir(size, source);
  const t0 = performance.now();
  const g = generateTrajectory(dir, { atoms: size.atoms, frames: size.frames, source: source.file, assembly: source.assembly, stem: `synthetic-${size.atoms}`, log });
  log(`${g.generated ? `generated in ${((performance.now() - t0) / 1000).toFixed(1)} s` : 'reusing'} ${g.dcd} (${(g.dcdBytes / 1e6).toFixed(1)} MB)`);
  return { ...g, dir };
}
