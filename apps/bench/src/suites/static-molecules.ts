/**
 * Static molecules: the rows of the thesis's Table 4.1 (preprocessing on server and client,
 * bytes, load time, frame rate per renderer) and the same structures in NGL, Mol* and 3Dmol.js in
 * the same browser on the same canvas, reported as ratios to ours.
 *
 * One repetition = a fresh server process (cold parse and payload caches) and fresh pages. Per
 * dataset: a cold load and a warm load of the impostor view, then frame rate for every renderer
 * (grid renderers with the grid built on the server), then the grid built in the worker. Every
 * frame rate is taken over ≥ minMs and ≥ minFrames, each frame finished by a 1-pixel read-back;
 * the share of the screen covered is measured on a still of the fitted view next to it.
 */
import { markPartialDraws } from '../partial-draws.ts';
import { matchedRunsFor, peerRunName, type MatchedRun } from '../matched-runs.ts';
import { existsSync, statSync } from 'node:fs';
import type { BrowserContext, Page } from '@playwright/test';
import { decodeMolecule } from '@vizstream/codec';
import { OrbitCamera } from '../../../../packages/render/src/camera.ts';
import { coverageMask, spheresOfMolecule, type Spheres } from '../../../../e2e/analytic.ts';
import { startServer } from '../../../../e2e/server-process.ts';
import { coverage, guardedContext, iou, TimeoutError, viewImage, within } from '../browser.ts';
import { DATASETS, datasetPath, structureRoots, ensureGenerated, type Dataset } from '../datasets.ts';
import { peerVersion, startFileServer } from '../file-server.ts';
import { openOurs, ourChange, ourSpin, ourStill } from '../ours.ts';
import { PEERS, openPeer, peerLoad, peerSpin, type PeerSpec } from '../peers.ts';
import { bytesText, figure, fmt } from '../stats.ts';
import { thumbnail } from '../thumbnail.ts';
import type { BenchContext, BenchSuite, Cell, Figure, LinePlot, Section, SectionImage, Table } from '../suite.ts';

const RENDERERS = ['impostor', 'grid', 'grid-webgl1', 'polygon'] as const;
type Renderer = (typeof RENDERERS)[number];

interface FrameRun { fps: number; frames: number; ms: number; frameMsMedian: number; coverage: number; iou: number | null }
interface OurRun {
  rep: number;
  cold: { loadMs: number; bytes: number; downloadMs: number; parseMs: number; preprocessMs: number; decodeMs: number };
  warmLoadMs: number;
  /**
   * Request to first frame of the grid view with the grid built in the page's worker (warm
   * server), opened from a link in a fresh page: the load runs beside the page's own start-up.
   * Null where the grid renderer is unavailable.
   */
  gridClientLoadMs: number | null;
  /**
   * The same view requested in a viewer already open (showing the smallest listed structure in the
   * grid view): as the peers' loads are timed, with the library loaded. Null where unavailable.
   */
  gridOpenLoadMs: number | null;
  atomsDrawn: number;
  renderers: Partial<Record<Renderer, FrameRun | { error: string }>>;
  serverGrid: { bytes: number; preprocessMs: number; downloadMs: number; switchMs: number } | null;
  clientGrid: { bytes: number; gridMs: number; downloadMs: number; switchMs: number } | null;
  /** Our fastest renderer when zoomed in or out to the screen share of the fastest peer run of this repetition (`peer`). */
  matched: (MatchedRun & { renderer: Renderer; frames: number; target: number }) | null;
}
interface PeerRun {
  rep: number; peer: string; variant: string; variantLabel: string; status: 'ok' | 'timeout' | 'crashed' | 'partial';
  message?: string; loadMs?: number; fps?: number; frames?: number; ms?: number; coverage?: number; buffer?: [number, number]; atoms?: number | null;
}
interface DatasetResult {
  dataset: Dataset; ours: OurRun[]; peers: PeerRun[]; gridDims: [number, number, number] | null; fileBytes: number; unavailable: Record<string, string>;
  /** Renderers that reached the frame-rate cap in an earlier repetition: not spun again (the same cap would be reached). */
  tooSlow: Partial<Record<Renderer, string>>;
}

const LARGE = 500_000;

function isFrame(r: FrameRun | { error: string } | undefined): r is FrameRun {
  return !!r && 'fps' in r;
}

function median(xs: number[]): number {
  return figure(xs, '').median;
}

async function spheresFromServer(base: string, id: string, assembly: string): Promise<Spheres> {
  const res = await fetch(`${base}/api/structures/${encodeURIComponent(id)}?assembly=${assembly}&grid=0`);
  if (res.status !== 200) throw new Error(`payload for ${id}: HTTP ${res.status}`);
  return spheresOfMolecule(decodeMolecule(new Uint8Array(await res.arrayBuffer())));
}

async function gridDims(base: string, id: string, assembly: string): Promise<[number, number, number] | null> {
  const res = await fetch(`${base}/api/structures/${encodeURIComponent(id)}?assembly=${assembly}&grid=1`);
  if (res.status !== 200) return null;
  const m = decodeMolecule(new Uint8Array(await res.arrayBuffer()));
  return m.grid ? [...m.grid.dims] as [number, number, number] : null;
}

function analyticMask(camera: string, spheres: Spheres, width: number, height: number): Uint8Array {
  const vs = OrbitCamera.fromString(camera).viewState(width, height);
  return coverageMask({ view: Array.from(vs.view), projection: Array.from(vs.projection), width, height }, spheres);
}

function isLimit(message: string): boolean {
  return /limit|too many|413/i.test(message);
}

function isCrash(message: string): boolean {
  return /crash|Target closed|has been closed|out of memory/i.test(message);
}

