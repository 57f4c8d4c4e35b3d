/**
 * Manual check of the web app as a user sees it (not a test; the e2e suite lives in e2e/).
 *
 *   pnpm exec tsx apps/web/dev/check-ui.ts [--url http://127.0.0.1:PORT] [--only a,b]
 *
 * Without --url it starts `vizstream dev` on a free port. Screenshots go to /tmp/web-*.png.
 * Steps: initial load, colours, renderers, camera link round trip, malformed upload (banner,
 * old molecule kept), client-side preprocessing, spin fps.
 */
import { chromium, type Page } from '@playwright/test';
import { spawn, type ChildProcess } from 'node:child_process';
import { createServer } from 'node:net';
import { createServer as createHttpServer } from 'node:http';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePng } from '../../../e2e/png.ts';

const repoRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '../../..');
const argv = process.argv.slice(2);
const arg = (name: string): string | undefined => {
  const i = argv.indexOf(name);
  return i >= 0 ? argv[i + 1] : undefined;
};
const only = arg('--only')?.split(',');
const want = (step: string) => !only || only.includes(step);

function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      const port = typeof a === 'object' && a ? a.port : 0;
      s.close(() => ok(port));
    });
  });
}

/** Loopback PDB mirror: `/<ID>.cif` from ../shared/data/structures (as the e2e suite does). */
function startMirror(): Promise<string> {
  const dir = join(repoRoot, '..', 'shared', 'data', 'structures');
  const server = createHttpServer((req, res) => {
    const m = /^\/([0-9A-Za-z]{4})\.cif$/.exec(req.url ?? '');
    const file = m ? join(dir, `${m[1]!.toUpperCase()}.cif`) : '';
    if (!m || !existsSync(file)) return void res.writeHead(404).end('not found');
    res.writeHead(200, { 'content-type': 'chemical/x-mmcif' }).end(readFileSync(file));
  });
  return new Promise((ok) =>
    server.listen(0, '127.0.0.1', () => {
      const a = server.address();
      server.unref();
      ok(`http://127.0.0.1:${typeof a === 'object' && a ? a.port : 0}`);
    }),
  );
}

async function startDev(): Promise<{ url: string; child: ChildProcess }> {
  const port = await freePort();
  const mirror = await startMirror();
  const child = spawn('pnpm', ['-s', 'vizstream', 'dev', '--port', String(port)], {
    cwd: repoRoot,
    stdio: ['ignore', 'pipe', 'pipe'],
    detached: true,
    env: { ...process.env, VIZSTREAM_PDB_MIRROR: mirror },
  });
  return new Promise((ok, fail) => {
    let out = '';
    const timer = setTimeout(() => fail(new Error(`dev server did not start:\n${out}`)), 90_000);
    const on = (b: Buffer) => {
      out += b.toString();
      const m = /listening on (http:\/\/[^\s]+)/.exec(out);
      if (m) {
        clearTimeout(timer);
        ok({ url: m[1]!.replace(/\/$/, ''), child });
      }
    };
    child.stdout!.on('data', on);
    child.stderr!.on('data', on);
    child.once('exit', (c) => fail(new Error(`dev server exited ${c}:\n${out}`)));
  });
}

const log = (...a: unknown[]) => console.log('[check]', ...a);

async function loaded(page: Page, label: string): Promise<unknown> {
  let r: unknown;
  for (let attempt = 0; ; attempt++) {
    try {
      await page.waitForFunction(() => !!window.vizstream);
      r = await page.evaluate(() =>
        window.vizstream.loaded.then(
          (v) => ({ ok: true as const, v }),
          (e: Error) => ({ ok: false as const, error: e.message }),
        ),
      );
      break;
    } catch (e) {
      // Vite reloads the page once after optimizing new dependencies on the first visit.
      if (attempt < 3 && /context was destroyed|navigation/i.test((e as Error).message)) continue;
      throw e;
    }
  }
  log(label, JSON.stringify(r));
  return r;
}

async function stats(page: Page) {
  return page.evaluate(() => window.vizstream.stats());
}

/** Screenshot of the viewport without overlays, decoded. */
async function viewPixels(page: Page) {
  const tag = await page.addStyleTag({ content: '#status,.stats-panel,#progress{visibility:hidden !important}' });
  const buf = await page.locator('#viewport').screenshot();
  await tag.evaluate((el) => el.remove());
  return decodePng(buf);
}

function litFraction(img: { data: Uint8Array; width: number; height: number }): number {
  let lit = 0;
  const n = img.width * img.height;
  for (let i = 0; i < n; i++) {
    const r = img.data[4 * i]!, g = img.data[4 * i + 1]!, b = img.data[4 * i + 2]!;
    if (r + g + b > 90) lit++;
  }
  return lit / n;
}

