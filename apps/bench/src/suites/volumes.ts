/**
 * Volumes (issue 6): thesis Figures 6.6 and 6.7 (transfer + decompression time and time per brick
 * against the brick size, Snappy off/on, per emulated link), frame rates for MIP and a transfer
 * function per volume size, time to first image per size and residency scheme, and empty-space
 * skipping + early termination against plain marching on the 3J6R density. The real server
 * (`vizstream serve`) serves generated volumes (src/volume-datasets.ts); the page is driven through
 * `window.vizstream` only (src/volume-page.ts); links are emulated over CDP (src/network.ts).
 */
import { join } from 'node:path';
import type { BrowserContext, Page } from '@playwright/test';
import { BRICK_SIZES } from '../../../../packages/volume/src/index.ts';
import { startServer } from '../../../../e2e/server-process.ts';
import { NETWORKS, cdpSession } from '../network.ts';
import { bytesText, fmt } from '../stats.ts';
import type { BenchContext, BenchSuite, Cell, LinePlot, Section, SectionImage, Table } from '../suite.ts';
import { dimsText, ensureVolumes, volumeDatasets, VOLUME_CACHE, type VolumeDataset } from '../volume-datasets.ts';
import { FIRST_IMAGE_REPS, FRAME_VARIANT, FramesError, measureFirstImages, measureFrames, type FirstImage, type FrameRate, type FramesOptions, type VolumeFrames } from '../volume-frames.ts';
import { loadVolume, openVolumePage } from '../volume-page.ts';
import { warmVariant } from '../volume-server.ts';
import { measureTransfer, type TransferRun } from '../volume-transfer.ts';

/** Brick edges from the whole volume in one brick (the first offered size ≥ its largest dimension) down to 32. */
function brickSizes(dims: readonly number[]): number[] {
  const max = Math.max(...dims);
  const out: number[] = [];
  for (const s of BRICK_SIZES) if (s >= 32) { out.push(s); if (s >= max) break; }
  return out.sort((a, b) => b - a);
}

/** The brick size the refinement targets are judged on (64³ + Snappy, the thesis's recommendation). */
const TARGET_BRICK = 64;
const TARGET_VARIANT = `${TARGET_BRICK}-thesis-snappy`;

/** "min–max" of a frame rate's windows, or null (one window). */
function fpsSpread(r: FrameRate | null): string | null {
  return r && r.windows > 1 ? `${fmt(r.fpsMin, 2)}–${fmt(r.fpsMax, 2)}` : null;
}

/** "min–max" of a first-image measurement, or null. */
function spread(f: FirstImage | undefined): string | null {
  return f && f.minMs !== null && f.maxMs !== null ? `${fmt(f.minMs, 0)}–${fmt(f.maxMs, 0)}` : null;
}

interface FramesResult { dataset: VolumeDataset; frames?: VolumeFrames; error?: string; /** First images measured before a later failure (FramesError). */ first?: FirstImage[] }

const voxels = (d: VolumeDataset) => d.dims![0] * d.dims![1] * d.dims![2];
const col = (key: string, label: string, digits?: number) => (digits === undefined ? { key, label } : { key, label, digits });

