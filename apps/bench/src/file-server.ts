/**
 * The peers' web server on 127.0.0.1: the bench's own peer pages (peers/), each peer's browser
 * bundle straight from node_modules, and the structure files by name from the data roots (the
 * same files the vizstream server reads). Nothing else is served.
 */
import { createServer, type Server } from 'node:http';
import { createReadStream, existsSync, readFileSync, realpathSync, statSync } from 'node:fs';
import { extname, join, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const benchRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '..');
const modules = join(benchRoot, 'node_modules');

const libFiles: Record<string, string> = {
  'ngl.js': join(modules, 'ngl', 'dist', 'ngl.js'),
  'molstar.js': join(modules, 'molstar', 'build', 'viewer', 'molstar.js'),
  'molstar.css': join(modules, 'molstar', 'build', 'viewer', 'molstar.css'),
  '3Dmol-min.js': join(modules, '3dmol', 'build', '3Dmol-min.js'),
};

export const peerPackages = { ngl: 'ngl', molstar: 'molstar', '3dmol': '3dmol' } as const;

export function peerVersion(pkg: string): string {
  try {
    return (JSON.parse(readFileSync(join(modules, pkg, 'package.json'), 'utf8')) as { version: string }).version;
  } catch {
    return 'not installed';
  }
}

const types: Record<string, string> = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.pdb': 'text/plain; charset=utf-8', '.cif': 'text/plain; charset=utf-8', '.gro': 'text/plain; charset=utf-8',
};

export function peersInstalled(): string[] {
  return Object.entries(libFiles).filter(([, f]) => !existsSync(f)).map(([k]) => k);
}

export interface FileServer { url: string; server: Server; requests: number; close(): Promise<void> }

export function startFileServer(dataRoots: string[]): Promise<FileServer> {
  const peersDir = join(benchRoot, 'peers');
  const state = { requests: 0 };
  const server = createServer((req, res) => {
    state.requests++;
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://127.0.0.1').pathname);
    let file: string | null = null;
    if (path.startsWith('/peers/')) {
      const f = resolve(peersDir, path.slice('/peers/'.length));
      if (f.startsWith(peersDir + sep)) file = f;
    } else if (path.startsWith('/lib/')) {
      file = libFiles[path.slice(5)] ?? null;
    } else if (path.startsWith('/data/')) {
      const name = path.slice(6);
      if (/^[\w.+-]+$/.test(name)) {
        for (const root of dataRoots) {
          const f = join(root, name);
          if (existsSync(f) && realpathSync(f).startsWith(realpathSync(root))) { file = f; break; }
        }
      }
    }
    if (!file || !existsSync(file) || !statSync(file).isFile()) { res.writeHead(404, { 'content-type': 'text/plain' }).end('not found'); return; }
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream', 'content-length': statSync(file).size, 'cache-control': 'no-store' });
    createReadStream(file).pipe(res);
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => {
    const a = server.address();
    const url = `http://127.0.0.1:${typeof a === 'object' && a ? a.port : 0}`;
    ok({
      url, server,
      get requests() { return state.requests; },
      close: () => new Promise<void>((done) => { server.closeAllConnections(); server.close(() => done()); }),
    });
  }));
}