/**
 * Request to first frame of `id` in the grid view with a client-side grid, asked of a viewer that
 * is already open: the page first shows the smallest listed structure (other than `id`) in that
 * view, then `vizstream.load` requests `id`. This is how the peers' loads are timed (their
 * library loaded and ready, then the request).
 */
async function openViewerLoad(context: BrowserContext, base: string, id: string, assembly: string, width: number, height: number, capMs: number, errors: string[]): Promise<number> {
  const res = await fetch(`${base}/api/structures`);
  if (!res.ok) throw new Error(`GET /api/structures: HTTP ${res.status}`);
  const list = (await res.json()) as { id: string; bytes: number }[];
  const first = list.filter((e) => e.id !== id).sort((a, b) => a.bytes - b.bytes)[0];
  if (!first) throw new Error('the server lists no other structure to open first');
  const V = await openOurs(context, base, { structure: first.id, assembly: '0', renderer: 'grid', pre: 'client', color: 'element' }, width, height, capMs);
  try {
    errors.push(...V.errors);
    const outcome = await within(capMs, `vizstream load of ${id} in an open viewer`, V.page.evaluate(async ([s, a]) => {
      try { await window.vizstream.load({ structure: s, assembly: a }); return null; } catch (e) { return String((e as Error).message ?? e); }
    }, [id, assembly] as const));
    if (outcome !== null) throw new Error(`vizstream: ${outcome}`);
    const stats = await V.page.evaluate(() => window.vizstream.stats());
    if (stats.structure !== id) throw new Error(`the open viewer shows ${String(stats.structure)}, not ${id}`);
    return stats.loadMs ?? NaN;
  } finally {
    await V.page.close();
  }
}

