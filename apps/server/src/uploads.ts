/**
 * Uploaded files: stored under `uploadDir` as `<sha256 prefix><ext>` with a sidecar
 * `<file>.json` holding the original name. Ids are `upload:<sha256 prefix><ext>`, so the same
 * bytes uploaded twice get the same id.
 */
import { createHash } from 'node:crypto';
import { promises as fs } from 'node:fs';
import path from 'node:path';
import { structureExtension, STRUCTURE_EXTENSIONS_TEXT, formatOf } from './formats.ts';
import { HttpError } from './http-error.ts';
import type { ListedStructure } from './data-roots.ts';

export const UPLOAD_PREFIX = 'upload:';
const STORED_NAME = /^[0-9a-f]{24}\.(pdb|ent|cif|mmcif|gro)(\.gz)?$/;

export interface UploadMeta {
  name: string;
  bytes: number;
}

/** Validates the `name` query parameter of an upload: a plain file name with a structure extension. */
export function checkUploadName(name: unknown): string {
  if (typeof name !== 'string' || name.length === 0) throw new HttpError(400, 'missing ?name=FILE (the uploaded file name)');
  if (name.length > 255) throw new HttpError(400, 'file name too long');
  if (/[\x00-\x1f/\\]/.test(name) || name === '.' || name === '..') throw new HttpError(400, 'file name must be a plain name without path separators');
  if (structureExtension(name) === null) throw new HttpError(400, `unsupported file type "${name}": expected ${STRUCTURE_EXTENSIONS_TEXT}`);
  return name;
}

export class UploadStore {
  constructor(readonly dir: string) {}

  /** The stored file name for these bytes and original name. */
  storedName(bytes: Uint8Array, originalName: string): string {
    const hash = createHash('sha256').update(bytes).digest('hex').slice(0, 24);
    return `${hash}${structureExtension(originalName)!.toLowerCase()}`;
  }

  async save(stored: string, bytes: Uint8Array, originalName: string): Promise<string> {
    await fs.mkdir(this.dir, { recursive: true });
    const file = path.join(this.dir, stored);
    const tmp = `${file}.${process.pid}.${Date.now()}.tmp`;
    await fs.writeFile(tmp, bytes);
    await fs.rename(tmp, file);
    const meta: UploadMeta = { name: originalName, bytes: bytes.byteLength };
    await fs.writeFile(`${file}.json`, JSON.stringify(meta));
    return UPLOAD_PREFIX + stored;
  }

  /** Path of an uploaded file for an `upload:` id, or null when it does not exist. */
  async resolve(id: string): Promise<{ file: string; name: string } | null> {
    const stored = id.slice(UPLOAD_PREFIX.length);
    if (!STORED_NAME.test(stored)) throw new HttpError(400, `malformed upload id "${id}"`);
    const file = path.join(this.dir, stored);
    try {
      const st = await fs.stat(file);
      if (!st.isFile()) return null;
    } catch {
      return null;
    }
    return { file, name: (await this.readMeta(file))?.name ?? stored };
  }

  private async readMeta(file: string): Promise<UploadMeta | null> {
    try {
      const meta = JSON.parse(await fs.readFile(`${file}.json`, 'utf8')) as Partial<UploadMeta>;
      return typeof meta.name === 'string' ? { name: meta.name, bytes: Number(meta.bytes) || 0 } : null;
    } catch {
      return null;
    }
  }

  async list(maxFiles = 10_000): Promise<ListedStructure[]> {
    let names: string[];
    try {
      names = await fs.readdir(this.dir);
    } catch {
      return [];
    }
    const out: ListedStructure[] = [];
    for (const stored of names.sort()) {
      if (out.length >= maxFiles) break;
      if (!STORED_NAME.test(stored)) continue;
      const file = path.join(this.dir, stored);
      let bytes: number;
      try {
        bytes = (await fs.stat(file)).size;
      } catch {
        continue;
      }
      const name = (await this.readMeta(file))?.name ?? stored;
      out.push({ id: UPLOAD_PREFIX + stored, name, format: formatOf(stored)!, bytes });
    }
    return out;
  }
}
