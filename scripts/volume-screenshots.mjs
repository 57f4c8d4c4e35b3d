// Screenshots of the volume view in headless Chromium (SwiftShader), for looking at it as a user:
//   node scripts/volume-screenshots.mjs [--url http://127.0.0.1:5173] [--out /tmp] [--shots betaGal-mip,betaGal-tf,lidc-ct]
// Needs a running `vizstream dev` (or serve) that lists ../shared/data/volumes. Prints first-image
// and refinement times per shot; PNGs go to OUT/volume-<shot>.png.
import { chromium } from '@playwright/test';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const base = arg('url', 'http://127.0.0.1:5173');
const out = arg('out', '/tmp');
const SHOTS = {
  'betaGal-mip': { name: 'betaGal.mrc', q: { vmode: 'mip' } },
  'betaGal-tf': { name: 'betaGal.mrc', q: { vmode: 'tf', tf: 'cryo-em' }, drag: [60, 50] },
  'lidc-ct': { name: 'lidc2_256x256x133_uint8.raw.gz', q: { vmode: 'tf', tf: 'ct-bone' }, drag: [0, 110] },
  'lidc-mip': { name: 'lidc2_256x256x133_uint8.raw.gz', q: { vmode: 'mip', scheme: 'mip' } },
  '3pqr-tf': { name: '3pqr.ccp4.gz', q: { vmode: 'tf', tf: 'hot' } },
  'blobs-tf': { name: 'blobs_48x40x36_uint8.raw', q: { vmode: 'tf', tf: 'rainbow', variant: '32-thesis' } },
};
const wanted = arg('shots', 'betaGal-mip,betaGal-tf,lidc-ct').split(',');
const list = await (await fetch(`${base}/api/volumes`)).json();
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  for (const shot of wanted) {
    const s = SHOTS[shot];
    if (!s) throw new Error(`unknown shot ${shot}`);
    const entry = list.find((e) => e.name === s.name);
    if (!entry) { console.log(`${shot}: ${s.name} not listed, skipped`); continue; }
    const page = await browser.newPage({ viewport: { width: 720, height: 480 } });
    page.on('pageerror', (e) => console.log(`${shot}: page error ${e.message}`));
    await page.goto(`${base}/?${new URLSearchParams({ volume: entry.id, ...s.q })}`);
    await page.waitForFunction(() => window.vizstream?.volume().firstImageMs != null || window.vizstream?.volume().error, undefined, { timeout: 60_000 });
    await page.evaluate(() => window.vizstream.volumeRefined());
    if (s.drag) {
      // Turn it like a user would: a drag across the view.
      const box = await page.locator('#viewport').boundingBox();
      const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      await page.mouse.move(cx + s.drag[0], cy + s.drag[1], { steps: 4 });
      await page.mouse.up();
    }
    await page.evaluate(() => window.vizstream.frame());
    const st = await page.evaluate(() => window.vizstream.volume());
    await page.locator('#viewport canvas:visible').first().screenshot({ path: `${out}/volume-${shot}.png` });
    await page.screenshot({ path: `${out}/volume-${shot}-page.png` });
    console.log(`${shot}: first brick ${st.firstBrickMs?.toFixed(0)} ms, first image ${st.firstImageMs?.toFixed(0)} ms, refined ${st.refinementMs?.toFixed(0)} ms, ${st.bricksLoaded}/${st.bricksTotal} bricks, ${st.bytesReceived} B, full res ${(st.fullResolutionFraction * 100).toFixed(0)} %, frame ${st.frameMs.toFixed(0)} ms, error ${st.error}`);
    await page.close();
  }
} finally {
  await browser.close();
}
