/**
 * A short volume measurement for iterating on one figure of the volume suite without its ~25
 * minutes: the time to first image of one volume per residency scheme, as volume-frames.ts takes
 * it (quiet page, empty cache, emulated Wi-Fi, one warm-up then N measured loads), or the
 * transfer rows of one variant (volume-transfer.ts) on chosen links. Same browser flags, server
 * and page driving as the suite; prints each sample and its breakdown. Not part of `pnpm bench`.
 *
 *   tsx apps/bench/src/volume-probe.ts first FILE [--schemes thesis,mip] [--reps 5] [--width 1024 --height 768]
 *   tsx apps/bench/src/volume-probe.ts transfer FILE [--variant 64-thesis-snappy] [--networks lan,wifi] [--reps 1]
 *
 * FILE is a name under /tmp/vizstream-bench-volumes (e.g. turbulent_s1_1024x1024x1024_uint8.raw);
 * `first` takes several, comma-separated, and interleaves their loads (rep by rep), so sizes are
 * compared under the same load of a shared machine.
 */
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../../e2e/server-process.ts';
import { launchBrowser } from './browser.ts';
import { NETWORKS, cdpSession, clearCache, emulate, idealMs } from './network.ts';
import { figure } from './stats.ts';
import { VOLUME_CACHE } from './volume-datasets.ts';
import { FRAME_VARIANT } from './volume-frames.ts';
import { loadVolume, openVolumePage, quiesceVolume } from './volume-page.ts';
import { warmVariant } from './volume-server.ts';

const argv = process.argv.slice(2);
const opt = (n: string, d: string) => { const i = argv.indexOf(n); return i >= 0 ? argv[i + 1]! : d; };
const [what, file] = argv;
if ((what !== 'first' && what !== 'transfer') || !file) {
  console.error('usage: volume-probe.ts first|transfer FILE [options] (see the header)');
  process.exit(2);
}
const repoRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '..', '..', '..');
const reps = Number(opt('--reps', what === 'first' ? '5' : '1'));
const width = Number(opt('--width', what === 'first' ? '1024' : '64'));
const height = Number(opt('--height', what === 'first' ? '768' : '48'));
const capMs = Number(opt('--cap', '600000'));
const median = (xs: number[]) => figure(xs, 'ms').median;

const server = await startServer([VOLUME_CACHE, join(repoRoot, 'fixtures', 'structures')]);
const browser = await launchBrowser();
try {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  // The page opens a small volume first (as the suite does): `/?volume=` streams it whole with the thesis scheme.
  const vp = await openVolumePage(context, server.url, opt('--open', 'turbulent_s1_256x256x128_uint8.raw'), width, height, capMs);
  const cdp = await cdpSession(vp.page);
  vp.page.on('console', (m) => { if (m.text().startsWith('[probe]')) console.log(m.text()); });
  if (what === 'first') {
    const wifi = NETWORKS.find((n) => n.id === 'wifi')!;
    const files = file.split(',');
    for (const f of files) await warmVariant(server.url, f, FRAME_VARIANT, false);
    for (const scheme of opt('--schemes', 'thesis,mip').split(',') as ('thesis' | 'mip')[]) {
      const samples = new Map<string, number[]>(files.map((f) => [f, []]));
      // As the suite (volume-frames.ts): the link stays emulated through every load, quiesce included.
      await emulate(cdp, wifi);
      try {
        for (let rep = -1; rep < reps; rep++) {
          for (const f of files) {
            await quiesceVolume(vp.page, f, FRAME_VARIANT, capMs);
            await clearCache(cdp);
            const r = await loadVolume(vp.page, { volume: f, variant: FRAME_VARIANT, scheme, mode: 'mip', refine: false }, capMs);
            const b = r.stats.firstImage;
            console.log(`${f} ${scheme} ${rep < 0 ? 'warm-up' : `rep ${rep}`}: first image ${r.stats.firstImageMs?.toFixed(0)} ms (meta ${b.metaMs?.toFixed(0)}, brick ${b.brickMs?.toFixed(0)}, fetch ${b.fetchMs?.toFixed(0)}, decode ${b.decodeMs?.toFixed(0)}, upload ${b.uploadMs?.toFixed(0)}, draw ${b.drawMs?.toFixed(0)}, texture ${b.textureBytes} B)`);
            if (rep >= 0 && r.stats.firstImageMs !== null) samples.get(f)!.push(r.stats.firstImageMs);
          }
        }
      } finally {
        await emulate(cdp, null);
      }
      const meds = files.map((f) => median(samples.get(f)!));
      for (const f of files) console.log(`${f} ${scheme}: median ${median(samples.get(f)!).toFixed(0)} ms (${samples.get(f)!.map((x) => x.toFixed(0)).join(', ')})`);
      if (files.length > 1) console.log(`${scheme}: max ÷ min of the medians ${(Math.max(...meds) / Math.min(...meds)).toFixed(2)}`);
    }
  } else {
    const variant = opt('--variant', '64-thesis-snappy');
    const info = await warmVariant(server.url, file, variant, true);
    console.log(`${variant}: ${info.bricks} bricks, ${(info.bytes / 1e6).toFixed(2)} MB`);
    await loadVolume(vp.page, { volume: file, variant: FRAME_VARIANT, scheme: 'mip', mode: 'mip', refine: false }, capMs);
    for (let rep = 0; rep < reps; rep++) {
      for (const id of opt('--networks', 'lan,wifi').split(',')) {
        const net = NETWORKS.find((n) => n.id === id)!;
        // As the suite (volume-transfer.ts): a head-brick load between switching the emulation on and the measured load.
        await emulate(cdp, net);
        try {
          await quiesceVolume(vp.page, file, variant, capMs);
          await clearCache(cdp);
          const r = await loadVolume(vp.page, { volume: file, variant, scheme: 'mip', mode: 'mip' }, capMs);
          const s = r.stats;
          const ideal = idealMs(net, s.bytesReceived);
          console.log(`${variant} ${id}: ${s.refinementMs?.toFixed(0)} ms for ${s.bricksLoaded} bricks, ${(s.bytesReceived / 1e6).toFixed(2)} MB, ideal ${ideal.toFixed(0)} ms, ratio ${((s.refinementMs ?? NaN) / ideal).toFixed(2)}, first image ${s.firstImageMs?.toFixed(0)} ms`);
          // When the received bytes (counted as each brick reaches the page) crossed each share: a
          // slope below the link rate in the middle is the pipeline, a long tail the last bricks' work.
          const at = (share: number) => r.curve.find((p) => p.bytes >= share * s.bytesReceived)?.ms ?? NaN;
          const w = s.work;
          console.log(`  client work: worker decode ${w.decodeMs.toFixed(0)} ms, plan ${w.planMs.toFixed(0)} ms; main-thread upload ${w.uploadMs.toFixed(0)} ms; ${w.frames} refinement frames, ${w.frameGpuMs.toFixed(0)} ms on the GPU`);
          console.log(`  bytes at the page: 10 % ${at(0.1).toFixed(0)} ms, 50 % ${at(0.5).toFixed(0)}, 90 % ${at(0.9).toFixed(0)}, 100 % ${at(1).toFixed(0)}; 10→90 % at ${((0.8 * s.bytesReceived * 8) / (at(0.9) - at(0.1)) / 1e3).toFixed(1)} Mbit/s (link ${net.downBits / 1e6})`);
        } finally {
          await emulate(cdp, null);
        }
      }
    }
  }
  if (vp.errors.length) console.log(`page errors: ${vp.errors.join('; ')}`);
} finally {
  await browser.close();
  await server.stop();
}
