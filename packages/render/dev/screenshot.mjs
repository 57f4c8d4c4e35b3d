// Screenshots of the dev page for every renderer (SwiftShader WebGL2), to /tmp/render-<kind>.png,
// plus the frame times and an impostor-vs-grid pixel comparison.
// Usage: node packages/render/dev/screenshot.mjs [--n 2000] [--size 512] [--kinds impostor,grid,polygon] [--query "ops=4"] [--port 0]
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { fileURLToPath } from 'node:url';

const args = process.argv.slice(2);
const opt = (k, d) => {
  const i = args.indexOf(`--${k}`);
  return i >= 0 ? args[i + 1] : d;
};
const n = opt('n', '2000');
const size = opt('size', '512');
const kinds = opt('kinds', 'impostor,grid,grid-webgl1,polygon').split(',');
const extra = opt('query', '');
const tag = opt('tag', '');

const server = await createServer({
  configFile: fileURLToPath(new URL('./vite.config.ts', import.meta.url)),
  server: { port: Number(opt('port', '0')), host: '127.0.0.1' },
});
await server.listen();
const addr = server.httpServer.address();
const base = `http://127.0.0.1:${addr.port}/`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const results = {};
const pixels = {};
try {
  for (const kind of kinds) {
    const page = await browser.newPage({ viewport: { width: Number(size) + 20, height: Number(size) + 60 } });
    page.on('console', (m) => { if (m.type() === 'error' && !m.text().includes('404')) console.error(`[${kind}] ${m.text()}`); });
    page.on('pageerror', (e) => console.error(`[${kind}] ${e.message}`));
    const url = `${base}?renderer=${kind}&n=${n}&size=${size}${extra ? `&${extra}` : ''}`;
    await page.goto(url, { waitUntil: 'commit' });
    await page.waitForFunction(() => window.__dev && window.__dev.ready, null, { timeout: 300_000 });
    const dev = await page.evaluate(() => ({ ...window.__dev, pixels: undefined }));
    results[kind] = dev;
    if (dev.error) {
      console.log(`${kind}: ERROR ${dev.error}`);
    } else {
      const file = `/tmp/render-${kind}${tag}.png`;
      await page.locator('canvas').screenshot({ path: file });
      pixels[kind] = Buffer.from(await page.evaluate(() => window.__dev.pixels()), 'base64');
      console.log(`${dev.kind}: ${dev.atomsDrawn} atoms, frames ${dev.times.map((t) => t.toFixed(1)).join(' ')} ms, median ${dev.medianMs.toFixed(1)} ms -> ${file}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}

// Impostor vs grid (and others vs impostor): share of pixels whose max channel difference > 24.
const ref = pixels.impostor;
if (ref) {
  for (const [kind, px] of Object.entries(pixels)) {
    if (kind === 'impostor' || px.length !== ref.length) continue;
    let differ = 0, sum = 0;
    for (let i = 0; i < ref.length; i += 4) {
      const d = Math.max(Math.abs(ref[i] - px[i]), Math.abs(ref[i + 1] - px[i + 1]), Math.abs(ref[i + 2] - px[i + 2]));
      sum += d;
      if (d > 24) differ++;
    }
    const count = ref.length / 4;
    console.log(`impostor vs ${kind}: ${((100 * differ) / count).toFixed(2)}% pixels differ by > 24, mean max-channel diff ${(sum / count).toFixed(2)}`);
  }
}
