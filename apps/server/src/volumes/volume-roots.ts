/**
 * Volume files under the data roots (the same roots and jail as structures): listing, bounded and
 * recursive, and id resolution. Ids follow the structure ids: the `/`-separated path relative to
 * the root, prefixed by the root's index when there are several roots (an unprefixed path is then
 * looked up in each root in order). A file is a volume when its name has a volume extension
 * (`volumeExtension` of @vizstream/volume: .raw .mrc .map .ccp4 .dx .nrrd, each optionally .gz, and .nhdr).
 */
import { promises as fs, type Dirent } from 'node:fs';
import path from 'node:path';
import { volumeExtension, volumeFormatOf, type VolumeFormat } from '@vizstream/volume';
import { DEFAULT_LIST_LIMITS, type ListLimits } from '../data-roots.ts';
import { checkRelativePath, isInside, realRoots, resolveInRoot } from '../jail.ts';

export interface ListedVolume {
  id: string;
  name: string;
  format: VolumeFormat;
  bytes: number;
}

export interface ResolvedVolume {
  id: string;
  /** Realpath of the file. */
  file: string;
  /** Realpath of the root it lies in (detached NRRD data must stay inside it). */
  root: string;
}

export function isVolumeFile(name: string): boolean {
  return volumeExtension(name) !== null;
}

export class VolumeRoots {
  constructor(
    readonly roots: readonly string[],
    readonly limits: ListLimits = DEFAULT_LIST_LIMITS,
  ) {}

  private idFor(rootIndex: number, rel: string): string {
    return this.roots.length > 1 ? `${rootIndex}/${rel}` : rel;
  }

  async list(): Promise<ListedVolume[]> {
    const reals = await realRoots(this.roots);
    const out: ListedVolume[] = [];
    const budget = { files: this.limits.maxFiles, entries: this.limits.maxEntries };
    for (let i = 0; i < reals.length; i++) {
      const root = reals[i];
      if (root === null || root === undefined) continue;
      await this.walk(root, root, [], 0, i, out, budget);
    }
    return out;
  }

  private async walk(root: string, dir: string, relParts: string[], depth: number, rootIndex: number, out: ListedVolume[], budget: { files: number; entries: number }): Promise<void> {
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
      if (isDir) await this.walk(root, full, rel, depth + 1, rootIndex, out, budget);
      else if (isFile && isVolumeFile(name)) {
        let bytes: number;
        try {
          bytes = (await fs.stat(full)).size;
        } catch {
          continue;
        }
        out.push({ id: this.idFor(rootIndex, rel.join('/')), name, format: volumeFormatOf(name)!, bytes });
        budget.files--;
      }
    }
  }

  /** Resolves an id to a volume file inside a root, or null when unknown. Bad syntax throws 400. */
  async resolve(id: string): Promise<ResolvedVolume | null> {
    const segments = checkRelativePath(id);
    const reals = await realRoots(this.roots);
    if (reals.length > 1 && /^(0|[1-9][0-9]*)$/.test(segments[0]!) && segments.length > 1) {
      const index = Number(segments[0]);
      const root = reals[index];
      if (root !== undefined) {
        const rest = segments.slice(1).join('/');
        if (root === null || !isVolumeFile(rest)) return null;
        const file = await resolveInRoot(root, rest);
        return file === null ? null : { id: this.idFor(index, rest), file, root };
      }
    }
    if (!isVolumeFile(id)) return null;
    for (let i = 0; i < reals.length; i++) {
      const root = reals[i];
      if (root === null || root === undefined) continue;
      const file = await resolveInRoot(root, id);
      if (file !== null) return { id: this.idFor(i, id), file, root };
    }
    return null;
  }
}
