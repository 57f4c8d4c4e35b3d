/**
 * Helpers of the trajectory streaming tests: the real app + `/ws/trajectory` on 127.0.0.1:0, a
 * `ws` client with a bounded message queue, and writers of small synthetic trajectory files
 * (CHARMM DCD, PSF, multi-model PDB, multi-frame GRO).
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { WebSocket } from 'ws';
import { createApp, type AppConfig } from '../src/app.ts';
import { attachTrajectorySockets, type TrajectorySockets } from '../src/trajectories/socket.ts';
import type { TrajectoryOptions } from '../src/trajectories/service.ts';

export interface RunningTrajectoryServer {
  base: string;
  wsUrl: string;
  app: ReturnType<typeof createApp>;
  server: Server;
  sockets: TrajectorySockets;
  close(): Promise<void>;
}

export async function startTrajectoryServer(
  dataRoots: string[],
  uploadDir: string,
  trajectories: Partial<TrajectoryOptions> = {},
  extra: Partial<AppConfig> = {},
): Promise<RunningTrajectoryServer> {
  const app = createApp({
    dataRoots,
    uploadDir,
    pdbMirror: 'http://127.0.0.1:9/unused',
    maxUploadBytes: 1024 * 1024,
    maxExpandedAtoms: 4_000_000,
    log: () => undefined,
    trajectories: { idleCloseMs: 0, pingIntervalMs: 0, ...trajectories },
    ...extra,
  });
  const server = createServer(app);
  const sockets = attachTrajectorySockets(server, app.locals.trajectories);
  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve());
  });
  const { port } = server.address() as AddressInfo;
  return {
    base: `http://127.0.0.1:${port}`,
    wsUrl: `ws://127.0.0.1:${port}/ws/trajectory`,
    app,
    server,
    sockets,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

export type Message = { kind: 'json'; value: any } | { kind: 'binary'; bytes: Uint8Array };

/** A `ws` client that queues what it receives (at most `maxQueued` messages). */
export class TestClient {
  /** Every client not yet closed, so a failed test cannot leave sockets behind for the next one. */
  static readonly live = new Set<TestClient>();
  readonly messages: Message[] = [];
  private waiter: (() => void) | null = null;
  closeCode: number | null = null;
  readonly closed: Promise<{ code: number; reason: string }>;
  received = 0;
  receivedBytes = 0;

  private constructor(
    readonly ws: WebSocket,
    readonly maxQueued = 100_000,
  ) {
    ws.binaryType = 'nodebuffer';
    ws.on('message', (data: Buffer, isBinary: boolean) => {
      this.received++;
      this.receivedBytes += data.byteLength;
      if (this.messages.length >= this.maxQueued) throw new Error('test client: message queue overflow');
      this.messages.push(isBinary ? { kind: 'binary', bytes: new Uint8Array(data.buffer, data.byteOffset, data.byteLength) } : { kind: 'json', value: JSON.parse(data.toString('utf8')) });
      this.waiter?.();
    });
    TestClient.live.add(this);
    this.closed = new Promise((resolve) => {
      ws.on('close', (code: number, reason: Buffer) => {
        TestClient.live.delete(this);
        this.closeCode = code;
        resolve({ code, reason: reason.toString() });
        this.waiter?.();
      });
    });
    ws.on('error', () => undefined);
  }

  static connect(url: string, opts: { autoPong?: boolean } = {}): Promise<TestClient> {
    return new Promise((resolve, reject) => {
      const ws = new WebSocket(url, { perMessageDeflate: false, ...opts });
      const c = new TestClient(ws);
      ws.once('open', () => resolve(c));
      ws.once('error', reject);
    });
  }

  send(m: unknown): void {
    this.ws.send(typeof m === 'string' ? m : JSON.stringify(m));
  }

