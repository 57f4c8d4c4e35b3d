/**
 * The server's side of wire speed alone: a WebSocket client in the bench's own Node process (no
 * browser) opens the same `/ws/trajectory` session as the page's wire-speed mode (format 2, raw
 * u16, looping) and keeps `window` `next` requests in flight, as the page's worker does, counting
 * whole binary frames. What it measures is server read + quantize + encode + send + the loopback
 * socket, the part of the end-to-end figure that no browser, decoder or rasterizer can speed up.
 *
 * Bounded: open + warm-up + measurement end by openCapMs + warmMs + capMs, and the socket is
 * closed on every path.
 */
import WebSocket from 'ws';
import { wsUrl } from './trajectory-measure.ts';

export interface SocketRateOptions { trajectory: string; window: number; openCapMs: number; warmMs: number; minMs: number; capMs: number }

export interface SocketRate {
  frames: number;
  ms: number;
  fps: number;
  bytesPerFrame: number;
  /** MB/s of frame messages received (10^6 bytes). */
  mbs: number;
  window: number;
  /** Frames/s of every window when several were measured (this result is their median window). */
  samples?: number[];
}

export function socketRate(base: string, o: SocketRateOptions): Promise<SocketRate> {
  return new Promise<SocketRate>((resolve, reject) => {
    const ws = new WebSocket(wsUrl(base));
    ws.binaryType = 'arraybuffer';
    let opened = false;
    let t0 = 0;
    let measuring = false;
    let frames = 0;
    let bytes = 0;
    let started = Infinity;
    const finish = (err: Error | null, r?: SocketRate): void => {
      clearTimeout(cap);
      ws.removeAllListeners();
      ws.on('error', () => undefined);
      ws.terminate();
      if (err) reject(err);
      else resolve(r!);
    };
    // open (topology + first frames read on the server: tens of seconds at 1 M atoms) + warm-up + measurement
    const capTotal = o.openCapMs + o.warmMs + o.capMs;
    const cap = setTimeout(() => finish(new Error(`socket rate of ${o.trajectory}: no result within ${capTotal} ms (${opened ? `${frames} frames measured` : 'not opened'})`)), capTotal);
    ws.on('open', () => ws.send(JSON.stringify({ op: 'open', trajectory: o.trajectory, format: 2, codec: { delta: false, snappy: false }, loop: true })));
    ws.on('error', (e) => finish(new Error(`socket rate of ${o.trajectory}: ${e.message}`)));
    ws.on('close', () => finish(new Error(`socket rate of ${o.trajectory}: the server closed the socket`)));
    ws.on('message', (data: ArrayBuffer | Buffer, isBinary: boolean) => {
      if (!isBinary) {
        const m = JSON.parse(String(data)) as { op: string; message?: string };
        if (m.op === 'error') finish(new Error(`socket rate of ${o.trajectory}: server error: ${m.message ?? ''}`));
        return;
      }
      if (!opened) {
        // the atom table: start the window
        opened = true;
        started = performance.now();
        for (let k = 0; k < o.window; k++) ws.send('{"op":"next"}');
        return;
      }
      const now = performance.now();
      if (!measuring && now - started >= o.warmMs) {
        measuring = true;
        t0 = now;
      } else if (measuring) {
        frames++;
        bytes += (data as ArrayBuffer).byteLength;
        const ms = now - t0;
        if ((ms >= o.minMs && frames >= 3) || ms >= o.capMs) {
          finish(null, { frames, ms, fps: (frames * 1000) / ms, bytesPerFrame: bytes / frames, mbs: bytes / 1000 / ms, window: o.window });
          return;
        }
      }
      ws.send('{"op":"next"}');
    });
  });
}