function diff(a: { data: Uint8Array }, b: { data: Uint8Array }): number {
  if (a.data.length !== b.data.length) return Infinity;
  let d = 0;
  for (let i = 0; i < a.data.length; i++) if (Math.abs(a.data[i]! - b.data[i]!) > 2) d++;
  return d / 4;
}

async function main(): Promise<void> {
  let base = arg('--url');
  let child: ChildProcess | null = null;
  if (!base) {
    const dev = await startDev();
    base = dev.url;
    child = dev.child;
    log('dev server at', base);
  }
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    args: [
      '--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    ],
  });
  const failures: string[] = [];
  const check = (cond: boolean, what: string) => {
    log(cond ? 'OK  ' : 'FAIL', what);
    if (!cond) failures.push(what);
  };
  try {
    const ctx = await browser.newContext({ viewport: { width: 800, height: 600 } });
    const page = await ctx.newPage();
    page.on('console', (m) => log('console.' + m.type(), m.text()));
    page.on('pageerror', (e) => log('pageerror', e.message));
    // First visit: Vite may optimize late-discovered dependencies (worker imports) and reload.
    await page.goto(base + '/');
    await loaded(page, 'warm-up');
    await page.waitForTimeout(1500);
    await page.goto(base + '/');
    await loaded(page, 'initial');
    await page.screenshot({ path: '/tmp/web-initial.png' });
    const s0 = await stats(page);
    log('stats', JSON.stringify(s0));
    check(s0.atomsDrawn > 0, 'initial molecule drawn');
    const img0 = await viewPixels(page);
    check(litFraction(img0) > 0.02, `molecule visible (lit ${litFraction(img0).toFixed(3)})`);
    log('url', page.url());
    const s0Camera = (await page.evaluate(() => window.vizstream.camera()))!;

    if (want('color')) {
      for (const c of ['chain', 'residue', 'bfactor', 'element']) {
        await page.selectOption('#color-select', c);
        await loaded(page, `color ${c}`);
        if (c === 'chain') await page.screenshot({ path: '/tmp/web-color-chain.png' });
      }
      check((await stats(page)).color === 'element', 'colour back to element');
    }

    if (want('renderers')) {
      for (const r of ['grid', 'grid-webgl1', 'polygon', 'impostor']) {
        await page.selectOption('#renderer-select', r);
        const res = (await loaded(page, `renderer ${r}`)) as { ok: boolean };
        const st = await stats(page);
        await page.screenshot({ path: `/tmp/web-renderer-${r}.png` });
        const lit = litFraction(await viewPixels(page));
        check(res.ok && st.renderer === r && lit > 0.02, `renderer ${r}: drawn ${st.atomsDrawn}, lit ${lit.toFixed(3)}`);
      }
    }

    if (want('camera')) {
      const box = (await page.locator('#viewport').boundingBox())!;
      const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      await page.mouse.move(cx + 80, cy + 30, { steps: 5 });
      await page.mouse.up();
      await page.mouse.wheel(0, -200);
      await page.selectOption('#renderer-select', 'grid');
      await page.selectOption('#color-select', 'chain');
      await loaded(page, 'after drag');
      const link = await page.evaluate(() => window.vizstream.url());
      log('link', link);
      check(/camera=c1_/.test(link) && /renderer=grid/.test(link) && /color=chain/.test(link), 'URL holds camera, renderer, colour');
      const a = await viewPixels(page);
      const page2 = await ctx.newPage();
      await page2.goto(link);
      await loaded(page2, 'reopened link');
      const b = await viewPixels(page2);
      const d = diff(a, b);
      await page2.screenshot({ path: '/tmp/web-link-reopened.png' });
      check(d < 50, `reopened link renders the same view (${d} differing pixels)`);
      check((await page2.evaluate(() => window.vizstream.camera())) === (await page.evaluate(() => window.vizstream.camera())), 'same camera string');
      await page2.close();
      // Double-click and `f` fit: same target and distance as the initial fit (rotation kept).
      const fitted = (c: string) => c.split('_').slice(1, 5).join('_');
      await page.mouse.dblclick(cx, cy);
      const afterDbl = (await page.evaluate(() => window.vizstream.camera()))!;
      await page.mouse.wheel(0, 300);
      await page.waitForTimeout(100);
      await page.keyboard.press('f');
      const afterF = (await page.evaluate(() => window.vizstream.camera()))!;
      const initialCam = new URL(page.url()).searchParams.get('camera') ?? '';
      log('fit cameras', afterDbl, afterF, s0Camera);
      check(fitted(afterDbl) === fitted(s0Camera) && fitted(afterF) === fitted(s0Camera), 'double-click and f fit the molecule');
      void initialCam;
      await page.selectOption('#renderer-select', 'impostor');
      await page.selectOption('#color-select', 'element');
      await loaded(page, 'back to impostor');
    }

    if (want('upload')) {
      const before = await stats(page);
      await page.setInputFiles('#file-input', { name: 'broken.pdb', mimeType: 'chemical/x-pdb', buffer: Buffer.from('ATOM      1  N   ALA A   1      xx.xxx  yy.yyy  zz.zzz\nGARBAGE\n') });
      await page.locator('#banner:not([hidden])').waitFor({ timeout: 30_000 });
      const res = (await loaded(page, 'malformed upload')) as { ok: boolean };
      await page.screenshot({ path: '/tmp/web-error-banner.png' });
      const after = await stats(page);
      const lit = litFraction(await viewPixels(page));
      check(!res.ok, 'loaded rejected for malformed upload');
      check(after.structure === before.structure && after.atomsDrawn > 0 && lit > 0.02, 'previous molecule still on screen');
      log('banner:', await page.locator('#banner-text').textContent(), '| lastError:', await page.evaluate(() => window.vizstream.lastError()));
      // A good upload: the same atoms as a tiny PDB.
      const good = ['ATOM      1  CA  GLY A   1       0.000   0.000   0.000  1.00 10.00           C',
        'ATOM      2  O   GLY A   1       3.000   0.000   0.000  1.00 20.00           O',
        'ATOM      3  N   GLY A   1       0.000   3.000   0.000  1.00 30.00           N', 'END', ''].join('\n');
      await page.setInputFiles('#file-input', { name: 'three.pdb', mimeType: 'chemical/x-pdb', buffer: Buffer.from(good) });
      const r2 = (await loaded(page, 'good upload')) as { ok: boolean };
      await page.screenshot({ path: '/tmp/web-upload-good.png' });
      check(r2.ok && (await stats(page)).atomCount === 3, 'uploaded 3-atom file shown');
      check(await page.locator('#banner').isHidden(), 'banner cleared after success');
      // Drag-and-drop of a file onto the view.
      await page.evaluate((text) => {
        const dt = new DataTransfer();
        dt.items.add(new File([text], 'dropped.pdb', { type: 'chemical/x-pdb' }));
        const el = document.getElementById('viewport')!;
        for (const type of ['dragenter', 'dragover', 'drop']) el.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
      }, good.replace('GLY', 'ALA'));
      const r3 = (await loaded(page, 'dropped file')) as { ok: boolean };
      check(r3.ok && (await page.locator('#structure-select option:checked').textContent())!.includes('dropped.pdb'), 'dropped file loaded and named in the list');
      // Right-drag pans: the camera target moves, the distance stays.
      const cam0 = (await page.evaluate(() => window.vizstream.camera()))!;
      const vb = (await page.locator('#viewport').boundingBox())!;
      await page.mouse.move(vb.x + 200, vb.y + 200);
      await page.mouse.down({ button: 'right' });
      await page.mouse.move(vb.x + 260, vb.y + 230, { steps: 4 });
      await page.mouse.up({ button: 'right' });
      const cam1 = (await page.evaluate(() => window.vizstream.camera()))!;
      const f0 = cam0.split('_'), f1 = cam1.split('_');
      check(f0.slice(1, 4).join() !== f1.slice(1, 4).join() && f0.slice(4).join() === f1.slice(4).join(), 'right-drag pans');
    }

    if (want('client')) {
      await page.goto(base + '/?renderer=grid&pre=client');
      await loaded(page, 'client grid');
      const st = await stats(page);
      log('client stats', JSON.stringify(st));
      check(st.gridSource === 'client' && typeof st.clientGridMs === 'number', `client grid built (${st.clientGridMs} ms)`);
      await page.click('[data-testid=pre-server]');
      await loaded(page, 'server grid');
      const st2 = await stats(page);
      check(st2.gridSource === 'server' && st2.preprocessMs !== null, `server grid (${st2.preprocessMs} ms preprocess)`);
      await page.screenshot({ path: '/tmp/web-grid-timings.png' });
    }

    if (want('spin')) {
      await page.evaluate(() => window.vizstream.spin(90));
      await page.waitForTimeout(2500);
      const st = await stats(page);
      await page.evaluate(() => window.vizstream.spin(0));
      log('spin stats', JSON.stringify(st));
      check(st.fps > 0 && st.frames > 3, `spinning: ${st.fps.toFixed(1)} fps, ${st.frames} frames`);
    }

    if (want('assembly')) {
      await page.goto(base + '/?structure=1%2F3J6R.pdb');
      await loaded(page, '3J6R asym');
      const a0 = await stats(page);
      await page.selectOption('#assembly-select', '1');
      await page.waitForTimeout(150);
      await page.screenshot({ path: '/tmp/web-progress.png' });
      await loaded(page, '3J6R assembly 1');
      const a1 = await stats(page);
      await page.screenshot({ path: '/tmp/web-assembly1.png' });
      check(a1.assembly === '1' && a1.atomsDrawn > 30 * a0.atomsDrawn, `assembly 1 drawn: ${a1.atomsDrawn} atoms vs ${a0.atomsDrawn}`);
      // 16 M atoms with a server-built grid: over the server's expansion limit (413); the capsid stays.
      await page.evaluate(() => window.vizstream.setRenderer('grid'));
      const r = (await loaded(page, '3J6R grid')) as { ok: boolean };
      log('3J6R assembly grid', JSON.stringify(await stats(page)));
      await page.evaluate(() => window.vizstream.load({ structure: '1/1M4X.pdb', assembly: 1 }).catch(() => undefined));
      const big = (await loaded(page, '1M4X assembly 1 grid')) as { ok: boolean };
      await page.screenshot({ path: '/tmp/web-too-large.png' });
      const after = await stats(page);
      check(r.ok && !big.ok && after.structure === '1/3J6R.pdb' && after.atomsDrawn > 0, `too-large grid refused, previous kept (${await page.locator('#banner-text').textContent()})`);
      await page.evaluate(() => window.vizstream.setRenderer('impostor'));
      await loaded(page, 'impostor');
    }

    if (want('progress')) {
      // Record every label the progress bar shows during a big client-side load.
      await page.evaluate(() => {
        const w = window as unknown as { __labels: string[] };
        w.__labels = [];
        const label = document.getElementById('progress-label')!;
        new MutationObserver(() => {
          const t = label.textContent ?? '';
          if (w.__labels[w.__labels.length - 1] !== t) w.__labels.push(t);
        }).observe(label, { childList: true, characterData: true, subtree: true });
      });
      await page.evaluate(() => window.vizstream.setPreprocess('client'));
      await page.evaluate(() => window.vizstream.setRenderer('grid'));
      const p = page.evaluate(() => window.vizstream.load({ structure: '1/3J6R.pdb', assembly: 1 }).then(() => 'ok', (e: Error) => e.message));
      await page
        .waitForFunction(() => /grid/i.test(document.getElementById('progress-label')?.textContent ?? '') && !document.getElementById('progress')!.hidden, null, { polling: 10, timeout: 20_000 })
        .then(async () => {
          log('progress element', JSON.stringify(await page.evaluate(() => {
            const el = document.getElementById('progress')!;
            const r = el.getBoundingClientRect();
            return { hidden: el.hidden, display: getComputedStyle(el).display, r: [r.x, r.y, r.width, r.height], label: el.textContent };
          })));
          await page.screenshot({ path: '/tmp/web-progress.png' });
        })
        .catch(() => log('progress bar not caught on screen'));
      log('big load:', await p);
      const labels = await page.evaluate(() => (window as unknown as { __labels: string[] }).__labels);
      log('progress labels:', JSON.stringify(labels));
      check(labels.some((l) => l.startsWith('Downloading')) && labels.some((l) => /grid/i.test(l)), 'progress shows download and grid phases');
      check(await page.locator('#progress').isHidden(), 'progress bar hidden after load');
      log('client stats', JSON.stringify(await stats(page)));
      await page.screenshot({ path: '/tmp/web-client-grid.png' });
    }

    if (want('pdb')) {
      await page.fill('#pdb-input', '1crn');
      await page.click('#pdb-fetch');
      const r = (await loaded(page, 'pdb:1CRN')) as { ok: boolean };
      log('pdb result ok =', r.ok, 'banner', await page.locator('#banner-text').textContent());
      await page.screenshot({ path: '/tmp/web-pdb.png' });
    }
    writeFileSync('/tmp/web-check-summary.txt', failures.length ? failures.join('\n') : 'all OK');
  } finally {
    await browser.close();
    // The dev server runs in its own process group (pnpm -> tsx -> node): stop the whole group.
    if (child?.pid) {
      try {
        process.kill(-child.pid, 'SIGTERM');
      } catch {
        /* already gone */
      }
    }
  }
  log(failures.length ? `${failures.length} FAILED:\n  ${failures.join('\n  ')}` : 'all checks OK');
  process.exit(failures.length ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(2);
});
