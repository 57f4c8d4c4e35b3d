/**
 * The real MD trajectories of ../shared/data/trajectories (adk_dims.dcd, md.xtc) for the codec
 * benchmarks, encoded as the worker benchmark sees them: chain [1,5,6] at 0.02 Å (the float32-safe
 * bound), trajectory box, a key frame every 10. Bench only, not part of the package (the XTC reader
 * comes from the structure package).
 */
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readDcd } from '../test/helpers.ts';
import { memoryByteSource, openTrajectory } from '../../structure/src/trajectory/index.ts';

/** The [1,5,6] 0.02 Å encoder the tests use (one definition for tests and benchmarks). */
export { encodeBitpack002 } from '../test/helpers.ts';

const dir = fileURLToPath(new URL('../../../../shared/data/trajectories/', import.meta.url));

export const REAL_MD_FILES = ['adk_dims.dcd', 'md.xtc'] as const;

/** Every frame of one file (Å, xyz interleaved), or null when the file is absent. */
export async function loadRealMd(name: string): Promise<{ atoms: number; frames: Float32Array[] } | null> {
  if (!existsSync(dir + name)) return null;
  if (name.endsWith('.dcd')) {
    const t = readDcd(readFileSync(dir + name));
    return { atoms: t.atomCount, frames: t.frames };
  }
  const r = await openTrajectory(memoryByteSource(new Uint8Array(readFileSync(dir + name))), name);
  const frames: Float32Array[] = [];
  for (let i = 0; i < r.frameCount; i++) frames.push(new Float32Array((await r.readFrame(i)).positions));
  return { atoms: r.atomCount, frames };
}
