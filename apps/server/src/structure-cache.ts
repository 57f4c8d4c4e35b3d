/**
 * Parsed structures, cached in memory in an LRU bounded by total atom count, keyed by the
 * source's content key (path + size + mtime, upload hash, PDB id). Concurrent loads of the same
 * source share one parse.
 */
import { parseStructure, type Structure } from '@vizstream/structure';
import { HttpError, oneLine } from './http-error.ts';
import { WeightedLru } from './lru.ts';
import type { Source } from './sources.ts';

export interface Parsed {
  structure: Structure;
  /** Wall time of the parse that produced this structure (ms). */
  parseMs: number;
  /** True when this call found it in the cache. */
  cached: boolean;
}

/** Turns anything the parser throws into a one-line client error naming the file (and line). */
export function parseFailure(err: unknown, name: string, status: number, prefix = ''): HttpError {
  const message = oneLine(err instanceof Error ? err.message : String(err));
  const named = message.includes(name) ? message : `${name}: ${message}`;
  return new HttpError(status, prefix + named);
}

export function parseBytes(bytes: Uint8Array, name: string, status = 422, prefix = ''): { structure: Structure; parseMs: number } {
  const t0 = performance.now();
  try {
    const structure = parseStructure(bytes, name);
    return { structure, parseMs: performance.now() - t0 };
  } catch (err) {
    throw parseFailure(err, name, status, prefix);
  }
}

export class StructureCache {
  private readonly lru: WeightedLru<string, { structure: Structure; parseMs: number }>;
  private readonly inFlight = new Map<string, Promise<{ structure: Structure; parseMs: number }>>();

  constructor(maxAtoms: number) {
    this.lru = new WeightedLru(maxAtoms, 256);
  }

  /** Inserts an already parsed structure (an upload parsed while validating it). */
  put(key: string, structure: Structure, parseMs: number): void {
    this.lru.set(key, { structure, parseMs }, Math.max(1, structure.atomCount));
  }

  async load(source: Source): Promise<Parsed> {
    const hit = this.lru.get(source.key);
    if (hit !== undefined) return { ...hit, cached: true };
    let pending = this.inFlight.get(source.key);
    if (pending === undefined) {
      pending = this.parse(source).finally(() => this.inFlight.delete(source.key));
      this.inFlight.set(source.key, pending);
    }
    return { ...(await pending), cached: false };
  }

  private async parse(source: Source): Promise<{ structure: Structure; parseMs: number }> {
    const bytes = await source.read();
    const prefix = source.parseErrorStatus === 502 ? 'PDB mirror sent a file that does not parse: ' : '';
    const parsed = parseBytes(bytes, source.name, source.parseErrorStatus, prefix);
    if (source.parsed) await source.parsed(bytes);
    this.put(source.key, parsed.structure, parsed.parseMs);
    return parsed;
  }
}
