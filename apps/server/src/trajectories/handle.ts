/**
 * One open trajectory, shared by every session that streams it: the reader (one file handle),
 * the topology, a frame cache (LRU by bytes) fed by demanded reads and by each session's
 * read-ahead, and the quantization box of format 2 frames.
 *
 * Reads run one at a time (the reader is sequential anyway); a demanded frame always goes before
 * queued read-ahead, so one session's prefetching never delays another session's frame.
 */
import type { Structure } from '@vizstream/structure';
import type { Vec3 } from '@vizstream/codec';
import { WeightedLru } from '../lru.ts';
import type { TrajectoryEntry } from './catalog.ts';
import { openFileByteSource, type FileByteSource } from './file-source.ts';
import { openTrajectory, type TrajectoryReader } from './readers.ts';

export interface CachedFrame {
  index: number;
  /** xyz interleaved, Å; shared by every session: never written to. */
  positions: Float32Array;
  /** 3×3 box vectors (Å, rows a, b, c) or null. */
  box: Float64Array | null;
  /** ps, NaN when unknown. */
  time: number;
  /** Data bounding box of the frame (NaN-free atoms only). */
  min: Vec3;
  max: Vec3;
}

export interface HandleLimits {
  /** Frame cache budget of this trajectory, bytes. */
  cacheBytes: number;
  /** Most read-ahead requests waiting at once (older ones are dropped). */
  maxPrefetchQueue: number;
}

interface Pending {
  index: number;
  promise: Promise<CachedFrame>;
  resolve(f: CachedFrame): void;
  reject(e: unknown): void;
  demanded: boolean;
}

/** Margin added around the data box when the quantization box is made or grown. */
export function boxMargin(min: Vec3, max: Vec3): number {
  const extent = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2], 0);
  return Math.max(2, 0.1 * extent);
}

export class TrajectoryHandle {
  refs = 0;
  reads = 0;
  hits = 0;
  prefetched = 0;
  /** Format 2 quantization box: sampled frames' box plus a margin (see open), grows when a frame leaves it. */
  quantMin: Vec3 = [0, 0, 0];
  quantMax: Vec3 = [0, 0, 0];
  /** Bumped whenever the quantization box grows (sessions then start a new key frame). */
  boxVersion = 0;
  firstBox: Float64Array | null = null;
  private readonly cache: WeightedLru<number, CachedFrame>;
  private readonly pending = new Map<number, Pending>();
  private demandQueue: Pending[] = [];
  private prefetchQueue: Pending[] = [];
  private reading = false;
  private closed = false;
  lingerTimer: NodeJS.Timeout | null = null;

  private constructor(
    readonly entry: TrajectoryEntry,
    readonly topology: Structure,
    private readonly reader: TrajectoryReader,
    private readonly source: FileByteSource,
    readonly limits: HandleLimits,
  ) {
    this.cache = new WeightedLru(limits.cacheBytes, 100_000);
  }

  static async open(entry: TrajectoryEntry, topology: Structure, limits: HandleLimits): Promise<TrajectoryHandle> {
    const source = await openFileByteSource(entry.trajectoryFile);
    try {
      const name = entry.trajectoryFile.slice(entry.trajectoryFile.lastIndexOf('/') + 1);
      const reader = await openTrajectory(source, name, { atomCount: topology.atomCount });
      if (reader.frameCount < 1) throw new Error(`${name}: no complete frame`);
      const h = new TrajectoryHandle(entry, topology, reader, source, limits);
      // Quantization box: frames sampled across the trajectory (first, quartiles, last), plus a
      // margin, so that few trajectories ever need to grow it (each growth costs a key frame).
      const n = reader.frameCount;
      const samples = [...new Set([0, Math.floor(n / 4), Math.floor(n / 2), Math.floor((3 * n) / 4), n - 1])];
      const min: Vec3 = [Infinity, Infinity, Infinity];
      const max: Vec3 = [-Infinity, -Infinity, -Infinity];
      for (const i of samples) {
        const f = await h.frame(i);
        if (i === 0) h.firstBox = f.box;
        for (let a = 0; a < 3; a++) {
          min[a] = Math.min(min[a]!, f.min[a]!);
          max[a] = Math.max(max[a]!, f.max[a]!);
        }
      }
      const m = boxMargin(min, max);
      h.quantMin = [min[0] - m, min[1] - m, min[2] - m];
      h.quantMax = [max[0] + m, max[1] + m, max[2] + m];
      return h;
    } catch (err) {
      await source.close().catch(() => undefined);
      throw err;
    }
  }

  get atomCount(): number {
    return this.reader.atomCount;
  }
  get frameCount(): number {
    return this.reader.frameCount;
  }
  get timestep(): number | undefined {
    return this.reader.timestep;
  }
  get isClosed(): boolean {
    return this.closed;
  }

  /** Grows the quantization box so that it holds `f` (with a margin); true when it grew. */
  fitBox(f: CachedFrame): boolean {
    const lo = this.quantMin;
    const hi = this.quantMax;
    if (f.min[0] >= lo[0] && f.min[1] >= lo[1] && f.min[2] >= lo[2] && f.max[0] <= hi[0] && f.max[1] <= hi[1] && f.max[2] <= hi[2]) return false;
    const min: Vec3 = [Math.min(lo[0], f.min[0]), Math.min(lo[1], f.min[1]), Math.min(lo[2], f.min[2])];
    const max: Vec3 = [Math.max(hi[0], f.max[0]), Math.max(hi[1], f.max[1]), Math.max(hi[2], f.max[2])];
    const m = boxMargin(min, max);
    this.quantMin = [min[0] - m, min[1] - m, min[2] - m];
    this.quantMax = [max[0] + m, max[1] + m, max[2] + m];
    this.boxVersion++;
    return true;
  }

