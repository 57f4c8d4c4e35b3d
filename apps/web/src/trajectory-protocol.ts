/**
 * Messages between the main thread (trajectory-client.ts) and the trajectory worker
 * (trajectory-worker.ts). Every message carries the `session` it belongs to, so replies of a
 * closed session are recognized and dropped.
 */
import type { ColorScheme } from './view-state.ts';

/** Frame wire format: 1 = thesis layout (Figure 5.2), 2 = positions only. */
export type TrajectoryFormat = 1 | 2;

export interface TrajectoryCodecOptions {
  /** Format 2: temporal delta + zigzag-varint against the previous frame. */
  delta: boolean;
  /** Snappy-compress the payload (format 1: the body). */
  snappy: boolean;
  /** Format 2 with delta: a key frame at least every N frames. */
  keyInterval?: number;
  /** Format 2: max quantization error per coordinate, Å. */
  errorBound?: number;
  /** Format 2 integer stage: 'varint' (server default) or 'bitpack' (chain [1,5,6]; decoded by the same FrameDecoder). */
  pack?: 'varint' | 'bitpack';
}

export interface OpenRequest {
  type: 'open';
  session: number;
  /** ws:// URL of the trajectory socket. */
  url: string;
  trajectory: string;
  /** Topology file name (`adk.psf`) instead of the server's pairing; absent = the pairing. */
  topology?: string;
  format: TrajectoryFormat;
  codec: TrajectoryCodecOptions;
  color: ColorScheme;
}

/** Ask for one frame (`{"op":"frame","index"}`; the answer is one frame message, a key frame after a jump). */
export interface FrameRequest {
  type: 'frame';
  session: number;
  index: number;
}

/**
 * Wire-speed playback: the worker keeps up to `window` frame requests in flight from frame
 * `from` on, each acknowledged by an `uploaded` message (trajectory-window.ts).
 */
export interface StreamRequest {
  type: 'stream';
  session: number;
  from: number;
  frames: number;
  loop: boolean;
  window: number;
  /** Upper bound on frames per second; 0 = none. */
  fps: number;
  /**
   * How the frames travel: 'http', one streamed fetch of GET /api/trajectory-frames (Chromium
   * reads it ~10× faster than WebSocket messages), or 'websocket', `frame` requests on the
   * session's socket (the player picks with resolveTransport).
   */
  transport: StreamTransport;
}

export type StreamTransport = 'http' | 'websocket';
/** The player's choice: a transport, or 'auto' (resolveTransport). */
export type StreamTransportChoice = StreamTransport | 'auto';
export const STREAM_TRANSPORTS: readonly StreamTransportChoice[] = ['auto', 'http', 'websocket'];

/**
 * Raw frame size (6 B/atom) from which 'auto' streams over HTTP. Measured on this project's
 * 2-core SwiftShader machine, same run: at 959 k atoms (5.75 MB frames) a streamed fetch
 * delivers ~3× the frames of socket requests (the socket alone tops out at 12–30 MB/s in
 * Chromium, a fetch body at 150–480 MB/s); with small frames the socket is ahead (adk,
 * 20 kB: ~3600 against ~1500 frames/s; md, 104 kB: ~470 against ~320). Between 104 kB and
 * 5.75 MB nothing was measured: 1 MB (~170 k atoms) is the guess in between.
 */
export const AUTO_HTTP_FRAME_BYTES = 1_000_000;

export function resolveTransport(choice: StreamTransportChoice, atoms: number): StreamTransport {
  if (choice !== 'auto') return choice;
  return 6 * atoms >= AUTO_HTTP_FRAME_BYTES ? 'http' : 'websocket';
}

/** Stop issuing stream requests (those in flight are still answered). */
export interface StopStreamRequest {
  type: 'stop';
  session: number;
}

/** A stream frame was uploaded to the GPU: its request leaves the window. */
export interface UploadedRequest {
  type: 'uploaded';
  session: number;
  index: number;
}

export interface RateRequest {
  type: 'rate';
  session: number;
  fps: number;
  realtime: boolean;
}

export interface CloseRequest {
  type: 'close';
  session: number;
}

/**
 * Benchmarks: decode these frame messages (format 2, in order, as a session would receive them)
 * `passes` times with the worker's own @vizstream/codec FrameDecoder and report the time. The
 * messages are copied, never transferred back; `session` is only echoed.
 */
export interface DecodeBenchRequest {
  type: 'decode-bench';
  session: number;
  id: number;
  messages: ArrayBuffer[];
  passes: number;
  /** FrameDecoder({ reuse }) (the player's worker decodes with reuse: true) */
  reuse: boolean;
  /** FrameDecoder({ backend }): chain [1,5,6] decoder, 'auto' (the player's: WebAssembly where available), 'wasm' or 'js' */
  backend: 'auto' | 'wasm' | 'js';
}

export type TrajectoryWorkerRequest = OpenRequest | FrameRequest | StreamRequest | StopStreamRequest | UploadedRequest | RateRequest | CloseRequest | DecodeBenchRequest;

/** The server's `opened` answer. */
export interface OpenedReply {
  type: 'opened';
  session: number;
  atoms: number;
  frames: number;
  /** ps between frames; null when the file does not say. */
  timestep: number | null;
  /** Periodic box of frame 0 as the server sent it (3×3 rows, Å), or null. */
  box: number[] | null;
}

/** Static per-atom data (the atom table), sent once per session. */
export interface AtomsReply {
  type: 'atoms';
  session: number;
  name: string;
  atomCount: number;
  frameCount: number;
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
  radii: Float32Array;
  /** RGBA, 4 per atom. */
  colors: Uint8Array;
  bytes: number;
}

export interface FrameReply {
  type: 'frame';
  session: number;
  index: number;
  /** 3 × u16 per atom, quantized to [bboxMin, bboxMax]; its buffer was transferred. */
  positions: Uint16Array;
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
  /** ps, NaN when unknown. */
  time: number;
  /** Size of the WebSocket message. */
  bytes: number;
  /** Decode time in the worker, ms. */
  decodeMs: number;
  /** Codec chain of a format 2 frame (e.g. ['quantize-u16']); ['thesis'] for format 1. */
  chain: string[];
  /** True when the positions are a view into the received message (no decode copy). */
  view: boolean;
  /** Answer to a wire-speed stream request (acknowledge it with `uploaded`). */
  stream: boolean;
  /** Worker time from the request to this reply, ms. */
  requestMs: number;
  /** Session totals in the worker when this frame was posted. */
  totals: WorkerTotals;
}

export interface WorkerTotals {
  /** Frame messages received from the socket. */
  framesReceived: number;
  /** Frame messages decoded. */
  framesDecoded: number;
  /** Bytes of all binary messages received (atom table included). */
  bytesReceived: number;
}

export interface TrajectoryErrorReply {
  type: 'error';
  session: number;
  message: string;
}

/** The socket closed (by the server, the network, or a close request). */
export interface ClosedReply {
  type: 'closed';
  session: number;
  reason: string;
}

/** Answer to a DecodeBenchRequest: ms per pass over all messages, decoded output bytes per pass. */
export interface DecodeBenchReply {
  type: 'decode-bench';
  session: number;
  id: number;
  passMs: number[];
  outBytesPerPass: number;
  frames: number;
  chains: string[];
  /** the chain [1,5,6] decoder that ran ('wasm' or 'js') */
  backend: string;
  error: string | null;
}

export type TrajectoryWorkerReply = OpenedReply | AtomsReply | FrameReply | TrajectoryErrorReply | ClosedReply | DecodeBenchReply;
