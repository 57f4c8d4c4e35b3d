/** What `window.vizstream.volume()` reports (and the panel shows) about the volume on screen. */
import type { ResidencyScheme } from '@vizstream/render/volume-core';
import type { ImportanceMeasure } from './volume-meta.ts';

export interface VolumeStats {
  volume: string | null;
  variant: string | null;
  scheme: ResidencyScheme;
  importance: ImportanceMeasure;
  mode: 'mip' | 'tf';
  step: number;
  bricksLoaded: number;
  bricksTotal: number;
  /** Brick message bytes received for the volume on screen. */
  bytesReceived: number;
  /** From the page's request (open) to the first drawn image (GPU finished), ms. */
  firstImageMs: number | null;
  /** From the request to the first brick's arrival on the main thread (before upload and draw), ms. */
  firstBrickMs: number | null;
  /**
   * Where the time to the first image went (ms, page clock from the request): meta.json at the
   * main thread (`metaMs`), the first brick's fetch and decode in the worker (`fetchMs`,
   * `decodeMs`), its arrival (`brickMs` = firstBrickMs), the texture allocation + upload of the
   * first image's data (`uploadMs`), and the first draw until the GPU finished it (`drawMs`).
   */
  firstImage: { metaMs: number | null; fetchMs: number | null; decodeMs: number | null; brickMs: number | null; uploadMs: number | null; drawMs: number | null; textureBytes: number | null };
  /** GPU bytes of the volume's textures now (the first image needs only the coarsest brick's). */
  textureBytes: number;
  /** Mip scheme: level-0 z slabs (0 = level 0 is a mip level of the one volume texture). */
  slabs: number;
  /**
   * Where the client's time went while bricks streamed in, summed over the bricks of the volume on
   * screen (ms): the worker's decoding (Snappy, voxel conversion) and upload planning (level map,
   * occupancy ranges, upsampling), the main thread's uploads (VolumeRenderer.apply), and the
   * refinement frames drawn (`frames`) with their GPU time, submit to fence (`frameGpuMs`).
   */
  work: { decodeMs: number; planMs: number; uploadMs: number; frames: number; frameGpuMs: number };
  /** From the request until every brick was uploaded, ms. */
  refinementMs: number | null;
  /** Share of the volume's voxels resident at level 0. */
  fullResolutionFraction: number;
  /** Bricks that arrived after finer data covered all their cells (nothing uploaded). */
  bricksRedundant: number;
  frameMs: number;
  dims: [number, number, number] | null;
  levels: number;
  loading: boolean;
  error: string | null;
  /** The volume is drawn in the molecule's scene (rays stop at the atoms' depth). */
  combined: boolean;
  /** In a combined scene: false while hidden with setVolumeVisible(false). */
  visible: boolean;
  /** Voxel precision on the GPU (16 only where a 16-bit format filters) and the texture format. */
  bits: 8 | 16;
  voxelFormat: 'r8' | 'r16-norm' | 'r32f' | 'r16f' | null;
}