  /** The next message, waiting at most `timeoutMs`. */
  async recv(timeoutMs = 10_000): Promise<Message> {
    const deadline = Date.now() + timeoutMs;
    while (this.messages.length === 0) {
      if (this.closeCode !== null) throw new Error(`socket closed (${this.closeCode}) while waiting for a message`);
      const left = deadline - Date.now();
      if (left <= 0) throw new Error(`no message within ${timeoutMs} ms`);
      await new Promise<void>((resolve) => {
        const t = setTimeout(resolve, left);
        this.waiter = () => {
          clearTimeout(t);
          resolve();
        };
      });
      this.waiter = null;
    }
    return this.messages.shift()!;
  }

  async json(op?: string, timeoutMs?: number): Promise<any> {
    const m = await this.recv(timeoutMs);
    if (m.kind !== 'json') throw new Error(`expected a JSON message${op ? ` "${op}"` : ''}, got ${m.bytes.byteLength} binary bytes`);
    if (op !== undefined && m.value.op !== op) throw new Error(`expected op "${op}", got ${JSON.stringify(m.value)}`);
    return m.value;
  }

  async binary(timeoutMs?: number): Promise<Uint8Array> {
    const m = await this.recv(timeoutMs);
    if (m.kind !== 'binary') throw new Error(`expected a binary message, got ${JSON.stringify(m.value)}`);
    return m.bytes;
  }

  close(): void {
    this.ws.close();
  }

  static terminateAll(): void {
    for (const c of TestClient.live) c.ws.terminate();
    TestClient.live.clear();
  }
}

/** Polls `cond` every 10 ms for at most `timeoutMs`. */
export async function waitFor(cond: () => boolean | Promise<boolean>, timeoutMs = 5000, what = 'condition'): Promise<void> {
  const deadline = Date.now() + timeoutMs;
  while (!(await cond())) {
    if (Date.now() > deadline) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 10));
  }
}

// ------------------------------------------------------------------------------------------------
// synthetic files

/** Position of atom `i` in frame `f` (Å), smooth in f so that deltas are small. */
export function syntheticPosition(i: number, f: number): [number, number, number] {
  return [1.5 * (i % 10) + 0.05 * f + 0.3 * Math.sin(0.7 * f + i), 1.5 * Math.floor(i / 10) - 0.03 * f, 2 * Math.cos(0.2 * i) + 0.02 * f * Math.cos(i)];
}

export function syntheticFrames(atoms: number, frames: number): Float32Array[] {
  const out: Float32Array[] = [];
  for (let f = 0; f < frames; f++) {
    const p = new Float32Array(3 * atoms);
    for (let i = 0; i < atoms; i++) p.set(syntheticPosition(i, f), 3 * i);
    out.push(p);
  }
  return out;
}

/** A CHARMM DCD (little-endian, 32-bit record markers, no unit cell). */
export function writeDcd(frames: Float32Array[], atoms: number, deltaAkma = 0.5): Uint8Array {
  const parts: Uint8Array[] = [];
  const record = (body: Uint8Array): void => {
    const m = new Uint8Array(4);
    new DataView(m.buffer).setInt32(0, body.byteLength, true);
    parts.push(m, body, m.slice());
  };
  const h = new Uint8Array(84);
  const hv = new DataView(h.buffer);
  h.set([67, 79, 82, 68], 0); // CORD
  const icntrl = (k: number, v: number): void => hv.setInt32(4 + 4 * k, v, true);
  icntrl(0, frames.length);
  icntrl(1, 0);
  icntrl(2, 1);
  icntrl(3, frames.length);
  hv.setFloat32(4 + 4 * 9, deltaAkma, true);
  icntrl(19, 24);
  record(h);
  const title = new Uint8Array(4 + 80);
  new DataView(title.buffer).setInt32(0, 1, true);
  title.set(new TextEncoder().encode('* synthetic test trajectory'.padEnd(80)), 4);
  record(title);
  const n = new Uint8Array(4);
  new DataView(n.buffer).setInt32(0, atoms, true);
  record(n);
  for (const p of frames) {
    for (let a = 0; a < 3; a++) {
      const axis = new Float32Array(atoms);
      for (let i = 0; i < atoms; i++) axis[i] = p[3 * i + a]!;
      record(new Uint8Array(axis.buffer));
    }
  }
  const total = parts.reduce((s, p) => s + p.byteLength, 0);
  const out = new Uint8Array(total);
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.byteLength;
  }
  return out;
}

