/** Flags shared by `serve` and `dev`, turned into an AppConfig. */
import { existsSync, statSync } from 'node:fs';
import path from 'node:path';
import { DEFAULTS, pdbMirrorFromEnv, type AppConfig } from '../config.ts';
import { LOCAL_CACHE } from '../paths.ts';
import { UsageError, numberFlag, type FlagKind, type ParsedArgs } from './args.ts';
import { CliError } from './load.ts';
import { parseRawSpacing, type VolumeConfig } from '../volumes/volume-config.ts';

export const SERVER_FLAGS: Record<string, FlagKind> = {
  port: 'string',
  host: 'string',
  data: 'list',
  'upload-dir': 'string',
  'cache-dir': 'string',
  'max-upload-mb': 'string',
  'max-expanded-atoms': 'string',
  'raw-spacing': 'list',
};

export interface ListenOptions {
  port: number;
  host: string;
}

export function listenOptions(args: ParsedArgs, defaultPort: number | undefined, command: string): ListenOptions {
  if (defaultPort === undefined && !args.strings.has('port')) throw new UsageError(`${command} needs --port P (0 picks a free port)`);
  const port = numberFlag(args, 'port', defaultPort ?? 0, { min: 0, max: 65535, integer: true });
  const host = args.strings.get('host') ?? '127.0.0.1';
  if (!/^[A-Za-z0-9.:-]+$/.test(host)) throw new UsageError(`option --host: bad host "${host}"`);
  return { port, host };
}

export function checkDataDirs(dirs: string[]): string[] {
  return dirs.map((d) => {
    const abs = path.resolve(d);
    if (!existsSync(abs) || !statSync(abs).isDirectory()) throw new CliError(`data directory ${d} does not exist or is not a directory`);
    return abs;
  });
}

export function appConfig(args: ParsedArgs, dataRoots: string[]): AppConfig & VolumeConfig {
  const maxUploadMb = numberFlag(args, 'max-upload-mb', DEFAULTS.maxUploadBytes / (1024 * 1024), { min: 0.001, max: 16384 });
  const maxExpandedAtoms = numberFlag(args, 'max-expanded-atoms', DEFAULTS.maxExpandedAtoms, { min: 1, max: 1e9, integer: true });
  let rawSpacing: VolumeConfig['rawSpacing'];
  try {
    const list = args.lists.get('raw-spacing');
    if (list && list.length > 0) rawSpacing = parseRawSpacing(list);
  } catch (e) {
    throw new UsageError((e as Error).message);
  }
  return {
    ...(rawSpacing ? { rawSpacing } : {}),
    dataRoots,
    uploadDir: path.resolve(args.strings.get('upload-dir') ?? path.join(LOCAL_CACHE, 'uploads')),
    cacheDir: path.resolve(args.strings.get('cache-dir') ?? LOCAL_CACHE),
    pdbMirror: pdbMirrorFromEnv(),
    maxUploadBytes: Math.round(maxUploadMb * 1024 * 1024),
    maxExpandedAtoms,
  };
}

export function urlOf(host: string, port: number): string {
  return `http://${host.includes(':') ? `[${host}]` : host}:${port}`;
}
