/**
 * The contract every renderer (impostor spheres, grid ray casting on WebGL2 and WebGL1, polygon
 * baseline) fulfils, so the Viewer can switch between them without knowing their internals.
 * Each renderer owns its canvas because a canvas can hold only one kind of context.
 */
import type { MeshMessage } from '@vizstream/codec';
import type { SlabArrays } from '@vizstream/grid';
import type { LightingMode, LightingSettings } from './lighting/lighting-settings.ts';
import type { PlacedPairs, PrepackedGrid } from './packed-grid.ts';
import type { StagedPairs } from './grid-textures.ts';
export type RendererKind = 'impostor' | 'grid' | 'grid-webgl1' | 'polygon';

export interface InstanceGroupData {
  /** First atom of the group in the scene arrays. */
  start: number;
  /** Number of atoms in the group. */
  count: number;
  /** 12 floats per operator: a row-major 3×4 affine matrix [r00 r01 r02 t0 r10 r11 r12 t1 r20 r21 r22 t2]. */
  operators: Float32Array;
}

export interface GridData {
  dims: [number, number, number];
  origin: [number, number, number];
  cellSize: [number, number, number];
  /**
   * Two u32 per cell (x fastest, then y, then z): start into atomIndices, count. Both empty while
   * `slabs` holds the grid: read them through gridArrays (grid-arrays.ts), which merges then.
   */
  cells: Uint32Array;
  atomIndices: Uint32Array;
  /**
   * The grid as z-slabs not merged yet (@vizstream/grid buildGridSlab's arrays, in z order): a
   * client-side build on two threads sends them as built, since the grid renderer draws from
   * `prepacked` and only a renderer that reads the plain grid needs them merged (gridArrays).
   */
  slabs?: SlabArrays[] | undefined;
  /**
   * The grid renderer's packed textures, already made (packed-grid.ts; a worker makes them beside
   * the grid build): used instead of packing on this thread, and released once uploaded.
   */
  prepacked?: PrepackedGrid | undefined;
  /**
   * The prepacked grid's sphere-pair textures, uploaded ahead of the scene on this page
   * (grid-textures.ts stagePairs): taken over instead of uploading the slabs' pairs again when
   * they match. Page-side only (never crosses threads).
   */
  stagedPairs?: StagedPairs | undefined;
}

export interface SceneData {
  atomCount: number;
  /** Quantization box in Å: position = bboxMin + q / 65535 * (bboxMax - bboxMin). */
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
  /** 3 × u16 per atom. */
  positions: Uint16Array;
  /** Radius per atom in Å. */
  radii: Float32Array;
  /** RGBA, 4 bytes per atom. */
  colors: Uint8Array;
  groups: InstanceGroupData[];
  /** Present for the grid renderers (server- or client-built). */
  grid?: GridData;
}

/** Camera state handed to a renderer each frame. Matrices are column-major (WebGL convention). */
export interface ViewState {
  view: Float32Array;
  projection: Float32Array;
  /** Inverse of view: camera-to-world. */
  viewInverse: Float32Array;
  /** Camera position in world space. */
  eye: [number, number, number];
  width: number;
  height: number;
  /** Direction towards the light, in view space (normalized). */
  lightDirView: [number, number, number];
  /** Perspective (true) or orthographic (false). */
  perspective: boolean;
  near: number;
  far: number;
}

export interface DrawResult {
  atomsDrawn: number;
}

export interface DrawOptions {
  /** The caller waits for the GPU after this frame: CPU pass timing may finish each pass. */
  sync?: boolean;
}

/**
 * Something drawn after a frame's opaque geometry, into the same context: the volume ray marcher
 * of a combined molecule + volume scene. `draw` composites over the default framebuffer (which
 * holds the finished molecule image) and gets the opaque pass's depth as a DEPTH_COMPONENT
 * texture (window depth, viewport size) so rays stop at the geometry already drawn.
 */
export interface SceneOverlay {
  draw(view: ViewState, depth: WebGLTexture): void;
}

export interface SceneRenderer {
  readonly kind: RendererKind;
  readonly canvas: HTMLCanvasElement;
  /** The renderer's WebGL2 context, where it takes overlays (impostor, grid). */
  readonly context?: WebGL2RenderingContext;
  /** Optional (impostor, grid): draw `overlay` after the opaque geometry of every frame (null: none). */
  setOverlay?(overlay: SceneOverlay | null): void;
  /** Upload the scene once; throws an Error with a clear message if the scene cannot be shown (too large for this renderer, missing grid...). */
  setScene(scene: SceneData): void;
  /**
   * Optional (grid): upload a coming grid's sphere pairs ahead of its scene (grid-textures.ts
   * stagePairs), for that scene's grid.stagedPairs; null when this renderer cannot.
   */
  stagePairs?(parts: readonly PlacedPairs[]): StagedPairs | null;
  setColors(colors: Uint8Array): void;
  /**
   * Optional: a new trajectory frame of the same atoms (3 × u16 per atom, quantized to the new
   * box). Re-uploads only the positions and updates the dequantization box; radii, colours and
   * groups stay. Renderers without it (the grid ray casters, whose grid indexes static atoms)
   * cannot play trajectories.
   */
  updatePositions?(positions: Uint16Array, bboxMin: [number, number, number], bboxMax: [number, number, number]): void;
  draw(view: ViewState, opts?: DrawOptions): DrawResult;
  /**
   * Optional (impostor): false while the last draw of a playing trajectory is still running on
   * the GPU (its fence not signalled; a non-blocking query). Uploading or drawing then would queue
   * behind it, and on a CPU rasterizer block the calling thread for the length of that draw.
   */
  readonly gpuIdle?: boolean;
  /** Optional (impostor, grid): lighting mode and parameters (lighting/lighting-settings.ts); throws LightingError on a bad value. */
  setLighting?(change: Partial<LightingSettings>): void;
  /** Settings as set, and the mode actually drawn (phong when float render targets are missing). */
  readonly lighting?: LightingSettings;
  readonly effectiveLightingMode?: LightingMode;
  /** Optional (impostor, grid): triangle meshes drawn with the spheres in one depth buffer. */
  setMeshes?(meshes: readonly MeshMessage[]): void;
  /** Milliseconds per pass of the last measured frame (spheres, meshes, ssao, blurX, blurY, edges, composite: those that ran). */
  readonly passMs?: Record<string, number>;
  /** Optional (grid): how empty cells are skipped now (grid-renderer.ts); the image is the same. */
  readonly emptySpaceSkip?: 'chessboard' | 'octant';
  /** Optional (grid): whether the scene's sphere pairs were uploaded ahead of it (stagePairs) and taken over. */
  readonly pairsUploadedAhead?: boolean;
  /** Resize the drawing buffer (CSS pixels × devicePixelRatio handled by the Viewer). */
  resize(width: number, height: number): void;
  dispose(): void;
}