async function measureOurs(ctx: BenchContext, base: string, id: string, d: Dataset, rep: number, res: DatasetResult, ctxPages: Awaited<ReturnType<typeof guardedContext>>, analytic: { spheres: Spheres | null }, images: SectionImage[], match: { coverage: number; peer: string } | null): Promise<OurRun | null> {
  const { config: c } = ctx;
  const params = { structure: id, assembly: d.assembly, renderer: 'impostor', color: 'element', pre: 'server' };
  const tag = `${d.key} rep ${rep + 1}`;
  const A = await openOurs(ctxPages.context, base, params, c.width, c.height, c.loadCapMs);
  const s0 = A.stats;
  await A.page.close();
  // The view a user opens for the fastest first frame of a large structure: the grid renderer,
  // its grid built in the page's worker from the small payload (no 80 MB server grid). Opened
  // while no other page of ours is open (as every first frame here and the peers' are timed),
  // so that a loaded million-atom page does not share the cores and the renderer process.
  let gridClientLoadMs: number | null = null;
  let gridOpenLoadMs: number | null = null;
  const gridErrors: string[] = [];
  if (!res.unavailable.grid) {
    try {
      const G = await openOurs(ctxPages.context, base, { ...params, renderer: 'grid', pre: 'client' }, c.width, c.height, c.loadCapMs);
      gridClientLoadMs = G.stats.loadMs ?? NaN;
      gridErrors.push(...G.errors);
      await G.page.close();
    } catch (e) {
      ctx.log(`${tag}: grid view with a client-side grid did not load (${(e as Error).message})`);
    }
    try {
      gridOpenLoadMs = await openViewerLoad(ctxPages.context, base, id, d.assembly, c.width, c.height, c.loadCapMs, gridErrors);
    } catch (e) {
      ctx.log(`${tag}: grid view with a client-side grid, requested in an open viewer, did not load (${(e as Error).message})`);
    }
  }
  const B = await openOurs(ctxPages.context, base, params, c.width, c.height, c.loadCapMs);
  let page: Page = B.page;
  try {
    const run: OurRun = {
      rep,
      cold: { loadMs: s0.loadMs ?? NaN, bytes: s0.bytes ?? NaN, downloadMs: s0.downloadMs ?? NaN, parseMs: s0.parseMs ?? NaN, preprocessMs: s0.preprocessMs ?? NaN, decodeMs: s0.decodeMs ?? NaN },
      warmLoadMs: B.stats.loadMs ?? NaN,
      gridClientLoadMs,
      gridOpenLoadMs,
      atomsDrawn: B.stats.atomsDrawn,
      renderers: {}, serverGrid: null, clientGrid: null, matched: null,
    };
    if (!Number.isFinite(run.cold.loadMs) || !Number.isFinite(run.warmLoadMs)) ctx.fail(`${tag}: load time is not a number`);
    if (B.stats.atomsDrawn !== d.atoms) ctx.log(`${tag}: ${B.stats.atomsDrawn} atoms drawn, expected ${d.atoms} (culling or a different count)`);
    const camera = await page.evaluate(() => window.vizstream.camera());
    if (!camera) throw new Error('page has no camera');
    if (analytic.spheres === null && rep === 0) analytic.spheres = await spheresFromServer(base, id, d.assembly);
    const expected = analytic.spheres ? analyticMask(camera, analytic.spheres, c.width, c.height) : null;

    let timedOut = false;
    for (const r of RENDERERS) {
      if (res.unavailable[r]) continue;
      if (res.tooSlow[r]) { run.renderers[r] = { error: `too slow in an earlier repetition: ${res.tooSlow[r]}` }; continue; }
      try {
        if (r !== 'impostor') {
          const t = performance.now();
          const st = await ourChange(page, 'renderer', r, c.loadCapMs);
          if (r === 'grid') run.serverGrid = { bytes: st.bytes ?? NaN, preprocessMs: st.preprocessMs ?? NaN, downloadMs: st.downloadMs ?? NaN, switchMs: performance.now() - t };
        }
        await ourStill(page, camera);
        const { image } = await viewImage(page, c.width, c.height);
        const cov = coverage(image);
        if (cov.share < 0.002) ctx.fail(`${tag} ${r}: blank canvas (${(cov.share * 100).toFixed(2)} % covered)`);
        if (rep === 0 && r === 'impostor') images.push(thumbnail(`${d.label}: vizstream impostor`, image));
        const spin = await ourSpin(page, { minMs: c.minMs, minFrames: c.minFrames, capMs: c.capMs, dps: c.spinDps });
        if (!Number.isFinite(spin.fps) || spin.frames === 0) ctx.fail(`${tag} ${r}: no finished frames`);
        if (spin.frames < c.minFrames) ctx.log(`${tag} ${r}: only ${spin.frames} frames within ${c.capMs / 1000} s (slow, reported as is)`);
        const fit = expected ? iou(cov.mask, expected) : null;
        // A frame rate of a wrong picture is no measurement: the still must match the projected spheres.
        if (fit !== null && fit < 0.8) ctx.fail(`${tag} ${r}: the picture does not match the projected spheres (IoU ${fit.toFixed(3)}, ${(cov.share * 100).toFixed(1)} % covered)`);
        run.renderers[r] = { fps: spin.fps, frames: spin.frames, ms: spin.ms, frameMsMedian: median(spin.frameMs), coverage: cov.share, iou: fit };
        ctx.log(`${tag} ${r}: ${spin.fps.toFixed(2)} fps over ${spin.frames} frames, ${(cov.share * 100).toFixed(1)} % covered`);
      } catch (e) {
        const msg = (e as Error).message;
        if (isLimit(msg)) { res.unavailable[r] = msg; ctx.log(`${tag} ${r}: unavailable (${msg})`); continue; }
        if (e instanceof TimeoutError) {
          // Slow, not broken: keep what was measured. The page is still busy drawing: the
          // matched-coverage spin and the client-grid columns below run on a fresh page.
          run.renderers[r] = { error: `too slow: ${msg}` };
          res.tooSlow[r] = msg;
          ctx.log(`${tag} ${r}: too slow (${msg}); the other measurements go on in a fresh page, later repetitions skip it`);
          timedOut = true;
          break;
        }
        throw e;
      }
    }
    // Framed like the fastest peer, our renderers within 2× of our fastest at our own fit (the
    // order can change with the framing: the grid's cost follows covered pixels, the impostors'
    // atoms); the fastest of them counts.
    const own = RENDERERS.flatMap((k) => { const m = run.renderers[k]; return m && 'fps' in m ? [{ k, fps: m.fps, coverage: m.coverage }] : []; });
    const top = Math.max(0, ...own.map((o) => o.fps));
    if (timedOut) {
      await page.close();
      page = (await openOurs(ctxPages.context, base, params, c.width, c.height, c.loadCapMs)).page;
      await ourStill(page, camera);
    }
    if (match !== null) {
      for (const o of own.filter((x) => x.fps >= top / 2)) {
        await ourChange(page, 'renderer', o.k, c.loadCapMs);
        const m = await matchedSpin(ctx, page, camera, o.k, o.coverage, match, tag);
        if (m && (!run.matched || m.fps > run.matched.fps)) run.matched = m;
      }
    }
    // The grid built in the worker instead (Table 4.1's client-side columns); any grid renderer will do.
    if (!res.unavailable['grid-webgl1'] || !res.unavailable.grid) {
      const gridRenderer = !res.unavailable.grid ? 'grid' : 'grid-webgl1';
      await ourChange(page, 'renderer', gridRenderer, c.loadCapMs);
      const t = performance.now();
      const st = await ourChange(page, 'pre', 'client', c.loadCapMs);
      run.clientGrid = { bytes: st.bytes ?? NaN, gridMs: st.clientGridMs ?? NaN, downloadMs: st.downloadMs ?? NaN, switchMs: performance.now() - t };
      if (!Number.isFinite(run.clientGrid.gridMs)) ctx.fail(`${tag}: client grid time is not a number`);
    }
    const errs = [...A.errors, ...B.errors, ...gridErrors];
    if (errs.length) ctx.fail(`${tag}: page errors: ${errs.join('; ')}`);
    return run;
  } finally {
    await page.close();
  }
}

/**
 * Zoom our view in or out (camera distance only) until it covers `target` of the screen, the
 * share the fastest peer covers (coverage goes about as 1/distance²), then measure: our frame
 * rate at that peer's framing, so the ratio is neither flattered by a looser fit nor penalized
 * by a tighter one (on a CPU rasterizer cost follows shaded pixels).
 */
async function matchedSpin(ctx: BenchContext, page: Page, camera: string, renderer: Renderer, current: number, match: { coverage: number; peer: string }, tag: string): Promise<OurRun['matched']> {
  const c = ctx.config;
  const target = match.coverage;
  const cam = OrbitCamera.fromString(camera);
  let share = current;
  for (let i = 0; i < 6 && Math.abs(share / target - 1) > 0.03; i++) {
    cam.zoom(Math.min(4, Math.max(0.25, Math.sqrt(target / Math.max(share, 1e-4)))));
    await ourStill(page, cam.toString());
    share = coverage((await viewImage(page, c.width, c.height)).image).share;
  }
  const spin = await ourSpin(page, { minMs: c.minMs, minFrames: c.minFrames, capMs: c.capMs, dps: c.spinDps });
  if (!Number.isFinite(spin.fps) || spin.frames === 0) ctx.fail(`${tag} ${renderer} matched: no finished frames`);
  ctx.log(`${tag} ${renderer} at ${(share * 100).toFixed(1)} % covered (fastest peer ${match.peer} ${(target * 100).toFixed(1)} %): ${spin.fps.toFixed(2)} fps over ${spin.frames} frames`);
  await ourStill(page, camera);
  return { peer: match.peer, renderer, fps: spin.fps, frames: spin.frames, coverage: share, target };
}

