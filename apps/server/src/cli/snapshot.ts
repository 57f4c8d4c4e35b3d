/**
 * Renders any vizstream view headless and writes a PNG (issue 6, item 6):
 *
 *   pnpm -s vizstream snapshot "http://127.0.0.1:8080/?structure=...&camera=..." --out FILE.png [--width 1280 --height 720]
 *
 * puppeteer-core drives the same Chromium as the tests (CHROMIUM_PATH or /usr/bin/chromium, the
 * e2e flags). The page's control panel and overlays are hidden and its viewport pinned to
 * width × height before the app starts, so a view without a camera is fitted to that canvas.
 * Only 127.0.0.1 is reachable. Waits for the structure (`whenLoaded()`), for a trajectory view's
 * frame (`frame=K` of the link, else 0), for a volume in the view at full refinement
 * (`volumeRefined()`), and one finished frame; the page's `timeout` bounds it all.
 */
import { writeFileSync } from 'node:fs';
import puppeteer from 'puppeteer-core';
import { chromiumArgs, chromiumPath } from './chromium.ts';
import { UsageError, exactlyOnePositional, numberFlag, parseArgs } from './args.ts';

/** The part of the page's `window.vizstream` this command uses (the server never imports DOM code). */
interface PageApi {
  vizstream: {
    whenLoaded(): Promise<unknown>; frame(): Promise<unknown>; stats(): unknown; lastError(): string | null;
    volume(): { firstImageMs: number | null; error: string | null }; volumeRefined(): Promise<void>;
    trajectory(): { frame: number; frames: number };
  };
}

export interface SnapshotOptions { url: string; out: string; width: number; height: number; timeoutMs?: number }

export function pinStyle(width: number, height: number): string {
  return `<style id="snapshot-pin">#panel { display: none !important; } #stage > *:not(#viewport) { display: none !important; }
#viewport { position: fixed !important; left: 0 !important; top: 0 !important; width: ${width}px !important; height: ${height}px !important; }</style>`;
}

export async function snapshot(o: SnapshotOptions): Promise<{ bytes: number; stats: unknown }> {
  const target = new URL(o.url);
  if (target.hostname !== '127.0.0.1' && target.hostname !== 'localhost') throw new Error(`snapshot: only loopback views are rendered (got ${target.host})`);
  const timeout = o.timeoutMs ?? 300_000;
  const browser = await puppeteer.launch({
    executablePath: chromiumPath, headless: true,
    args: [...chromiumArgs, '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1, EXCLUDE localhost'],
    defaultViewport: { width: o.width, height: o.height, deviceScaleFactor: 1 },
  });
  try {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e instanceof Error ? e.message : String(e)));
    await page.setRequestInterception(true);
    page.on('request', (req) => {
      const u = new URL(req.url());
      const local = u.protocol === 'data:' || u.protocol === 'blob:' || u.hostname === '127.0.0.1' || u.hostname === 'localhost';
      if (!local) { void req.abort('blockedbyclient'); return; }
      if (req.isNavigationRequest() && req.resourceType() === 'document' && u.origin === target.origin) {
        void (async () => {
          try {
            const res = await fetch(req.url());
            const html = (await res.text()).replace('</head>', `${pinStyle(o.width, o.height)}</head>`);
            await req.respond({ status: res.status, contentType: res.headers.get('content-type') ?? 'text/html', body: html });
          } catch {
            await req.abort('failed');
          }
        })();
        return;
      }
      void req.continue();
    });
    await page.goto(o.url, { timeout });
    await page.waitForFunction(() => typeof (globalThis as unknown as PageApi).vizstream !== 'undefined', { timeout });
    // A volume in the view (alone or with its structure) is drawn at full refinement; a
    // trajectory view at the frame of its link (`frame=K`, else 0).
    const q = new URL(o.url).searchParams;
    const frameText = q.get('frame')?.trim() ?? '';
    const trajectory = q.has('trajectory') ? { frame: /^\d+$/.test(frameText) ? Number(frameText) : 0, deadline: Date.now() + timeout } : null;
    const view = { volume: q.has('volume'), structure: trajectory === null && (q.has('structure') || !q.has('volume')), trajectory };
    const outcome = await page.evaluate(async (w) => {
      const v = (globalThis as unknown as PageApi).vizstream;
      try {
        if (w.structure) await v.whenLoaded();
        if (w.trajectory) {
          const want = w.trajectory.frame;
          for (;;) {
            const err = v.lastError();
            if (err !== null) return err;
            const t = v.trajectory();
            if (t.frame === want) break;
            if (t.frames > 0 && want >= t.frames) return `frame ${want} is past the last frame (${t.frames - 1})`;
            if (Date.now() > w.trajectory.deadline) return `frame ${want} was not drawn in time (frame on screen: ${t.frame})`;
            await new Promise((r) => setTimeout(r, 50));
          }
        }
        if (w.volume) {
          while (v.volume().firstImageMs === null && v.volume().error === null) await new Promise((r) => setTimeout(r, 50));
          if (v.volume().error) return v.volume().error;
          await v.volumeRefined();
        }
        await v.frame();
        return null;
      } catch (e) { return String((e as Error).message ?? e); }
    }, view);
    if (outcome !== null) throw new Error(`the view did not load: ${outcome}`);
    if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
    const png = await page.screenshot({ clip: { x: 0, y: 0, width: o.width, height: o.height }, type: 'png' });
    writeFileSync(o.out, png);
    return { bytes: png.byteLength, stats: await page.evaluate(() => (globalThis as unknown as PageApi).vizstream.stats()) };
  } finally {
    await browser.close();
  }
}

export async function snapshotCommand(argv: readonly string[], write: (s: string) => void): Promise<void> {
  const args = parseArgs(argv, { out: 'string', width: 'string', height: 'string' }, 'snapshot');
  const url = exactlyOnePositional(args, 'a VIEW-URL', 'snapshot');
  const out = args.strings.get('out');
  if (out === undefined) throw new UsageError('option --out FILE.png is required');
  const width = numberFlag(args, 'width', 1280, { min: 16, max: 8192, integer: true });
  const height = numberFlag(args, 'height', 720, { min: 16, max: 8192, integer: true });
  const r = await snapshot({ url, out, width, height });
  write(`wrote ${out} (${width}×${height}, ${r.bytes} bytes)\n`);
}
