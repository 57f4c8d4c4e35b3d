/**
 * The server's state behind the routes: where ids point (sources), the parsed-structure cache and
 * the payload cache. Routes stay thin; this is where a request's work is decided.
 */
import { createHash } from 'node:crypto';
import { summarize, type Structure } from '@vizstream/structure';
import { DEFAULTS, defaultCacheDir, type AppConfig } from './config.ts';
import { DataRoots, type ListedStructure } from './data-roots.ts';
import { WeightedLru } from './lru.ts';
import { buildPayload, type EncodedPayload } from './molecule.ts';
import { PdbMirror } from './pdb-mirror.ts';
import { queryKey, type PayloadQuery } from './query.ts';
import { resolveSource, type Source } from './sources.ts';
import { StructureCache } from './structure-cache.ts';
import { SurfaceLibrary } from './surfaces.ts';
import { UploadStore } from './uploads.ts';

/** Bump when the payload layout or its building changes, so cached ETags stop matching. */
const PAYLOAD_VERSION = '1';

export interface Payload extends EncodedPayload {
  parseMs: number;
  cached: boolean;
  etag: string;
}

export class Library {
  readonly roots: DataRoots;
  readonly uploads: UploadStore;
  readonly pdb: PdbMirror;
  readonly structures: StructureCache;
  /** Surfaces of selections (`/api/structures/<id>/surface`), sharing the parsed structures. */
  readonly surfaces: SurfaceLibrary;
  private readonly payloads: WeightedLru<string, EncodedPayload & { parseMs: number }>;

  constructor(readonly config: AppConfig) {
    this.roots = new DataRoots(config.dataRoots);
    this.uploads = new UploadStore(config.uploadDir);
    this.pdb = new PdbMirror({
      mirror: config.pdbMirror,
      cacheDir: config.cacheDir ?? defaultCacheDir(),
      timeoutMs: config.pdbTimeoutMs ?? DEFAULTS.pdbTimeoutMs,
      maxBytes: config.maxDownloadBytes ?? DEFAULTS.maxDownloadBytes,
    });
    this.structures = new StructureCache(config.structureCacheAtoms ?? DEFAULTS.structureCacheAtoms);
    this.payloads = new WeightedLru(config.payloadCacheBytes ?? DEFAULTS.payloadCacheBytes, 64);
    this.surfaces = new SurfaceLibrary(this.structures, config);
  }

  async list(): Promise<ListedStructure[]> {
    const [files, uploads] = await Promise.all([this.roots.list(), this.uploads.list()]);
    return [...files, ...uploads];
  }

  source(id: string): Promise<Source> {
    return resolveSource(id, { roots: this.roots, uploads: this.uploads, pdb: this.pdb });
  }

  async info(id: string): Promise<Record<string, unknown>> {
    const source = await this.source(id);
    const { structure } = await this.structures.load(source);
    return describe(source, structure);
  }

  /** ETag of a payload: computable before any parsing, so a revalidation costs no work. */
  etag(source: Source, q: PayloadQuery): string {
    const h = createHash('sha1').update(`${PAYLOAD_VERSION}\n${source.key}\n${queryKey(q)}\n${this.config.maxExpandedAtoms}`);
    return `"${h.digest('hex').slice(0, 32)}"`;
  }

  async payload(source: Source, q: PayloadQuery): Promise<Payload> {
    const key = `${source.key}\n${queryKey(q)}`;
    const etag = this.etag(source, q);
    const hit = this.payloads.get(key);
    if (hit !== undefined) return { ...hit, cached: true, etag };
    const parsed = await this.structures.load(source);
    const again = this.payloads.get(key);
    if (again !== undefined) return { ...again, cached: true, etag };
    const built = { ...buildPayload(parsed.structure, { ...q, maxExpandedAtoms: this.config.maxExpandedAtoms }), parseMs: parsed.parseMs };
    this.payloads.set(key, built, built.bytes.byteLength);
    return { ...built, cached: false, etag };
  }
}

/** `GET /api/structures/:id/info`: the id, its name, and the summary (`vizstream inspect`). */
export function describe(source: Source, s: Structure): Record<string, unknown> {
  return {
    id: source.id,
    ...summarize(s),
    warnings: s.warnings.slice(0, 50),
  };
}
