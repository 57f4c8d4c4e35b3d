/**
 * Files of one kind (structures, volumes) under the data roots: listing (recursive, bounded) and
 * id resolution, both inside the jail.
 *
 * Ids are URL-safe relative paths with `/` separators. With one data root the id is the path
 * relative to it (`4E43.pdb`, `sub/x.cif.gz`); with several roots it is prefixed by the root's
 * index (`0/4E43.pdb`, `1/md.gro`). When several roots are configured an unprefixed path is also
 * accepted and looked up in each root in order (first match wins), so `4E43.pdb` keeps working.
 */
import { promises as fs, type Dirent } from 'node:fs';
import path from 'node:path';
import { checkRelativePath, isInside, realRoots, resolveInRoot } from './jail.ts';

export interface ListedFile<F extends string> {
  id: string;
  name: string;
  format: F;
  bytes: number;
}

export interface ResolvedFile {
  /** Canonical id. */
  id: string;
  /** Realpath of the file (inside a root). */
  file: string;
  /** Realpath of the root it lies in. */
  root: string;
}

export interface ListLimits {
  maxDepth: number;
  maxFiles: number;
  /** Directory entries examined in total, so a huge tree of other files cannot stall a request. */
  maxEntries: number;
}

export const DEFAULT_LIST_LIMITS: ListLimits = { maxDepth: 8, maxFiles: 10_000, maxEntries: 200_000 };

/** Which file names belong to this kind, and their format. */
export interface FileKind<F extends string> {
  /** The format of a file name of this kind, or null when the name is not of this kind. */
  formatOf(name: string): F | null;
}

interface Budget { files: number; entries: number }

export class RootedFiles<F extends string> {
  constructor(
    readonly roots: readonly string[],
    private readonly kind: FileKind<F>,
    readonly limits: ListLimits = DEFAULT_LIST_LIMITS,
  ) {}

  private idFor(rootIndex: number, rel: string): string {
    return this.roots.length > 1 ? `${rootIndex}/${rel}` : rel;
  }

  private accepts(name: string): boolean {
    return this.kind.formatOf(name) !== null;
  }

  async list(): Promise<ListedFile<F>[]> {
    const reals = await realRoots(this.roots);
    const out: ListedFile<F>[] = [];
    const budget: Budget = { files: this.limits.maxFiles, entries: this.limits.maxEntries };
    for (let i = 0; i < reals.length; i++) {
      const root = reals[i];
      if (root === null || root === undefined) continue;
      await this.walk(root, root, [], 0, i, out, budget);
    }
    return out;
  }

  private async walk(root: string, dir: string, relParts: string[], depth: number, rootIndex: number, out: ListedFile<F>[], budget: Budget): Promise<void> {
    if (depth > this.limits.maxDepth || budget.files <= 0) return;
    let entries: Dirent[];
    try {
      entries = await fs.readdir(dir, { withFileTypes: true });
    } catch {
      return;
    }
    entries.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    for (const entry of entries) {
      if (budget.files <= 0 || budget.entries <= 0) return;
      budget.entries--;
      const name = entry.name;
      if (name.startsWith('.') || name === 'node_modules') continue;
      if (!/^[^\x00-\x1f/\\]+$/.test(name)) continue;
      const full = path.join(dir, name);
      let isDir = entry.isDirectory();
      let isFile = entry.isFile();
      if (entry.isSymbolicLink()) {
        // Follow links only when they stay inside this root.
        try {
          const real = await fs.realpath(full);
          if (!isInside(root, real)) continue;
          const st = await fs.stat(real);
          isDir = st.isDirectory();
          isFile = st.isFile();
        } catch {
          continue;
        }
      }
      const rel = [...relParts, name];
      if (isDir) {
        await this.walk(root, full, rel, depth + 1, rootIndex, out, budget);
        continue;
      }
      const format = isFile ? this.kind.formatOf(name) : null;
      if (format === null) continue;
      let bytes: number;
      try {
        bytes = (await fs.stat(full)).size;
      } catch {
        continue;
      }
      out.push({ id: this.idFor(rootIndex, rel.join('/')), name, format, bytes });
      budget.files--;
    }
  }

  /** Resolves an id to a file of this kind inside a root, or null when unknown. Bad syntax throws 400. */
  async resolve(id: string): Promise<ResolvedFile | null> {
    const segments = checkRelativePath(id);
    const reals = await realRoots(this.roots);
    if (reals.length === 0) return null;
    if (reals.length > 1 && /^(0|[1-9][0-9]*)$/.test(segments[0]!) && segments.length > 1) {
      const index = Number(segments[0]);
      const root = reals[index];
      if (root !== undefined) {
        const rest = segments.slice(1).join('/');
        if (root === null || !this.accepts(rest)) return null;
        const file = await resolveInRoot(root, rest);
        return file === null ? null : { id: this.idFor(index, rest), file, root };
      }
    }
    if (!this.accepts(id)) return null;
    for (let i = 0; i < reals.length; i++) {
      const root = reals[i];
      if (root === null || root === undefined) continue;
      const file = await resolveInRoot(root, id);
      if (file !== null) return { id: this.idFor(i, id), file, root };
    }
    return null;
  }
}
