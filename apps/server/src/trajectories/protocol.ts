/**
 * Control messages of `/ws/trajectory` (client → server JSON), validated strictly: unknown ops,
 * unknown fields, wrong types and out-of-range values are errors with a one-line reason. Byte
 * layouts and the full protocol: docs/wire-format.md, "Trajectory streaming".
 */
import type { ColorScheme } from '@vizstream/structure';

export interface CodecRequest {
  /** Delta-code non-key frames against the previous one (format 2; default true). */
  delta: boolean;
  /** Snappy-compress frame payloads (default false). */
  snappy: boolean;
  /** A key frame every N frames (format 2; default 10). */
  keyInterval: number;
  /** Requested max |error| per coordinate, Å (format 2; default: the u16 step of the box / 2). */
  errorBound: number | null;
  /** Format 2 integer stage: 'varint' (default; chains [1], [1,2,3]) or 'bitpack' (chain [1,5,6], key frames too). */
  pack: 'varint' | 'bitpack';
}

const PACKS: readonly CodecRequest['pack'][] = ['varint', 'bitpack'];

/** The open request's `codec` object -> CodecRequest (defaults filled in). */
function parseCodec(c: Json, op: string): CodecRequest {
  only(c, 'open codec', ['delta', 'snappy', 'keyInterval', 'errorBound', 'pack']);
  const keyInterval = c.keyInterval ?? 10;
  if (typeof keyInterval !== 'number' || !Number.isInteger(keyInterval) || keyInterval < 1 || keyInterval > MAX_KEY_INTERVAL) {
    throw new ProtocolError(`open: codec.keyInterval must be an integer in [1, ${MAX_KEY_INTERVAL}], got ${describe(keyInterval)}`, op);
  }
  const eb = c.errorBound ?? null;
  if (eb !== null && (typeof eb !== 'number' || !(eb > 0) || eb > 10)) {
    throw new ProtocolError(`open: codec.errorBound must be a number of Å in (0, 10], got ${describe(eb)}`, op);
  }
  const pack = c.pack ?? 'varint';
  if (!PACKS.includes(pack as CodecRequest['pack'])) throw new ProtocolError(`open: codec.pack must be one of ${PACKS.join(', ')}, got ${describe(pack)}`, op);
  return { delta: bool(c.delta, 'codec.delta', op, true), snappy: bool(c.snappy, 'codec.snappy', op, false), keyInterval, errorBound: eb as number | null, pack: pack as CodecRequest['pack'] };
}

export interface OpenRequest {
  op: 'open';
  trajectory: string;
  /**
   * Topology file to pair with the trajectory instead of the catalog's pairing: a name in the
   * trajectory's directory (`adk.psf`) or a topology id (`1/adk.psf`); null = the catalog's pair.
   */
  topology: string | null;
  format: 1 | 2;
  codec: CodecRequest;
  color: ColorScheme;
  /** `next` after the last frame wraps to frame 0 (default false: an `end` reply). */
  loop: boolean;
}

export type ClientMessage =
  | OpenRequest
  | { op: 'frame'; index: number }
  | { op: 'next' }
  | { op: 'seek'; index: number }
  | { op: 'rate'; fps: number; realtime: boolean }
  | { op: 'close' };

export class ProtocolError extends Error {
  constructor(
    message: string,
    readonly request?: string,
  ) {
    super(message);
    this.name = 'ProtocolError';
  }
}

const COLORS: readonly ColorScheme[] = ['element', 'chain', 'residue', 'bfactor'];
export const MAX_KEY_INTERVAL = 10_000;
export const MAX_FPS = 1000;
/** Longest `topology` name accepted (the path jail's limit). */
export const MAX_TOPOLOGY_NAME = 1024;

type Json = Record<string, unknown>;

function isObject(v: unknown): v is Json {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function only(m: Json, op: string, allowed: readonly string[]): void {
  for (const k of Object.keys(m)) {
    if (k !== 'op' && !allowed.includes(k)) throw new ProtocolError(`unknown field "${k.slice(0, 40)}" in ${op}`, op);
  }
}

function index(m: Json, op: string): number {
  const v = m.index;
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0) throw new ProtocolError(`${op}: index must be an integer >= 0, got ${describe(v)}`, op);
  return v;
}

function bool(v: unknown, what: string, op: string, dflt: boolean): boolean {
  if (v === undefined) return dflt;
  if (typeof v !== 'boolean') throw new ProtocolError(`${op}: ${what} must be true or false, got ${describe(v)}`, op);
  return v;
}

function describe(v: unknown): string {
  if (v === undefined) return 'nothing';
  const s = JSON.stringify(v) ?? String(v);
  return s.length > 40 ? `${s.slice(0, 40)}...` : s;
}

/** Parses one text message; throws ProtocolError with a reason fit for the error reply. */
export function parseClientMessage(text: string): ClientMessage {
  let m: unknown;
  try {
    m = JSON.parse(text);
  } catch {
    throw new ProtocolError('invalid JSON');
  }
  if (!isObject(m)) throw new ProtocolError('a message must be a JSON object with an "op"');
  const op = m.op;
  if (typeof op !== 'string') throw new ProtocolError('missing "op"');
  switch (op) {
    case 'open': {
      only(m, op, ['trajectory', 'topology', 'format', 'codec', 'color', 'loop']);
      if (typeof m.trajectory !== 'string' || m.trajectory.length === 0) throw new ProtocolError('open: trajectory must be a non-empty string id', op);
      const topology = m.topology ?? null;
      if (topology !== null && (typeof topology !== 'string' || topology.length === 0 || topology.length > MAX_TOPOLOGY_NAME)) {
        throw new ProtocolError(`open: topology must be a topology file name of 1..${MAX_TOPOLOGY_NAME} characters, got ${describe(topology)}`, op);
      }
      const format = m.format ?? 2;
      if (format !== 1 && format !== 2) throw new ProtocolError(`open: format must be 1 or 2, got ${describe(format)}`, op);
      const c = m.codec ?? {};
      if (!isObject(c)) throw new ProtocolError('open: codec must be an object', op);
      const codec = parseCodec(c, op);
      const color = m.color ?? 'element';
      if (typeof color !== 'string' || !COLORS.includes(color as ColorScheme)) {
        throw new ProtocolError(`open: color must be one of ${COLORS.join(', ')}, got ${describe(color)}`, op);
      }
      return {
        op,
        trajectory: m.trajectory,
        topology: topology as string | null,
        format,
        codec,
        color: color as ColorScheme,
        loop: bool(m.loop, 'loop', op, false),
      };
    }
    case 'frame':
    case 'seek':
      only(m, op, ['index']);
      return { op, index: index(m, op) };
    case 'next':
    case 'close':
      only(m, op, []);
      return { op };
    case 'rate': {
      only(m, op, ['fps', 'realtime']);
      const fps = m.fps ?? 0;
      if (typeof fps !== 'number' || !(fps >= 0) || fps > MAX_FPS) throw new ProtocolError(`rate: fps must be a number in [0, ${MAX_FPS}] (0 = unpaced), got ${describe(fps)}`, op);
      return { op, fps, realtime: bool(m.realtime, 'realtime', op, false) };
    }
    default:
      throw new ProtocolError(`unknown op ${describe(op)}`, op.slice(0, 40));
  }
}
