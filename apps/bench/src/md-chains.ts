/**
 * Format 2 chains on the real MD trajectories at the issue #3 error bound (0.02 Å): runs
 * `vizstream encode TRAJ --top TOP --format 2 --max-error 0.02 --delta --pack P [--snappy] --json`
 * (apps/server's CLI, a child process) per trajectory and chain and returns its JSON: bytes per
 * atom per frame, the measured max error of the Float32 positions a client decodes, and encode /
 * decode MB/s (Float32 input bytes, 12 per atom, per second; decode includes dequantization).
 */
import { spawn } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { join } from 'node:path';

export interface MdChainRow {
  data: string;
  chain: string;
  bytesPerAtomPerFrame: number;
  maxErrorAngstrom: number;
  encodeMBs: number;
  decodeMBs: number;
}

export const MD_TRAJECTORIES = [
  { data: 'adk', traj: 'adk_dims.dcd', top: 'adk.psf' },
  { data: 'md', traj: 'md.xtc', top: 'md.gro' },
] as const;

export const MD_CHAINS = [
  { chain: 'delta+varint [1,2,3]', args: ['--pack', 'varint'] },
  { chain: 'predict+bitpack [1,5,6]', args: ['--pack', 'bitpack'] },
  { chain: 'predict+bitpack+snappy [1,5,6,4]', args: ['--pack', 'bitpack', '--snappy'] },
] as const;

function encodeJson(repoRoot: string, args: string[], timeoutMs: number): Promise<Record<string, number>> {
  return new Promise((ok, fail) => {
    const child = spawn(process.execPath, ['--import', 'tsx', join(repoRoot, 'apps/server/src/cli.ts'), 'encode', ...args, '--json'], { cwd: repoRoot, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    child.stdout.on('data', (b: Buffer) => { out += b.toString(); });
    child.stderr.on('data', (b: Buffer) => { err += b.toString(); });
    const timer = setTimeout(() => { child.kill('SIGKILL'); fail(new Error(`vizstream encode ${args.join(' ')} did not finish in ${timeoutMs / 1000} s`)); }, timeoutMs);
    child.once('exit', (code) => {
      clearTimeout(timer);
      if (code !== 0) return fail(new Error(`vizstream encode exited with ${code}: ${err.slice(-500)}`));
      try {
        ok(JSON.parse(out.trim()) as Record<string, number>);
      } catch {
        fail(new Error(`vizstream encode printed no JSON: ${out.slice(0, 200)}`));
      }
    });
  });
}

/** null when the shared trajectories are absent. */
export async function runMdChains(repoRoot: string, log: (s: string) => void): Promise<{ rows: MdChainRow[]; xtcBytesPerAtomPerFrame: number } | null> {
  const dir = join(repoRoot, '..', 'shared', 'data', 'trajectories');
  if (!MD_TRAJECTORIES.every((t) => existsSync(join(dir, t.traj)) && existsSync(join(dir, t.top)))) return null;
  const rows: MdChainRow[] = [];
  for (const t of MD_TRAJECTORIES) {
    for (const c of MD_CHAINS) {
      const j = await encodeJson(repoRoot, [join(dir, t.traj), '--top', join(dir, t.top), '--format', '2', '--max-error', '0.02', '--delta', ...c.args], 300_000);
      rows.push({ data: t.data, chain: c.chain, bytesPerAtomPerFrame: j.bytesPerAtomPerFrame!, maxErrorAngstrom: j.maxErrorAngstrom!, encodeMBs: j.encodeMBs!, decodeMBs: j.decodeMBs! });
      log(`codec ${t.data} ${c.chain}: ${j.bytesPerAtomPerFrame} B/atom/frame`);
    }
  }
  // md.xtc's own size: 17411 atoms × 51 frames (docs of ../shared/data)
  return { rows, xtcBytesPerAtomPerFrame: statSync(join(dir, 'md.xtc')).size / 51 / 17411 };
}
