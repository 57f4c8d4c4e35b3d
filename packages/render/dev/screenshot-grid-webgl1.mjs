// Renders the grid-webgl1 dev page in headless Chromium (SwiftShader) and writes screenshots.
//   node packages/render/dev/screenshot-grid-webgl1.mjs [outDir=/tmp] [port=0]
// Starts its own Vite dev server (config next to this file), opens a few variants of the page,
// prints the page's self-check (coverage vs the JS traversal twin) and exits non-zero if a page
// failed or more than 0.5 % of its pixels disagree with the twin.
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';

const outDir = process.argv[2] ?? '/tmp';
const port = Number(process.argv[3] ?? 0);
const configFile = fileURLToPath(new URL('./vite.config.mjs', import.meta.url));

const variants = [
  ['grid-webgl1-random', 'scene=random&n=300&view=outside'],
  ['grid-webgl1-pair', 'scene=pair&view=outside&yaw=20&pitch=35&density=20'],
  ['grid-webgl1-pair-top', 'scene=pair&view=outside&yaw=0&pitch=80&density=20&assign=sphere'],
  ['grid-webgl1-sphere-ortho', 'scene=random&n=300&view=ortho&assign=sphere&yaw=-40'],
  ['grid-webgl1-inside', 'scene=random&n=400&view=inside&yaw=75&pitch=5'],
];

const server = await createServer({ configFile, server: { port, host: '127.0.0.1', strictPort: port !== 0 } });
await server.listen();
const address = server.httpServer.address();
const base = `http://127.0.0.1:${address.port}`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: [
    '--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync',
  ],
});
let failed = false;
try {
  const page = await browser.newPage({ viewport: { width: 300, height: 300 } });
  page.on('console', (m) => { if (m.type() === 'error') console.error('[page]', m.text()); });
  page.on('pageerror', (e) => console.error('[page error]', e.message));
  for (const [name, query] of variants) {
    await page.goto(`${base}/grid-webgl1.html?${query}`);
    await page.waitForFunction(() => window.__gridDev?.done === true, null, { timeout: 120_000 });
    const result = await page.evaluate(() => window.__gridDev);
    const file = `${outDir}/${name}.png`;
    await page.locator('canvas').first().screenshot({ path: file });
    const share = result.mismatches / result.pixels;
    console.log(`${file}: ${result.error ?? `coverage ${(100 * result.coverage).toFixed(1)} %, ${result.mismatches} px differ from castRay (${(100 * share).toFixed(2)} %)`}`);
    if (result.stats) console.log('   ', JSON.stringify(result.stats));
    if (result.error || !(result.coverage > 0.02) || share > 0.005) failed = true;
  }
} finally {
  await browser.close();
  await server.close();
}
process.exit(failed ? 1 : 0);
