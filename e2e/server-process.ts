/**
 * Starts the real vizstream server (`vizstream serve --port 0`) on 127.0.0.1 for the e2e suite and
 * a loopback PDB mirror it fetches `pdb:XXXX` ids from. Nothing here is mocked: the server is the
 * production CLI, serving the built app from apps/web/dist.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { createServer, type Server } from 'node:http';
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '..');
export const sharedData = resolve(repoRoot, '..', 'shared', 'data');
export const hasSharedData = existsSync(join(sharedData, 'structures'));

export interface Running { url: string; stop(): Promise<void> }

/** A loopback stand-in for files.rcsb.org/download: serves `<ID>.cif` from the given directory. */
export function startMirror(dir: string): Promise<{ url: string; server: Server }> {
  const server = createServer((req, res) => {
    const m = /^\/([0-9A-Za-z]{4})\.cif$/.exec(req.url ?? '');
    const file = m ? join(dir, `${m[1]!.toUpperCase()}.cif`) : '';
    if (!m || !existsSync(file)) { res.writeHead(404).end('not found'); return; }
    res.writeHead(200, { 'content-type': 'chemical/x-mmcif' }).end(readFileSync(file));
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => {
    const addr = server.address();
    ok({ url: `http://127.0.0.1:${typeof addr === 'object' && addr ? addr.port : 0}`, server });
  }));
}

export function startServer(dataDirs: string[], env: Record<string, string> = {}, timeoutMs = 60_000, extraArgs: readonly string[] = []): Promise<Running> {
  const args = ['--import', 'tsx', join(repoRoot, 'apps/server/src/cli.ts'), 'serve', '--port', '0', '--host', '127.0.0.1'];
  for (const d of dataDirs) args.push('--data', d);
  args.push(...extraArgs);
  const child: ChildProcess = spawn(process.execPath, args, { cwd: repoRoot, env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
  return new Promise((ok, fail) => {
    let out = '';
    const timer = setTimeout(() => { child.kill('SIGKILL'); fail(new Error(`server did not start in ${timeoutMs} ms:\n${out}`)); }, timeoutMs);
    const onData = (chunk: Buffer) => {
      out += chunk.toString();
      const m = /listening on (http:\/\/127\.0\.0\.1:\d+)/.exec(out);
      if (m) {
        clearTimeout(timer);
        ok({
          url: m[1]!,
          stop: () => new Promise<void>((done) => {
            if (child.exitCode !== null) return done();
            child.once('exit', () => done());
            child.kill('SIGTERM');
            setTimeout(() => child.kill('SIGKILL'), 5000).unref();
          }),
        });
      }
    };
    child.stdout!.on('data', onData);
    child.stderr!.on('data', onData);
    child.once('exit', (code) => { clearTimeout(timer); fail(new Error(`server exited with ${code}:\n${out}`)); });
  });
}
