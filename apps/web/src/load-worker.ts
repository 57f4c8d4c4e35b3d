/// <reference lib="webworker" />
/**
 * Module worker: fetches a molecule message (reporting download progress), decodes it, colours
 * the atoms and, for client-side preprocessing, builds the uniform grid, then hands the typed
 * arrays to the main thread as transferables. The per-atom attributes needed for colouring stay
 * here so a colour change is one loop in this worker and no refetch.
 */
import { decodeMolecule, dequantizePositions, quantizePositions, type MoleculeMessage } from '@vizstream/codec';
import { colorAtoms } from '@vizstream/structure';
import { buildGridParallel, gridSlabWorkerReady, PARALLEL_GRID_MIN_ATOMS, warmGridSlabHelperCode, warmGridSlabWorker } from './grid-build-parallel.ts';
import { gridBuildWarmupSteps, runSteps } from './grid-build-warmup.ts';
import type { SceneData } from '@vizstream/render';
import { assemblePrepacked, octantDistanceCodesOfSlabs, placedPairs, sphereWords, type PrepackedGrid } from '@vizstream/render/grid-packing';
import { errorFromBody, ApiError } from './api.ts';
import type { ColorScheme } from './view-state.ts';
import type {
  GridSummary,
  LoadRequest,
  LoadTimings,
  LoadPhase,
  WorkerReply,
  WorkerRequest,
} from './worker-protocol.ts';

declare const self: DedicatedWorkerGlobalScope;

/** Largest assembly the worker materializes to build a client-side grid. */
const MAX_EXPANDED_ATOMS = 10_000_000;
const PROGRESS_INTERVAL_MS = 50;
/** Longest wait for the grid-slab helper to finish starting before a large client-side grid build. */
const HELPER_READY_CAP_MS = 300;

interface ColorAttributes {
  element: Uint8Array;
  chainIndex: Uint16Array | Uint32Array;
  residueKind: Uint8Array;
  bFactor: Float32Array;
}

/**
 * Attributes of decoded loads, kept for recolouring: the one on screen (committed) and any newer
 * one the main thread has not shown yet (it may fail to upload, leaving the old one on screen).
 */
const kept = new Map<number, ColorAttributes>();
const inFlight = new Map<number, AbortController>();

function post(msg: WorkerReply, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function progress(seq: number, phase: LoadPhase, loaded: number, total: number | null): void {
  post({ type: 'progress', seq, phase, loaded, total });
}

function headerMs(h: Headers, name: string): number | null {
  const v = h.get(name);
  if (v === null || v.trim() === '') return null;
  const n = Number(v);
  return Number.isFinite(n) ? n : null;
}

/** Fetch the body with progress; returns the bytes as one ArrayBuffer. */
async function download(req: LoadRequest, signal: AbortSignal): Promise<{ body: ArrayBuffer; headers: Headers; ms: number }> {
  const t0 = performance.now();
  let res: Response;
  try {
    res = await fetch(req.url, { signal, headers: { accept: 'application/octet-stream' } });
  } catch (e) {
    if (signal.aborted) throw e;
    throw new ApiError(`Network error while fetching the structure: ${(e as Error).message}`);
  }
  if (!res.ok) throw errorFromBody(res.status, res.statusText, await res.text().catch(() => ''));
  const lenHeader = res.headers.get('content-length');
  // Content-Length counts encoded bytes; with a compressed transfer the stream yields more.
  const encoded = (res.headers.get('content-encoding') ?? 'identity') !== 'identity';
  let total: number | null = lenHeader !== null && !encoded ? Number(lenHeader) : null;
  if (total !== null && !(Number.isFinite(total) && total >= 0)) total = null;
  progress(req.seq, 'download', 0, total);
  if (!res.body) {
    const body = await res.arrayBuffer();
    return { body, headers: res.headers, ms: performance.now() - t0 };
  }
  const reader = res.body.getReader();
  let buf = total !== null ? new Uint8Array(total) : null;
  const chunks: Uint8Array[] = [];
  let loaded = 0;
  let lastPost = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (buf) {
      if (loaded + value.length > buf.length) {
        // Longer than announced: fall back to collecting chunks.
        chunks.push(buf.subarray(0, loaded));
        buf = null;
        total = null;
      } else {
        buf.set(value, loaded);
      }
    }
    if (!buf) chunks.push(value);
    loaded += value.length;
    const now = performance.now();
    if (now - lastPost > PROGRESS_INTERVAL_MS) {
      lastPost = now;
      progress(req.seq, 'download', loaded, total);
    }
  }
  progress(req.seq, 'download', loaded, total ?? loaded);
  let body: ArrayBuffer;
  if (buf) {
    body = loaded === buf.length ? buf.buffer : buf.slice(0, loaded).buffer;
  } else {
    const all = new Uint8Array(loaded);
    let o = 0;
    for (const c of chunks) {
      all.set(c, o);
      o += c.length;
    }
    body = all.buffer;
  }
  return { body, headers: res.headers, ms: performance.now() - t0 };
}

