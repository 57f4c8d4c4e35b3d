/**
 * Messages between the page and the brick-fetch worker (volume-worker.ts). Every reply carries
 * the `seq` of the open request it belongs to; replies of an older request are dropped.
 */
import type { ResidencyScheme, UploadPlan } from '@vizstream/render/volume-core';
import type { BrickRef, ImportanceMeasure, VolumeMetaDoc } from './volume-meta.ts';

export interface VolumeOpenRequest {
  type: 'open';
  seq: number;
  /** Absolute URL of the variant base (ends with /): meta.json, importance.json, bricks/… below it. */
  base: string;
  scheme: ResidencyScheme;
  measure: ImportanceMeasure;
  /** Requests in flight at most (default 6), single bricks or batches; a batch in its last quarter no longer counts (brick-batch.ts releaseAfter). */
  maxInFlight: number;
  /** Stop starting fetches after this many bricks (test hook; null = all). */
  holdAfter: number | null;
  /** Voxel precision of the upload plans: 8 (u8) or 16 (u16 over the value range). */
  bits: 8 | 16;
}

export type VolumeWorkerRequest =
  | VolumeOpenRequest
  /** Re-sort the bricks not requested yet. */
  | { type: 'measure'; seq: number; measure: ImportanceMeasure }
  /** Change the hold (null = fetch everything). */
  | { type: 'hold'; seq: number; holdAfter: number | null }
  | { type: 'close' };

export interface VolumeMetaReply {
  type: 'meta';
  seq: number;
  meta: VolumeMetaDoc;
  bricksTotal: number;
  occupancyCell: number;
  order: BrickRef[];
}

export interface VolumeBrickReply {
  type: 'brick';
  seq: number;
  plan: UploadPlan;
  /** Bytes of the brick message as received. */
  bytes: number;
  fetchMs: number;
  /** Worker time to decode the message (Snappy where flagged) and convert its voxels, ms. */
  decodeMs: number;
  /** Worker time to plan the upload (level map, occupancy ranges, the thesis scheme's upsampling), ms. */
  planMs: number;
  /** Bricks delivered so far in this request, this one included. */
  delivered: number;
}

/**
 * The coarsest brick (one brick covering the whole volume), decoded and converted, posted before
 * its upload plan: the page draws the first image from it alone in a small texture and allocates
 * the full-size textures only afterwards.
 */
export interface VolumePreviewReply {
  type: 'preview';
  seq: number;
  level: number;
  brick: [number, number, number];
  /** The brick's voxels (x fastest), u8 or u16 as the request's bits. */
  data: Uint8Array | Uint16Array;
  bytes: number;
  fetchMs: number;
  decodeMs: number;
}

export type VolumeWorkerReply =
  | VolumeMetaReply
  | VolumePreviewReply
  | VolumeBrickReply
  | { type: 'done'; seq: number; ms: number }
  | { type: 'error'; seq: number; message: string };
