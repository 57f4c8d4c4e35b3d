/**
 * Time to first image for each volume and residency scheme (emulated Wi-Fi, empty browser cache,
 * warm server: one unmeasured load per volume and scheme first, then FIRST_IMAGE_REPS measured
 * ones, the volumes taken in turn; each load stops at the first image and starts on a quiet page —
 * see quiesceVolume; median, min and max reported), then per volume the fully refined volume unthrottled: a still (blank-canvas check, report
 * thumbnail) and frame rates while spinning — MIP and transfer function, or for the molecule
 * density the transfer function with and without empty-space skipping + early termination.
 * Frames follow the report's rule (ours.ts ourSpin: 1-pixel read-back after each frame, ≥ minMs
 * and ≥ minFrames, at most capMs).
 */
import type { CDPSession, Page } from '@playwright/test';
import type { BenchConfig, SectionImage } from './suite.ts';
import type { VolumeStats } from '../../web/src/volume-stats.ts';
import { decodePng } from '../../../e2e/png.ts';
import { coverage } from './browser.ts';
import { clearCache, emulate, type NetworkProfile } from './network.ts';
import { ourSpin } from './ours.ts';
import { thumbnail } from './thumbnail.ts';
import { loadVolume, quiesceVolume } from './volume-page.ts';
import { warmVariant } from './volume-server.ts';

export const FRAME_VARIANT = '64-thesis';

/**
 * Measured loads per size and scheme for the time to first image (after one warm-up load). Five,
 * not three: on SwiftShader under load, one or two first draws in five took 5–11 s instead of
 * ~0.3 s (drawMs in `breakdown`; the preview alone was drawn, cause not found), which a median
 * of three does not always absorb.
 */
export const FIRST_IMAGE_REPS = 5;

/** `firstImageMs` / `firstBrickMs` are medians over `samples` (request to first drawn image, ms). */
/** `breakdown`: each sample's VolumeStats.firstImage (where its time went: meta, fetch, decode, upload, draw). */
export interface FirstImage { scheme: 'thesis' | 'mip'; firstImageMs: number | null; firstBrickMs: number | null; samples: number[]; minMs: number | null; maxMs: number | null; breakdown: VolumeStats['firstImage'][]; error?: string }
/** fps = median over `windows` spin windows (each ≥ minMs and ≥ minFrames); frames and ms summed over them. */
export interface FrameRate { label: string; mode: 'mip' | 'tf'; accel: boolean; fps: number; fpsMin: number; fpsMax: number; windows: number; frames: number; ms: number; frameMsMedian: number }
export interface VolumeFrames { first: FirstImage[]; refineMs: number | null; coverage: number; rates: FrameRate[]; /** Scheme of the refined load the frame rates were measured on. */ refinedScheme: 'thesis' | 'mip' }

export interface FramesOptions {
  server: string;
  id: string;
  label: string;
  molecule: boolean;
  voxels: number;
  wifi: NetworkProfile;
  config: BenchConfig;
  log(m: string): void;
}

function median(xs: number[]): number {
  const v = [...xs].sort((a, b) => a - b);
  return v.length ? (v.length % 2 ? v[v.length >> 1]! : (v[v.length / 2 - 1]! + v[v.length / 2]!) / 2) : NaN;
}

/**
 * Time to first image of every volume, per scheme, round-robin: one unmeasured warm-up load per
 * volume, then FIRST_IMAGE_REPS rounds of one measured load per volume. Interleaved, so that the
 * machine's state over the minutes of measuring (another process, the page's memory after a
 * large volume) falls on every size alike: the sizes are compared with each other (the flatness
 * target), and measured one after the other in blocks a slow spell lands on one size's five loads.
 * A scheme that fails on a volume (a texture limit) is recorded for that volume and the rounds go
 * on without it.
 */
export async function measureFirstImages(page: Page, cdp: CDPSession, sets: FramesOptions[]): Promise<Map<string, FirstImage[]>> {
  const out = new Map<string, FirstImage[]>(sets.map((o) => [o.id, []]));
  for (const o of sets) await warmVariant(o.server, o.id, FRAME_VARIANT, false);
  for (const scheme of ['thesis', 'mip'] as const) {
    const samples = new Map<string, { ms: number[]; bricks: number[]; breakdown: VolumeStats['firstImage'][] }>(sets.map((o) => [o.id, { ms: [], bricks: [], breakdown: [] }]));
    const failed = new Map<string, string>();
    // The link stays emulated through all the loads (quiesce included: it fetches one brick).
    // Switching the emulation off and on between loads makes Chromium throttle the next load's
    // start far below the link rate now and then (seen as stalls of seconds at 1 Gbit/s).
    await emulate(cdp, sets[0]!.wifi);
    try {
      for (let rep = -1; rep < FIRST_IMAGE_REPS; rep++) {
        for (const o of sets) {
          if (failed.has(o.id)) continue;
          // Loads of volumes above 512³ get proportionally longer (1024³: 8× the load cap).
          const capMs = o.config.loadCapMs * Math.max(1, o.voxels / 512 ** 3);
          try {
            // Nothing left streaming or drawing from the load before (quiesceVolume).
            await quiesceVolume(page, o.id, FRAME_VARIANT, capMs);
            await clearCache(cdp);
            const r = await loadVolume(page, { volume: o.id, variant: FRAME_VARIANT, scheme, mode: 'mip', refine: false }, capMs);
            if (rep < 0) continue;
            if (r.stats.firstImageMs === null) throw new Error('no first image time');
            const x = samples.get(o.id)!;
            x.ms.push(r.stats.firstImageMs);
            x.breakdown.push(r.stats.firstImage);
            if (r.stats.firstBrickMs !== null) x.bricks.push(r.stats.firstBrickMs);
          } catch (e) {
            // One scheme's limit (the thesis scheme's single 1 GiB texture at 1024³) must not hide the others' figures.
            if (o.voxels < 1024 ** 3) throw e;
            failed.set(o.id, (e as Error).message.split('\n')[0]!);
          }
        }
      }
    } finally {
      await emulate(cdp, null);
    }
    for (const o of sets) {
      const err = failed.get(o.id);
      if (err !== undefined) {
        out.get(o.id)!.push({ scheme, firstImageMs: null, firstBrickMs: null, samples: [], minMs: null, maxMs: null, breakdown: [], error: err });
        o.log(`${o.label} ${scheme}: not measured (${err})`);
        continue;
      }
      const x = samples.get(o.id)!;
      out.get(o.id)!.push({ scheme, firstImageMs: median(x.ms), firstBrickMs: x.bricks.length ? median(x.bricks) : null, samples: x.ms, minMs: Math.min(...x.ms), maxMs: Math.max(...x.ms), breakdown: x.breakdown });
      o.log(`${o.label} ${scheme}: first image median ${median(x.ms).toFixed(0)} ms (${x.ms.map((v) => v.toFixed(0)).join(', ')}) on ${o.wifi.id}, after a warm-up load, sizes interleaved`);
    }
  }
  return out;
}