function isIdentity(op: Float32Array, o: number): boolean {
  const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];
  for (let i = 0; i < 12; i++) if (Math.abs(op[o + i]! - id[i]!) > 1e-6) return false;
  return true;
}

/** True when the message draws every atom exactly once, untransformed. */
function isMaterialized(m: MoleculeMessage): boolean {
  if (m.groups.length === 0) return true;
  if (m.groups.length !== 1) return false;
  const g = m.groups[0]!;
  return g.start === 0 && g.count === m.atomCount && g.operators.length === 12 && isIdentity(g.operators, 0);
}

interface Materialized {
  count: number;
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  radii: Float32Array;
  attrs: ColorAttributes;
  /** New quantized positions when the assembly was expanded. */
  positions: Uint16Array | null;
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
}

/**
 * Dequantized x/y/z of every drawn atom. A multi-operator assembly is expanded (each group's atoms
 * once per operator) because a grid indexes concrete atoms; the expansion is bounded.
 */
function materialize(m: MoleculeMessage, attrs: ColorAttributes): Materialized {
  const xyz = dequantizePositions(m.positions, m.bboxMin, m.bboxMax);
  if (isMaterialized(m)) {
    const n = m.atomCount;
    const x = new Float32Array(n);
    const y = new Float32Array(n);
    const z = new Float32Array(n);
    for (let i = 0, j = 0; i < n; i++, j += 3) {
      x[i] = xyz[j]!;
      y[i] = xyz[j + 1]!;
      z[i] = xyz[j + 2]!;
    }
    return { count: n, x, y, z, radii: m.radii, attrs, positions: null, bboxMin: m.bboxMin, bboxMax: m.bboxMax };
  }
  const total = expandedCount(m);
  if (total > MAX_EXPANDED_ATOMS) {
    throw new Error(
      `Assembly has ${total.toLocaleString('en-US')} atoms; client-side grid building is limited to ` +
        `${MAX_EXPANDED_ATOMS.toLocaleString('en-US')}. Use server preprocessing or the impostor renderer.`,
    );
  }
  const x = new Float32Array(total);
  const y = new Float32Array(total);
  const z = new Float32Array(total);
  const radii = new Float32Array(total);
  const element = new Uint8Array(total);
  const chainIndex = new Uint32Array(total);
  const residueKind = new Uint8Array(total);
  const bFactor = new Float32Array(total);
  let k = 0;
  let lo0 = Infinity, lo1 = Infinity, lo2 = Infinity, hi0 = -Infinity, hi1 = -Infinity, hi2 = -Infinity;
  for (const g of m.groups) {
    const ops = g.operators;
    const from = g.start, to = g.start + g.count;
    for (let o = 0; o + 12 <= ops.length; o += 12) {
      // The per-atom values of this copy are the group's own: block copies.
      radii.set(m.radii.subarray(from, to), k);
      element.set(attrs.element.subarray(from, to), k);
      chainIndex.set(attrs.chainIndex.subarray(from, to), k);
      residueKind.set(attrs.residueKind.subarray(from, to), k);
      bFactor.set(attrs.bFactor.subarray(from, to), k);
      const r00 = ops[o]!, r01 = ops[o + 1]!, r02 = ops[o + 2]!, t0 = ops[o + 3]!;
      const r10 = ops[o + 4]!, r11 = ops[o + 5]!, r12 = ops[o + 6]!, t1 = ops[o + 7]!;
      const r20 = ops[o + 8]!, r21 = ops[o + 9]!, r22 = ops[o + 10]!, t2 = ops[o + 11]!;
      for (let i = from; i < to; i++, k++) {
        const px = xyz[3 * i]!, py = xyz[3 * i + 1]!, pz = xyz[3 * i + 2]!;
        const qx = r00 * px + r01 * py + r02 * pz + t0;
        const qy = r10 * px + r11 * py + r12 * pz + t1;
        const qz = r20 * px + r21 * py + r22 * pz + t2;
        x[k] = qx;
        y[k] = qy;
        z[k] = qz;
        if (qx < lo0) lo0 = qx;
        if (qx > hi0) hi0 = qx;
        if (qy < lo1) lo1 = qy;
        if (qy > hi1) hi1 = qy;
        if (qz < lo2) lo2 = qz;
        if (qz > hi2) hi2 = qz;
      }
    }
  }
  if (total === 0) lo0 = lo1 = lo2 = hi0 = hi1 = hi2 = 0;
  const bboxMin: [number, number, number] = [lo0, lo1, lo2];
  const bboxMax: [number, number, number] = [hi0, hi1, hi2];
  const positions = quantizePositions(x, y, z, bboxMin, bboxMax);
  return {
    count: total,
    x,
    y,
    z,
    radii,
    attrs: { element, chainIndex, residueKind, bFactor },
    positions,
    bboxMin,
    bboxMax,
  };
}

