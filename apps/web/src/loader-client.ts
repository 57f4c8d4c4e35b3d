/**
 * Main-thread side of the load worker: one request = one promise. Loads are numbered; a newer
 * load cancels the older ones in the worker and their promises reject with a LoadSuperseded.
 */
import type { ColorScheme } from './view-state.ts';
import type {
  ColorsReply,
  GridPairsReply,
  GridSource,
  LoadedReply,
  ProgressReply,
  WorkerReply,
  WorkerRequest,
} from './worker-protocol.ts';

export class LoadError extends Error {
  constructor(message: string, readonly status: number | null) {
    super(message);
    this.name = 'LoadError';
  }
}

export class LoadSuperseded extends Error {
  constructor() {
    super('load superseded by a newer one');
    this.name = 'LoadSuperseded';
  }
}

interface PendingLoad {
  resolve: (r: LoadedReply) => void;
  reject: (e: Error) => void;
  onProgress: (p: ProgressReply) => void;
  onPairs: ((p: GridPairsReply) => void) | undefined;
}

interface PendingRecolor {
  seq: number;
  resolve: (r: ColorsReply) => void;
  reject: (e: Error) => void;
}

export interface LoadOptions {
  url: string;
  color: ColorScheme;
  grid: GridSource;
  density?: number;
  assign?: 'bbox' | 'sphere';
}

export class LoaderClient {
  private readonly worker: Worker;
  private seq = 0;
  private readonly loads = new Map<number, PendingLoad>();
  private readonly recolors: PendingRecolor[] = [];

  constructor() {
    this.worker = new Worker(new URL('./load-worker.ts', import.meta.url), { type: 'module', name: 'vizstream-load' });
    this.worker.onmessage = (ev: MessageEvent<WorkerReply>) => this.onReply(ev.data);
    this.worker.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.failAll(new LoadError(`Load worker failed: ${ev.message || 'script error'}`, null));
    };
    this.worker.onmessageerror = () => this.failAll(new LoadError('Load worker sent an unreadable message', null));
  }

  /** `onPairs`: a client-side grid's sphere pairs, ahead of the 'loaded' reply (GridPairsReply). */
  load(opts: LoadOptions, onProgress: (p: ProgressReply) => void, onPairs?: (p: GridPairsReply) => void): { seq: number; promise: Promise<LoadedReply> } {
    const seq = ++this.seq;
    for (const [s, p] of this.loads) {
      p.reject(new LoadSuperseded());
      this.loads.delete(s);
    }
    const promise = new Promise<LoadedReply>((resolve, reject) => {
      this.loads.set(seq, { resolve, reject, onProgress, onPairs });
    });
    this.send({ type: 'load', seq, url: new URL(opts.url, location.href).href, color: opts.color, grid: opts.grid, ...(opts.density !== undefined ? { density: opts.density } : {}), ...(opts.assign !== undefined ? { assign: opts.assign } : {}) });
    return { seq, promise };
  }

  recolor(seq: number, color: ColorScheme): Promise<ColorsReply> {
    return new Promise<ColorsReply>((resolve, reject) => {
      this.recolors.push({ seq, resolve, reject });
      this.send({ type: 'recolor', seq, color });
    });
  }

  /** Tell the worker which load is on screen so it can drop the others' attributes. */
  commit(seq: number): void {
    this.send({ type: 'commit', seq });
  }

  cancel(seq: number): void {
    const p = this.loads.get(seq);
    if (p) {
      this.loads.delete(seq);
      p.reject(new LoadSuperseded());
    }
    this.send({ type: 'cancel', seq });
  }

  dispose(): void {
    this.failAll(new LoadError('loader disposed', null));
    this.worker.terminate();
  }

  private send(msg: WorkerRequest): void {
    this.worker.postMessage(msg);
  }

  private failAll(e: Error): void {
    for (const p of this.loads.values()) p.reject(e);
    this.loads.clear();
    for (const r of this.recolors.splice(0)) r.reject(e);
  }

  private onReply(msg: WorkerReply): void {
    switch (msg.type) {
      case 'progress':
        this.loads.get(msg.seq)?.onProgress(msg);
        break;
      case 'grid-pairs':
        this.loads.get(msg.seq)?.onPairs?.(msg);
        break;
      case 'loaded': {
        const p = this.loads.get(msg.seq);
        if (p) {
          this.loads.delete(msg.seq);
          p.resolve(msg);
        }
        break;
      }
      case 'colors': {
        const r = this.recolors.shift();
        r?.resolve(msg);
        break;
      }
      case 'error': {
        if (msg.recolor) {
          this.recolors.shift()?.reject(new LoadError(msg.message, msg.status));
          break;
        }
        const p = this.loads.get(msg.seq);
        if (p) {
          this.loads.delete(msg.seq);
          p.reject(new LoadError(msg.message, msg.status));
        }
        break;
      }
    }
  }
}