function transferSection(transfer: VolumeDataset, runs: TransferRun[]): { tables: Table[]; plots: LinePlot[] } {
  const loadsPer = Math.max(...runs.map((r) => r.samples.length));
  const maxDim = Math.max(...transfer.dims!);
  const rows: Record<string, Cell>[] = runs.map((r) => ({
    network: NETWORKS.find((n) => n.id === r.network)!.label,
    brick: r.brickSize >= maxDim ? `${r.brickSize}³ (one brick)` : `${r.brickSize}³`,
    snappy: r.snappy ? 'on' : 'off', bricks: r.bricks, bytes: bytesText(r.bytes), totalMs: r.totalMs, perBrickMs: r.perBrickMs,
    idealMs: r.idealMs, ratio: r.totalMs / r.idealMs, firstImageMs: r.firstImageMs,
    decodeMs: r.work.decodeMs, planMs: r.work.planMs, uploadMs: r.work.uploadMs,
    range: r.samples.length > 1 ? `${fmt(Math.min(...r.samples), 0)}–${fmt(Math.max(...r.samples), 0)} (${r.samples.length} loads)` : null,
  }));
  const series = (y: (r: TransferRun) => number) => NETWORKS.flatMap((n) => [false, true].map((snappy) => ({
    name: `${n.id}${snappy ? ' + Snappy' : ''}`,
    points: runs.filter((r) => r.network === n.id && r.snappy === snappy).map((r) => ({ x: r.brickSize, y: y(r) })).sort((a, b) => a.x - b.x),
  }))).filter((s) => s.points.length);
  const curveVariant = TARGET_VARIANT;
  const curves: LinePlot = {
    kind: 'line', id: 'volume-refinement', title: `Refinement: share at full resolution against time since the request (${transfer.label}, ${curveVariant}, per-level scheme)`,
    xLabel: 'ms since request', yLabel: 'full-resolution fraction',
    series: runs.filter((r) => r.variant === curveVariant).map((r) => ({ name: r.network, points: [{ x: 0, y: 0 }, ...r.curve.map((p) => ({ x: Math.max(1, p.ms), y: p.fraction }))] })),
  };
  return {
    tables: [{
      id: 'volume-transfer', title: `Figures 6.6 / 6.7: transfer + decompression of ${transfer.label} (${bytesText(voxels(transfer))} u8) by brick size`,
      note: `Total = request (openVolume) to the last brick decoded in the worker and uploaded (VolumeStats.refinementMs), every level of the pyramid included, per-level scheme (no upsampling), browser cache emptied before each load, every brick encoded on the server beforehand; per brick = total ÷ bricks. Links emulated with CDP Network.emulateNetworkConditions on the page, which here throttles the page's and its brick worker's fetches (checked: total ≥ bytes ÷ rate on the slow links); latency is added per request; the worker asks for bricks in batches (one request for about 4 M voxels: 16 bricks of 64³, 128 of 32³, 2 of 128³, one of 256³ and up; the queue's last bricks shared out over the requests), 6 requests in flight, a batch leaving the window once 3/4 of its bricks are in; refinement frames paced to 1/4 of the renderer's time. Ideal = received bytes ÷ link rate. Worker decode / plan and upload (the median load's VolumeStats.work): the client's time summed over the bricks — the brick worker's decoding (Snappy, voxel conversion) and upload planning (level map, occupancy ranges in a WebAssembly SIMD kernel), and the main thread's texture uploads. The emulation is switched on once per variant and link, followed by one unmeasured load of a small head brick, and stays on through that link's loads: a load started right after the emulation was switched off and on is now and then throttled to ~40 KB per response every ~0.8 s for seconds to minutes (seen on LAN as on Wi-Fi; 4 of 6 LAN loads when switched before each, none this way). Each row is the median of ${loadsPer} load(s) of that variant on that link (min–max column).`,
      columns: [col('network', 'link'), col('brick', 'brick'), col('snappy', 'Snappy'), col('bricks', 'bricks', 0), col('bytes', 'received'), col('totalMs', 'total ms', 0), col('range', 'min–max ms'), col('perBrickMs', 'ms / brick', 2), col('idealMs', 'bytes ÷ rate ms', 0), col('ratio', 'total ÷ ideal', 2), col('firstImageMs', 'first image ms', 0), col('decodeMs', 'worker decode ms', 0), col('planMs', 'worker plan ms', 0), col('uploadMs', 'upload ms', 0)],
      rows,
    }],
    plots: [
      { kind: 'line', id: 'volume-transfer-total', title: `Transfer + decompression against brick size (${transfer.label})`, xLabel: 'brick edge (voxels)', yLabel: 'ms', xLog: true, yLog: true, series: series((r) => r.totalMs) },
      { kind: 'line', id: 'volume-transfer-brick', title: `Time per brick against brick size (${transfer.label})`, xLabel: 'brick edge (voxels)', yLabel: 'ms / brick', xLog: true, yLog: true, series: series((r) => r.perBrickMs) },
      curves,
    ],
  };
}

/** One unmeasured first image per scheme, so no measured load pays for compiling the page's shaders. */
async function warmPage(page: Page, server: string, id: string, schemes: ('thesis' | 'mip')[], capMs: number): Promise<void> {
  await warmVariant(server, id, FRAME_VARIANT, false);
  for (const scheme of schemes) await loadVolume(page, { volume: id, variant: FRAME_VARIANT, scheme, mode: 'mip', refine: false }, capMs);
}

