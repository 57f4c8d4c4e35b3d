/**
 * Wire-speed frames over HTTP (the trajectory worker's 'http' stream transport): one streamed
 * fetch of `GET /api/trajectory-frames/<id>?from=K...` (server: frame-stream.ts), read record by
 * record (frame-stream-records.ts). The window works as with socket requests: a frame counts as
 * in flight from its arrival until the main thread reports it uploaded, and while `window` frames
 * are in flight the body is not read, so TCP stops the server (its session pauses at the
 * high-water mark) and nothing piles up. Aborting the fetch ends the server's session.
 */
import type { OpenRequest, StreamTransport } from './trajectory-protocol.ts';
import { FrameStreamError, RecordParser } from './frame-stream-records.ts';

export const FRAME_STREAM_PATH = '/api/trajectory-frames';

export interface HttpStreamOptions {
  open: OpenRequest;
  from: number;
  frames: number;
  loop: boolean;
  fps: number;
  window: number;
}

export interface HttpStreamHandlers {
  /** A JSON record (the socket's replies: opened, frame, end, error). */
  json(text: string): void;
  /** A binary frame message, the index it should be; resolves once it has been decoded and posted. */
  frame(data: ArrayBuffer, index: number, waitedMs: number): Promise<void>;
  /** The stream ended (count reached, `end`, or stopped); error is null when it ended cleanly. */
  done(error: string | null): void;
}

/** The frame stream URL for a session: same host as its socket, http(s) for ws(s). */
export function frameStreamUrl(o: HttpStreamOptions): string {
  const ws = new URL(o.open.url);
  const base = `${ws.protocol === 'wss:' ? 'https:' : 'http:'}//${ws.host}`;
  const id = o.open.trajectory.split('/').map(encodeURIComponent).join('/');
  const q = new URLSearchParams({ from: String(o.from), loop: o.loop ? '1' : '0', fps: String(o.fps), format: String(o.open.format), color: o.open.color });
  if (!o.loop) q.set('count', String(Math.max(1, o.frames - o.from)));
  const c = o.open.codec;
  q.set('delta', c.delta ? '1' : '0');
  q.set('snappy', c.snappy ? '1' : '0');
  if (c.keyInterval !== undefined) q.set('keyInterval', String(c.keyInterval));
  if (c.errorBound !== undefined) q.set('errorBound', String(c.errorBound));
  if (c.pack !== undefined) q.set('pack', c.pack);
  if (o.open.topology !== undefined) q.set('topology', o.open.topology);
  return `${base}${FRAME_STREAM_PATH}/${id}?${q.toString()}`;
}

export class HttpFrameStream {
  readonly transport: StreamTransport = 'http';
  /** Frames delivered and not yet uploaded by the main thread. */
  inFlight = 0;
  /** The frame index the next binary record should be. */
  nextIndex: number;
  done = false;
  private readonly ctrl = new AbortController();
  private wake: (() => void) | null = null;

  constructor(
    private readonly o: HttpStreamOptions,
    private readonly on: HttpStreamHandlers,
  ) {
    this.nextIndex = o.from;
    void this.run();
  }

  /** A frame of this stream was uploaded: it leaves the window. */
  uploaded(): void {
    this.inFlight = Math.max(0, this.inFlight - 1);
    this.resume();
  }

  stop(): void {
    if (this.done) return;
    this.done = true;
    this.ctrl.abort();
    this.resume();
  }

  private resume(): void {
    const w = this.wake;
    this.wake = null;
    w?.();
  }

  private async run(): Promise<void> {
    let error: string | null = null;
    try {
      const url = frameStreamUrl(this.o);
      const res = await fetch(url, { signal: this.ctrl.signal, cache: 'no-store' });
      if (!res.ok || res.body === null) {
        let why = `HTTP ${res.status}`;
        try {
          const j = (await res.json()) as { error?: string };
          if (j.error) why += `: ${j.error}`;
        } catch {
          /* not JSON */
        }
        throw new Error(`frame stream ${url}: ${why}`);
      }
      const reader = res.body.getReader();
      const parser = new RecordParser();
      let lastAt = performance.now();
      for (;;) {
        for (let r = parser.next(); r !== null; r = parser.next()) {
          if (this.done) return;
          if (r.kind === 'json') {
            this.on.json(r.text);
            continue;
          }
          const index = this.nextIndex;
          this.nextIndex = index + 1 >= this.o.frames ? (this.o.loop ? 0 : this.o.frames) : index + 1;
          this.inFlight++;
          const now = performance.now();
          await this.on.frame(r.payload, index, now - lastAt);
          lastAt = performance.now();
        }
        while (!this.done && this.inFlight >= this.o.window) await new Promise<void>((resolve) => (this.wake = resolve));
        if (this.done) return;
        const { done, value } = await reader.read();
        if (done) {
          parser.end();
          return;
        }
        parser.push(value);
      }
    } catch (e) {
      if (this.done) return; // stopped: the abort is not an error
      error = e instanceof FrameStreamError ? e.message : (e as Error).message;
    } finally {
      const stopped = this.done;
      this.done = true;
      if (!stopped || error !== null) this.on.done(error);
    }
  }
}
