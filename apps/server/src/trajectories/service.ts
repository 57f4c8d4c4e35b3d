/**
 * The trajectory side of the server: the catalog (pairs under the data roots), the topology cache,
 * the open trajectories shared by sessions (reference counted, closed when idle), and the live
 * sessions (for stats and shutdown).
 */
import { HttpError } from '../http-error.ts';
import { TrajectoryCatalog, DEFAULT_CATALOG_LIMITS, unknownTrajectory, type TrajectoryListing } from './catalog.ts';
import { TrajectoryHandle } from './handle.ts';
import { TopologyCache } from './topology.ts';

export interface TrajectoryOptions {
  /** Frame cache budget per open trajectory, bytes (default 256 MiB). */
  cacheBytes: number;
  /** Frames each session reads ahead of its cursor (default 4). */
  prefetch: number;
  /** A session stops sending while `ws.bufferedAmount` is above this (default 4 MiB)... */
  highWaterBytes: number;
  /** ...and resumes once it is at or below this (default 1 MiB). */
  lowWaterBytes: number;
  /** A socket whose unsent data passes this is closed (1008): the client is not reading (default 64 MiB). */
  maxBufferedBytes: number;
  /** Largest client message (ws `maxPayload`); larger ones close the socket with 1009 (default 64 KiB). */
  maxMessageBytes: number;
  /** Frame requests a session queues at most; more get an error reply (default 64). */
  maxQueuedRequests: number;
  /** A trajectory no session uses is closed after this long (default 30 s; 0 = at once). */
  idleCloseMs: number;
  /** WebSocket ping interval; a client that misses a pong is dropped (default 30 s; 0 = off). */
  pingIntervalMs: number;
  /** How often a paused session checks `bufferedAmount` (default 10 ms). */
  drainPollMs: number;
  /** Topology cache budget, atoms (default 20 M). */
  topologyCacheAtoms: number;
}

export const TRAJECTORY_DEFAULTS: TrajectoryOptions = {
  cacheBytes: 256 * 1024 * 1024,
  prefetch: 4,
  highWaterBytes: 4 * 1024 * 1024,
  lowWaterBytes: 1024 * 1024,
  maxBufferedBytes: 64 * 1024 * 1024,
  maxMessageBytes: 64 * 1024,
  maxQueuedRequests: 64,
  idleCloseMs: 30_000,
  pingIntervalMs: 30_000,
  drainPollMs: 10,
  topologyCacheAtoms: 20_000_000,
};

/** What a session reports in `stats()`. */
export interface SessionStats {
  trajectory: string;
  format: number;
  cursor: number;
  sent: number;
  skipped: number;
  bytesSent: number;
  queued: number;
  paused: boolean;
  bufferedAmount: number;
}

export interface SessionLike {
  stats(): SessionStats;
  close(reason?: string): void;
}

export class TrajectoryService {
  readonly options: TrajectoryOptions;
  readonly topologies: TopologyCache;
  readonly catalog: TrajectoryCatalog;
  readonly sessions = new Set<SessionLike>();
  private readonly handles = new Map<string, Promise<TrajectoryHandle>>();
  private closed = false;

  constructor(
    dataRoots: readonly string[],
    options: Partial<TrajectoryOptions> = {},
    readonly log: (line: string) => void = (line) => console.error(line),
  ) {
    this.options = { ...TRAJECTORY_DEFAULTS, ...options };
    if (!(this.options.lowWaterBytes <= this.options.highWaterBytes)) this.options.lowWaterBytes = this.options.highWaterBytes;
    this.topologies = new TopologyCache(this.options.topologyCacheAtoms);
    this.catalog = new TrajectoryCatalog(dataRoots, this.topologies, DEFAULT_CATALOG_LIMITS, log);
  }

  list(): Promise<TrajectoryListing[]> {
    return this.catalog.list();
  }

  /**
   * The open trajectory for an id, with one more reference (pair with `release`); `topology`
   * names another topology than the catalog's pairing (TrajectoryCatalog.withTopology).
   */
  async acquire(id: string, topology: string | null = null): Promise<TrajectoryHandle> {
    if (this.closed) throw new HttpError(503, 'server is shutting down');
    const paired = await this.catalog.resolve(id);
    if (paired === null) throw unknownTrajectory(id);
    const entry = topology === null ? paired : await this.catalog.withTopology(paired, topology);
    const key = `${entry.trajectoryKey}\n${entry.topologyKey}`;
    for (let attempt = 0; attempt < 3; attempt++) {
      let p = this.handles.get(key);
      if (p === undefined) {
        p = (async () => {
          const topology = await this.topologies.load(entry.topologyFile, entry.topology.slice(entry.topology.lastIndexOf('/') + 1), entry.topologyKey);
          return TrajectoryHandle.open(entry, topology, { cacheBytes: this.options.cacheBytes, maxPrefetchQueue: 64 });
        })();
        this.handles.set(key, p);
        p.catch(() => {
          if (this.handles.get(key) === p) this.handles.delete(key);
        });
      }
      const h = await p;
      if (h.isClosed) {
        if (this.handles.get(key) === p) this.handles.delete(key);
        continue;
      }
      if (h.lingerTimer !== null) {
        clearTimeout(h.lingerTimer);
        h.lingerTimer = null;
      }
      h.refs++;
      return h;
    }
    throw new Error(`${id}: could not open the trajectory`);
  }

  release(h: TrajectoryHandle): void {
    h.refs = Math.max(0, h.refs - 1);
    if (h.refs > 0 || h.isClosed) return;
    const key = `${h.entry.trajectoryKey}\n${h.entry.topologyKey}`;
    const drop = (): void => {
      h.lingerTimer = null;
      if (h.refs > 0) return;
      this.handles.delete(key);
      void h.close();
    };
    if (this.options.idleCloseMs <= 0 || this.closed) drop();
    else {
      h.lingerTimer = setTimeout(drop, this.options.idleCloseMs);
      h.lingerTimer.unref();
    }
  }

  async stats(): Promise<{ sessions: SessionStats[]; trajectories: ReturnType<TrajectoryHandle['stats']>[] }> {
    const trajectories: ReturnType<TrajectoryHandle['stats']>[] = [];
    for (const p of this.handles.values()) {
      const h = await p.catch(() => null);
      if (h !== null && !h.isClosed) trajectories.push(h.stats());
    }
    return { sessions: [...this.sessions].map((s) => s.stats()), trajectories };
  }

  async close(): Promise<void> {
    this.closed = true;
    for (const s of [...this.sessions]) s.close('server shutting down');
    const all = [...this.handles.values()];
    this.handles.clear();
    await Promise.all(all.map((p) => p.then((h) => h.close(), () => undefined)));
  }
}