async function measurePeer(ctx: BenchContext, fileUrl: string, spec: PeerSpec, d: Dataset, rep: number, ctxPages: Awaited<ReturnType<typeof guardedContext>>, images: SectionImage[]): Promise<PeerRun[]> {
  const { config: c } = ctx;
  const out: PeerRun[] = [];
  const url = `${fileUrl}/data/${d.file}`;
  const variants = [{ id: 'default', label: 'default', creation: true }, ...spec.creationVariants.map((v) => ({ ...v, creation: true }))];
  for (const v of variants) {
    const tag = `${d.key} rep ${rep + 1} ${spec.label} ${v.id}`;
    const def = out.find((p) => p.variant === 'default');
    if (v.id !== 'default' && def && def.status !== 'ok') {
      // The default did not get through (timeout or crash): a variant with the same load would not either.
      out.push({ rep, peer: spec.label, variant: v.id, variantLabel: v.label, status: def.status, message: `not tried: the default ${def.status === 'timeout' ? 'timed out' : 'crashed'}` });
      continue;
    }
    let page: Page | null = null;
    try {
      const opened = await openPeer(ctxPages.context, fileUrl, spec, v.id, c.width, c.height, c.loadCapMs);
      page = opened.page;
      const l = await peerLoad(page, spec.label, url, d.format, d.assembly, c.loadCapMs);
      const info = await page.evaluate(() => window.bench.info());
      const runOne = async (variant: string, label: string, loadMs: number | undefined) => {
        await within(c.capMs + 60_000, `${spec.label} still`, page!.evaluate(() => window.bench.still()));
        const { image } = await viewImage(page!, c.width, c.height);
        const cov = coverage(image);
        if (cov.share < 0.002) ctx.fail(`${tag}: blank canvas (${(cov.share * 100).toFixed(2)} % covered)`);
        if (rep === 0 && variant === 'default') images.push(thumbnail(`${d.label}: ${spec.label} default`, image));
        const s = await peerSpin(page!, spec.label, { minMs: c.minMs, minFrames: c.minFrames, capMs: c.capMs, dps: c.spinDps });
        if (!Number.isFinite(s.fps) || s.frames === 0) ctx.fail(`${tag}: no finished frames`);
        const run: PeerRun = { rep, peer: spec.label, variant, variantLabel: label, status: 'ok', fps: s.fps, frames: s.frames, ms: s.ms, coverage: cov.share, buffer: [info.bufferWidth, info.bufferHeight], atoms: l.atoms };
        if (loadMs !== undefined) run.loadMs = loadMs;
        out.push(run);
        ctx.log(`${d.key} rep ${rep + 1} ${spec.label} ${variant}: ${loadMs !== undefined ? `load ${loadMs.toFixed(0)} ms, ` : ''}${s.fps.toFixed(2)} fps over ${s.frames} frames, ${(cov.share * 100).toFixed(1)} % covered, buffer ${info.bufferWidth}×${info.bufferHeight}`);
      };
      if (!Number.isFinite(l.loadMs)) ctx.fail(`${tag}: load time is not a number`);
      await runOne(v.id, v.label, l.loadMs);
      if (v.id === 'default') for (const rv of spec.runtimeVariants) {
        await within(c.capMs + 60_000, `${spec.label} variant`, page.evaluate((name) => window.bench.setVariant(name), rv.id));
        await runOne(rv.id, rv.label, undefined);
      }
      const errs = [...opened.errors, ...(await page.evaluate(() => window.bench.errors()))];
      if (errs.length) ctx.log(`${tag}: page errors: ${errs.join('; ')}`);
    } catch (e) {
      const msg = (e as Error).message;
      if (e instanceof TimeoutError || /Timeout/.test(msg)) {
        out.push({ rep, peer: spec.label, variant: v.id, variantLabel: v.label, status: 'timeout', message: msg.split('\n')[0]! });
        ctx.log(`${tag}: did not finish (${msg.split('\n')[0]})`);
      } else if (isCrash(msg)) {
        out.push({ rep, peer: spec.label, variant: v.id, variantLabel: v.label, status: 'crashed', message: msg.split('\n')[0]! });
        ctx.log(`${tag}: page crashed (${msg.split('\n')[0]})`);
      } else {
        ctx.fail(`${tag}: ${msg.split('\n').slice(0, 3).join(' ')}`);
      }
    } finally {
      if (page) await page.close().catch(() => undefined);
    }
  }
  return out;
}

function fig(xs: number[], unit: string): Figure | null {
  const f = figure(xs, unit);
  return f.n ? f : null;
}

