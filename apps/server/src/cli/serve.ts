/**
 * `vizstream serve --port P --data DIR [--data DIR2] [--host 127.0.0.1] [--web DIR]`: the API and
 * the built web app (apps/web/dist unless --web) on one port.
 */
import { existsSync } from 'node:fs';
import { createServer } from 'node:http';
import path from 'node:path';
import { createApp } from '../app.ts';
import { attachTrajectorySockets } from '../trajectories/socket.ts';
import { WEB_DIST } from '../paths.ts';
import { UsageError, parseArgs } from './args.ts';
import { closeOnSignals, listen } from './listen.ts';
import { CliError } from './load.ts';
import { SERVER_FLAGS, appConfig, checkDataDirs, listenOptions, urlOf } from './server-options.ts';

export async function serveCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, { ...SERVER_FLAGS, web: 'string' }, 'serve');
  if (args.positionals.length > 0) throw new UsageError(`serve takes no positional arguments, got "${args.positionals[0]}"`);
  const { port, host } = listenOptions(args, undefined, 'serve');
  const data = args.lists.get('data') ?? [];
  if (data.length === 0) throw new UsageError('serve needs --data DIR (repeatable)');
  const dataRoots = checkDataDirs(data);
  const webDist = path.resolve(args.strings.get('web') ?? WEB_DIST);
  if (!existsSync(path.join(webDist, 'index.html'))) {
    throw new CliError(`the web app is not built (${path.join(webDist, 'index.html')} missing): run \`pnpm build\` first`);
  }
  const app = createApp({ ...appConfig(args, dataRoots), webDist });
  const server = createServer(app);
  attachTrajectorySockets(server, app.locals.trajectories);
  const bound = await listen(server, port, host);
  closeOnSignals(server);
  write(`vizstream listening on ${urlOf(host, bound)}\n`);
}
