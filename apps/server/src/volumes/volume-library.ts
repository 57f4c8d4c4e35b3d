/**
 * The state behind the volume routes: which ids are volumes (VolumeRoots), the built volumes
 * (pyramid + layouts + importance) in an LRU bounded by bytes, the encoded bricks in another LRU,
 * and the content version of each file identity (path, size, mtime) so that a revalidation
 * (If-None-Match) or a stale `?v=` is answered without loading anything.
 *
 * Volumes are built on first request; concurrent requests for the same file share one build.
 * A request whose client has gone away before its brick is encoded costs no encoding.
 */
import { promises as fs } from 'node:fs';
import path from 'node:path';
import { brickRegion, encodeBrickRegion, variantName, VolumeError, type Variant } from '@vizstream/volume';
import { ensureSnappy } from '@vizstream/codec';
import { HttpError } from '../http-error.ts';
import { WeightedLru } from '../lru.ts';
import { BuiltVolume } from './built-volume.ts';
import { loadVolumeFile } from './load-volume.ts';
import { VOLUME_DEFAULTS, type VolumeConfig } from './volume-config.ts';
import { VolumeRoots, type ListedVolume, type ResolvedVolume } from './volume-roots.ts';

export interface VolumeHandle extends ResolvedVolume {
  /** File identity: realpath, size, mtime. */
  key: string;
}

export interface VolumeStats {
  loads: number;
  builds: number;
  bricksEncoded: number;
  brickCacheHits: number;
  /** Brick requests whose client disconnected before encoding (no work done for them). */
  abandoned: number;
}

export class VolumeLibrary {
  readonly roots: VolumeRoots;
  readonly stats: VolumeStats = { loads: 0, builds: 0, bricksEncoded: 0, brickCacheHits: 0, abandoned: 0 };
  private readonly config: Required<VolumeConfig>;
  private readonly built: WeightedLru<string, BuiltVolume>;
  private readonly bricks: WeightedLru<string, Uint8Array>;
  private readonly versions = new WeightedLru<string, string>(100_000, 100_000);
  private readonly inflight = new Map<string, Promise<BuiltVolume>>();

  constructor(dataRoots: readonly string[], config: VolumeConfig = {}) {
    this.config = { ...VOLUME_DEFAULTS, ...Object.fromEntries(Object.entries(config).filter(([, v]) => v !== undefined)) };
    this.roots = new VolumeRoots(dataRoots);
    this.built = new WeightedLru(this.config.volumeCacheBytes, 256);
    this.bricks = new WeightedLru(this.config.brickCacheBytes, 100_000);
  }

  list(): Promise<ListedVolume[]> {
    return this.roots.list();
  }

  async handle(id: string): Promise<VolumeHandle> {
    const r = await this.roots.resolve(id);
    if (r === null) throw new HttpError(404, `unknown volume "${id}"`);
    const st = await fs.stat(r.file);
    return { ...r, key: `${r.file}\n${st.size}\n${st.mtimeMs}` };
  }

  /** The content version when this file identity has been loaded before. */
  knownVersion(h: VolumeHandle): string | undefined {
    return this.versions.get(h.key);
  }

  async volume(h: VolumeHandle): Promise<BuiltVolume> {
    const hit = this.built.get(h.key);
    if (hit !== undefined) return hit;
    let p = this.inflight.get(h.key);
    if (p === undefined) {
      p = this.build(h).finally(() => this.inflight.delete(h.key));
      this.inflight.set(h.key, p);
    }
    return p;
  }

  private async build(h: VolumeHandle): Promise<BuiltVolume> {
    this.stats.loads++;
    let b: BuiltVolume;
    try {
      const spacing = this.config.rawSpacing[h.id] ?? this.config.rawSpacing[path.basename(h.file)];
      const raw = spacing ? { spacing } : undefined;
      const loaded = await loadVolumeFile(h.file, { maxVoxels: this.config.maxVolumeVoxels, maxFileBytes: this.config.maxVolumeFileBytes, jailRoot: h.root, raw });
      b = new BuiltVolume(loaded);
    } catch (err) {
      if (err instanceof VolumeError) throw new HttpError(422, err.message);
      throw err;
    }
    this.stats.builds++;
    this.versions.set(h.key, b.version, 1);
    this.built.set(h.key, b, b.bytes);
    return b;
  }

  /** Refuses (400) a variant whose brick format cannot address this volume's layout. */
  check(b: BuiltVolume, v: Variant): void {
    try {
      b.check(v);
    } catch (err) {
      if (err instanceof VolumeError) throw new HttpError(400, err.message);
      throw err;
    }
  }

  /**
   * The encoded brick, from the cache or encoded now; null when the index is outside the layout,
   * 'gone' when `gone()` — asked right before encoding — says the client has disconnected.
   */
  async brick(h: VolumeHandle, b: BuiltVolume, v: Variant, level: number, idx: [number, number, number], gone: () => boolean): Promise<Uint8Array | 'gone' | null> {
    const r = brickRegion(b.layout(v.brickSize), level, idx);
    if (r === null) return null;
    const key = `${h.key}\n${variantName(v)}\n${level}/${idx.join('_')}`;
    const hit = this.bricks.get(key);
    if (hit !== undefined) {
      this.stats.brickCacheHits++;
      return hit;
    }
    if (v.snappy) await ensureSnappy();
    if (gone()) {
      this.stats.abandoned++;
      return 'gone';
    }
    const bytes = encodeBrickRegion(b.pyramid, r, v, b.encoding(v));
    this.stats.bricksEncoded++;
    this.bricks.set(key, bytes, bytes.byteLength);
    return bytes;
  }
}
