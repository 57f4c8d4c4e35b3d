/**
 * One client's stream of one trajectory (thesis §5.2 flow control): the client asks for each frame
 * (`next` once it has issued the draw call of the current one, or `frame` N), so it is never
 * flooded and no frame is skipped unless it asked to keep real-time pace (`rate` with
 * `realtime`). Requests are served one at a time, in order:
 *
 * * before a frame is sent, the session waits while `ws.bufferedAmount` is above the high-water
 *   mark (paused; it resumes at the low-water mark), so a slow client costs one frame of buffer,
 *   not an unbounded queue; other sessions are never blocked by it (they share only the frame
 *   cache and the reader, where demanded reads go first);
 * * format 2 frames go through a per-session `FrameEncoder` (delta chains against the previous
 *   frame *this client* received, a key frame every keyInterval frames); a jump (seek, `frame` N,
 *   a real-time skip, a loop) gives a fresh key frame, so the client never needs frames it did not
 *   get;
 * * after each frame the next `prefetch` frames are read ahead into the shared cache.
 */
import { FrameEncoder, encodeAtomTable, encodeFrame1, ensureSnappy, float32ErrorBound, quantizationStep } from '@vizstream/codec';
import { colorAtoms } from '@vizstream/structure';
import { gatherAttributes } from '../atom-attributes.ts';
import type { CachedFrame, TrajectoryHandle } from './handle.ts';
import { ProtocolError, type OpenRequest } from './protocol.ts';
import type { SessionLike, SessionStats, TrajectoryOptions } from './service.ts';

export type FrameRequest = { op: 'frame'; index: number } | { op: 'next' } | { op: 'seek'; index: number };

/**
 * Where a session's messages go: the `ws` WebSocket of `/ws/trajectory`, or the chunked HTTP
 * response of `/api/trajectory-frames` (frame-stream.ts), which frames each message the same way.
 */
export interface FrameSink {
  /** 1 while messages can be sent (WebSocket.OPEN). */
  readonly readyState: number;
  /** Bytes queued and not yet handed to the network. */
  readonly bufferedAmount: number;
  send(data: string): void;
  send(data: Uint8Array, opts: { binary: boolean }): void;
}

export interface SessionOptions {
  /** Send the atom table after `opened` (default true; a frame stream beside a socket session already has it). */
  atomTable?: boolean;
}

export interface SessionHost {
  options: TrajectoryOptions;
  release(h: TrajectoryHandle): void;
  sessions: Set<SessionLike>;
}

/** `ws.readyState` of an open socket (WebSocket.OPEN). */
const OPEN = 1;

export class Session implements SessionLike {
  private queue: FrameRequest[] = [];
  private busy = false;
  private closed = false;
  private paused = false;
  private cursor = 0;
  private fps = 0;
  private realtime = false;
  /** Real-time playback clock: frame `index` was due at time `t` (ms, performance.now()). */
  private anchor: { t: number; index: number } | null = null;
  private lastSentAt = -Infinity;
  private encoder: FrameEncoder | null = null;
  private encoderBoxVersion = -1;
  private timer: NodeJS.Timeout | null = null;
  private wake: (() => void) | null = null;
  private readonly attrs: ReturnType<typeof gatherAttributes>;
  private readonly rgba: Uint8Array;
  private rgb: Uint8Array | null = null;
  /** errorBound in effect for the current encoder (null: the u16 step of the box). */
  private errorBound: number | null = null;
  sent = 0;
  skipped = 0;
  bytesSent = 0;

  constructor(
    private readonly ws: FrameSink,
    readonly handle: TrajectoryHandle,
    readonly request: OpenRequest,
    private readonly host: SessionHost,
    private readonly sessionOptions: SessionOptions = {},
  ) {
    const attrs = gatherAttributes(handle.topology);
    this.attrs = attrs;
    this.rgba = colorAtoms(request.color, { element: attrs.element, chainIndex: attrs.chainIndex, residueKind: attrs.residueKind, bFactor: attrs.bFactor });
    host.sessions.add(this);
  }

  /** Sends the `opened` reply and (unless SessionOptions.atomTable is false) the atom table. */
  async start(): Promise<void> {
    const h = this.handle;
    const r = this.request;
    if (r.codec.snappy) await ensureSnappy();
    this.errorBound = this.effectiveErrorBound();
    const format2 = r.format === 2;
    const keyInterval = format2 && r.codec.delta ? r.codec.keyInterval : 0;
    this.sendJson({
      op: 'opened',
      trajectory: h.entry.id,
      topology: h.entry.topology,
      atoms: h.atomCount,
      frames: h.frameCount,
      timestep: h.timestep ?? null,
      box: h.firstBox === null ? null : Array.from(h.firstBox),
      format: r.format,
      codec: { delta: format2 && r.codec.delta, snappy: r.codec.snappy, keyInterval, errorBound: format2 ? this.errorBound : null, pack: format2 ? r.codec.pack : 'varint' },
      color: r.color,
      loop: r.loop,
      bboxMin: h.quantMin,
      bboxMax: h.quantMax,
    });
    if (this.sessionOptions.atomTable !== false) this.sendAtomTable(keyInterval);
    h.prefetch(this.ahead(0));
  }

