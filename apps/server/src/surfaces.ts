/**
 * Surfaces of selections (`GET /api/structures/:id/surface`): the parsed structure from the shared
 * structure cache, the selection, `moleculeSurface` (@vizstream/surface), and an LRU of encoded
 * meshes bounded by bytes (like the molecule payloads). Failures map to statuses: an empty
 * selection 422, a grid over `maxSurfaceCells` 413.
 */
import { createHash } from 'node:crypto';
import { selectionMask, maskToIndices } from '@vizstream/structure';
import { SurfaceTooLargeError, moleculeSurface } from '@vizstream/surface';
import { HttpError } from './http-error.ts';
import { WeightedLru } from './lru.ts';
import type { Source } from './sources.ts';
import type { StructureCache } from './structure-cache.ts';
import { surfaceQueryKey, type SurfaceQuery } from './surface-query.ts';

/** Bump when the surface algorithm or layout changes, so cached ETags stop matching. */
const SURFACE_VERSION = '1';

export const SURFACE_DEFAULTS = {
  surfaceCacheBytes: 256 * 1024 * 1024,
  maxSurfaceCells: 32 * 1024 * 1024,
};

export interface BuiltSurface {
  bytes: Uint8Array;
  atoms: number;
  vertices: number;
  triangles: number;
  grid: [number, number, number];
  parseMs: number;
  selectMs: number;
  densityMs: number;
  marchMs: number;
  colorMs: number;
  encodeMs: number;
  /** selection + surface + encoding */
  buildMs: number;
}

export interface SurfaceResult extends BuiltSurface {
  cached: boolean;
  etag: string;
}

export class SurfaceLibrary {
  private readonly lru: WeightedLru<string, BuiltSurface>;
  private readonly maxCells: number;

  constructor(
    private readonly structures: StructureCache,
    opts: { surfaceCacheBytes?: number; maxSurfaceCells?: number } = {},
  ) {
    this.lru = new WeightedLru(opts.surfaceCacheBytes ?? SURFACE_DEFAULTS.surfaceCacheBytes, 64);
    this.maxCells = opts.maxSurfaceCells ?? SURFACE_DEFAULTS.maxSurfaceCells;
  }

  etag(source: Source, q: SurfaceQuery): string {
    const h = createHash('sha1').update(`surface ${SURFACE_VERSION}\n${source.key}\n${surfaceQueryKey(q)}\n${this.maxCells}`);
    return `"${h.digest('hex').slice(0, 32)}"`;
  }

  async surface(source: Source, q: SurfaceQuery): Promise<SurfaceResult> {
    const key = `${source.key}\n${surfaceQueryKey(q)}`;
    const etag = this.etag(source, q);
    const hit = this.lru.get(key);
    if (hit !== undefined) return { ...hit, cached: true, etag };
    const { structure, parseMs } = await this.structures.load(source);
    const t0 = performance.now();
    const indices = maskToIndices(selectionMask(structure, q.selection));
    const selectMs = performance.now() - t0;
    if (indices.length === 0) throw new HttpError(422, `selection "${q.select}" matched no atoms in ${source.name} (${structure.atomCount} atoms)`);
    let s;
    try {
      s = moleculeSurface(structure, indices, {
        spacing: q.spacing,
        iso: q.iso,
        sigmaScale: q.sigma,
        color: q.color,
        index: q.index,
        maxCells: this.maxCells,
      });
    } catch (err) {
      if (err instanceof SurfaceTooLargeError) throw new HttpError(413, `selection "${q.select}" of ${source.name}: ${err.message}`);
      if (err instanceof RangeError) throw new HttpError(422, `selection "${q.select}" of ${source.name}: ${err.message}`);
      throw err;
    }
    const built: BuiltSurface = {
      bytes: s.bytes,
      atoms: s.atoms,
      vertices: s.vertices,
      triangles: s.triangles,
      grid: s.mesh.grid.dims,
      parseMs,
      selectMs,
      densityMs: s.timings.densityMs,
      marchMs: s.timings.marchMs,
      colorMs: s.timings.nearestMs + s.timings.colorMs,
      encodeMs: s.timings.encodeMs,
      buildMs: selectMs + s.timings.totalMs,
    };
    this.lru.set(key, built, built.bytes.byteLength);
    return { ...built, cached: false, etag };
  }
}
