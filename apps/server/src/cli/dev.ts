/**
 * `vizstream dev [--port 5173] [--host 127.0.0.1] [--data DIR ...]`: the API plus the web app
 * through Vite in middleware mode (HMR on the same port). Data roots default to
 * fixtures/structures and, when present, ../shared/data/structures, ../shared/data/trajectories
 * and ../shared/data/volumes.
 */
import { existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import path from 'node:path';
import type { RequestHandler } from 'express';
import { createApp } from '../app.ts';
import { attachTrajectorySockets } from '../trajectories/socket.ts';
import { FIXTURE_STRUCTURES, REPO_ROOT, SHARED_DATA, WEB_VITE_CONFIG } from '../paths.ts';
import { UsageError, parseArgs } from './args.ts';
import { closeOnSignals, listen } from './listen.ts';
import { CliError } from './load.ts';
import { SERVER_FLAGS, appConfig, checkDataDirs, listenOptions, urlOf } from './server-options.ts';

function isDir(p: string): boolean {
  return existsSync(p) && statSync(p).isDirectory();
}

export function defaultDevRoots(): string[] {
  const candidates = [FIXTURE_STRUCTURES, path.join(SHARED_DATA, 'structures'), path.join(SHARED_DATA, 'trajectories'), path.join(SHARED_DATA, 'volumes')];
  return candidates.filter(isDir);
}

export async function devCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, SERVER_FLAGS, 'dev');
  if (args.positionals.length > 0) throw new UsageError(`dev takes no positional arguments, got "${args.positionals[0]}"`);
  const { port, host } = listenOptions(args, 5173, 'dev');
  const data = args.lists.get('data');
  const dataRoots = data !== undefined ? checkDataDirs(data) : defaultDevRoots();
  if (!existsSync(WEB_VITE_CONFIG)) throw new CliError(`${path.relative(REPO_ROOT, WEB_VITE_CONFIG)} not found: the web app is missing`);

  let vite: typeof import('vite');
  try {
    vite = await import('vite');
  } catch (err) {
    throw new CliError(`cannot load vite (${(err as Error).message}): run pnpm install`);
  }
  const server = createServer();
  const devServer = await vite.createServer({
    configFile: WEB_VITE_CONFIG,
    server: { middlewareMode: true, ws: { server } },
  });
  const app = createApp({ ...appConfig(args, dataRoots), frontend: devServer.middlewares as unknown as RequestHandler });
  server.on('request', app);
  attachTrajectorySockets(server, app.locals.trajectories);
  const bound = await listen(server, port, host);
  closeOnSignals(server, () => devServer.close());
  write(`vizstream dev: data roots ${dataRoots.length > 0 ? dataRoots.join(', ') : '(none)'}\n`);
  write(`vizstream listening on ${urlOf(host, bound)}\n`);
}
