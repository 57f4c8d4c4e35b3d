/** `parseStructure`: bytes or text in, `Structure` out, format chosen from the name or content. */
import { parseGRO } from './gro.ts';
import { parseMmCIF } from './mmcif.ts';
import { StructureParseError, type Structure, type StructureFormat } from './model.ts';
import { parsePDB } from './pdb.ts';
import { decodeText, formatFromContent, formatFromName, gunzip, isGzip, looksBinary, stripGz } from './sniff.ts';

export interface ParseOptions {
  /** Skip detection and use this parser. */
  format?: StructureFormat;
}

export function parseStructure(input: Uint8Array | string, fileName: string, opts: ParseOptions = {}): Structure {
  let name = fileName;
  let text: string;
  if (typeof input === 'string') {
    text = input;
  } else {
    let bytes = input;
    if (isGzip(bytes)) {
      bytes = gunzip(bytes, fileName);
      name = stripGz(fileName);
    }
    const format = opts.format ?? formatFromName(name);
    if (bytes.length === 0) throw new StructureParseError(fileName, 0, 'empty file');
    if (format === null && looksBinary(bytes)) {
      const mmtfLike = bytes[0] !== undefined && ((bytes[0] & 0xf0) === 0x80 || bytes[0] === 0xde || bytes[0] === 0xdf);
      throw new StructureParseError(fileName, 0, `unsupported format (binary data${mmtfLike ? ', looks like MessagePack/MMTF' : ''})`);
    }
    text = decodeText(bytes);
  }
  const format = opts.format ?? formatFromName(stripGz(name)) ?? formatFromContent(text);
  if (/^[\s\uFEFF]*$/.test(text.slice(0, 4096)) && /^[\s\uFEFF]*$/.test(text)) throw new StructureParseError(fileName, 0, 'empty file');
  if (format === null)
    throw new StructureParseError(fileName, 0, 'unsupported format (not recognized as PDB, mmCIF or GRO from the name or the content)');
  switch (format) {
    case 'pdb':
      return parsePDB(text, fileName);
    case 'mmcif':
      return parseMmCIF(text, fileName);
    case 'gro':
      return parseGRO(text, fileName);
    default:
      throw new StructureParseError(fileName, 0, `unsupported format ${String(format)}`);
  }
}