  /** The frame, from the cache or read now (ahead of any queued read-ahead). */
  frame(index: number): Promise<CachedFrame> {
    if (this.closed) return Promise.reject(new Error(`${this.entry.id}: trajectory closed`));
    const hit = this.cache.get(index);
    if (hit !== undefined) {
      this.hits++;
      return Promise.resolve(hit);
    }
    const p = this.pending.get(index);
    if (p !== undefined) {
      if (!p.demanded) {
        p.demanded = true;
        this.prefetchQueue = this.prefetchQueue.filter((q) => q !== p);
        this.demandQueue.push(p);
      }
      return p.promise;
    }
    const np = this.enqueue(index, true);
    this.pump();
    return np.promise;
  }

  /** Queues read-ahead of these frames (those not cached or already pending). */
  prefetch(indices: readonly number[]): void {
    if (this.closed) return;
    for (const i of indices) {
      if (i < 0 || i >= this.frameCount || this.cache.has(i) || this.pending.has(i)) continue;
      const p = this.enqueue(i, false);
      p.promise.catch(() => undefined); // a failed read-ahead is reported when (if) the frame is demanded
    }
    while (this.prefetchQueue.length > this.limits.maxPrefetchQueue) {
      const dropped = this.prefetchQueue.shift()!;
      this.pending.delete(dropped.index);
      dropped.reject(new Error('read-ahead dropped'));
    }
    this.pump();
  }

  private enqueue(index: number, demanded: boolean): Pending {
    let resolve!: (f: CachedFrame) => void;
    let reject!: (e: unknown) => void;
    const promise = new Promise<CachedFrame>((res, rej) => {
      resolve = res;
      reject = rej;
    });
    const p: Pending = { index, promise, resolve, reject, demanded };
    this.pending.set(index, p);
    (demanded ? this.demandQueue : this.prefetchQueue).push(p);
    return p;
  }

  private pump(): void {
    if (this.reading || this.closed) return;
    const p = this.demandQueue.shift() ?? this.prefetchQueue.shift();
    if (p === undefined) return;
    this.reading = true;
    this.read(p.index).then(
      (f) => {
        this.reading = false;
        this.pending.delete(p.index);
        if (!p.demanded) this.prefetched++;
        if (!this.closed) this.cache.set(p.index, f, f.positions.byteLength + (f.box?.byteLength ?? 0) + 128);
        p.resolve(f);
        this.pump();
      },
      (err) => {
        this.reading = false;
        this.pending.delete(p.index);
        p.reject(err);
        this.pump();
      },
    );
  }

  private async read(index: number): Promise<CachedFrame> {
    this.reads++;
    const f = await this.reader.readFrame(index);
    const pos = f.positions;
    const { min, max } = f.bounds ?? positionBounds(pos);
    const time = f.time ?? (this.reader.timestep !== undefined ? index * this.reader.timestep : NaN);
    return { index, positions: pos, box: f.box, time, min, max };
  }

  stats(): { id: string; refs: number; cachedFrames: number; cacheBytes: number; reads: number; hits: number; prefetched: number; pending: number } {
    return {
      id: this.entry.id,
      refs: this.refs,
      cachedFrames: this.cache.size,
      cacheBytes: this.cache.weight,
      reads: this.reads,
      hits: this.hits,
      prefetched: this.prefetched,
      pending: this.pending.size,
    };
  }

  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    if (this.lingerTimer !== null) clearTimeout(this.lingerTimer);
    this.lingerTimer = null;
    const err = new Error(`${this.entry.id}: trajectory closed`);
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
    this.demandQueue = [];
    this.prefetchQueue = [];
    this.cache.clear();
    // Let a read in progress finish before the file handle goes.
    const deadline = Date.now() + 5000;
    while (this.reading && Date.now() < deadline) await new Promise((r) => setTimeout(r, 5));
    this.reader.close?.();
    await this.source.close().catch(() => undefined);
  }
}

/**
 * Per-axis min and max of interleaved xyz, NaN ignored; an axis with no number (none, or only
 * NaN) gets 0..0, for readers that give no bounds of their own (TrajectoryFrame.bounds). A plain
 * function, not inline in the async read, which V8 optimizes less.
 */
export function positionBounds(pos: Float32Array): { min: Vec3; max: Vec3 } {
  const min: Vec3 = [0, 0, 0];
  const max: Vec3 = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const [lo, hi] = axisRange(pos, a);
    if (lo <= hi) {
      min[a] = lo;
      max[a] = hi;
    }
  }
  return { min, max };
}

/**
 * [min, max] of pos[a], pos[a + 3], ... (NaN skipped; [Infinity, -Infinity] when none). One axis
 * per pass with Math.min / Math.max, which V8 compiles without branches: on coordinates in no
 * particular order ~5 ms at 959 k atoms where compare-and-assign over the three axes took ~13.
 */
function axisRange(pos: Float32Array, a: number): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  const n = pos.length;
  for (let i = a; i < n; i += 3) {
    const v = pos[i]!;
    if (v === v) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  }
  return [lo, hi];
}
