/**
 * The `/ws/trajectory` WebSocket endpoint, on the same HTTP server as the API. One connection
 * holds at most one session at a time; its control messages are handled in the order they
 * arrive. Invalid messages get `{"op":"error"}` replies; the socket and the server stay up.
 * Upgrades to other paths are left to other listeners (Vite's HMR in `dev`), or refused with 404
 * when there are none.
 */
import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { WebSocketServer, type RawData, type WebSocket } from 'ws';
import { HttpError, oneLine } from '../http-error.ts';
import { parseClientMessage, ProtocolError, type ClientMessage, type OpenRequest } from './protocol.ts';
import { Session } from './session.ts';
import type { TrajectoryService } from './service.ts';

export const TRAJECTORY_WS_PATH = '/ws/trajectory';

/** Control messages a connection holds while an earlier one (an open) is still in progress. */
const MAX_PENDING_MESSAGES = 256;

export interface TrajectorySockets {
  readonly wss: WebSocketServer;
  /** Live connections. */
  readonly connections: ReadonlySet<Connection>;
  close(): Promise<void>;
}

function describeFailure(err: unknown): string {
  if (err instanceof ProtocolError || err instanceof HttpError) return err.message;
  return oneLine(err instanceof Error ? err.message : String(err));
}

export class Connection {
  private session: Session | null = null;
  private chain: Promise<void> = Promise.resolve();
  private pending = 0;
  private disposed = false;
  alive = true;

  constructor(
    readonly ws: WebSocket,
    private readonly service: TrajectoryService,
    private readonly onDispose: (c: Connection) => void,
  ) {
    ws.on('message', (data: RawData, isBinary: boolean) => this.onMessage(data, isBinary));
    ws.on('close', () => this.dispose());
    ws.on('error', () => this.dispose());
    ws.on('pong', () => {
      this.alive = true;
    });
  }

  get currentSession(): Session | null {
    return this.session;
  }

  private reply(obj: Record<string, unknown>): void {
    if (this.ws.readyState !== 1) return;
    if (this.ws.bufferedAmount > this.service.options.maxBufferedBytes) {
      // Not reading and still sending: drop the client rather than queue without bound.
      this.ws.terminate();
      return;
    }
    this.ws.send(JSON.stringify(obj));
  }

  private error(message: string, request?: string): void {
    this.reply(request === undefined ? { op: 'error', message } : { op: 'error', request, message });
  }

  private onMessage(data: RawData, isBinary: boolean): void {
    if (this.disposed) return;
    if (isBinary) {
      this.error('binary messages are not accepted: send JSON control messages');
      return;
    }
    const text = Array.isArray(data) ? Buffer.concat(data).toString('utf8') : Buffer.from(data as ArrayBuffer).toString('utf8');
    let m: ClientMessage;
    try {
      m = parseClientMessage(text);
    } catch (err) {
      this.error(describeFailure(err), err instanceof ProtocolError ? err.request : undefined);
      return;
    }
    if (this.pending >= MAX_PENDING_MESSAGES) {
      this.error(`too many messages waiting (limit ${MAX_PENDING_MESSAGES})`, m.op);
      return;
    }
    this.pending++;
    this.chain = this.chain
      .then(() => this.dispatch(m))
      .catch((err) => this.error(describeFailure(err), m.op))
      .finally(() => {
        this.pending--;
      });
  }

  private async dispatch(m: ClientMessage): Promise<void> {
    if (this.disposed) return;
    switch (m.op) {
      case 'open':
        await this.open(m);
        return;
      case 'close':
        if (this.session === null) throw new ProtocolError('close: no trajectory is open', 'close');
        this.session.close();
        this.session = null;
        this.reply({ op: 'closed' });
        return;
      case 'rate':
        this.need(m.op).setRate(m.fps, m.realtime);
        return;
      default:
        this.need(m.op).enqueue(m);
    }
  }

  private need(op: string): Session {
    if (this.session === null || this.session.isClosed) throw new ProtocolError(`${op}: no trajectory is open (send {"op":"open"} first)`, op);
    return this.session;
  }

  private async open(m: OpenRequest): Promise<void> {
    // A new open replaces the current session.
    this.session?.close();
    this.session = null;
    const handle = await this.service.acquire(m.trajectory, m.topology);
    if (this.disposed) {
      this.service.release(handle);
      return;
    }
    let session: Session;
    try {
      session = new Session(this.ws, handle, m, this.service);
    } catch (err) {
      this.service.release(handle);
      throw err;
    }
    try {
      await session.start();
    } catch (err) {
      session.close();
      throw err;
    }
    if (this.disposed) {
      session.close();
      return;
    }
    this.session = session;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.session?.close();
    this.session = null;
    this.onDispose(this);
  }
}

/** Serves `/ws/trajectory` on `server` (upgrade requests to that path). */
export function attachTrajectorySockets(server: Server, service: TrajectoryService): TrajectorySockets {
  const wss = new WebSocketServer({ noServer: true, maxPayload: service.options.maxMessageBytes, perMessageDeflate: false });
  const connections = new Set<Connection>();

  const onUpgrade = (req: IncomingMessage, socket: Duplex, head: Buffer): void => {
    const url = req.url ?? '';
    const q = url.indexOf('?');
    const pathname = q >= 0 ? url.slice(0, q) : url;
    if (pathname !== TRAJECTORY_WS_PATH) {
      // Someone else's upgrade (Vite HMR); refuse it only when nobody else listens.
      if (server.listenerCount('upgrade') <= 1) {
        socket.end('HTTP/1.1 404 Not Found\r\nConnection: close\r\nContent-Length: 0\r\n\r\n');
      }
      return;
    }
    wss.handleUpgrade(req, socket, head, (ws) => wss.emit('connection', ws, req));
  };

  wss.on('connection', (ws: WebSocket) => {
    connections.add(new Connection(ws, service, (c) => connections.delete(c)));
  });
  wss.on('error', (err) => service.log(`vizstream: websocket server: ${err.message}`));
  server.on('upgrade', onUpgrade);

  let ping: NodeJS.Timeout | null = null;
  if (service.options.pingIntervalMs > 0) {
    ping = setInterval(() => {
      for (const c of connections) {
        if (!c.alive) {
          c.ws.terminate();
          continue;
        }
        c.alive = false;
        c.ws.ping();
      }
    }, service.options.pingIntervalMs);
    ping.unref();
  }

  let closing: Promise<void> | null = null;
  const close = (): Promise<void> => {
    if (closing !== null) return closing;
    if (ping !== null) clearInterval(ping);
    server.off('upgrade', onUpgrade);
    for (const c of connections) {
      c.dispose();
      c.ws.terminate();
    }
    closing = new Promise<void>((resolve) => wss.close(() => resolve())).then(() => service.close());
    return closing;
  };
  // server.close() waits for every socket, upgraded ones included: end the WebSockets first.
  const serverClose = server.close.bind(server);
  server.close = ((cb?: (err?: Error) => void) => {
    void close();
    return serverClose(cb);
  }) as Server['close'];
  return { wss, connections, close };
}