function summarize(ctx: BenchContext, results: DatasetResult[], env: Record<string, unknown>, images: SectionImage[]): Section {
  const c = ctx.config;
  const rows41: Record<string, Cell>[] = [];
  const peerRows: Record<string, Cell>[] = [];
  const silhouette: Record<string, Cell>[] = [];
  const fpsSeries = new Map<string, { x: number; y: number; yMin: number; yMax: number; label: string }[]>();
  const loadSeries = new Map<string, { x: number; y: number; yMin: number; yMax: number; label: string }[]>();
  const bytesGroups: { label: string; bars: { name: string; value: number }[] }[] = [];
  const summaryRows: string[][] = [];
  const targets: { name: string; value: string; met: boolean | null }[] = [];
  const add = (m: typeof fpsSeries, name: string, x: number, f: Figure | null, label: string) => {
    if (!f) return;
    if (!m.has(name)) m.set(name, []);
    m.get(name)!.push({ x, y: f.median, yMin: f.min, yMax: f.max, label });
  };
  const perDataset: Record<string, unknown>[] = [];

  for (const r of results) {
    const d = r.dataset;
    const ours = r.ours;
    const fr = (k: Renderer) => fig(ours.map((o) => o.renderers[k]).filter(isFrame).map((x) => x.fps), 'fps');
    const cov = (k: Renderer) => median(ours.map((o) => o.renderers[k]).filter(isFrame).map((x) => x.coverage));
    const iouOf = (k: Renderer) => median(ours.map((o) => o.renderers[k]).filter(isFrame).map((x) => x.iou ?? NaN));
    const fpsBy: Record<string, Figure | null> = Object.fromEntries(RENDERERS.map((k) => [k, fr(k)]));
    const why = (k: Renderer): string | null => (r.unavailable[k] ? 'limit' : ours.some((o) => { const x = o.renderers[k]; return !!x && 'error' in x; }) ? 'too slow' : null);
    const coldLoad = fig(ours.map((o) => o.cold.loadMs), 'ms');
    const warmLoad = fig(ours.map((o) => o.warmLoadMs), 'ms');
    const gridClientLoad = fig(ours.map((o) => o.gridClientLoadMs ?? NaN), 'ms');
    const gridOpenLoad = fig(ours.map((o) => o.gridOpenLoadMs ?? NaN), 'ms');
    // Our fastest first frame: the impostor view (warm server, from a link), the grid view with a
    // client-side grid from a link, or that view requested in an open viewer (as the peers' loads).
    const loadCandidates = [
      { view: 'impostor view from a link', f: warmLoad },
      { view: 'grid view with a client-side grid, from a link', f: gridClientLoad },
      { view: 'grid view with a client-side grid, requested in an open viewer', f: gridOpenLoad },
    ].filter((x): x is { view: string; f: Figure } => x.f !== null);
    const bestLoad = loadCandidates.reduce<{ view: string; f: Figure } | null>((b, x) => (!b || x.f.median < b.f.median ? x : b), null);
    rows41.push({
      dataset: d.label, atoms: d.atoms,
      clientPre: fig(ours.map((o) => o.clientGrid?.gridMs ?? NaN), 'ms'),
      clientMem: ours[0]?.clientGrid ? bytesText(ours[0].clientGrid.bytes) : '–',
      clientLoad: fig(ours.map((o) => o.clientGrid?.downloadMs ?? NaN), 'ms'),
      serverPre: fig(ours.map((o) => o.serverGrid?.preprocessMs ?? NaN), 'ms'),
      serverMem: ours[0]?.serverGrid ? bytesText(ours[0].serverGrid.bytes) : (r.unavailable.grid ? 'limit' : '–'),
      serverLoad: fig(ours.map((o) => o.serverGrid?.downloadMs ?? NaN), 'ms'),
      parse: fig(ours.map((o) => o.cold.parseMs), 'ms'),
      coldLoad, warmLoad, gridClientLoad, gridOpenLoad,
      impostor: fpsBy.impostor ?? why('impostor'), grid: fpsBy.grid ?? why('grid'), gridWebgl1: fpsBy['grid-webgl1'] ?? why('grid-webgl1'), polygon: fpsBy.polygon ?? why('polygon'),
      gridRes: r.gridDims ? r.gridDims.join('×') : '–',
    });
    for (const k of RENDERERS) add(fpsSeries, `vizstream ${k}`, d.atoms, fpsBy[k] ?? null, d.label);
    add(loadSeries, 'vizstream (cold server)', d.atoms, coldLoad, d.label);
    add(loadSeries, 'vizstream (warm server)', d.atoms, warmLoad, d.label);
    add(loadSeries, 'vizstream grid view, client-side grid', d.atoms, gridClientLoad, d.label);
    add(loadSeries, 'vizstream grid view, client-side grid, open viewer', d.atoms, gridOpenLoad, d.label);
    silhouette.push({
      dataset: d.label,
      ...Object.fromEntries(RENDERERS.flatMap((k) => [[`${k}Fps`, fpsBy[k] ?? null], [`${k}Iou`, Number.isFinite(iouOf(k)) ? iouOf(k) : null]])),
    });
    const payloadNoGrid = median(ours.map((o) => o.cold.bytes));
    const payloadGrid = median(ours.map((o) => o.serverGrid?.bytes ?? NaN));
    bytesGroups.push({
      label: d.label,
      bars: [
        { name: `${d.format.toUpperCase()} file`, value: r.fileBytes / d.atoms },
        ...(Number.isFinite(payloadNoGrid) ? [{ name: 'vizstream payload', value: payloadNoGrid / d.atoms }] : []),
        ...(Number.isFinite(payloadGrid) ? [{ name: 'vizstream payload + grid', value: payloadGrid / d.atoms }] : []),
      ],
    });

    // Ours at its best renderer on this dataset, and each peer variant against it.
    let bestOurs: { k: Renderer; f: Figure } | null = null;
    for (const k of RENDERERS) { const f = fpsBy[k]; if (f && (!bestOurs || f.median > bestOurs.f.median)) bestOurs = { k, f }; }
    const keys = new Map<string, PeerRun[]>();
    for (const p of r.peers) { const key = `${p.peer}\u0000${p.variant}`; if (!keys.has(key)) keys.set(key, []); keys.get(key)!.push(p); }
    const peerFigures = [...keys.values()].map((runs) => {
      const ok = runs.filter((p) => p.status === 'ok');
      const first = runs[0]!;
      return {
        runs, ok, first, name: peerRunName(first),
        fpsF: fig(ok.map((p) => p.fps!), 'fps'),
        loadF: fig(ok.filter((p) => p.loadMs !== undefined).map((p) => p.loadMs!), 'ms'),
        covM: median(ok.map((p) => p.coverage!)),
      };
    });
    let bestPeer: { name: string; fps: number; cov: number } | null = null;
    let bestPeerLoad: { name: string; ms: number } | null = null;
    for (const p of peerFigures) {
      if (p.fpsF && (!bestPeer || p.fpsF.median > bestPeer.fps)) bestPeer = { name: p.name, fps: p.fpsF.median, cov: p.covM };
      if (p.loadF && (!bestPeerLoad || p.loadF.median < bestPeerLoad.ms)) bestPeerLoad = { name: p.name, ms: p.loadF.median };
    }
    // Framed like a peer: only the repetitions framed like that peer (matched-runs.ts).
    const matchedFor = (peer: string) => fig(matchedRunsFor(ours, peer).map((m) => m.fps), 'fps');
    const bestMatched = bestPeer ? matchedRunsFor(ours, bestPeer.name) : [];
    const matchedF = fig(bestMatched.map((m) => m.fps), 'fps');
    const matchedCov = median(bestMatched.map((m) => m.coverage));
    peerRows.push({ dataset: d.label, viewer: `vizstream ${bestOurs?.k ?? ''}`, variant: 'best renderer', loadMs: bestLoad?.f ?? null, fps: bestOurs?.f ?? null, coverage: bestOurs ? cov(bestOurs.k) * 100 : null, buffer: `${c.width}×${c.height}`, fpsRatio: null, matchedRatio: null, loadRatio: null, status: 'ok' });
    const matchedBy = [...new Set(bestMatched.map((m) => m.renderer))].join('/');
    if (matchedF) peerRows.push({ dataset: d.label, viewer: `vizstream ${matchedBy}`, variant: `framed to the fastest peer's coverage (${bestMatched.length} of ${ours.length} repetitions framed like ${bestPeer!.name})`, loadMs: null, fps: matchedF, coverage: matchedCov * 100, buffer: `${c.width}×${c.height}`, fpsRatio: null, matchedRatio: null, loadRatio: null, status: 'ok' });
    for (const { runs, ok, first, name, fpsF, loadF, covM } of peerFigures) {
      const status = ok.length === runs.length ? 'ok' : `${runs.length - ok.length}/${runs.length} ${runs.find((p) => p.status !== 'ok')!.status}`;
      const matchedHere = matchedFor(name);
      peerRows.push({
        dataset: d.label, viewer: first.peer, variant: first.variantLabel, loadMs: loadF, fps: fpsF, coverage: Number.isFinite(covM) ? covM * 100 : null,
        buffer: ok[0]?.buffer ? ok[0].buffer.join('×') : '–',
        fpsRatio: bestOurs && fpsF ? bestOurs.f.median / fpsF.median : null,
        matchedRatio: matchedHere && fpsF ? matchedHere.median / fpsF.median : null,
        loadRatio: bestLoad && loadF ? bestLoad.f.median / loadF.median : null,
        status,
      });
      add(fpsSeries, name, d.atoms, fpsF, d.label);
      if (first.variant === 'default' || loadF) add(loadSeries, name, d.atoms, loadF, d.label);
    }
    const fpsRatio = bestOurs && bestPeer ? bestOurs.f.median / bestPeer.fps : null;
    const matchedRatio = matchedF && bestPeer ? matchedF.median / bestPeer.fps : null;
    const ratioText = (x: number | null) => (x !== null ? `${fmt(x, 2)}×` : '–');
    const pct = (x: number) => `${fmt(x * 100, 1)} %`;
    const fpsTargetText = () =>
      `${ratioText(matchedRatio)} at matched coverage (${matchedF ? `${matchedBy} ${fmt(matchedF.median, 2)} fps at ${pct(matchedCov)}` : 'not measured'} vs ${bestPeer!.name} ${fmt(bestPeer!.fps, 2)} fps at ${pct(bestPeer!.cov)}); ` +
      `${ratioText(fpsRatio)} at own fit (${bestOurs!.k} ${fmt(bestOurs!.f.median, 2)} fps at ${pct(cov(bestOurs!.k))})`;
    const loadRatioCold = coldLoad && bestPeerLoad ? coldLoad.median / bestPeerLoad.ms : null;
    const loadRatioWarm = warmLoad && bestPeerLoad ? warmLoad.median / bestPeerLoad.ms : null;
    const loadRatioBest = bestLoad && bestPeerLoad ? bestLoad.f.median / bestPeerLoad.ms : null;
    summaryRows.push([
      d.label, String(d.atoms), fmt(bestLoad?.f.median, 0),
      ...RENDERERS.map((k) => fmt(fpsBy[k]?.median, 1)),
      bestPeer ? `${fmt(bestPeer.fps, 1)} ${bestPeer.name}` : '–',
      ratioText(fpsRatio), ratioText(matchedRatio),
      loadRatioBest !== null ? `${fmt(loadRatioBest, 2)}×` : '–',
    ]);
    if (d.atoms >= 900_000) {
      targets.push({ name: `${d.label}: best renderer ≥ 5× best peer fps`, value: fpsRatio !== null ? fpsTargetText() : 'no peer figure', met: fpsRatio !== null ? (matchedRatio ?? fpsRatio) >= 5 : null });
      const gridText = (gridClientLoad && bestPeerLoad ? `; grid view with a client-side grid from a link ${fmt(gridClientLoad.median / bestPeerLoad.ms, 2)}× (${fmt(gridClientLoad.median, 0)} ms)` : '')
        + (gridOpenLoad && bestPeerLoad ? `, requested in an open viewer ${fmt(gridOpenLoad.median / bestPeerLoad.ms, 2)}× (${fmt(gridOpenLoad.median, 0)} ms)` : '');
      targets.push({
        name: `${d.label}: request-to-first-frame ≤ 0.5× best peer`,
        value: loadRatioBest !== null
          ? `${fmt(loadRatioBest, 2)}× with the ${bestLoad!.view} (vs ${bestPeerLoad!.name} ${fmt(bestPeerLoad!.ms, 0)} ms); impostor view: cold server ${fmt(loadRatioCold, 2)}×, warm ${fmt(loadRatioWarm, 2)}× (${fmt(coldLoad?.median, 0)} / ${fmt(warmLoad?.median, 0)} ms)${gridText}`
          : 'no peer figure',
        met: loadRatioBest !== null ? loadRatioBest <= 0.5 : null,
      });
    } else if (d.atoms >= 40_000 && d.atoms <= 60_000) {
      targets.push({ name: `${d.label}: best renderer ≥ 1.5× best peer fps`, value: fpsRatio !== null ? fpsTargetText() : 'no peer figure', met: fpsRatio !== null ? (matchedRatio ?? fpsRatio) >= 1.5 : null });
    }
    const poly = iouOf('polygon'), imp = iouOf('impostor');
    if (Number.isFinite(poly) && Number.isFinite(imp)) {
      targets.push({ name: `${d.label}: polygon silhouette less accurate than impostor`, value: `IoU polygon ${fmt(poly, 3)} at ${fmt(fpsBy.polygon?.median, 1)} fps vs impostor ${fmt(imp, 3)} at ${fmt(fpsBy.impostor?.median, 1)} fps`, met: poly < imp });
    }
    perDataset.push({ dataset: d, gridDims: r.gridDims, fileBytes: r.fileBytes, unavailable: r.unavailable, ours: r.ours, peers: r.peers });
  }

  const num = (key: string, label: string, digits = 1) => ({ key, label, digits });
  const t41: Table = {
    id: 'table-4-1', title: `Table 4.1 reproduced (${c.width}×${c.height}, grid density 5)`,
    note: 'Client: grid built in the browser worker (Preproc.), payload without grid (Mem.), its download (Loading). Server: grid built on the server (Preproc.), payload with grid (Mem.), download (Loading, includes the server preprocessing). Parse: server parse of the file (cold). Load: request to first finished frame of the impostor view with a cold and a warm server cache, and of the grid view with its grid built in the worker (warm server), each opened from a link in a fresh page; open viewer: the grid view requested in a viewer already showing a small structure (as the peers\' loads are timed). fps: finished frames per second while spinning (1-pixel read-back after each frame).',
    columns: [{ key: 'dataset', label: 'structure' }, { key: 'atoms', label: 'atoms', digits: 0 }, num('clientPre', 'client preproc. ms'), { key: 'clientMem', label: 'client mem.' }, num('clientLoad', 'client loading ms'),
      num('serverPre', 'server preproc. ms'), { key: 'serverMem', label: 'server mem.' }, num('serverLoad', 'server loading ms'), num('parse', 'server parse ms'),
      num('coldLoad', 'load ms (cold)', 0), num('warmLoad', 'load ms (warm)', 0), num('gridClientLoad', 'load ms (grid view, client grid)', 0), num('gridOpenLoad', 'load ms (same, open viewer)', 0), num('impostor', 'impostor fps'), num('grid', 'grid fps'), num('gridWebgl1', 'grid-webgl1 fps'), num('polygon', 'polygon fps'), { key: 'gridRes', label: 'grid res.' }],
    rows: rows41,
  };
  const tPeers: Table = {
    id: 'peers', title: 'Peers in the same browser: same file, same canvas, spacefill, each viewer fitted by its own fit',
    note: 'fps ratio = vizstream best renderer at its own fit ÷ this viewer (> 1: vizstream faster); fps ratio (matched) = vizstream\'s fastest renderer when zoomed in or out to cover the share of the screen the fastest peer run of each repetition covers (every renderer within 2× of our own-fit best is tried) ÷ this viewer, over the repetitions framed like this viewer (blank for the others; the figure the targets use: same framing, same shaded pixels); load ratio = vizstream\'s fastest first frame (the impostor view on a warm server or the grid view with a client-side grid, from a link; or that grid view requested in a viewer already open) ÷ this viewer\'s load (< 1: vizstream faster). Loads are request to first finished frame with the library already loaded. Covered = share of the screen the fitted structure covers on a still: on a CPU rasterizer cost follows shaded pixels, so compare frame rates at similar coverage. Buffer = the drawing buffer (3Dmol.js upscales to 2× by default). Status partial = the run covered under an eighth of the median share of the peer runs of its repetition (it drew only part of the structure) and is left out of the figures and ratios.',
    columns: [{ key: 'dataset', label: 'structure' }, { key: 'viewer', label: 'viewer' }, { key: 'variant', label: 'variant' }, num('loadMs', 'load ms', 0), num('fps', 'fps', 2), num('coverage', 'covered %', 1), { key: 'buffer', label: 'buffer' }, num('fpsRatio', 'fps ratio', 2), num('matchedRatio', 'fps ratio (matched)', 2), num('loadRatio', 'load ratio', 2), { key: 'status', label: 'status' }],
    rows: peerRows,
  };
  const tSil: Table = {
    id: 'silhouette', title: 'Silhouette accuracy: IoU of covered pixels against the projected spheres (CPU reference from the page camera and the server payload)',
    columns: [{ key: 'dataset', label: 'structure' }, ...RENDERERS.flatMap((k) => [num(`${k}Fps`, `${k} fps`, 1), num(`${k}Iou`, `${k} IoU`, 3)])],
    rows: silhouette,
  };
  const toSeries = (m: typeof fpsSeries) => [...m.entries()].map(([name, points]) => ({ name, points: points.sort((a, b) => a.x - b.x) }));
  const fpsPlot: LinePlot = { kind: 'line', id: 'fps-vs-atoms', title: `Frame rate against atom count (${c.width}×${c.height}; median, bars min–max)`, xLabel: 'atoms', yLabel: 'fps', xLog: true, yLog: true, series: toSeries(fpsSeries) };
  const loadPlot: LinePlot = { kind: 'line', id: 'load-vs-atoms', title: 'Request to first frame against atom count', xLabel: 'atoms', yLabel: 'ms', xLog: true, yLog: true, series: toSeries(loadSeries) };
  return {
    id: 'static-molecules',
    title: 'Static molecules',
    description: `Thesis Table 4.1 rows and peers (NGL ${peerVersion('ngl')}, Mol* ${peerVersion('molstar')}, 3Dmol.js ${peerVersion('3dmol')}) on ${results.length} datasets, ${c.reps} repetition(s) (${c.repsLarge} for ≥ ${LARGE.toLocaleString('en-US')} atoms). Frame rate over ≥ ${c.minMs / 1000} s and ≥ ${c.minFrames} frames (at most ${c.capMs / 1000} s), spinning at ${c.spinDps}°/s.`,
    tables: [t41, tPeers, tSil],
    plots: [fpsPlot, loadPlot, { kind: 'bar', id: 'bytes-per-atom', title: 'Bytes per atom per format (file on disk, vizstream payload without and with the grid)', yLabel: 'bytes / atom', yLog: true, groups: bytesGroups }],
    images,
    summary: { columns: ['structure', 'atoms', 'load ms', ...RENDERERS.map((k) => `${k} fps`), 'best peer fps', 'fps ×', 'fps × matched', 'load ×'], rows: summaryRows },
    targets,
    data: { environment: env, peers: { ngl: peerVersion('ngl'), molstar: peerVersion('molstar'), '3dmol': peerVersion('3dmol') }, datasets: perDataset },
  };
}