const NAMES = ['N', 'CA', 'C', 'O', 'CB', 'HA', 'HB1', 'OG', 'SD', 'H'];
const MASSES = [14.007, 12.011, 12.011, 15.999, 12.011, 1.008, 1.008, 15.999, 32.06, 1.008];
export const SYNTHETIC_ELEMENTS = [7, 6, 6, 8, 6, 1, 1, 8, 16, 1];

/** A PSF with `atoms` atoms, 10 per residue, segments PROA (first half) and PROB. */
export function writePsf(atoms: number): string {
  const lines = ['PSF CMAP', '', '       1 !NTITLE', '* synthetic', '', `${String(atoms).padStart(8)} !NATOM`];
  for (let i = 0; i < atoms; i++) {
    const seg = i < atoms / 2 ? 'PROA' : 'PROB';
    const k = i % 10;
    lines.push(
      `${String(i + 1).padStart(8)} ${seg} ${String(Math.floor(i / 10) + 1).padEnd(4)} ALA  ${NAMES[k]!.padEnd(4)} ${String(k + 1).padStart(4)} ${(0.1).toFixed(6).padStart(14)}${MASSES[k]!.toFixed(4).padStart(14)}           0`,
    );
  }
  lines.push('', '       0 !NBOND: bonds', '');
  return lines.join('\n');
}

/** A multi-model PDB (one MODEL block per frame). */
export function writeMultiModelPdb(frames: Float32Array[], atoms: number): string {
  const lines: string[] = [];
  frames.forEach((p, f) => {
    lines.push(`MODEL     ${String(f + 1).padStart(4)}`);
    for (let i = 0; i < atoms; i++) {
      const k = i % 10;
      const name = NAMES[k]!;
      lines.push(
        'ATOM  ' +
          String(i + 1).padStart(5) +
          ' ' +
          (name.length < 4 ? ` ${name}`.padEnd(4) : name) +
          ' ALA A' +
          String(Math.floor(i / 10) + 1).padStart(4) +
          '    ' +
          p[3 * i]!.toFixed(3).padStart(8) +
          p[3 * i + 1]!.toFixed(3).padStart(8) +
          p[3 * i + 2]!.toFixed(3).padStart(8) +
          '  1.00  0.00          ' +
          (name === 'SD' ? ' S' : name[0]!.padStart(2)),
      );
    }
    lines.push('ENDMDL');
  });
  lines.push('END', '');
  return lines.join('\n');
}

/** A multi-frame GRO (nm, %8.3f), time in the title. */
export function writeGroFrames(frames: Float32Array[], atoms: number): string {
  const lines: string[] = [];
  frames.forEach((p, f) => {
    lines.push(`synthetic t= ${(f * 2).toFixed(5)}`, String(atoms).padStart(5));
    for (let i = 0; i < atoms; i++) {
      lines.push(
        String(Math.floor(i / 10) + 1).padStart(5) +
          'ALA'.padEnd(5) +
          NAMES[i % 10]!.padStart(5) +
          String(i + 1).padStart(5) +
          (p[3 * i]! / 10).toFixed(3).padStart(8) +
          (p[3 * i + 1]! / 10).toFixed(3).padStart(8) +
          (p[3 * i + 2]! / 10).toFixed(3).padStart(8),
      );
    }
    lines.push('   5.00000   5.00000   5.00000');
  });
  return lines.join('\n') + '\n';
}

export function rel(root: string, file: string): string {
  return path.relative(root, file).split(path.sep).join('/');
}
