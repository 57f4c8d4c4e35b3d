/** Reads and parses a structure file for the CLI; failures become one-line CliErrors. */
import { readFile } from 'node:fs/promises';
import { parseStructure, type Structure } from '@vizstream/structure';
import { oneLine } from '../http-error.ts';

export class CliError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CliError';
  }
}

export async function loadStructureFile(file: string): Promise<Structure> {
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (err) {
    const code = (err as NodeJS.ErrnoException).code;
    throw new CliError(`${file}: cannot read (${code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'is a directory' : (code ?? (err as Error).message)})`);
  }
  try {
    return parseStructure(bytes, file);
  } catch (err) {
    const message = oneLine(err instanceof Error ? err.message : String(err));
    throw new CliError(message.includes(file) ? message : `${file}: ${message}`);
  }
}
