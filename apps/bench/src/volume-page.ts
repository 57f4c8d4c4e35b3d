/**
 * The vizstream page in volume mode, driven through `window.vizstream` only: open the page (the
 * pinned canvas of ours.ts), then `openVolume` per measurement. Request interception is switched
 * off once the page has loaded (Playwright would otherwise pause every brick request in the
 * harness); the host-resolver rule of browser.ts still maps every name but 127.0.0.1 to nothing,
 * and requests not to 127.0.0.1 are recorded.
 */
import type { BrowserContext, Page } from '@playwright/test';
import type { VolumeStats } from '../../web/src/volume-stats.ts';
import { isLoopback, within } from './browser.ts';
import { openOurs } from './ours.ts';

export interface VolumePage { page: Page; errors: string[]; foreign: string[] }

/**
 * Opens `/?volume=FIRST` (a volume view on its own: no structure is loaded, so later
 * `openVolume` calls stay on the volume's own canvas instead of joining a molecule's scene).
 */
export async function openVolumePage(context: BrowserContext, base: string, first: string, width: number, height: number, capMs: number): Promise<VolumePage> {
  const { page, errors } = await openOurs(context, base, { volume: first }, width, height, capMs);
  await page.unrouteAll({ behavior: 'ignoreErrors' });
  const foreign: string[] = [];
  page.on('request', (r) => { if (!isLoopback(r.url())) foreign.push(r.url()); });
  return { page, errors, foreign };
}

export interface CurvePoint { ms: number; fraction: number; bricks: number; bytes: number }

export interface VolumeLoad {
  stats: VolumeStats;
  /** fullResolutionFraction against ms since the request, sampled every ~pollMs on the page. */
  curve: CurvePoint[];
  /** Page clock: request to refinement done (volumeRefined resolved), ms. */
  wallMs: number;
}

/** `holdAfter`: fetch only that many bricks (openVolume's test hook; 1 = the coarsest brick only, nothing streams after the first image). */
export interface LoadOptions { volume: string; variant: string; scheme: 'thesis' | 'mip'; mode: 'mip' | 'tf'; pollMs?: number; refine?: boolean; holdAfter?: number }

/**
 * Opens a volume and waits for its first image and (with refine, the default) for the worker's
 * last brick to be uploaded (`refinementMs` set, `loading` false) — not for the frame after it,
 * which on a software rasterizer can take seconds. The page samples `volume()` meanwhile.
 */
export async function loadVolume(page: Page, o: LoadOptions, capMs: number): Promise<VolumeLoad> {
  const r = await within(capMs + 10_000, `volume ${o.volume} ${o.variant} ${o.scheme}`, page.evaluate(async ({ volume, variant, scheme, mode, pollMs, refine, capMs, holdAfter }) => {
    const v = window.vizstream;
    const curve: { ms: number; fraction: number; bricks: number; bytes: number }[] = [];
    const t0 = performance.now();
    // No named inner functions in page callbacks: tsx would wrap them in a helper the page lacks.
    let first: string | null | undefined;
    v.openVolume({ volume, variant, scheme, mode, ...(holdAfter !== null ? { holdAfter } : {}) }).then(() => { first = null; }, (e: Error) => { first = String(e.message ?? e); });
    for (;;) {
      await new Promise((ok) => setTimeout(ok, pollMs));
      const s = v.volume();
      const ms = performance.now() - t0;
      // From the first image on: until then volume() may still describe the previous load of the same variant.
      if (first === null && s.volume === volume && s.variant === variant && s.bricksLoaded > 0) curve.push({ ms, fraction: s.fullResolutionFraction, bricks: s.bricksLoaded, bytes: s.bytesReceived });
      if (typeof first === 'string') return { ok: false as const, error: first };
      if (s.error) return { ok: false as const, error: s.error };
      if (first === null && (!refine || !s.loading)) return { ok: true as const, stats: s, curve, wallMs: ms };
      if (ms > capMs) return { ok: false as const, error: `${refine ? 'not refined' : 'no first image'} within ${capMs} ms (${s.bricksLoaded}/${s.bricksTotal} bricks)` };
    }
  }, { ...o, pollMs: o.pollMs ?? 20, refine: o.refine ?? true, capMs, holdAfter: o.holdAfter ?? null }));
  // The bench builds apps/web/dist only when it is missing: an older build may not know a variant.
  if (!r.ok) throw new Error(`volume ${o.volume} ${o.variant}: ${r.error}${/unknown variant/.test(r.error) ? ' (apps/web/dist predates this variant: run pnpm run build)' : ''}`);
  return { stats: r.stats, curve: r.curve, wallMs: r.wallMs };
}

/**
 * Leaves the page quiet before a measured load: the previous load (stopped at its first image)
 * would otherwise go on streaming and drawing behind the next one — on a software rasterizer a
 * refining frame at a large canvas takes seconds, and the next first image would wait for it.
 * Opens `volume` holding all but the coarsest brick (one small fetch: fine under link emulation),
 * then waits for a finished frame.
 */
export async function quiesceVolume(page: Page, volume: string, variant: string, capMs: number): Promise<void> {
  await loadVolume(page, { volume, variant, scheme: 'mip', mode: 'mip', refine: false, holdAfter: 1 }, capMs);
  await within(capMs, `quiet frame after ${volume}`, page.evaluate(() => window.vizstream.frame()));
}