/** The fully refined volume: still, coverage and frame rates, with its first images (measureFirstImages) alongside. */
export async function measureFrames(page: Page, o: FramesOptions, images: SectionImage[], first: FirstImage[]): Promise<VolumeFrames> {
  // Loads of volumes above 512³ get proportionally longer (1024³: 8× the load cap).
  const capMs = o.config.loadCapMs * Math.max(1, o.voxels / 512 ** 3);
  try {
    return await refinedFrames(page, o, capMs, first, images);
  } catch (e) {
    // the first images were measured: keep them beside the failure (the flat-first-image target needs every size)
    throw new FramesError((e as Error).message, first);
  }
}

/** A failure after the first images were measured; they travel with it. */
export class FramesError extends Error {
  constructor(
    message: string,
    readonly first: FirstImage[],
  ) {
    super(message);
    this.name = 'FramesError';
  }
}

async function refinedFrames(page: Page, o: FramesOptions, capMs: number, first: FirstImage[], images: SectionImage[]): Promise<VolumeFrames> {
  const c = o.config;
  // 1024³ and up: the mip scheme (z slabs of level 0). The thesis scheme's one 1 GiB texture
  // loses the context on SwiftShader, and Chromium then gives the page no WebGL2 at all ("WebGL2
  // is not available", checked: a thesis refinement of 1024³, then any open fails in 30 ms), so
  // trying it first left the fallback nothing to measure on.
  const refinedScheme: 'thesis' | 'mip' = o.voxels >= 1024 ** 3 ? 'mip' : 'thesis';
  const full = await loadVolume(page, { volume: o.id, variant: FRAME_VARIANT, scheme: refinedScheme, mode: 'tf' }, capMs);
  o.log(`${o.label}: refined (${refinedScheme} scheme, unthrottled) in ${full.stats.refinementMs?.toFixed(0)} ms`);
  await page.evaluate(() => window.vizstream.frame());
  // The element itself (as e2e/page-helpers.ts canvasImage): the volume canvas sits below the
  // hidden molecule canvas in #viewport's flow, outside the pinned top-left rectangle.
  const image = decodePng(await page.locator('[data-testid=volume-canvas]').screenshot({ animations: 'disabled', timeout: c.loadCapMs }));
  const cov = coverage(image).share;
  images.push(thumbnail(`${o.label}: transfer function, ${FRAME_VARIANT}, ${refinedScheme} scheme`, image));
  const rates: FrameRate[] = [];
  const spin = async (label: string, mode: 'mip' | 'tf', accel: boolean) => {
    await page.evaluate(({ mode, accel }) => window.vizstream.setRendering({ mode, skipping: accel, earlyTermination: accel }), { mode, accel });
    // Repeated windows (config.reps): the row is their median with min–max, as elsewhere in the report.
    const fps: number[] = [];
    const frameMs: number[] = [];
    let frames = 0;
    let ms = 0;
    for (let rep = 0; rep < c.reps; rep++) {
      const s = await ourSpin(page, { minMs: c.minMs, minFrames: c.minFrames, capMs: c.capMs, dps: c.spinDps });
      fps.push(s.fps);
      frameMs.push(...s.frameMs);
      frames += s.frames;
      ms += s.ms;
      o.log(`${o.label} ${label}: ${s.fps.toFixed(2)} fps over ${s.frames} frames${c.reps > 1 ? ` (window ${rep + 1} of ${c.reps})` : ''}`);
    }
    rates.push({ label, mode, accel, fps: median(fps), fpsMin: Math.min(...fps), fpsMax: Math.max(...fps), windows: fps.length, frames, ms, frameMsMedian: median(frameMs) });
  };
  if (o.molecule) {
    await spin('TF, skipping + early termination', 'tf', true);
    await spin('TF, plain marching', 'tf', false);
  } else {
    await spin('MIP', 'mip', true);
    await spin('TF', 'tf', true);
  }
  await page.evaluate(() => window.vizstream.setRendering({ skipping: true, earlyTermination: true }));
  return { first, refineMs: full.stats.refinementMs, coverage: cov, rates, refinedScheme };
}
