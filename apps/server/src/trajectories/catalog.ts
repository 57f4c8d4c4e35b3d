/**
 * Topology + trajectory pairs under the data roots (`GET /api/trajectories`) and id resolution.
 *
 * Pairing rule, per directory (files of different directories are never paired):
 *
 * * trajectory files: `.dcd`, `.xtc`, `.trr`; topology files: `.psf`, `.pdb`/`.ent`, `.gro`
 *   (extensions case-insensitive; compressed files are not streamable and are ignored);
 * * a topology with stem T pairs with a trajectory with stem R (the name without its extension)
 *   when R = T, or when R starts with T followed by `_`, `-` or `.` (`adk.psf` + `adk_dims.dcd`,
 *   `md.gro` + `md.xtc`, `run.psf` + `run.part2.dcd`);
 * * candidates are tried in order: exact stem first, then the longest T; for equal stems by
 *   format — for DCD: PSF, PDB, GRO; for XTC/TRR: GRO, PDB, PSF — and the first one whose atom
 *   count equals the trajectory's wins. A trajectory with no matching topology is not listed;
 * * a `.pdb`/`.ent` with several MODEL blocks, or a `.gro` with several frames, is a trajectory on
 *   its own (topology = trajectory = that file) when it is at most `maxScanBytes` large.
 *
 * Ids are the trajectory file's path relative to its data root (`adk_dims.dcd`, `sub/md.xtc`,
 * `nmr.pdb`), prefixed by the root's index when several roots are configured (`1/md.xtc`), like
 * structure ids. The jail is the same: every file is realpath'd and must lie inside its root.
 */
import { promises as fs, type Dirent } from 'node:fs';
import path from 'node:path';
import { HttpError } from '../http-error.ts';
import { checkRelativePath, isInside, realRoots } from '../jail.ts';
import { openFileByteSource } from './file-source.ts';
import { openTrajectory, type TrajectoryFormat } from './readers.ts';
import { TopologyCache, topologyFormatOf, type TopologyFormat } from './topology.ts';

/** What `GET /api/trajectories` lists. */
export interface TrajectoryListing {
  id: string;
  /** Id of the topology file (= `trajectory` for a multi-model PDB or multi-frame GRO). */
  topology: string;
  /** Id of the trajectory file. */
  trajectory: string;
  atoms: number;
  frames: number;
  format: TrajectoryFormat;
  topologyFormat: TopologyFormat;
}

export interface TrajectoryEntry extends TrajectoryListing {
  topologyFile: string;
  trajectoryFile: string;
  /** File-version key of the trajectory (realpath, size, mtime) and of the topology. */
  trajectoryKey: string;
  topologyKey: string;
  /** Data root of the trajectory and its directory below it (segments), for topology names. */
  rootIndex: number;
  dir: string[];
}

export interface CatalogLimits {
  maxDepth: number;
  maxFiles: number;
  maxEntries: number;
  /** Largest PDB/GRO scanned for several models/frames. */
  maxScanBytes: number;
}

export const DEFAULT_CATALOG_LIMITS: CatalogLimits = { maxDepth: 8, maxFiles: 10_000, maxEntries: 200_000, maxScanBytes: 64 * 1024 * 1024 };

interface DirFile {
  name: string;
  real: string;
  size: number;
  mtimeMs: number;
}

const TRAJECTORY_EXTENSIONS = new Set(['.dcd', '.xtc', '.trr']);
const SEPARATORS = ['_', '-', '.'];
const PREFERENCE: Record<string, TopologyFormat[]> = { dcd: ['psf', 'pdb', 'gro'], xtc: ['gro', 'pdb', 'psf'], trr: ['gro', 'pdb', 'psf'] };

function extOf(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot <= 0 ? '' : name.slice(dot).toLowerCase();
}

function stemOf(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot <= 0 ? name : name.slice(0, dot);
}

function fileKey(f: DirFile): string {
  return `${f.real}:${f.size}:${f.mtimeMs}`;
}

