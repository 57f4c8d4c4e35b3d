/** Configuration of the HTTP app, with the defaults of the optional knobs. */
import os from 'node:os';
import path from 'node:path';
import type { RequestHandler } from 'express';
import { DEFAULT_PDB_MIRROR } from './pdb-mirror.ts';
import type { TrajectoryOptions } from './trajectories/service.ts';

export interface AppConfig {
  /** Directories whose structure files are listed and served (the jail). */
  dataRoots: string[];
  /** Where uploads are stored (created on first upload). */
  uploadDir: string;
  /** Where PDB downloads are cached (`<cacheDir>/pdb/XXXX.cif`); default `<os tmpdir>/vizstream-cache`. */
  cacheDir?: string;
  /** Base URL of the PDB mirror: files are fetched as `${pdbMirror}/${XXXX}.cif`. */
  pdbMirror: string;
  /** Upload body limit in bytes (over it: 413). */
  maxUploadBytes: number;
  /** Largest assembly expanded server-side for grid=1 (over it: 413). */
  maxExpandedAtoms: number;
  /** Built web app to serve (`apps/web/dist`), index.html for `/`. */
  webDist?: string;
  /** Middleware serving the web app instead of webDist (the dev command mounts Vite here). */
  frontend?: RequestHandler;
  /** Parsed-structure cache budget, total atoms (default 20 M, about 1 GB of typed arrays). */
  structureCacheAtoms?: number;
  /** Payload cache budget, bytes (default 512 MiB). */
  payloadCacheBytes?: number;
  /** Surface mesh cache budget, bytes (default 256 MiB, ≤ 64 entries). */
  surfaceCacheBytes?: number;
  /** Largest density grid of one surface, grid points (default 32 Mi; over it: 413). */
  maxSurfaceCells?: number;
  /** Timeout of one PDB download, ms (default 30 s). */
  pdbTimeoutMs?: number;
  /** Largest PDB download, bytes (default 512 MiB). */
  maxDownloadBytes?: number;
  /** Trajectory streaming limits (frame cache, read-ahead, backpressure; see trajectories/service.ts). */
  trajectories?: Partial<TrajectoryOptions>;
  /** Where 5xx errors are logged (default console.error). */
  log?: (line: string) => void;
}

export const DEFAULTS = {
  structureCacheAtoms: 20_000_000,
  payloadCacheBytes: 512 * 1024 * 1024,
  pdbTimeoutMs: 30_000,
  maxDownloadBytes: 512 * 1024 * 1024,
  maxUploadBytes: 256 * 1024 * 1024,
  maxExpandedAtoms: 4_000_000,
};

export function defaultCacheDir(): string {
  return path.join(os.tmpdir(), 'vizstream-cache');
}

/** The mirror from `VIZSTREAM_PDB_MIRROR`, else RCSB. */
export function pdbMirrorFromEnv(env: NodeJS.ProcessEnv = process.env): string {
  const v = env.VIZSTREAM_PDB_MIRROR;
  return v !== undefined && v.trim() !== '' ? v.trim() : DEFAULT_PDB_MIRROR;
}
