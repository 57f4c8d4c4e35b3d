/** Starting the real app on 127.0.0.1:0 and temporary directories. */
import { mkdtempSync, rmSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import type { Server } from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { createApp, type AppConfig } from '../src/app.ts';

export interface Running {
  base: string;
  server: Server;
  app: ReturnType<typeof createApp>;
  close(): Promise<void>;
}

export function tempDir(prefix: string): { dir: string; remove(): void } {
  const dir = mkdtempSync(path.join(os.tmpdir(), `vizstream-${prefix}-`));
  return { dir, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

export async function startApp(config: Partial<AppConfig> & { dataRoots: string[]; uploadDir: string }): Promise<Running> {
  const app = createApp({
    pdbMirror: 'http://127.0.0.1:9/unused',
    maxUploadBytes: 1024 * 1024,
    maxExpandedAtoms: 4_000_000,
    log: () => undefined,
    ...config,
  });
  const server = await new Promise<Server>((resolve, reject) => {
    const s = app.listen(0, '127.0.0.1', (err?: Error) => (err ? reject(err) : resolve(s)));
  });
  const { port } = server.address() as AddressInfo;
  return {
    base: `http://127.0.0.1:${port}`,
    server,
    app,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

export async function json(res: Response): Promise<any> {
  const text = await res.text();
  try {
    return JSON.parse(text);
  } catch {
    throw new Error(`not JSON (status ${res.status}): ${text.slice(0, 200)}`);
  }
}

/** Checks an error response: the status, JSON `{ error }`, no stack trace. */
export async function expectJsonError(res: Response, status: number | number[]): Promise<string> {
  const statuses = Array.isArray(status) ? status : [status];
  const body = await json(res);
  if (!statuses.includes(res.status)) throw new Error(`expected status ${statuses.join('|')}, got ${res.status}: ${JSON.stringify(body)}`);
  if (!res.headers.get('content-type')?.startsWith('application/json')) throw new Error(`error is not JSON: ${res.headers.get('content-type')}`);
  if (typeof body.error !== 'string' || body.error.length === 0) throw new Error(`no error message: ${JSON.stringify(body)}`);
  if (/\n\s+at /.test(body.error) || body.stack !== undefined) throw new Error(`stack trace leaked: ${body.error}`);
  return body.error as string;
}
