/**
 * The data-root jail. A relative path is accepted only when, after resolving every symlink with
 * `fs.realpath`, it names a regular file inside one of the (realpath'd) data roots. Rejected: NUL
 * bytes, absolute paths, drive letters, backslashes, `.`/`..`/empty segments, symlink escapes.
 */
import { promises as fs } from 'node:fs';
import path from 'node:path';
import { HttpError } from './http-error.ts';

/** Max length of a relative id path; longer ids are refused before touching the disk. */
const MAX_REL_LENGTH = 1024;

/** Splits and checks the syntax of a relative path; throws 400 on anything but plain segments. */
export function checkRelativePath(rel: string): string[] {
  if (rel.length === 0) throw new HttpError(400, 'empty structure id');
  if (rel.length > MAX_REL_LENGTH) throw new HttpError(400, 'structure id too long');
  if (rel.includes('\0')) throw new HttpError(400, 'structure id contains a NUL byte');
  if (rel.includes('\\')) throw new HttpError(400, 'structure id contains a backslash');
  if (rel.startsWith('/') || /^[A-Za-z]:/.test(rel)) throw new HttpError(400, 'absolute paths are not structure ids');
  const segments = rel.split('/');
  for (const s of segments) {
    if (s === '' || s === '.' || s === '..') throw new HttpError(400, `invalid path segment "${s}" in structure id`);
    if (/[\x00-\x1f]/.test(s)) throw new HttpError(400, 'structure id contains control characters');
  }
  return segments;
}

/** True when `child` (a realpath) is `root` or lies below it. */
export function isInside(root: string, child: string): boolean {
  if (child === root) return true;
  const prefix = root.endsWith(path.sep) ? root : root + path.sep;
  return child.startsWith(prefix);
}

/** Realpath of each root; roots that do not exist are dropped (with their index kept as null). */
export async function realRoots(roots: readonly string[]): Promise<(string | null)[]> {
  return Promise.all(
    roots.map(async (r) => {
      try {
        const real = await fs.realpath(path.resolve(r));
        const st = await fs.stat(real);
        return st.isDirectory() ? real : null;
      } catch {
        return null;
      }
    }),
  );
}

/**
 * Resolves `rel` inside `root` (already a realpath). Returns the file's realpath, or null when it
 * does not exist, is not a regular file, or escapes the root. Syntax errors throw 400.
 */
export async function resolveInRoot(root: string, rel: string): Promise<string | null> {
  const segments = checkRelativePath(rel);
  const candidate = path.join(root, ...segments);
  let real: string;
  try {
    real = await fs.realpath(candidate);
  } catch {
    return null;
  }
  if (!isInside(root, real)) return null;
  try {
    const st = await fs.stat(real);
    return st.isFile() ? real : null;
  } catch {
    return null;
  }
}
