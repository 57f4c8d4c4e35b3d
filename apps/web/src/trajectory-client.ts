/**
 * Main-thread side of the trajectory worker: numbers sessions, forwards requests and hands each
 * reply of the current session to the listener (replies of a closed session are dropped).
 */
import { trajectorySocketUrl } from './api.ts';
import type {
  AtomsReply,
  DecodeBenchReply,
  FrameReply,
  OpenedReply,
  TrajectoryCodecOptions,
  StreamTransport,
  TrajectoryFormat,
  TrajectoryWorkerReply,
  TrajectoryWorkerRequest,
} from './trajectory-protocol.ts';
import type { ColorScheme } from './view-state.ts';

export interface TrajectoryListener {
  opened(r: OpenedReply): void;
  atoms(r: AtomsReply): void;
  frame(r: FrameReply): void;
  error(message: string): void;
  closed(reason: string): void;
}

export interface TrajectoryOpenOptions {
  trajectory: string;
  /** Topology file name instead of the server's pairing. */
  topology?: string;
  format: TrajectoryFormat;
  codec: TrajectoryCodecOptions;
  color: ColorScheme;
}

export class TrajectoryClient {
  private readonly worker: Worker;
  private session = 0;
  private open_ = false;
  private benchId = 0;
  private readonly benches = new Map<number, (r: DecodeBenchReply) => void>();

  constructor(private readonly listener: TrajectoryListener) {
    this.worker = new Worker(new URL('./trajectory-worker.ts', import.meta.url), { type: 'module', name: 'vizstream-trajectory' });
    this.worker.onmessage = (ev: MessageEvent<TrajectoryWorkerReply>) => this.onReply(ev.data);
    this.worker.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.listener.error(`Trajectory worker failed: ${ev.message || 'script error'}`);
    };
    this.worker.onmessageerror = () => this.listener.error('Trajectory worker sent an unreadable message');
  }

  get isOpen(): boolean {
    return this.open_;
  }

  /** Opens a new session (closing the previous one); returns its number. */
  open(o: TrajectoryOpenOptions): number {
    const session = ++this.session;
    this.open_ = true;
    this.send({
      type: 'open',
      session,
      url: trajectorySocketUrl(),
      trajectory: o.trajectory,
      ...(o.topology !== undefined ? { topology: o.topology } : {}),
      format: o.format,
      codec: o.codec,
      color: o.color,
    });
    return session;
  }

  /** Ask for frame `index` (one frame in flight at a time: the player's flow control). */
  requestFrame(index: number): void {
    if (this.open_) this.send({ type: 'frame', session: this.session, index });
  }

  /** Wire speed: the worker keeps up to `window` requests in flight from frame `from` on. */
  stream(o: { from: number; frames: number; loop: boolean; window: number; fps: number; transport: StreamTransport }): void {
    if (this.open_) this.send({ type: 'stream', session: this.session, ...o });
  }

  stopStream(): void {
    if (this.open_) this.send({ type: 'stop', session: this.session });
  }

  /** A stream frame is on the GPU: its request leaves the worker's window. */
  uploaded(index: number): void {
    if (this.open_) this.send({ type: 'uploaded', session: this.session, index });
  }

  rate(fps: number, realtime: boolean): void {
    if (this.open_) this.send({ type: 'rate', session: this.session, fps, realtime });
  }

  close(): void {
    if (!this.open_) return;
    this.open_ = false;
    this.send({ type: 'close', session: this.session });
  }

  /** Benchmarks: decode `messages` in the trajectory worker `passes` times (DecodeBenchRequest). */
  decodeBench(messages: ArrayBuffer[], passes: number, reuse: boolean, backend: 'auto' | 'wasm' | 'js' = 'auto'): Promise<DecodeBenchReply> {
    const id = ++this.benchId;
    return new Promise((resolve) => {
      this.benches.set(id, resolve);
      this.send({ type: 'decode-bench', session: this.session, id, messages, passes, reuse, backend });
    });
  }

  dispose(): void {
    this.close();
    this.worker.terminate();
  }

  private send(msg: TrajectoryWorkerRequest): void {
    this.worker.postMessage(msg);
  }

  private onReply(msg: TrajectoryWorkerReply): void {
    if (msg.type === 'decode-bench') {
      const done = this.benches.get(msg.id);
      this.benches.delete(msg.id);
      done?.(msg);
      return;
    }
    if (msg.session !== this.session) return;
    switch (msg.type) {
      case 'opened':
        this.listener.opened(msg);
        break;
      case 'atoms':
        this.listener.atoms(msg);
        break;
      case 'frame':
        if (this.open_) this.listener.frame(msg);
        break;
      case 'error':
        this.listener.error(msg.message);
        break;
      case 'closed':
        if (!this.open_) return;
        this.open_ = false;
        this.listener.closed(msg.reason);
        break;
    }
  }
}
