/**
 * One entry point for every reader: the format comes from the file name (after a `.gz`) or, for
 * unknown names, from the content (MRC 'MAP ' stamp, NRRD magic, DX 'object' line).
 */
import { readDx } from './dx.ts';
import { gunzipChecked, isGzip } from './gzip.ts';
import { DEFAULT_MAX_VOXELS, VolumeError, type Volume } from './model.ts';
import { readMrc } from './mrc.ts';
import { readNrrd } from './nrrd.ts';
import { readRaw, type RawOptions } from './raw.ts';

export type VolumeFormat = 'raw' | 'mrc' | 'dx' | 'nrrd';

const EXTENSIONS: Record<string, VolumeFormat> = {
  '.raw': 'raw',
  '.mrc': 'mrc',
  '.map': 'mrc',
  '.ccp4': 'mrc',
  '.dx': 'dx',
  '.nrrd': 'nrrd',
  '.nhdr': 'nrrd',
};

/** The volume extension of a name (`.mrc`, `.ccp4.gz`, …) or null; case-insensitive. */
export function volumeExtension(name: string): string | null {
  const lower = name.slice(name.lastIndexOf('/') + 1).toLowerCase();
  const gz = lower.endsWith('.gz');
  const base = gz ? lower.slice(0, -3) : lower;
  const dot = base.lastIndexOf('.');
  if (dot <= 0) return null;
  const ext = base.slice(dot);
  if (!(ext in EXTENSIONS) || (gz && ext === '.nhdr')) return null;
  return gz ? `${ext}.gz` : ext;
}

export function volumeFormatOf(name: string): VolumeFormat | null {
  const ext = volumeExtension(name);
  return ext === null ? null : EXTENSIONS[ext.replace(/\.gz$/, '')]!;
}

export const VOLUME_EXTENSIONS_TEXT = '.raw .mrc .map .ccp4 .dx .nrrd (each optionally .gz), .nhdr';

export interface ReadVolumeOptions {
  format?: VolumeFormat;
  maxVoxels?: number;
  /** Dims / type / endianness of raw files whose name does not carry them. */
  raw?: RawOptions;
  /** Bytes of a detached NRRD data file. */
  detached?: Uint8Array;
}

function sniff(bytes: Uint8Array): VolumeFormat | null {
  const head = String.fromCharCode(...bytes.subarray(0, 64));
  if (head.startsWith('NRRD000')) return 'nrrd';
  if (bytes.length >= 1024 && bytes[208] === 0x4d && bytes[209] === 0x41 && bytes[210] === 0x50 && bytes[211] === 0x20) return 'mrc';
  if (/^(#[^\n]*\n|\s)*object\s/.test(head)) return 'dx';
  return null;
}

export function readVolume(bytes: Uint8Array, fileName: string, opts: ReadVolumeOptions = {}): Volume {
  const maxVoxels = opts.maxVoxels ?? DEFAULT_MAX_VOXELS;
  let format = opts.format ?? volumeFormatOf(fileName);
  let body = bytes;
  if (format === null || format === 'dx' || format === 'nrrd') {
    // Whole-file gzip for the text-header formats (raw and MRC check their sizes first themselves).
    if (isGzip(bytes)) body = gunzipChecked(fileName, bytes, { maxBytes: maxVoxels * 32 + (1 << 20) });
    format ??= sniff(body);
  }
  switch (format) {
    case 'raw':
      return readRaw(body, fileName, { maxVoxels, ...opts.raw });
    case 'mrc':
      return readMrc(body, fileName, { maxVoxels });
    case 'dx':
      return readDx(body, fileName, { maxVoxels });
    case 'nrrd':
      return readNrrd(body, fileName, { maxVoxels, detached: opts.detached });
    default:
      throw new VolumeError(fileName, `unknown volume format (expected ${VOLUME_EXTENSIONS_TEXT})`);
  }
}