/** Topology candidates of a trajectory, best first (see the pairing rule). */
export function topologyCandidates(trajectoryName: string, names: readonly string[]): string[] {
  const stem = stemOf(trajectoryName);
  const pref = PREFERENCE[extOf(trajectoryName).slice(1)] ?? ['psf', 'pdb', 'gro'];
  const scored: { name: string; exact: boolean; len: number; rank: number }[] = [];
  for (const name of names) {
    const format = topologyFormatOf(name);
    if (format === null || name === trajectoryName) continue;
    const t = stemOf(name);
    const exact = t === stem;
    if (!exact && !SEPARATORS.some((s) => stem.startsWith(t + s))) continue;
    scored.push({ name, exact, len: t.length, rank: pref.indexOf(format) });
  }
  scored.sort((a, b) => Number(b.exact) - Number(a.exact) || b.len - a.len || a.rank - b.rank || (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
  return scored.map((s) => s.name);
}

interface TrajectoryInfo {
  atoms: number;
  frames: number;
  format: TrajectoryFormat;
}

export class TrajectoryCatalog {
  /** Facts about file versions (atom and frame counts), so a listing opens each file once. */
  private readonly infos = new Map<string, Promise<TrajectoryInfo | null>>();
  private static readonly MAX_INFOS = 4096;

  constructor(
    readonly roots: readonly string[],
    readonly topologies: TopologyCache,
    readonly limits: CatalogLimits = DEFAULT_CATALOG_LIMITS,
    private readonly log: (line: string) => void = () => undefined,
  ) {}

  private idFor(rootIndex: number, rel: string): string {
    return this.roots.length > 1 ? `${rootIndex}/${rel}` : rel;
  }

  async list(): Promise<TrajectoryListing[]> {
    const reals = await realRoots(this.roots);
    const out: TrajectoryListing[] = [];
    const budget = { files: this.limits.maxFiles, entries: this.limits.maxEntries };
    for (let i = 0; i < reals.length; i++) {
      const root = reals[i];
      if (root === null || root === undefined) continue;
      const dirs: { rel: string[]; files: DirFile[] }[] = [];
      await this.walk(root, root, [], 0, dirs, budget);
      for (const d of dirs) {
        for (const e of await this.pairDirectory(i, d.rel, d.files)) out.push(publicListing(e));
      }
    }
    return out;
  }

  /** The entry with this id, or null when unknown. Bad id syntax throws HttpError 400. */
  async resolve(id: string): Promise<TrajectoryEntry | null> {
    const segments = checkRelativePath(id);
    const reals = await realRoots(this.roots);
    const tryRoot = async (index: number, rel: string[]): Promise<TrajectoryEntry | null> => {
      const root = reals[index];
      if (root === null || root === undefined || rel.length === 0) return null;
      const dirRel = rel.slice(0, -1);
      let dirReal: string;
      try {
        dirReal = await fs.realpath(path.join(root, ...dirRel));
      } catch {
        return null;
      }
      if (!isInside(root, dirReal)) return null;
      const files = await this.readDirectory(root, dirReal);
      const entries = await this.pairDirectory(index, dirRel, files.filter((f) => !f.isDir && (topologyFormatOf(f.name) !== null || TRAJECTORY_EXTENSIONS.has(extOf(f.name)))));
      const want = this.idFor(index, rel.join('/'));
      return entries.find((e) => e.id === want) ?? null;
    };
    if (reals.length > 1 && /^(0|[1-9][0-9]*)$/.test(segments[0]!) && segments.length > 1 && Number(segments[0]) < reals.length) {
      return tryRoot(Number(segments[0]), segments.slice(1));
    }
    for (let i = 0; i < reals.length; i++) {
      const e = await tryRoot(i, segments);
      if (e !== null) return e;
    }
    return null;
  }

  private async readDirectory(root: string, dir: string, budget?: { entries: number }): Promise<(DirFile & { isDir: boolean })[]> {
    let entries: Dirent[];
    try {
      entries = await fs.readdir(dir, { withFileTypes: true });
    } catch {
      return [];
    }
    entries.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    const out: (DirFile & { isDir: boolean })[] = [];
    for (const entry of entries) {
      if (budget !== undefined) {
        if (budget.entries <= 0) break;
        budget.entries--;
      }
      const name = entry.name;
      if (name.startsWith('.') || name === 'node_modules') continue;
      if (!/^[^\x00-\x1f/\\]+$/.test(name)) continue;
      const full = path.join(dir, name);
      try {
        const real = entry.isSymbolicLink() ? await fs.realpath(full) : full;
        if (!isInside(root, real)) continue;
        const st = await fs.stat(real);
        if (st.isDirectory()) out.push({ name, real, size: 0, mtimeMs: 0, isDir: true });
        else if (st.isFile()) out.push({ name, real, size: st.size, mtimeMs: st.mtimeMs, isDir: false });
      } catch {
        continue;
      }
    }
    return out;
  }

  private async walk(
    root: string,
    dir: string,
    rel: string[],
    depth: number,
    out: { rel: string[]; files: DirFile[] }[],
    budget: { files: number; entries: number },
  ): Promise<void> {
    if (depth > this.limits.maxDepth || budget.files <= 0) return;
    const entries = await this.readDirectory(root, dir, budget);
    const files: DirFile[] = [];
    for (const e of entries) {
      if (e.isDir || budget.files <= 0) continue;
      if (topologyFormatOf(e.name) === null && !TRAJECTORY_EXTENSIONS.has(extOf(e.name))) continue;
      files.push(e);
      budget.files--;
    }
    if (files.length > 0) out.push({ rel, files });
    for (const e of entries) if (e.isDir) await this.walk(root, e.real, [...rel, e.name], depth + 1, out, budget);
  }

  /** Entries of one directory, by the pairing rule. */
  private async pairDirectory(rootIndex: number, rel: string[], files: DirFile[]): Promise<TrajectoryEntry[]> {
    const byName = new Map(files.map((f) => [f.name, f]));
    const names = files.map((f) => f.name);
    const idOf = (name: string): string => this.idFor(rootIndex, [...rel, name].join('/'));
    const out: TrajectoryEntry[] = [];
    for (const f of files) {
      const ext = extOf(f.name);
      if (TRAJECTORY_EXTENSIONS.has(ext)) {
        const info = await this.trajectoryInfo(f);
        if (info === null) continue;
        let paired = false;
        for (const cand of topologyCandidates(f.name, names)) {
          const t = byName.get(cand)!;
          const atoms = await this.topologyAtoms(t);
          if (atoms !== info.atoms) continue;
          out.push(this.entry(idOf(f.name), idOf(t.name), f, t, info, topologyFormatOf(t.name)!, rootIndex, rel));
          paired = true;
          break;
        }
        if (!paired) this.log(`vizstream: ${[...rel, f.name].join('/')}: no topology with ${info.atoms} atoms next to it (pairing rule in apps/server/README.md)`);
      } else {
        const format = topologyFormatOf(f.name);
        if ((format !== 'pdb' && format !== 'gro') || f.size > this.limits.maxScanBytes) continue;
        const info = await this.trajectoryInfo(f);
        if (info === null || info.frames < 2) continue;
        out.push(this.entry(idOf(f.name), idOf(f.name), f, f, info, format, rootIndex, rel));
      }
    }
    return out;
  }

  private entry(
    id: string,
    topology: string,
    traj: DirFile,
    topo: DirFile,
    info: TrajectoryInfo,
    topologyFormat: TopologyFormat,
    rootIndex: number,
    dir: string[],
  ): TrajectoryEntry {
    return {
      id,
      topology,
      trajectory: id,
      atoms: info.atoms,
      frames: info.frames,
      format: info.format,
      topologyFormat,
      topologyFile: topo.real,
      trajectoryFile: traj.real,
      trajectoryKey: fileKey(traj),
      topologyKey: fileKey(topo),
      rootIndex,
      dir,
    };
  }

  /**
   * `entry` with another topology: `name` is a topology file in the trajectory's directory
   * (`adk.psf`, `sub/adk.pdb`) or a topology id (`adk.psf`, `1/adk.psf` with several roots), a
   * served file (same jail as every id: realpath'd, inside its root, no dot files) with a
   * topology extension and the trajectory's atom count. Throws HttpError (400 bad syntax or
   * wrong kind of file, 404 unknown, 422 other atom count).
   */
  async withTopology(entry: TrajectoryEntry, name: string): Promise<TrajectoryEntry> {
    const segments = checkRelativePath(name);
    const base = segments[segments.length - 1]!;
    const format = topologyFormatOf(base);
    if (format === null) throw new HttpError(400, `topology "${name}" is not a topology file (.psf, .pdb, .ent or .gro)`);
    const reals = await realRoots(this.roots);
    const candidates: { root: number; rel: string[] }[] = [{ root: entry.rootIndex, rel: [...entry.dir, ...segments] }];
    if (reals.length > 1 && /^(0|[1-9][0-9]*)$/.test(segments[0]!) && segments.length > 1 && Number(segments[0]) < reals.length) {
      candidates.push({ root: Number(segments[0]), rel: segments.slice(1) });
    } else {
      candidates.push({ root: entry.rootIndex, rel: segments });
    }
    for (const c of candidates) {
      const root = reals[c.root];
      if (root === null || root === undefined || c.rel.some((s) => s.startsWith('.') || s === 'node_modules')) continue;
      let real: string;
      let st: Awaited<ReturnType<typeof fs.stat>>;
      try {
        real = await fs.realpath(path.join(root, ...c.rel));
        if (!isInside(root, real)) continue;
        st = await fs.stat(real);
      } catch {
        continue;
      }
      if (!st.isFile()) continue;
      const f: DirFile = { name: base, real, size: st.size, mtimeMs: st.mtimeMs };
      let atoms: number;
      try {
        atoms = (await this.topologies.load(real, base, fileKey(f))).atomCount;
      } catch (err) {
        throw new HttpError(422, `topology "${name}" does not parse: ${(err as Error).message}`);
      }
      if (atoms !== entry.atoms) throw new HttpError(422, `topology "${name}" has ${atoms} atoms, trajectory "${entry.id}" has ${entry.atoms}`);
      return { ...entry, topology: this.idFor(c.root, c.rel.join('/')), topologyFormat: format, topologyFile: real, topologyKey: fileKey(f) };
    }
    throw new HttpError(404, `unknown topology "${name}" (no such topology file next to trajectory "${entry.id}")`);
  }

  private async topologyAtoms(f: DirFile): Promise<number> {
    try {
      return (await this.topologies.load(f.real, f.name, fileKey(f))).atomCount;
    } catch (err) {
      this.log(`vizstream: topology ${f.name}: ${(err as Error).message}`);
      return -1;
    }
  }

  /** Atom and frame counts of a trajectory file version (null when it does not open). */
  private trajectoryInfo(f: DirFile): Promise<TrajectoryInfo | null> {
    const key = fileKey(f);
    let p = this.infos.get(key);
    if (p === undefined) {
      p = (async () => {
        const source = await openFileByteSource(f.real);
        try {
          const r = await openTrajectory(source, f.name);
          r.close?.();
          return { atoms: r.atomCount, frames: r.frameCount, format: r.format };
        } catch (err) {
          this.log(`vizstream: trajectory ${f.name}: ${(err as Error).message}`);
          return null;
        } finally {
          await source.close();
        }
      })().catch(() => null);
      if (this.infos.size >= TrajectoryCatalog.MAX_INFOS) this.infos.delete(this.infos.keys().next().value!);
      this.infos.set(key, p);
    }
    return p;
  }
}

function publicListing(e: TrajectoryEntry): TrajectoryListing {
  return { id: e.id, topology: e.topology, trajectory: e.trajectory, atoms: e.atoms, frames: e.frames, format: e.format, topologyFormat: e.topologyFormat };
}

/** 404 for an unknown trajectory id, as the HTTP routes and the socket report it. */
export function unknownTrajectory(id: string): HttpError {
  return new HttpError(404, `unknown trajectory "${id}"`);
}
