/**
 * Topologies of trajectories: PSF (parsePSF), PDB and GRO (parseStructure, first model). Parsed
 * once per file version and kept in an LRU bounded by atoms; concurrent loads share one parse.
 */
import { promises as fs } from 'node:fs';
import { parseStructure, type Structure } from '@vizstream/structure';
import { parsePSF } from '@vizstream/structure';
import { WeightedLru } from '../lru.ts';

export type TopologyFormat = 'psf' | 'pdb' | 'gro';

const TOPOLOGY_EXTENSIONS: Record<string, TopologyFormat> = { '.psf': 'psf', '.pdb': 'pdb', '.ent': 'pdb', '.gro': 'gro' };

/** Topology format of a file name (case-insensitive extension), or null. */
export function topologyFormatOf(name: string): TopologyFormat | null {
  const dot = name.lastIndexOf('.');
  if (dot <= 0) return null;
  return TOPOLOGY_EXTENSIONS[name.slice(dot).toLowerCase()] ?? null;
}

export class TopologyCache {
  private readonly lru: WeightedLru<string, Structure>;
  private readonly inFlight = new Map<string, Promise<Structure>>();

  constructor(maxAtoms: number) {
    this.lru = new WeightedLru(maxAtoms, 256);
  }

  /** `key` identifies the file version (realpath, size, mtime); `name` is used in error messages. */
  async load(file: string, name: string, key: string): Promise<Structure> {
    const hit = this.lru.get(key);
    if (hit !== undefined) return hit;
    let pending = this.inFlight.get(key);
    if (pending === undefined) {
      pending = parseTopology(file, name)
        .then((s) => {
          this.lru.set(key, s, Math.max(1, s.atomCount));
          return s;
        })
        .finally(() => this.inFlight.delete(key));
      this.inFlight.set(key, pending);
    }
    return pending;
  }
}

export async function parseTopology(file: string, name: string): Promise<Structure> {
  const bytes = new Uint8Array(await fs.readFile(file));
  if (topologyFormatOf(name) === 'psf') return parsePSF(new TextDecoder('latin1').decode(bytes), name);
  return parseStructure(bytes, name);
}
