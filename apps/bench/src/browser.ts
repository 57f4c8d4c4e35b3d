/**
 * Chromium for the bench: the e2e suite's flags (SwiftShader WebGL2 here; a real GPU when
 * CHROMIUM_PATH and VIZSTREAM_BENCH_CHROMIUM_FLAGS point at one), plus no frame-rate limit so a
 * fast renderer is not capped at the display rate. Every request that does not go to 127.0.0.1 is
 * aborted and recorded; the host resolver maps every other name to nothing as a second fence.
 */
import { chromium, type Browser, type BrowserContext, type Page } from '@playwright/test';
import { chromiumArgs, chromiumPath } from '../../server/src/cli/chromium.ts';
import { decodePng, type Image } from '../../../e2e/png.ts';

export const benchArgs = [
  ...chromiumArgs,
  '--disable-frame-rate-limit',
  '--disable-gpu-vsync',
  '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
  ...(process.env.VIZSTREAM_BENCH_CHROMIUM_FLAGS ?? '').split(/\s+/).filter(Boolean),
];

export async function launchBrowser(): Promise<Browser> {
  return chromium.launch({ executablePath: chromiumPath, args: benchArgs, headless: true });
}

export function isLoopback(url: string): boolean {
  if (url.startsWith('data:') || url.startsWith('blob:') || url === 'about:blank') return true;
  try {
    const u = new URL(url);
    return u.hostname === '127.0.0.1';
  } catch {
    return false;
  }
}

export interface GuardedContext { context: BrowserContext; blocked: string[] }

/** A context of exactly width × height CSS pixels at device pixel ratio 1, loopback only. */
export async function guardedContext(browser: Browser, width: number, height: number): Promise<GuardedContext> {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  const blocked: string[] = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (isLoopback(url)) return route.fallback();
    blocked.push(url);
    return route.abort('blockedbyclient');
  });
  return { context, blocked };
}

/** Rejects after `ms` with a message naming what took too long (the page side is bounded too). */
export async function within<T>(ms: number, what: string, p: Promise<T>): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  try {
    return await Promise.race([
      p,
      new Promise<never>((_, fail) => { timer = setTimeout(() => fail(new TimeoutError(`${what}: no result within ${Math.round(ms / 1000)} s`)), ms); }),
    ]);
  } finally {
    clearTimeout(timer);
  }
}

export class TimeoutError extends Error {}

/** The top-left width × height of the page as shown (the viewers' canvases sit there). */
export async function viewImage(page: Page, width: number, height: number, timeoutMs = 180_000): Promise<{ image: Image; png: Buffer }> {
  // A screenshot waits for a compositor frame: with a viewer drawing ~1 frame per 10 s that takes long.
  const png = await page.screenshot({ clip: { x: 0, y: 0, width, height }, animations: 'disabled', timeout: timeoutMs });
  return { image: decodePng(png), png };
}

/**
 * Share of the screen covered: pixels that differ from the background by more than `tolerance`,
 * over the image less a `frame`-pixel border (a viewer's own 1-px layout border must not count);
 * the background is read just inside that border at the top left. The mask is full size.
 */
export function coverage(img: Image, tolerance = 12, frame = 2): { share: number; mask: Uint8Array } {
  const d = img.data;
  const w = img.width, h = img.height;
  const o = (frame * w + frame) * 4;
  const br = d[o]!, bg = d[o + 1]!, bb = d[o + 2]!;
  const mask = new Uint8Array(w * h);
  let n = 0, total = 0;
  for (let y = frame; y < h - frame; y++) {
    for (let x = frame; x < w - frame; x++) {
      const i = y * w + x;
      total++;
      const m = Math.max(Math.abs(d[i * 4]! - br), Math.abs(d[i * 4 + 1]! - bg), Math.abs(d[i * 4 + 2]! - bb));
      if (m > tolerance) { mask[i] = 1; n++; }
    }
  }
  return { share: total ? n / total : 0, mask };
}

export function iou(a: Uint8Array, b: Uint8Array): number {
  let inter = 0, union = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i] && b[i]) inter++;
    if (a[i] || b[i]) union++;
  }
  return union === 0 ? 0 : inter / union;
}

/** The WebGL renderer string and version the browser reports (unmasked where allowed). */
export async function rendererInfo(page: Page): Promise<{ webgl2: string | null; webgl1: string | null; userAgent: string; hardwareConcurrency: number }> {
  // No named inner functions here: tsx would wrap them in a helper that does not exist in the page.
  const [webgl2, webgl1, userAgent, hardwareConcurrency] = await page.evaluate(() => {
    const out: (string | null)[] = [];
    for (const kind of ['webgl2', 'webgl']) {
      const gl = document.createElement('canvas').getContext(kind) as WebGLRenderingContext | null;
      if (!gl) { out.push(null); continue; }
      const ext = gl.getExtension('WEBGL_debug_renderer_info');
      out.push(String(ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER)));
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
    return [out[0] ?? null, out[1] ?? null, navigator.userAgent, navigator.hardwareConcurrency] as const;
  });
  return { webgl2, webgl1, userAgent, hardwareConcurrency };
}
