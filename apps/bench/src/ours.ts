/**
 * Drives the vizstream page through `window.vizstream` only (the same paths as the controls).
 * The page is served by the real server; the bench injects a style sheet that hides the control
 * panel and overlays and pins the viewport to exactly width × height CSS pixels at the top left,
 * before the app starts, so the camera is fitted to that canvas. Lighting is phong unless
 * `params.lighting` says otherwise, so frame rates compare like with like against the peers.
 */
import type { BrowserContext, Page } from '@playwright/test';
import type {} from '../../web/src/vizstream-global.ts';
import type { VizstreamStats } from '../../web/src/vizstream-global.ts';
import { within } from './browser.ts';

export interface SpinResult { frames: number; ms: number; fps: number; frameMs: number[]; counted: number }

export interface SpinOptions { minMs: number; minFrames: number; capMs: number; dps: number }

/** The pin rules as CSS text (also injected by an init script where the document must not be rewritten). */
export function pinCss(width: number, height: number): string {
  return `
#panel { display: none !important; }
#stage > *:not(#viewport) { display: none !important; }
#viewport { position: fixed !important; left: 0 !important; top: 0 !important; width: ${width}px !important; height: ${height}px !important; }
`;
}

function pinStyle(width: number, height: number): string {
  return `<style id="bench-pin">${pinCss(width, height)}</style>`;
}

export async function openOurs(context: BrowserContext, base: string, params: Record<string, string>, width: number, height: number, capMs: number): Promise<{ page: Page; stats: VizstreamStats; errors: string[] }> {
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const origin = new URL(base).origin;
  await page.route((u) => u.origin === origin && (u.pathname === '/' || u.pathname === '/index.html'), async (route) => {
    if (route.request().resourceType() !== 'document') return route.fallback();
    const res = await route.fetch();
    const html = (await res.text()).replace('</head>', `${pinStyle(width, height)}</head>`);
    await route.fulfill({ response: res, body: html, headers: { ...res.headers(), 'content-length': String(Buffer.byteLength(html)) } });
  });
  // Peers draw plain spacefill without ambient occlusion; our SSAO default is measured apart (suites/deferred.ts).
  await page.goto(`${base}/?${new URLSearchParams({ lighting: 'phong', ...params }).toString()}`);
  await within(capMs, `vizstream load of ${params.structure ?? 'default'}`, page.waitForFunction(() => typeof window.vizstream !== 'undefined', undefined, { timeout: capMs }));
  if (params.volume !== undefined && params.structure === undefined) {
    // A volume view on its own (no structure is loaded): ready at its first image.
    await within(capMs, `vizstream volume ${params.volume}`, page.waitForFunction(() => window.vizstream.volume().firstImageMs !== null || window.vizstream.volume().error !== null, undefined, { timeout: capMs }));
    const error = await page.evaluate(() => window.vizstream.volume().error);
    if (error) throw new Error(`vizstream volume ${params.volume}: ${error}`);
    return { page, stats: await page.evaluate(() => window.vizstream.stats()), errors };
  }
  const outcome = await within(capMs, `vizstream load of ${params.structure ?? 'default'}`, page.evaluate(async () => {
    try { await window.vizstream.whenLoaded(); return null; } catch (e) { return String((e as Error).message ?? e); }
  }));
  if (outcome !== null) throw new Error(`vizstream: ${outcome}`);
  const stats = await page.evaluate(() => window.vizstream.stats());
  return { page, stats, errors };
}

/** Runs a page action that yields the next first frame (setRenderer, setPreprocess) and returns stats after it. */
export async function ourChange(page: Page, what: 'renderer' | 'pre', value: string, capMs: number): Promise<VizstreamStats> {
  const error = await within(capMs, `vizstream ${what}=${value}`, page.evaluate(async ([w, v]) => {
    try {
      if (w === 'renderer') await window.vizstream.setRenderer(v as never);
      else await window.vizstream.setPreprocess(v as never);
      return null;
    } catch (e) { return String((e as Error).message ?? e); }
  }, [what, value] as const));
  if (error !== null) throw new Error(`vizstream ${what}=${value}: ${error}`);
  return page.evaluate(() => window.vizstream.stats());
}

/**
 * Spin and count finished frames: the render loop reads one pixel back after each spinning frame,
 * and `frame()` resolves after the next such frame, so consecutive frames are counted one by one.
 */
export async function ourSpin(page: Page, o: SpinOptions): Promise<SpinResult> {
  return within(o.capMs + 60_000, 'vizstream spin', page.evaluate(async ({ minMs, minFrames, capMs, dps }) => {
    const v = window.vizstream;
    v.spin(dps);
    try {
      await v.frame();
      const f0 = v.stats().frames;
      const frameMs: number[] = [];
      const t0 = performance.now();
      let frames = 0;
      for (;;) {
        const info = await v.frame();
        frames++;
        frameMs.push(info.frameMs);
        const el = performance.now() - t0;
        if ((el >= minMs && frames >= minFrames) || el >= capMs) break;
      }
      const ms = performance.now() - t0;
      return { frames, ms, fps: (frames * 1000) / ms, frameMs, counted: v.stats().frames - f0 };
    } finally {
      v.spin(0);
    }
  }, o));
}

/** Back to a camera and one finished frame (for the still image). */
export async function ourStill(page: Page, camera: string, capMs = 180_000): Promise<void> {
  await within(capMs, 'vizstream still', page.evaluate(async (c) => { await window.vizstream.setCamera(c); await window.vizstream.frame(); }, camera));
}
