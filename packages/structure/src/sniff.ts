/**
 * Input handling before parsing: gzip detection/decoding (fflate), byte -> text decoding, and the
 * choice of format from the file extension or, failing that, from the content.
 */
import { gunzipSync } from 'fflate';
import { StructureParseError, type StructureFormat } from './model.ts';

interface TextDecoderLike {
  decode(input: Uint8Array): string;
}
// TextDecoder exists in Node, browsers and workers, but is not part of the ES library typings.
const TextDecoderCtor = (globalThis as unknown as { TextDecoder: new (label?: string) => TextDecoderLike }).TextDecoder;

export function isGzip(bytes: Uint8Array): boolean {
  return bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b;
}

export function gunzip(bytes: Uint8Array, fileName: string): Uint8Array {
  try {
    return gunzipSync(bytes);
  } catch (e) {
    throw new StructureParseError(fileName, 0, `corrupt or truncated gzip data (${e instanceof Error ? e.message : String(e)})`);
  }
}

export function decodeText(bytes: Uint8Array): string {
  return new TextDecoderCtor('utf-8').decode(bytes);
}

/** Strip one ".gz" (case-insensitive) from a file name. */
export function stripGz(fileName: string): string {
  return /\.gz$/i.test(fileName) ? fileName.slice(0, -3) : fileName;
}

const EXTENSIONS: Record<string, StructureFormat> = {
  pdb: 'pdb',
  ent: 'pdb',
  pdb1: 'pdb',
  brk: 'pdb',
  cif: 'mmcif',
  mmcif: 'mmcif',
  mcif: 'mmcif',
  gro: 'gro',
};

const UNSUPPORTED: Record<string, string> = {
  mmtf: 'MMTF (binary MessagePack); use the mmCIF file of the entry instead',
  bcif: 'BinaryCIF; use the text mmCIF file instead',
  mol2: 'MOL2',
  sdf: 'SDF/MOL',
  mol: 'SDF/MOL',
  xyz: 'XYZ',
  psf: 'PSF (topology without coordinates)',
  dcd: 'DCD trajectory (read it with the trajectory readers)',
  xtc: 'XTC trajectory (read it with the trajectory readers)',
  trr: 'TRR trajectory (read it with the trajectory readers)',
};

function extension(fileName: string): string {
  const base = fileName.slice(fileName.lastIndexOf('/') + 1);
  const dot = base.lastIndexOf('.');
  return dot < 0 ? '' : base.slice(dot + 1).toLowerCase();
}

/** Format from the extension; throws for known-unsupported extensions; null when unknown. */
export function formatFromName(fileName: string): StructureFormat | null {
  const ext = extension(fileName);
  if (ext in EXTENSIONS) return EXTENSIONS[ext]!;
  if (ext in UNSUPPORTED) throw new StructureParseError(fileName, 0, `unsupported format ${ext}: ${UNSUPPORTED[ext]}`);
  return null;
}

/** True when the bytes look binary (NUL or many control bytes in the first 4 KiB). */
export function looksBinary(bytes: Uint8Array): boolean {
  const n = Math.min(bytes.length, 4096);
  let control = 0;
  for (let i = 0; i < n; i++) {
    const c = bytes[i]!;
    if (c === 0) return true;
    if (c < 32 && c !== 9 && c !== 10 && c !== 13 && c !== 12) control++;
  }
  return control > n / 20;
}

/** Format from the first lines of a text, or null. */
export function formatFromContent(text: string): StructureFormat | null {
  const head = text.slice(0, 65536);
  const lines = head.split('\n', 200);
  for (const raw of lines) {
    const line = raw.replace(/\r$/, '');
    const t = line.trimStart();
    if (t.length === 0 || t.startsWith('#')) continue;
    if (/^data_/i.test(t)) return 'mmcif';
    break;
  }
  for (const line of lines) {
    if (/^(ATOM  |HETATM|HEADER|CRYST1|MODEL |REMARK|COMPND|TITLE |SEQRES|EXPDTA)/.test(line)) return 'pdb';
  }
  // GRO: title, a positive integer count, then fixed-column atom lines.
  if (lines.length >= 3 && /^\s*\d+\s*$/.test(lines[1]!) && /^[\s\d]{5}.{10}[\s\d]{5}\s*-?\d+\.\d+/.test(lines[2]!)) return 'gro';
  return null;
}