/** Atoms after expanding every group's operators. */
function expandedCount(m: MoleculeMessage): number {
  if (m.groups.length === 0) return m.atomCount;
  let total = 0;
  for (const g of m.groups) total += g.count * Math.floor(g.operators.length / 12);
  return total;
}

function colorsFor(scheme: ColorScheme, attrs: ColorAttributes): Uint8Array {
  return colorAtoms(scheme, attrs);
}

async function load(req: LoadRequest): Promise<void> {
  const t0 = performance.now();
  const ctrl = new AbortController();
  inFlight.set(req.seq, ctrl);
  try {
    const { body, headers, ms: downloadMs } = await download(req, ctrl.signal);
    if (ctrl.signal.aborted) return;

    progress(req.seq, 'decode', 0, 1);
    const td = performance.now();
    let m: MoleculeMessage;
    try {
      m = decodeMolecule(body);
    } catch (e) {
      throw new Error(`Could not decode the molecule message (${body.byteLength} bytes): ${(e as Error).message}`);
    }
    const decodeMs = performance.now() - td;

    // Copies: the decoded arrays may be views into `body`, whose buffer is transferred below.
    let attrs: ColorAttributes = {
      element: m.element.slice(),
      chainIndex: m.chainIndex.slice(),
      residueKind: m.residueKind.slice(),
      bFactor: m.bFactor.slice(),
    };

    let scene: SceneData;
    let expanded = false;
    let clientGridMs: number | null = null;
    let gridBuildMs: number | null = null;
    let gridSummary: GridSummary | null = null;
    let colorMs = 0;

    if (req.grid === 'client') {
      progress(req.seq, 'grid', 0, 1);
      const tg = performance.now();
      // The build below runs without a break; a helper still starting would get its slab only
      // after this thread's own (grid-build-parallel.ts), so let it finish starting first.
      if (expandedCount(m) >= PARALLEL_GRID_MIN_ATOMS) await gridSlabWorkerReady(HELPER_READY_CAP_MS);
      if (ctrl.signal.aborted) return;
      const mat = materialize(m, attrs);
      // The grid renderer's textures are packed here too, slab by slab beside the build, with
      // the octant empty-space codes: the page only uploads them, and its first frame already
      // skips empty space by direction.
      const words = sphereWords(mat.positions ?? m.positions, mat.radii);
      const built = await buildGridParallel(mat.x, mat.y, mat.z, mat.radii, {
        ...(req.density !== undefined ? { density: req.density } : {}),
        ...(req.assign !== undefined ? { assign: req.assign } : {}),
      }, words.words);
      const grid = built.grid;
      if (built.packed) {
        // The pairs go to the page now, to be uploaded while the codes below are computed.
        const parts = placedPairs(built.packed);
        post({ type: 'grid-pairs', seq: req.seq, parts }, [...new Set(parts.flatMap((p) => [p.spheres.buffer, p.atomList.buffer]))]);
        for (const s of built.packed) {
          s.spheres = new Uint32Array(0); // transferred: the page puts them back (staged-grid-pairs.ts)
          s.atomList = new Uint32Array(0);
        }
      }
      const prepacked: PrepackedGrid | undefined = built.packed
        ? assemblePrepacked(grid.dims, built.packed, octantDistanceCodesOfSlabs(grid.dims, built.packed), words.radiusScale, true)
        : undefined;
      clientGridMs = performance.now() - tg;
      gridBuildMs = grid.stats?.buildMs ?? null;
      gridSummary = {
        dims: grid.dims,
        nonEmpty: grid.stats?.nonEmpty ?? null,
        maxPerCell: grid.stats?.maxPerCell ?? null,
        references: grid.stats?.references ?? grid.atomIndices.length,
      };
      attrs = mat.attrs;
      expanded = mat.positions !== null;
      progress(req.seq, 'color', 0, 1);
      const tc = performance.now();
      const colors = colorsFor(req.color, attrs);
      colorMs = performance.now() - tc;
      scene = {
        atomCount: mat.count,
        bboxMin: mat.bboxMin,
        bboxMax: mat.bboxMax,
        positions: mat.positions ?? m.positions,
        radii: mat.radii,
        colors,
        groups: expanded
          ? [{ start: 0, count: mat.count, operators: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]) }]
          : m.groups,
        grid: {
          dims: grid.dims, origin: grid.origin, cellSize: grid.cellSize, cells: grid.cells, atomIndices: grid.atomIndices, prepacked,
          ...(built.slabs ? { slabs: built.slabs } : {}),
        },
      };
    } else {
      progress(req.seq, 'color', 0, 1);
      const tc = performance.now();
      const colors = colorsFor(req.color, attrs);
      colorMs = performance.now() - tc;
      if (req.grid === 'server' && !m.grid) throw new Error('The server sent no grid although grid=1 was requested');
      if (m.grid) {
        gridSummary = { dims: m.grid.dims, nonEmpty: null, maxPerCell: null, references: m.grid.atomIndices.length };
      }
      scene = {
        atomCount: m.atomCount,
        bboxMin: m.bboxMin,
        bboxMax: m.bboxMax,
        positions: m.positions,
        radii: m.radii,
        colors,
        groups: m.groups,
        ...(m.grid ? { grid: m.grid } : {}),
      };
    }
    if (ctrl.signal.aborted) return;

    const timings: LoadTimings = {
      downloadMs,
      bytes: body.byteLength,
      parseMs: headerMs(headers, 'X-Vizstream-Parse-Ms'),
      preprocessMs: headerMs(headers, 'X-Vizstream-Preprocess-Ms'),
      decodeMs,
      colorMs,
      clientGridMs,
      gridBuildMs,
      workerMs: performance.now() - t0,
    };
    kept.set(req.seq, attrs);
    post(
      { type: 'loaded', seq: req.seq, name: m.name, chainIds: m.chainIds, color: req.color, scene, expanded, grid: gridSummary, timings },
      transferablesOf(scene),
    );
    scheduleWarmup();
  } catch (e) {
    if (ctrl.signal.aborted) return;
    post({
      type: 'error',
      seq: req.seq,
      message: e instanceof Error ? e.message : String(e),
      status: e instanceof ApiError ? e.status : null,
    });
  } finally {
    inFlight.delete(req.seq);
  }
}