async function run(ctx: BenchContext): Promise<Section> {
  const c = ctx.config;
  const quick = c.mode === 'quick';
  const [width, height] = quick ? [320, 240] : [1024, 768];
  const cfg = { ...c, width, height };
  const structure = join(ctx.repoRoot, '..', 'shared', 'data', 'structures', '3J6R.pdb');
  const { ready, skipped } = ensureVolumes(volumeDatasets(c.mode, structure), ctx.log);
  for (const s of skipped) ctx.log(`${s.label}: skipped (${s.reason})`);
  const transfer = ready.find((d) => d.role === 'transfer');
  // The molecule first, then ascending sizes: a 1 GiB volume that takes the page down comes last.
  const framesSets = ready.filter((d) => d.role !== 'transfer').sort((a, b) => (a.role === 'molecule' ? -1 : b.role === 'molecule' ? 1 : voxels(a) - voxels(b)));
  const images: SectionImage[] = [];
  let runs: TransferRun[] = [];
  const framesResults: FramesResult[] = [];
  const contexts: BrowserContext[] = [];
  const pageErrors: string[] = [];
  const foreign: string[] = [];
  const server = await startServer([VOLUME_CACHE, join(ctx.repoRoot, 'fixtures', 'structures')]);
  try {
    if (transfer) {
      // A small canvas: each brick's upload is followed by a frame, which must not starve the worker.
      const context = await ctx.browser.newContext({ viewport: { width: 64, height: 48 }, deviceScaleFactor: 1 });
      contexts.push(context);
      const vp = await openVolumePage(context, server.url, transfer.file!, 64, 48, c.loadCapMs);
      const cdp = await cdpSession(vp.page);
      await warmPage(vp.page, server.url, transfer.file!, ['mip'], c.loadCapMs);
      runs = await measureTransfer(vp.page, cdp, { server: server.url, id: transfer.file!, sizes: brickSizes(transfer.dims!), networks: NETWORKS, capMs: c.loadCapMs, reps: c.reps, log: ctx.log });
      for (const r of runs) if (!Number.isFinite(r.totalMs) || r.totalMs <= 0 || r.bytes <= 0) ctx.fail(`volumes: transfer ${r.variant} on ${r.network}: no time or no bytes`);
      // A throttle that did not apply would make every link row a loopback figure.
      for (const r of runs) if (r.network !== 'lan' && r.totalMs < 0.9 * r.idealMs) ctx.fail(`volumes: ${r.variant} on ${r.network} took ${r.totalMs.toFixed(0)} ms, less than bytes ÷ rate ${r.idealMs.toFixed(0)} ms: the link emulation did not apply`);
      pageErrors.push(...vp.errors);
      foreign.push(...vp.foreign);
      await vp.page.close();
    }
    if (framesSets.length > 0) {
      const context = await ctx.browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
      contexts.push(context);
      const vp = await openVolumePage(context, server.url, framesSets[0]!.file!, width, height, c.loadCapMs);
      const cdp = await cdpSession(vp.page);
      await warmPage(vp.page, server.url, framesSets[0]!.file!, ['thesis', 'mip'], c.loadCapMs);
      const opts = (d: VolumeDataset): FramesOptions => ({ server: server.url, id: d.file!, label: d.label, molecule: d.role === 'molecule', voxels: voxels(d), wifi: NETWORKS.find((n) => n.id === 'wifi')!, config: cfg, log: ctx.log });
      let firstImages = new Map<string, FirstImage[]>();
      try {
        firstImages = await measureFirstImages(vp.page, cdp, framesSets.map(opts));
      } catch (e) {
        ctx.fail(`volumes: time to first image: ${(e as Error).message.split('\n')[0]}`);
      }
      for (const d of framesSets) {
        try {
          const frames = await measureFrames(vp.page, opts(d), images, firstImages.get(d.file!) ?? []);
          for (const r of frames.rates) if (!Number.isFinite(r.fps) || r.frames === 0) ctx.fail(`volumes: ${d.label} ${r.label}: no finished frames`);
          if (frames.coverage < 0.002) ctx.fail(`volumes: ${d.label}: blank canvas (${(frames.coverage * 100).toFixed(2)} % covered)`);
          for (const f of frames.first) if (!f.error && (f.firstImageMs === null || !Number.isFinite(f.firstImageMs))) ctx.fail(`volumes: ${d.label} ${f.scheme}: no time to first image`);
          framesResults.push({ dataset: d, frames });
        } catch (e) {
          const msg = (e as Error).message.split('\n')[0]!;
          // The 1 GiB volume may exceed what the browser or the GPU holds: a limit, reported.
          const first = e instanceof FramesError ? e.first : undefined;
          if (voxels(d) >= 1024 ** 3) { framesResults.push({ dataset: d, error: msg, ...(first ? { first } : {}) }); ctx.log(`${d.label}: frame rates not measured (${msg})`); break; }
          else ctx.fail(`volumes: ${d.label}: ${msg}`);
        }
      }
      pageErrors.push(...vp.errors);
      foreign.push(...vp.foreign);
    }
  } finally {
    for (const x of contexts) await x.close().catch(() => undefined);
    await server.stop();
  }
  if (pageErrors.length) ctx.fail(`volumes: page errors: ${pageErrors.join('; ')}`);
  if (foreign.length) ctx.log(`volumes: ${foreign.length} request(s) not to 127.0.0.1 (resolver-blocked): ${[...new Set(foreign)].slice(0, 5).join(', ')}`);
  return summarize(ctx, { transfer, runs, framesResults, images, skipped, width, height, foreign });
}

