// Browser checks of the Viewer on the dev page (SwiftShader): renderer swaps keep one canvas in
// the container and the same view, readPixel sees the scene, a copied camera string restores the
// same image, context loss raises an `error` event and restoring re-uploads the scene.
// Usage: node packages/render/dev/viewer-check.mjs
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { fileURLToPath } from 'node:url';

const server = await createServer({ configFile: fileURLToPath(new URL('./vite.config.ts', import.meta.url)), server: { port: 0, host: '127.0.0.1' } });
await server.listen();
const base = `http://127.0.0.1:${server.httpServer.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
let failed = 0;
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) failed++; };
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.error(`pageerror: ${e.message}`));
  await page.goto(`${base}?renderer=impostor&n=500&size=256&frames=1`);
  await page.waitForFunction(() => window.__dev?.ready);
  const r = await page.evaluate(async () => {
    const v = window.__dev.viewer;
    const out = {};
    const centre = () => { v.render(); return [...v.readPixel(128, 128)]; };
    out.impostor = centre();
    for (const k of ['grid', 'grid-webgl1', 'polygon', 'impostor']) {
      v.setRenderer(k);
      out[k === 'impostor' ? 'impostorAgain' : k] = centre();
      out[`canvases-${k}`] = document.querySelectorAll('#view canvas').length;
    }
    // A grid renderer on a scene without a grid must throw and keep the current renderer.
    const s = v.currentScene;
    v.setScene({ ...s, grid: undefined }, { fit: false });
    try { v.setRenderer('grid'); out.noGrid = 'no error'; } catch (e) { out.noGrid = e.message; }
    out.kindAfterFailure = v.rendererKind;
    // Camera string round trip: same pixels.
    v.setScene(s, { fit: false });
    const str = v.camera.toString();
    const before = centre();
    v.camera.rotate(50, 20);
    v.camera.setFromString(str);
    out.cameraSame = JSON.stringify(before) === JSON.stringify(centre()) && v.camera.toString() === str;
    // Context loss and restore.
    const events = [];
    v.addEventListener('error', (e) => events.push(`error: ${e.message}`));
    v.addEventListener('restored', () => events.push('restored'));
    const ext = v.canvas.getContext('webgl2').getExtension('WEBGL_lose_context');
    ext.loseContext();
    await new Promise((res) => setTimeout(res, 200));
    out.lostRender = v.render();
    ext.restoreContext();
    await new Promise((res) => setTimeout(res, 500));
    out.afterRestore = centre();
    out.events = events;
    out.canvasesEnd = document.querySelectorAll('#view canvas').length;
    return out;
  });
  const bg = (px) => px[0] < 30 && px[1] < 30 && px[2] < 30;
  console.log(JSON.stringify(r));
  for (const k of ['impostor', 'grid', 'grid-webgl1', 'polygon', 'impostorAgain']) check(!bg(r[k]), `${k}: centre pixel shows a sphere ${r[k]}`);
  check(Math.max(...[0, 1, 2].map((i) => Math.abs(r.impostor[i] - r.grid[i]))) <= 8, 'impostor and grid centre pixels agree');
  for (const k of ['grid', 'grid-webgl1', 'polygon', 'impostor']) check(r[`canvases-${k}`] === 1, `one canvas after switching to ${k}`);
  check(/no grid/.test(r.noGrid) && r.kindAfterFailure === 'impostor', `grid without scene.grid throws (${r.noGrid}) and keeps ${r.kindAfterFailure}`);
  check(r.cameraSame, 'camera string restores the same view');
  check(r.events[0]?.startsWith('error: WebGL context lost'), `context loss -> error event (${r.events[0]})`);
  check(r.lostRender.atomsDrawn === 0, 'render while lost draws nothing and does not throw');
  check(r.events.includes('restored') && !bg(r.afterRestore) && r.canvasesEnd === 1, 'restored event, scene drawn again');
} finally {
  await browser.close();
  await server.close();
}
process.exit(failed ? 1 : 0);
