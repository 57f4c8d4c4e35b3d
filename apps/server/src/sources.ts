/**
 * Turns a structure id into a source: where its bytes come from, the name the parser sees, and a
 * cache key that changes when the file changes. Three kinds of ids:
 *
 * * `pdb:XXXX` — fetched through the PDB mirror (see pdb-mirror.ts);
 * * `upload:<hash><ext>` — an uploaded file (see uploads.ts);
 * * anything else — a relative path inside a data root (see data-roots.ts, jail.ts).
 */
import { promises as fs } from 'node:fs';
import { HttpError } from './http-error.ts';
import type { DataRoots } from './data-roots.ts';
import { PDB_PREFIX, parsePdbId, type PdbMirror } from './pdb-mirror.ts';
import { UPLOAD_PREFIX, type UploadStore } from './uploads.ts';

export interface Source {
  /** Canonical id. */
  id: string;
  /** File name handed to the parser (picks the format; appears in error messages). */
  name: string;
  /** Identity of the bytes: two sources with the same key have the same content. */
  key: string;
  /** Size on disk when known (0 for a not-yet-downloaded PDB entry). */
  bytes: number;
  read(): Promise<Uint8Array>;
  /** Called once the bytes parsed (the PDB mirror caches only files that parse). */
  parsed?(bytes: Uint8Array): Promise<void>;
  /** HTTP status to use when the bytes do not parse (422 for local files, 502 for the mirror). */
  parseErrorStatus: number;
}

export interface SourceDeps {
  roots: DataRoots;
  uploads: UploadStore;
  pdb: PdbMirror;
}

export async function resolveSource(id: string, deps: SourceDeps): Promise<Source> {
  if (id.startsWith(PDB_PREFIX)) {
    const code = parsePdbId(id);
    let fromCache = true;
    return {
      id: PDB_PREFIX + code,
      name: `${code}.cif`,
      key: PDB_PREFIX + code,
      bytes: 0,
      parseErrorStatus: 502,
      async read() {
        const got = await deps.pdb.read(code);
        fromCache = got.fromCache;
        return got.bytes;
      },
      async parsed(bytes) {
        if (!fromCache) await deps.pdb.save(code, bytes);
      },
    };
  }
  if (id.startsWith(UPLOAD_PREFIX)) {
    const found = await deps.uploads.resolve(id);
    if (found === null) throw new HttpError(404, `unknown structure "${id}"`);
    const st = await fs.stat(found.file);
    return fileSource(id, found.name, found.file, st.size, id, 422);
  }
  const found = await deps.roots.resolve(id);
  if (found === null) throw new HttpError(404, `unknown structure "${id}"`);
  const st = await fs.stat(found.file);
  const base = found.id.slice(found.id.lastIndexOf('/') + 1);
  return fileSource(found.id, base, found.file, st.size, `file:${found.file}:${st.size}:${st.mtimeMs}`, 422);
}

function fileSource(id: string, name: string, file: string, bytes: number, key: string, parseErrorStatus: number): Source {
  return {
    id,
    name,
    key,
    bytes,
    parseErrorStatus,
    async read() {
      return new Uint8Array(await fs.readFile(file));
    },
  };
}