interface Results { transfer: VolumeDataset | undefined; runs: TransferRun[]; framesResults: FramesResult[]; images: SectionImage[]; skipped: { label: string; reason: string }[]; width: number; height: number; foreign: string[] }

function summarize(ctx: BenchContext, r: Results): Section {
  const quick = ctx.config.mode === 'quick';
  const t = r.transfer && r.runs.length ? transferSection(r.transfer, r.runs) : { tables: [], plots: [] };
  const ok = r.framesResults.filter((f) => f.frames);
  const rate = (f: FramesResult, label: string) => f.frames?.rates.find((x) => x.label === label) ?? null;
  const fpsRows: Record<string, Cell>[] = r.framesResults.map((f) => {
    const m = f.dataset.role === 'molecule';
    const a = rate(f, m ? 'TF, skipping + early termination' : 'MIP'), b = rate(f, m ? 'TF, plain marching' : 'TF');
    return {
      dataset: f.dataset.label, dims: dimsText(f.dataset.dims!), bytes: bytesText(voxels(f.dataset)),
      first: m ? 'TF + skipping + ET' : 'MIP', firstFps: a?.fps ?? null, firstRange: fpsSpread(a), firstFrames: a?.frames ?? null,
      second: m ? 'TF, plain marching' : 'TF', secondFps: b?.fps ?? null, secondRange: fpsSpread(b), secondFrames: b?.frames ?? null,
      covered: f.frames ? f.frames.coverage * 100 : null, refineMs: f.frames?.refineMs ?? null,
      thesisFirst: (f.frames?.first ?? f.first)?.find((x) => x.scheme === 'thesis')?.firstImageMs ?? null,
      thesisRange: spread((f.frames?.first ?? f.first)?.find((x) => x.scheme === 'thesis')),
      mipFirst: (f.frames?.first ?? f.first)?.find((x) => x.scheme === 'mip')?.firstImageMs ?? null,
      mipRange: spread((f.frames?.first ?? f.first)?.find((x) => x.scheme === 'mip')),
      status: f.error ? `${f.first ? 'first images measured; frame rates ' : ''}not measured: ${f.error}` : [f.frames?.refinedScheme === 'mip' ? 'ok (fps on the mip scheme)' : 'ok', ...(f.frames?.first.filter((x) => x.error).map((x) => `${x.scheme}: ${x.error}`) ?? [])].join('; '),
    };
  });
  const fpsTable: Table = {
    id: 'volume-fps', title: `Frame rates and time to first image (${r.width}×${r.height}, variant ${FRAME_VARIANT})`,
    note: `fps: finished frames per second while spinning at ${ctx.config.spinDps}°/s, a 1-pixel read-back after each frame, over ≥ ${ctx.config.minMs / 1000} s and ≥ ${ctx.config.minFrames} frames (at most ${ctx.config.capMs / 1000} s) per window, median (min–max) of ${ctx.config.reps} window(s) one after the other; frames = all windows' frames; fully refined, thesis scheme (upsampled into one full-resolution texture; 1024³: mip scheme, whose level-0 z slabs fit where the thesis scheme's one 1 GiB texture loses WebGL for the page), step 0.5 voxel; MIP and TF with empty-space skipping and early termination on, unless "plain marching". First image: request to the first drawn image on emulated Wi-Fi (72 Mbit/s, 20 ms) with an empty browser cache and a warm server, median (min–max) of ${FIRST_IMAGE_REPS} loads after one unmeasured warm-up load per volume and scheme, the volumes taken in turn (one load of each per round, so a slow spell of the machine falls on every size alike), the link emulated throughout (each load after a head-brick-only load that leaves the page quiet), per residency scheme (thesis = upsampling; mip = per-level textures + indirection, no upsampling). Refined: unthrottled load until every brick is uploaded. On SwiftShader cost follows shaded pixels: read fps next to covered %.`,
    columns: [col('dataset', 'volume'), col('dims', 'dims'), col('bytes', 'u8 size'), col('first', 'render'), col('firstFps', 'fps', 2), col('firstRange', 'min–max'), col('firstFrames', 'frames', 0), col('second', 'render'), col('secondFps', 'fps', 2), col('secondRange', 'min–max'), col('secondFrames', 'frames', 0), col('covered', 'covered %', 1), col('refineMs', 'refined ms', 0), col('thesisFirst', 'first image ms (thesis)', 0), col('thesisRange', 'min–max'), col('mipFirst', 'first image ms (mip)', 0), col('mipRange', 'min–max'), col('status', 'status')],
    rows: fpsRows,
  };
  const sized = ok.filter((f) => f.dataset.role === 'frames');
  const firstPlot: LinePlot = {
    kind: 'line', id: 'volume-first-image', title: 'Time to first image against volume size (emulated Wi-Fi)', xLabel: 'voxels', yLabel: 'ms', xLog: true,
    series: (['thesis', 'mip'] as const).map((s) => ({ name: `${s} scheme`, points: sized.map((f) => ({ x: voxels(f.dataset), y: f.frames!.first.find((x) => x.scheme === s)?.firstImageMs ?? NaN, label: f.dataset.label })).filter((p) => Number.isFinite(p.y)) })),
  };
  const fpsPlot: LinePlot = {
    kind: 'line', id: 'volume-fps-size', title: `Frame rate against volume size (${r.width}×${r.height})`, xLabel: 'voxels', yLabel: 'fps', xLog: true, yLog: true,
    series: ['MIP', 'TF'].map((l) => ({ name: l, points: sized.map((f) => ({ x: voxels(f.dataset), y: rate(f, l)?.fps ?? NaN, label: f.dataset.label })).filter((p) => Number.isFinite(p.y)) })),
  };

  const targets: NonNullable<Section['targets']> = [];
  const tr = r.transfer;
  const stand = (what: string) => (quick ? `${what} (quick run: ${tr?.label ?? '–'} stands in for 512³)` : what);
  const wifiFirst = r.runs.find((x) => x.network === 'wifi' && x.variant === FRAME_VARIANT);
  targets.push({ name: stand('first image ≤ 150 ms after the request, 512³ on emulated Wi-Fi'), value: wifiFirst ? `${fmt(wifiFirst.firstImageMs, 0)} ms (${FRAME_VARIANT}; all variants ${fmt(Math.min(...r.runs.filter((x) => x.network === 'wifi').map((x) => x.firstImageMs ?? NaN)), 0)}–${fmt(Math.max(...r.runs.filter((x) => x.network === 'wifi').map((x) => x.firstImageMs ?? NaN)), 0)} ms)` : 'not measured', met: wifiFirst?.firstImageMs != null ? wifiFirst.firstImageMs <= 150 : null });
  for (const net of ['wifi', 'lte']) {
    const rs = r.runs.filter((x) => x.network === net);
    const best = rs.length ? rs.reduce((a, b) => (a.totalMs / a.idealMs <= b.totalMs / b.idealMs ? a : b)) : null;
    const def = rs.find((x) => x.variant === TARGET_VARIANT);
    const loads = def && def.samples.length > 1 ? `, median of ${def.samples.length} loads, ${def.samples.map((x) => fmt(x / def.idealMs, 2)).join(' / ')}×` : '';
    targets.push({ name: stand(`full refinement ≤ 1.15 × compressed bytes ÷ link rate on ${NETWORKS.find((n) => n.id === net)!.label}`), value: def && best ? `${TARGET_VARIANT} ${fmt(def.totalMs / def.idealMs, 2)}× (${fmt(def.totalMs, 0)} of ${fmt(def.idealMs, 0)} ms${loads}); best ${best.variant} ${fmt(best.totalMs / best.idealMs, 2)}×` : 'not measured', met: def ? def.totalMs / def.idealMs <= 1.15 : null });
  }
  const mol = ok.find((f) => f.dataset.role === 'molecule');
  const acc = mol ? rate(mol, 'TF, skipping + early termination') : null, plain = mol ? rate(mol, 'TF, plain marching') : null;
  targets.push({ name: 'empty-space skipping + early termination ≥ 2× plain marching on the 3J6R density', value: acc && plain ? `${fmt(acc.fps / plain.fps, 2)}× (${fmt(acc.fps, 2)} vs ${fmt(plain.fps, 2)} fps, ${mol!.dataset.label})` : (r.skipped.find((s) => s.label.startsWith('3J6R'))?.reason ?? 'not measured'), met: acc && plain ? acc.fps / plain.fps >= 2 : null });
  // Full run: 256³ to 1024³ (256×256×128 is below the range); quick: every size measured.
  // every size whose first images were measured, also one whose refinement failed afterwards (1024³)
  const withFirst = r.framesResults.filter((f) => f.dataset.role === 'frames' && (f.frames?.first ?? f.first) !== undefined);
  const mipFirst = withFirst.filter((f) => quick || Math.min(...f.dataset.dims!) >= 256).map((f) => ({ f, ms: (f.frames?.first ?? f.first)!.find((x) => x.scheme === 'mip')?.firstImageMs ?? NaN })).filter((x) => Number.isFinite(x.ms));
  const flat = mipFirst.length >= 2 ? Math.max(...mipFirst.map((x) => x.ms)) / Math.min(...mipFirst.map((x) => x.ms)) : null;
  targets.push({ name: `no-upsampling (mip) scheme: time to first image flat from ${quick ? 'the smallest to the largest size measured (quick; full: 256³ to 1024³)' : '256³ to 1024³'} (max ÷ min of the per-size medians of ${FIRST_IMAGE_REPS} ≤ 1.25)`, value: flat !== null ? `${fmt(flat, 2)}× (${mipFirst.map((x) => `${dimsText(x.f.dataset.dims!)} ${fmt(x.ms, 0)} ms`).join(', ')})` : 'fewer than two sizes measured', met: flat !== null ? flat <= 1.25 : null });

  const summaryRows: string[][] = [];
  for (const v of [...new Set(r.runs.map((x) => x.variant))]) {
    const rs = r.runs.filter((x) => x.variant === v);
    summaryRows.push([`${r.transfer?.label ?? ''} ${v}`, rs.map((x) => `${x.network} ${fmt(x.totalMs, 0)} ms (${fmt(x.perBrickMs, 1)}/brick, ${fmt(x.totalMs / x.idealMs, 2)}× ideal)`).join(', ')]);
  }
  for (const f of r.framesResults) summaryRows.push([f.dataset.label, f.frames ? `${f.frames.rates.map((x) => `${x.label} ${fmt(x.fps, 2)} fps`).join(', ')}; first image thesis ${fmt(f.frames.first[0]?.firstImageMs, 0)} / mip ${fmt(f.frames.first[1]?.firstImageMs, 0)} ms` : `not measured: ${f.error}`]);
  const desc = `Generated volumes (fixtures/volume-generators.ts, cached in ${VOLUME_CACHE}): ${[...(tr ? [tr] : []), ...r.framesResults.map((f) => f.dataset)].map((d) => `${d.label}${d.note ? ` (${d.note})` : ''}`).join('; ')}.${r.skipped.length ? ` Skipped: ${r.skipped.map((s) => `${s.label} (${s.reason})`).join('; ')}.` : ''} Served by \`vizstream serve\`, loaded by the page's brick worker through window.vizstream.openVolume.`;
  return {
    id: 'volumes', title: 'Volumes', description: desc,
    tables: [...t.tables, fpsTable], plots: [...t.plots, firstPlot, fpsPlot], images: r.images,
    summary: { columns: ['item', 'measured'], rows: summaryRows }, targets,
    data: { transfer: r.transfer ?? null, runs: r.runs, frames: r.framesResults, skipped: r.skipped, canvas: [r.width, r.height], foreignRequests: [...new Set(r.foreign)] },
  };
}

const suite: BenchSuite = { id: 'volumes', title: 'Volumes', order: 30, run };

export default suite;
