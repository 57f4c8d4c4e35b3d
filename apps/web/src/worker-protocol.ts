/**
 * Messages between the main thread (loader-client.ts) and the load worker (load-worker.ts).
 * Every message carries the `seq` of the load it belongs to, so replies of a superseded load are
 * recognized and dropped.
 */
import type { PlacedPairs, SceneData } from '@vizstream/render';
import type { ColorScheme } from './view-state.ts';

/** Where the uniform grid comes from: not needed, built by the server (grid=1) or in the worker. */
export type GridSource = 'none' | 'server' | 'client';

export interface LoadRequest {
  type: 'load';
  seq: number;
  /** Absolute or page-relative URL of the molecule message. */
  url: string;
  color: ColorScheme;
  grid: GridSource;
  /** Grid density ρ (cells per atom) for client-side builds. */
  density?: number;
  /** Atom-to-cell assignment for client-side builds (default the grid package's, 'bbox'). */
  assign?: 'bbox' | 'sphere';
}

export interface RecolorRequest {
  type: 'recolor';
  /** seq of the load whose atoms are recoloured. */
  seq: number;
  color: ColorScheme;
}

export interface CancelRequest {
  type: 'cancel';
  seq: number;
}

/** The main thread shows this load now: the worker may forget the attributes of every other one. */
export interface CommitRequest {
  type: 'commit';
  seq: number;
}

export type WorkerRequest = LoadRequest | RecolorRequest | CancelRequest | CommitRequest;

export type LoadPhase = 'download' | 'decode' | 'color' | 'grid';

export interface ProgressReply {
  type: 'progress';
  seq: number;
  phase: LoadPhase;
  /** Bytes so far in the download phase; else 0/1. */
  loaded: number;
  /** Content-Length when known; null when the size is unknown. */
  total: number | null;
}

export interface LoadTimings {
  /** From request start to the last body byte (ms). */
  downloadMs: number;
  /** Body bytes received. */
  bytes: number;
  /** Server headers X-Vizstream-Parse-Ms / X-Vizstream-Preprocess-Ms; null when absent (e.g. cached). */
  parseMs: number | null;
  preprocessMs: number | null;
  decodeMs: number;
  colorMs: number;
  /** Client-side grid: dequantize (+ assembly expansion) + buildGrid + the grid renderer's packed textures, ms; null when not built here. */
  clientGridMs: number | null;
  /** buildGrid's own stats.buildMs for a client build. */
  gridBuildMs: number | null;
  /** Total worker time for the load. */
  workerMs: number;
}

export interface GridSummary {
  dims: [number, number, number];
  nonEmpty: number | null;
  maxPerCell: number | null;
  references: number;
}

export interface LoadedReply {
  type: 'loaded';
  seq: number;
  name: string;
  chainIds: string[];
  /** Scheme the colours were computed with. */
  color: ColorScheme;
  scene: SceneData;
  /** True when the worker expanded a multi-operator assembly so it could build a grid. */
  expanded: boolean;
  grid: GridSummary | null;
  timings: LoadTimings;
}

export interface ColorsReply {
  type: 'colors';
  seq: number;
  color: ColorScheme;
  colors: Uint8Array;
  ms: number;
}

export interface ErrorReply {
  type: 'error';
  seq: number;
  message: string;
  status: number | null;
  /** The failure belongs to a recolor request rather than a load. */
  recolor?: boolean;
}

/**
 * A client-side grid's sphere pairs, sent as soon as every slab is packed and before the load's
 * 'loaded' reply (which follows once the empty-space codes are written), so the page can upload
 * them meanwhile. That reply's prepacked slabs then carry empty `spheres` / `atomList` arrays
 * (transferred here): the page puts these back in their place.
 */
export interface GridPairsReply {
  type: 'grid-pairs';
  seq: number;
  /** One per prepacked slab, z order. */
  parts: PlacedPairs[];
}

export type WorkerReply = ProgressReply | GridPairsReply | LoadedReply | ColorsReply | ErrorReply;
