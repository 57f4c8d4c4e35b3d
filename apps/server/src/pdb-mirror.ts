/**
 * `pdb:XXXX` ids: the mmCIF file is fetched once from `${mirror}/${XXXX}.cif` (the RCSB download
 * URL layout), bounded by a timeout and a size limit, and cached on disk as `<cacheDir>/pdb/XXXX.cif`
 * once it parses. Concurrent requests for the same id share one download.
 */
import { promises as fs } from 'node:fs';
import path from 'node:path';
import { HttpError } from './http-error.ts';

export const PDB_PREFIX = 'pdb:';
/** A PDB id: a digit 1-9 and three alphanumerics (case-insensitive). */
export const PDB_ID = /^[1-9][A-Za-z0-9]{3}$/;
export const DEFAULT_PDB_MIRROR = 'https://files.rcsb.org/download';

export interface PdbMirrorOptions {
  mirror: string;
  cacheDir: string;
  timeoutMs: number;
  maxBytes: number;
}

/** Parses `pdb:XXXX`; throws 400 when the code is not a PDB id. Returns the upper-case code. */
export function parsePdbId(id: string): string {
  const code = id.slice(PDB_PREFIX.length);
  if (!PDB_ID.test(code)) throw new HttpError(400, `invalid PDB id "${code}": expected 4 characters like 4E43`);
  return code.toUpperCase();
}

export class PdbMirror {
  private readonly inFlight = new Map<string, Promise<Uint8Array>>();
  /** Number of upstream requests made (for diagnostics and tests). */
  fetchCount = 0;

  constructor(readonly opts: PdbMirrorOptions) {}

  cachePath(code: string): string {
    return path.join(this.opts.cacheDir, 'pdb', `${code}.cif`);
  }

  /**
   * The bytes of `XXXX.cif`: from the disk cache when present, else downloaded (one download per
   * code at a time). Downloads are not cached until `save` is called, so the caller can parse
   * first and never cache a file that does not parse.
   */
  async read(code: string): Promise<{ bytes: Uint8Array; fromCache: boolean }> {
    const cached = this.cachePath(code);
    try {
      return { bytes: new Uint8Array(await fs.readFile(cached)), fromCache: true };
    } catch {
      // not cached yet
    }
    let pending = this.inFlight.get(code);
    if (pending === undefined) {
      pending = this.download(code).finally(() => this.inFlight.delete(code));
      this.inFlight.set(code, pending);
    }
    return { bytes: await pending, fromCache: false };
  }

  async save(code: string, bytes: Uint8Array): Promise<void> {
    const target = this.cachePath(code);
    await fs.mkdir(path.dirname(target), { recursive: true });
    const tmp = `${target}.${process.pid}.${Date.now()}.tmp`;
    await fs.writeFile(tmp, bytes);
    await fs.rename(tmp, target);
  }

  private async download(code: string): Promise<Uint8Array> {
    const url = `${this.opts.mirror.replace(/\/+$/, '')}/${code}.cif`;
    this.fetchCount++;
    const signal = AbortSignal.timeout(this.opts.timeoutMs);
    let response: Response;
    try {
      response = await fetch(url, { signal, redirect: 'follow' });
    } catch (err) {
      throw new HttpError(502, `PDB mirror unreachable for ${code}: ${failure(err, this.opts.timeoutMs)}`);
    }
    if (!response.ok) {
      await response.body?.cancel().catch(() => undefined);
      throw new HttpError(502, `PDB mirror returned ${response.status} for ${code} (${url})`);
    }
    return readBounded(response, this.opts.maxBytes, code, this.opts.timeoutMs);
  }
}

function failure(err: unknown, timeoutMs: number): string {
  const e = err as Error;
  if (e?.name === 'TimeoutError' || e?.name === 'AbortError') return `timed out after ${timeoutMs} ms`;
  const cause = (e as { cause?: { code?: string; message?: string } })?.cause;
  return cause?.code ?? cause?.message ?? e?.message ?? String(err);
}

async function readBounded(response: Response, maxBytes: number, code: string, timeoutMs: number): Promise<Uint8Array> {
  const declared = Number(response.headers.get('content-length'));
  if (Number.isFinite(declared) && declared > maxBytes) {
    await response.body?.cancel().catch(() => undefined);
    throw new HttpError(502, `PDB mirror file for ${code} is ${declared} bytes, over the ${maxBytes}-byte limit`);
  }
  if (response.body === null) return new Uint8Array(0);
  const reader = response.body.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.byteLength;
      if (total > maxBytes) {
        await reader.cancel().catch(() => undefined);
        throw new HttpError(502, `PDB mirror file for ${code} exceeds the ${maxBytes}-byte limit`);
      }
      chunks.push(value);
    }
  } catch (err) {
    if (err instanceof HttpError) throw err;
    throw new HttpError(502, `PDB mirror download of ${code} failed: ${failure(err, timeoutMs)}`);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.byteLength;
  }
  return out;
}
