/** Test helpers: real data from ../shared/data (tests skip when it is absent) and a PDB line writer. */
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect } from 'vitest';
import { StructureParseError } from '../src/index.ts';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repoRoot = path.resolve(here, '../../..');
export const dataRoot = path.resolve(repoRoot, '../shared/data');
export const hasData = existsSync(path.resolve(dataRoot, 'structures'));
export const noDataMessage = `../shared/data not found at ${dataRoot}: real-file tests skipped`;

export function dataFile(rel: string): string {
  return path.resolve(dataRoot, rel);
}

export function readData(rel: string): Uint8Array {
  const b = readFileSync(dataFile(rel));
  return new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
}

export interface PdbAtom {
  het?: boolean;
  serial?: number | string;
  /** Raw 4-character name field (columns 13-16). */
  name: string;
  alt?: string;
  res?: string;
  chain?: string;
  seq?: number | string;
  ins?: string;
  x: number | string;
  y: number | string;
  z: number | string;
  occ?: number;
  b?: number;
  element?: string;
}

function num(v: number | string, width: number, decimals: number): string {
  return (typeof v === 'number' ? v.toFixed(decimals) : v).padStart(width);
}

/** One ATOM/HETATM line in exact PDB columns. */
export function pdbAtom(a: PdbAtom): string {
  const line =
    (a.het ? 'HETATM' : 'ATOM').padEnd(6) +
    String(a.serial ?? 1).padStart(5) +
    ' ' +
    a.name.padEnd(4) +
    (a.alt ?? ' ') +
    (a.res ?? 'ALA').padStart(3) +
    ' ' +
    (a.chain ?? 'A') +
    String(a.seq ?? 1).padStart(4) +
    (a.ins ?? ' ') +
    '   ' +
    num(a.x, 8, 3) +
    num(a.y, 8, 3) +
    num(a.z, 8, 3) +
    num(a.occ ?? 1, 6, 2) +
    num(a.b ?? 10, 6, 2) +
    ' '.repeat(10) +
    (a.element ?? '').padStart(2);
  return line.padEnd(80);
}

/** Run `fn`, expect a StructureParseError naming `file` and `line` whose message matches `what`. */
export function expectParseError(fn: () => unknown, file: string, line: number, what: RegExp): StructureParseError {
  let err: unknown;
  try {
    fn();
  } catch (e) {
    err = e;
  }
  expect(err, 'expected a StructureParseError').toBeInstanceOf(StructureParseError);
  const e = err as StructureParseError;
  expect(e.file).toBe(file);
  expect(e.line).toBe(line);
  expect(e.message.startsWith(line > 0 ? `${file}:${line}: ` : `${file}: `)).toBe(true);
  expect(e.message).toMatch(what);
  return e;
}