/** The distinct ArrayBuffers behind the scene's arrays (a buffer listed twice is a DataCloneError). */
function transferablesOf(scene: SceneData): Transferable[] {
  const set = new Set<ArrayBuffer>();
  const add = (a: ArrayBufferView): void => {
    if (a.buffer instanceof ArrayBuffer && a.buffer.byteLength > 0) set.add(a.buffer);
  };
  add(scene.positions);
  add(scene.radii);
  add(scene.colors);
  for (const g of scene.groups) add(g.operators);
  if (scene.grid) {
    add(scene.grid.cells);
    add(scene.grid.atomIndices);
    for (const s of scene.grid.slabs ?? []) {
      add(s.cells);
      add(s.atomIndices);
    }
    for (const p of scene.grid.prepacked?.slabs ?? []) {
      add(p.cells);
      add(p.spheres);
      add(p.atomList);
    }
  }
  return [...set];
}

// A client-side grid of a large structure takes the second core: its helper starts now, while
// this worker is idle, rather than on the first such load (see warmGridSlabWorker).
warmGridSlabWorker();

/** Delay after the first load before the build code is warmed (grid-build-warmup.ts). */
const WARMUP_AFTER_MS = 250;
let warmupScheduled = false;

/** Once, a little after the first load: warm the grid build here and in the slab helper. */
function scheduleWarmup(): void {
  if (warmupScheduled) return;
  warmupScheduled = true;
  setTimeout(() => {
    if (inFlight.size > 0) { warmupScheduled = false; return; } // a load is running: after the next one
    warmGridSlabHelperCode();
    runSteps(gridBuildWarmupSteps());
  }, WARMUP_AFTER_MS);
}

self.onmessage = (ev: MessageEvent<WorkerRequest>) => {
  const req = ev.data;
  switch (req.type) {
    case 'load':
      for (const [seq, c] of inFlight) if (seq < req.seq) c.abort();
      void load(req);
      break;
    case 'commit':
      for (const seq of [...kept.keys()]) if (seq !== req.seq) kept.delete(seq);
      break;
    case 'cancel':
      inFlight.get(req.seq)?.abort();
      break;
    case 'recolor': {
      const attrs = kept.get(req.seq);
      if (!attrs) {
        post({ type: 'error', seq: req.seq, message: 'No loaded molecule to recolour', status: null, recolor: true });
        break;
      }
      try {
        const t = performance.now();
        const colors = colorsFor(req.color, attrs);
        post({ type: 'colors', seq: req.seq, color: req.color, colors, ms: performance.now() - t }, [colors.buffer]);
      } catch (e) {
        post({ type: 'error', seq: req.seq, message: (e as Error).message, status: null, recolor: true });
      }
      break;
    }
  }
};