const suite: BenchSuite = {
  id: 'static-molecules',
  title: 'Static molecules',
  order: 10,
  async run(ctx) {
    const c = ctx.config;
    const roots = structureRoots(ctx.repoRoot);
    const wanted = DATASETS.filter((d) => c.structures.includes(d.key));
    ensureGenerated(wanted.map((d) => d.key), ctx.log);
    const datasets = wanted.filter((d) => {
      const ok = existsSync(datasetPath(d, roots));
      if (!ok) ctx.log(`${d.key}: ${datasetPath(d, roots)} is absent, skipped`);
      return ok;
    });
    const results: DatasetResult[] = datasets.map((d) => ({ dataset: d, ours: [], peers: [], gridDims: null, fileBytes: statSync(datasetPath(d, roots)).size, unavailable: {}, tooSlow: {} }));
    const analytic = new Map<string, { spheres: Spheres | null }>(datasets.map((d) => [d.key, { spheres: null }]));
    const images: SectionImage[] = [];
    const fileServer = await startFileServer(ctx.dataRoots);
    const pages = await guardedContext(ctx.browser, c.width, c.height);
    const env: Record<string, unknown> = {};
    try {
      const maxReps = Math.max(c.reps, c.repsLarge);
      for (let rep = 0; rep < maxReps; rep++) {
        const server = await startServer(ctx.dataRoots);
        try {
          const list = (await (await fetch(`${server.url}/api/structures`)).json()) as { id: string; name: string }[];
          for (const r of results) {
            const d = r.dataset;
            if (rep >= (d.atoms >= LARGE ? c.repsLarge : c.reps)) continue;
            const id = list.find((s) => s.name === d.file)?.id;
            if (!id) { ctx.fail(`${d.file} is not listed by the server`); continue; }
            ctx.log(`— ${d.label} (${d.atoms.toLocaleString('en-US')} atoms), repetition ${rep + 1}`);
            if (c.peers) for (const spec of PEERS) r.peers.push(...(await measurePeer(ctx, fileServer.url, spec, d, rep, pages, images)));
            for (const p of markPartialDraws(r.peers.filter((x) => x.rep === rep))) ctx.log(`${d.key} rep ${rep + 1} ${p.peer} ${p.variant}: left out, ${p.message}`);
            // Our best renderer is re-measured framed like the fastest peer run of this repetition
            // (zoomed in or out to its share of the screen): the ratio the targets use.
            const peerRuns = r.peers.filter((p) => p.rep === rep && p.status === 'ok' && Number.isFinite(p.fps) && Number.isFinite(p.coverage));
            const fastest = peerRuns.reduce<PeerRun | null>((a, p) => (!a || p.fps! > a.fps! ? p : a), null);
            const match = fastest ? { coverage: fastest.coverage!, peer: peerRunName(fastest) } : null;
            try {
              const run = await measureOurs(ctx, server.url, id, d, rep, r, pages, analytic.get(d.key)!, images, match);
              if (run) r.ours.push(run);
              if (rep === 0) r.gridDims = r.unavailable.grid ? null : await gridDims(server.url, id, d.assembly);
            } catch (e) {
              ctx.fail(`vizstream ${d.key} rep ${rep + 1}: ${(e as Error).message.split('\n').slice(0, 3).join(' ')}`);
            }
            analytic.get(d.key)!.spheres = null;
          }
        } finally {
          await server.stop();
        }
      }
      if (pages.blocked.length) ctx.log(`blocked ${pages.blocked.length} request(s) not to 127.0.0.1: ${[...new Set(pages.blocked)].slice(0, 10).join(', ')}`);
      env.blockedRequests = [...new Set(pages.blocked)];
      env.peerFileServerRequests = fileServer.requests;
    } finally {
      await pages.context.close();
      await fileServer.close();
    }
    return summarize(ctx, results, env, images);
  },
};

export default suite;