  private sendAtomTable(keyInterval: number): void {
    const h = this.handle;
    const attrs = this.attrs;
    this.sendBinary(
      encodeAtomTable({
        name: h.entry.id,
        atomCount: h.atomCount,
        frameCount: h.frameCount,
        keyInterval,
        bboxMin: h.quantMin,
        bboxMax: h.quantMax,
        radii: attrs.radii,
        colors: this.rgba,
        element: attrs.element,
        chainIndex: attrs.chainIndex,
        chainIds: h.topology.authChainIds,
      }),
    );
  }

  get isClosed(): boolean {
    return this.closed;
  }

  enqueue(req: FrameRequest): void {
    if (this.closed) return;
    if (this.queue.length >= this.host.options.maxQueuedRequests) {
      throw new ProtocolError(`${this.queue.length} requests already queued (limit ${this.host.options.maxQueuedRequests}): wait for frames before asking for more`, req.op);
    }
    this.queue.push(req);
    if (!this.busy) void this.run();
  }

  setRate(fps: number, realtime: boolean): void {
    this.fps = fps;
    this.realtime = realtime && fps > 0;
    this.anchor = null;
    this.interruptSleep();
  }

  stats(): SessionStats {
    return {
      trajectory: this.handle.entry.id,
      format: this.request.format,
      cursor: this.cursor,
      sent: this.sent,
      skipped: this.skipped,
      bytesSent: this.bytesSent,
      queued: this.queue.length,
      paused: this.paused,
      bufferedAmount: this.ws.bufferedAmount,
    };
  }

  /** Stops the session: timers cleared, queue dropped, the trajectory reference released. */
  close(): void {
    if (this.closed) return;
    this.closed = true;
    this.queue = [];
    this.interruptSleep();
    this.host.sessions.delete(this);
    this.host.release(this.handle);
  }

  private async run(): Promise<void> {
    this.busy = true;
    try {
      while (!this.closed && this.queue.length > 0) {
        const req = this.queue.shift()!;
        try {
          await this.process(req);
        } catch (err) {
          if (this.closed) break;
          const message = err instanceof Error ? err.message : String(err);
          this.sendJson({ op: 'error', request: req.op, message: message.replace(/\s*[\r\n]+\s*/g, ' ') });
        }
      }
    } finally {
      this.busy = false;
    }
  }

  private checkIndex(op: string, index: number): void {
    const n = this.handle.frameCount;
    if (index >= n) throw new ProtocolError(`${op}: index ${index} out of range (the trajectory has ${n} frames, 0..${n - 1})`, op);
  }

  private async process(req: FrameRequest): Promise<void> {
    const n = this.handle.frameCount;
    if (req.op === 'seek') {
      this.checkIndex('seek', req.index);
      this.cursor = req.index;
      this.anchor = null;
      this.handle.prefetch(this.ahead(this.cursor));
      return;
    }
    if (!(await this.waitWritable())) return;
    let index: number;
    if (req.op === 'frame') {
      this.checkIndex('frame', req.index);
      index = req.index;
    } else {
      const next = await this.nextIndex();
      if (next === null) return;
      if (next >= n) {
        if (!this.request.loop) {
          this.cursor = n;
          this.sendJson({ op: 'end', frames: n });
          return;
        }
        index = next % n;
        this.anchor = this.realtime ? { t: performance.now(), index } : null;
      } else {
        index = next;
      }
    }
    const frame = await this.handle.frame(index);
    if (this.closed) return;
    this.sendFrame(frame);
    const now = performance.now();
    this.lastSentAt = now;
    if (req.op === 'frame' && this.realtime) this.anchor = { t: now, index };
    this.cursor = index + 1;
    this.handle.prefetch(this.ahead(this.cursor));
  }

