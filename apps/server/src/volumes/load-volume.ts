/**
 * Reading a volume file from disk for the server and the CLI: size checks before reading (a raw
 * file's size must match its dims and type; files over `maxFileBytes` are refused), the detached
 * data of a .nhdr (kept inside a root when one is given), and the content version — the hash that
 * makes brick URLs immutable: sha256 of the file's bytes (and of the detached data), prefixed by
 * the pack version so a layout change gives new URLs.
 */
import { createHash } from 'node:crypto';
import { promises as fs } from 'node:fs';
import path from 'node:path';
import { PACK_VERSION, isGzip, parseNrrdHeader, rawLayout, readVolume, volumeFormatOf, VolumeError, type RawOptions, type Volume } from '@vizstream/volume';
import { isInside } from '../jail.ts';

export interface LoadOptions {
  maxVoxels: number;
  maxFileBytes: number;
  /** Dims / type / endianness for raw files whose names do not carry them (CLI flags). */
  raw?: RawOptions;
  /** When set, a detached NRRD data file must resolve inside this directory. */
  jailRoot?: string;
}

export interface LoadedVolume {
  volume: Volume;
  /** 16 hex digits: the content version of the file (and its detached data). */
  version: string;
  readMs: number;
  fileBytes: number;
}

/** Reads a whole file into one Uint8Array (chunked, so files over 2 GiB work too). */
export async function readWhole(file: string, size: number): Promise<Uint8Array> {
  const out = new Uint8Array(size);
  const fh = await fs.open(file, 'r');
  try {
    let at = 0;
    while (at < size) {
      const { bytesRead } = await fh.read(out, at, Math.min(size - at, 1 << 28), at);
      if (bytesRead === 0) throw new VolumeError(path.basename(file), `file shrank while reading (${at} of ${size} bytes)`);
      at += bytesRead;
    }
  } finally {
    await fh.close();
  }
  return out;
}

async function sizeOf(file: string, name: string, max: number): Promise<number> {
  const st = await fs.stat(file);
  if (!st.isFile()) throw new VolumeError(name, 'not a regular file');
  if (st.size > max) throw new VolumeError(name, `file is ${st.size} bytes, over the limit of ${max}`);
  return st.size;
}

export async function loadVolumeFile(file: string, opts: LoadOptions): Promise<LoadedVolume> {
  const t0 = performance.now();
  const name = path.basename(file);
  const size = await sizeOf(file, name, opts.maxFileBytes);
  const format = volumeFormatOf(name);
  if (format === 'raw') {
    const layout = rawLayout(name, { maxVoxels: opts.maxVoxels, ...opts.raw }); // throws on absurd dims before reading
    if (!name.toLowerCase().endsWith('.gz') && size !== layout.bytes) {
      throw new VolumeError(name, `size mismatch: ${layout.dims.join('x')} ${layout.dtype} needs ${layout.bytes} bytes, the file has ${size}`);
    }
  }
  const bytes = await readWhole(file, size);
  const hash = createHash('sha256').update(`vizstream-volume ${PACK_VERSION}\n`).update(bytes);
  // Placement given from outside (raw spacing / origin) is part of what meta.json says: new version when it changes.
  if (format === 'raw' && (opts.raw?.spacing || opts.raw?.origin)) hash.update(`\nplacement ${JSON.stringify([opts.raw.spacing ?? null, opts.raw.origin ?? null])}`);
  let detached: Uint8Array | undefined;
  if (format === 'nrrd' && !isGzip(bytes)) {
    const h = parseNrrdHeader(bytes, name, opts.maxVoxels);
    if (h.dataFile !== undefined) {
      if (/^LIST$|%|\s/.test(h.dataFile)) throw new VolumeError(name, `unsupported NRRD data file "${h.dataFile}" (one file name only)`);
      const dataPath = path.resolve(path.dirname(file), h.dataFile);
      let real: string;
      try {
        real = await fs.realpath(dataPath);
      } catch {
        throw new VolumeError(name, `detached data file "${h.dataFile}" not found`);
      }
      if (opts.jailRoot !== undefined && !isInside(opts.jailRoot, real)) throw new VolumeError(name, `detached data file "${h.dataFile}" is outside the data root`);
      detached = await readWhole(real, await sizeOf(real, h.dataFile, opts.maxFileBytes));
      hash.update(detached);
    }
  }
  const volume = readVolume(bytes, name, { maxVoxels: opts.maxVoxels, raw: opts.raw, detached });
  return { volume, version: hash.digest('hex').slice(0, 16), readMs: performance.now() - t0, fileBytes: size + (detached?.length ?? 0) };
}