  /**
   * The frame a `next` sends, after waiting for its time when paced: the cursor, or with
   * real-time pacing the frame due now (frames in between are skipped). null when closed.
   */
  private async nextIndex(): Promise<number | null> {
    for (let guard = 0; guard < 1_000_000 && !this.closed; guard++) {
      const now = performance.now();
      if (!(this.fps > 0)) return this.cursor;
      const period = 1000 / this.fps;
      if (!this.realtime) {
        const due = this.lastSentAt + period;
        if (now >= due) return this.cursor;
        await this.sleep(due - now);
        continue;
      }
      if (this.anchor === null) {
        this.anchor = { t: now, index: this.cursor };
        return this.cursor;
      }
      const due = this.anchor.t + (this.cursor - this.anchor.index) * period;
      if (now < due) {
        await this.sleep(due - now);
        continue;
      }
      const index = Math.max(this.cursor, this.anchor.index + Math.floor((now - this.anchor.t) / period));
      this.skipped += Math.max(0, Math.min(index, this.handle.frameCount) - this.cursor);
      return index;
    }
    return null;
  }

  /** Waits while the socket has more than the high-water mark unsent; false when it closed. */
  private async waitWritable(): Promise<boolean> {
    const o = this.host.options;
    if (this.ws.readyState !== OPEN) return false;
    if (this.ws.bufferedAmount <= o.highWaterBytes) return true;
    this.paused = true;
    try {
      while (!this.closed) {
        if (this.ws.readyState !== OPEN) return false;
        if (this.ws.bufferedAmount <= o.lowWaterBytes) return true;
        await this.sleep(o.drainPollMs);
      }
      return false;
    } finally {
      this.paused = false;
    }
  }

  private sleep(ms: number): Promise<void> {
    return new Promise((resolve) => {
      this.wake = resolve;
      this.timer = setTimeout(() => {
        this.timer = null;
        this.wake = null;
        resolve();
      }, Math.max(0, ms));
    });
  }

  private interruptSleep(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const w = this.wake;
    this.wake = null;
    w?.();
  }

  /** Frames to read ahead from `from`. */
  private ahead(from: number): number[] {
    const n = this.handle.frameCount;
    const out: number[] = [];
    for (let k = 0; k < this.host.options.prefetch; k++) {
      let i = from + k;
      if (i >= n) {
        if (!this.request.loop) break;
        i %= n;
      }
      out.push(i);
    }
    return out;
  }

  /** requested errorBound when this box allows it, else null (the u16 step). */
  private effectiveErrorBound(): number | null {
    const e = this.request.codec.errorBound;
    if (e === null) return null;
    const step = quantizationStep(this.handle.quantMin, this.handle.quantMax);
    return Math.max(step[0], step[1], step[2]) > 2 * this.encoderBound(e) ? null : e;
  }

  /**
   * The bound the encoder quantizes with: the requested one less the float32 rounding of the
   * decoded positions, so that what a client dequantizes to Float32 is within `e` of the input.
   */
  private encoderBound(e: number): number {
    return float32ErrorBound(e, this.handle.quantMin, this.handle.quantMax);
  }

  private sendFrame(f: CachedFrame): void {
    const r = this.request;
    let bytes: Uint8Array;
    if (r.format === 2) {
      this.handle.fitBox(f);
      if (this.encoder === null || this.encoderBoxVersion !== this.handle.boxVersion) {
        this.errorBound = this.effectiveErrorBound();
        this.encoder = new FrameEncoder({
          box: 'trajectory',
          bboxMin: this.handle.quantMin,
          bboxMax: this.handle.quantMax,
          ...(this.errorBound !== null ? { errorBound: this.encoderBound(this.errorBound) } : {}),
          keyInterval: r.codec.delta ? r.codec.keyInterval : 1,
          delta: r.codec.delta,
          snappy: r.codec.snappy,
          pack: r.codec.pack,
        });
        this.encoderBoxVersion = this.handle.boxVersion;
      }
      bytes = this.encoder.encode(f.positions, f.index, f.time);
    } else {
      if (this.rgb === null) {
        const n = this.handle.atomCount;
        this.rgb = new Uint8Array(3 * n);
        for (let i = 0; i < n; i++) {
          this.rgb[3 * i] = this.rgba[4 * i]!;
          this.rgb[3 * i + 1] = this.rgba[4 * i + 1]!;
          this.rgb[3 * i + 2] = this.rgba[4 * i + 2]!;
        }
      }
      bytes = encodeFrame1({ positions: f.positions, radii: this.attrs.radii, colors: this.rgb }, { snappy: r.codec.snappy });
      this.sendJson({ op: 'frame', index: f.index, time: Number.isFinite(f.time) ? f.time : null, bytes: bytes.byteLength });
    }
    this.sendBinary(bytes);
    this.sent++;
    this.bytesSent += bytes.byteLength;
  }

  private sendJson(obj: Record<string, unknown>): void {
    if (this.ws.readyState !== OPEN) return;
    this.ws.send(JSON.stringify(obj));
  }

  private sendBinary(bytes: Uint8Array): void {
    if (this.ws.readyState !== OPEN) return;
    this.ws.send(bytes, { binary: true });
  }
}
