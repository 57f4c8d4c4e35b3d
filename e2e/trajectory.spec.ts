/**
 * Trajectory playback end to end: the real server streams adk (PSF + DCD) over /ws/trajectory,
 * the page's worker decodes, the main thread draws. Checks what a user sees and what the player
 * reports: frames in order with none skipped, a seek that changes the picture, pause that stops
 * the requests, rotation while playing, both frame formats; frame K on screen against frame K
 * read from the file in Node, a second client beside a playing one, wire-speed playback, a
 * topology chosen by name and a bad one.
 */
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { memoryByteSource, openTrajectory } from '../packages/structure/src/trajectory/index.ts';
import { coverageMask, type Spheres } from './analytic.ts';
import { baseUrl, canvasImage, foreground, fraction, imageDifference, intersectionOverUnion, pageCamera } from './page-helpers.ts';
import { sharedData } from './server-process.ts';

const trajectoryDir = join(sharedData, 'trajectories');
const hasTrajectories = existsSync(join(trajectoryDir, 'adk_dims.dcd')) && existsSync(join(trajectoryDir, 'adk.psf'));
const shotDir = join(import.meta.dirname, 'test-results', 'trajectory-shots');

/** Frame k of adk_dims.dcd read in Node with the project's own reader. */
async function adkFrameInNode(k: number): Promise<Float32Array> {
  const reader = await openTrajectory(memoryByteSource(new Uint8Array(readFileSync(join(trajectoryDir, 'adk_dims.dcd')))), 'adk_dims.dcd');
  try {
    return (await reader.readFrame(k)).positions;
  } finally {
    reader.close?.();
  }
}

function spheresOf(xyz: ArrayLike<number>, radii: ArrayLike<number>): Spheres {
  const count = radii.length;
  const s: Spheres = { x: new Float32Array(count), y: new Float32Array(count), z: new Float32Array(count), r: Float32Array.from(radii), count };
  for (let i = 0; i < count; i++) {
    s.x[i] = xyz[3 * i]!;
    s.y[i] = xyz[3 * i + 1]!;
    s.z[i] = xyz[3 * i + 2]!;
  }
  return s;
}

/** Waits (bounded) until the worker's received count has not moved for `quietMs`; returns the stats then. */
async function settle(page: Page, quietMs = 600, limitMs = 15_000) {
  return page.evaluate(
    async ({ quietMs, limitMs }) => {
      const v = window.vizstream;
      const t0 = performance.now();
      let last = v.trajectory().framesReceived;
      let since = performance.now();
      while (performance.now() - t0 < limitMs) {
        await new Promise((r) => setTimeout(r, 50));
        const now = v.trajectory().framesReceived;
        if (now !== last) {
          last = now;
          since = performance.now();
        } else if (performance.now() - since >= quietMs) break;
      }
      return v.trajectory();
    },
    { quietMs, limitMs },
  );
}

interface Listed { id: string; trajectory: string; atoms: number; frames: number }

async function adkId(): Promise<Listed> {
  const res = await fetch(`${baseUrl()}/api/trajectories`);
  expect(res.status).toBe(200);
  const list = (await res.json()) as Listed[];
  const hit = list.find((t) => t.trajectory.endsWith('adk_dims.dcd'));
  if (!hit) throw new Error(`adk_dims.dcd is not listed (listed: ${list.map((t) => t.id).join(', ')})`);
  return hit;
}

function stats(page: Page) {
  return page.evaluate(() => window.vizstream.trajectoryStats());
}

/** Opens `/?trajectory=...` and waits until its first frame is on screen. */
async function openLink(page: Page, id: string, format: 1 | 2): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${baseUrl()}/?${new URLSearchParams({ trajectory: id, tformat: String(format) }).toString()}`);
  await page.waitForFunction(() => typeof window.vizstream !== 'undefined' && window.vizstream.trajectoryStats().frame === 0, undefined, { timeout: 30_000 });
  // The frame is installed before its first draw: wait for a drawn frame.
  await page.evaluate(() => window.vizstream.frame());
  expect(errors, 'uncaught page errors').toEqual([]);
  expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
}

test.describe('trajectories', () => {
  test.skip(!hasTrajectories, `${join(sharedData, 'trajectories')} is absent: trajectory tests skipped`);

  test('adk streams every frame in order, pause stops requests, rotation stays live', async ({ page }) => {
    const adk = await adkId();
    await openLink(page, adk.id, 2);
    const first = await stats(page);
    expect(first.frames).toBe(adk.frames);
    expect(first.chain, 'format 2 raw chain').toBe('quantize-u16');
    expect(first.zeroCopy, 'raw positions are a view into the message').toBe(true);
    expect((await page.evaluate(() => window.vizstream.stats())).atomsDrawn).toBe(adk.atoms);

    // Play to the end as fast as frames come, recording the frame on screen at every animation frame.
    const seen = await page.evaluate(async () => {
      const v = window.vizstream;
      v.setLoop(false);
      v.setPlaybackRate(0, false);
      const frames: number[] = [];
      v.play();
      const t0 = performance.now();
      while (v.trajectoryStats().playing && performance.now() - t0 < 40_000) {
        frames.push(v.trajectoryStats().frame);
        await new Promise((r) => requestAnimationFrame(r));
      }
      return frames;
    });
    const end = await stats(page);
    expect(end.playing, 'stopped at the end without looping').toBe(false);
    expect(end.frame).toBe(adk.frames - 1);
    // Frame k+1 is asked for only after frame k was drawn: reaching the end from 0 takes exactly one reply per frame.
    expect(end.framesReceived, 'one frame message per frame').toBe(adk.frames);
    expect(end.framesSkipped).toBe(0);
    for (let i = 1; i < seen.length; i++) expect(seen[i]!, `frame order at sample ${i}`).toBeGreaterThanOrEqual(seen[i - 1]!);
    expect(end.deliveredFps).toBeGreaterThan(0);
    expect(end.bytesPerFrame).toBeGreaterThan(6 * adk.atoms);

    // Rotate while playing (looping): the camera turns and frames keep coming.
    await page.evaluate(() => {
      window.vizstream.setLoop(true);
      window.vizstream.play();
    });
    const before = { camera: await page.evaluate(() => window.vizstream.camera()), received: (await stats(page)).framesReceived };
    const box = (await page.locator('#viewport').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 70, box.y + box.height / 2 + 25, { steps: 6 });
    await page.mouse.up();
    await page.waitForTimeout(500);
    expect(await page.evaluate(() => window.vizstream.camera())).not.toBe(before.camera);
    expect((await stats(page)).framesReceived, 'frames kept arriving while rotating').toBeGreaterThan(before.received);

    // Pause: no more requests, so no more frames.
    await page.evaluate(() => window.vizstream.pause());
    await page.waitForTimeout(200);
    const paused = (await stats(page)).framesReceived;
    await page.waitForTimeout(1000);
    const later = await stats(page);
    expect(later.playing).toBe(false);
    expect(later.framesReceived, 'no frames while paused').toBe(paused);
    expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
  });

  for (const o of [{ format: 1 as const, delta: false }, { format: 2 as const, delta: true }, { format: 2 as const, delta: true, pack: 'bitpack' as const }]) {
    test(`format ${o.format}${o.delta ? ' (delta)' : ''}${'pack' in o ? ` (${o.pack})` : ''}: seeking to frame 50 shows the molecule moved`, async ({ page }) => {
      const adk = await adkId();
      await openLink(page, adk.id, 2);
      await page.evaluate((opts) => window.vizstream.openTrajectory({ trajectory: opts.id, format: opts.format, delta: opts.delta, ...(opts.pack ? { pack: opts.pack } : {}) }), { id: adk.id, pack: undefined as 'bitpack' | undefined, ...o });
      const s0 = await stats(page);
      expect(s0.frame).toBe(0);
      // Frame 0 is a key frame: no temporal delta (bitpack codes it against the previous atom).
      if ('pack' in o) expect(s0.chain).toMatch(/bitpack/);
      else expect(s0.chain).toBe(o.format === 1 ? 'thesis' : 'quantize-u16');
      const img0 = await canvasImage(page);

      await page.evaluate(() => window.vizstream.seek(50));
      const img50 = await canvasImage(page);
      expect((await stats(page)).frame).toBe(50);
      for (const img of [img0, img50]) expect(fraction(foreground(img)), 'molecule on screen').toBeGreaterThan(0.05);
      const diff = imageDifference(img0, img50);
      expect(diff.bigShare, 'share of pixels that changed between frames 0 and 50').toBeGreaterThan(0.03);

      // Stepping goes frame by frame (delta-coded in format 2 with delta on).
      await page.evaluate(() => window.vizstream.seek(51));
      const s51 = await stats(page);
      expect(s51.frame).toBe(51);
      if ('pack' in o) {
        expect(s51.chain).toMatch(/bitpack/);
        // Recent frames: 0 and 50 (key frames, coded against the previous atom) and 51 (delta): all below raw u16's 6 B/atom.
        expect(s51.bytesPerFrame / 3341, 'bit-packed frames in the browser: bytes per atom').toBeLessThan(6);
      } else if (o.delta) expect(s51.chain).toContain('delta');
      // Back to frame 0: the same picture as at the start (same camera, same positions).
      await page.evaluate(() => window.vizstream.seek(0));
      expect(imageDifference(img0, await canvasImage(page)).bigShare).toBeLessThan(0.001);
      expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
    });
  }
});

test.describe('trajectory view: frames against the file, clients, wire speed, topology', () => {
  test.skip(!hasTrajectories, `${trajectoryDir} is absent: trajectory tests skipped`);

  test('frame K on screen is frame K of the DCD read in Node (positions and pixels); seek lands on it', async ({ page }) => {
    const adk = await adkId();
    await openLink(page, adk.id, 2);
    const K = 63;
    const [fileK, file0] = await Promise.all([adkFrameInNode(K), adkFrameInNode(0)]);
    // Frames 0 and K differ, so both checks below can fail.
    let moved = 0;
    for (let i = 0; i < fileK.length; i++) moved = Math.max(moved, Math.abs(fileK[i]! - file0[i]!));
    expect(moved, 'largest coordinate change between frames 0 and K (Å)').toBeGreaterThan(2);

    await page.evaluate((k) => window.vizstream.seek(k), K);
    const t = await page.evaluate(() => window.vizstream.trajectory());
    expect(t.frame).toBe(K);
    const rb = await page.evaluate(() => window.vizstream.trajectoryFrame());
    expect(rb.frame).toBe(K);
    expect(rb.positions.length).toBe(fileK.length);
    let worst = 0;
    for (let i = 0; i < fileK.length; i++) {
      const d = Math.abs(rb.positions[i]! - fileK[i]!);
      const tol = (rb.step[i % 3]! / 2) * 1.001 + Math.abs(fileK[i]!) * 2 ** -20;
      if (d > tol) throw new Error(`coordinate ${i} (atom ${Math.floor(i / 3)}) of frame ${K}: page ${rb.positions[i]}, file ${fileK[i]} (off by ${d} Å, bound ${tol})`);
      worst = Math.max(worst, d);
    }
    expect(worst).toBeLessThanOrEqual(Math.max(...rb.step) / 2 * 1.001 + 1e-3);

    // The pixels: the screenshot's coverage against the file's frame K projected with the page camera.
    const img = await canvasImage(page);
    const cam = await pageCamera(page, img);
    const fg = foreground(img);
    const iouK = intersectionOverUnion(fg, coverageMask(cam, spheresOf(fileK, rb.radii)));
    const iou0 = intersectionOverUnion(fg, coverageMask(cam, spheresOf(file0, rb.radii)));
    console.log(`frame ${K}: IoU with file frame ${K} ${iouK.toFixed(4)}, with file frame 0 ${iou0.toFixed(4)}`);
    expect(iouK, 'screen vs file frame K').toBeGreaterThan(0.95);
    expect(iouK - iou0, 'frame K matches better than frame 0').toBeGreaterThan(0.02);
  });

  test('a second client opening the same trajectory does not disturb one that plays', async ({ page, browser }) => {
    const adk = await adkId();
    await openLink(page, adk.id, 2);
    await page.evaluate(() => {
      const v = window.vizstream;
      v.setLoop(true);
      v.setRate(0);
      v.play();
    });
    const watch = (ms: number) =>
      page.evaluate(async (ms) => {
        const v = window.vizstream;
        const start = v.trajectory();
        const frames: number[] = [];
        const t0 = performance.now();
        while (performance.now() - t0 < ms) {
          frames.push(v.trajectory().frame);
          await new Promise((r) => requestAnimationFrame(r));
        }
        const end = v.trajectory();
        return { frames, start, end, seconds: (performance.now() - t0) / 1000 };
      }, ms);
    const before = await watch(2500);
    const other = await browser.newContext();
    try {
      const page2 = await other.newPage();
      const during = watch(4000);
      await openLink(page2, adk.id, 2);
      await page2.evaluate(() => {
        // Capped: both pages rasterize on the same CPUs (SwiftShader); the server is what is under test.
        window.vizstream.setRate(10);
        window.vizstream.setLoop(true);
        window.vizstream.play();
      });
      const d = await during;
      const rate = (w: typeof before) => (w.end.framesReceived - w.start.framesReceived) / w.seconds;
      console.log(`first client: ${rate(before).toFixed(1)} frames/s alone, ${rate(d).toFixed(1)} frames/s while a second client opened and played`);
      const n = adk.frames;
      for (const w of [before, d]) {
        // In order, none skipped: the unwrapped advance of the frame on screen equals the frames drawn.
        let advance = 0;
        for (let i = 1; i < w.frames.length; i++) {
          const step = (w.frames[i]! - w.frames[i - 1]! + n) % n;
          expect(step, `frame ${w.frames[i - 1]} -> ${w.frames[i]} within one animation frame`).toBeLessThan(n / 2);
          advance += step;
        }
        const drawn = w.end.framesDrawn - w.start.framesDrawn;
        const firstToLast = (w.start.frame - w.frames[0]! + n) % n + advance + (w.end.frame - w.frames[w.frames.length - 1]! + n) % n;
        expect(firstToLast, 'frames advanced = frames drawn: none skipped').toBe(drawn);
        expect(w.end.framesSkipped).toBe(0);
        expect(drawn).toBeGreaterThan(5);
      }
      expect(rate(d), 'delivered rate does not collapse').toBeGreaterThan(rate(before) * 0.25);
      expect((await page2.evaluate(() => window.vizstream.trajectory())).framesReceived).toBeGreaterThan(1);
      expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
      expect(await page2.evaluate(() => window.vizstream.lastError())).toBeNull();
    } finally {
      await other.close();
    }
  });

  test('wire speed: ?mode=wire-speed&top=adk.psf opens in that mode; every frame received is decoded, the newest drawn; pause stops requests', async ({ page }) => {
    const adk = await adkId();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ trajectory: adk.id, top: 'adk.psf', mode: 'wire-speed' }).toString()}`);
    await page.waitForFunction(() => typeof window.vizstream !== 'undefined' && window.vizstream.trajectory().frame === 0, undefined, { timeout: 30_000 });
    expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
    // The page's `loaded` stands for the trajectory the link asked for: its first drawn frame.
    const outcome = await page.evaluate(async () => { const o = await window.vizstream.loaded; return { structure: o.structure, renderer: o.renderer, atomsDrawn: o.atomsDrawn }; });
    expect(outcome).toEqual({ structure: adk.id, renderer: 'impostor', atomsDrawn: adk.atoms });
    const t0 = await page.evaluate(() => window.vizstream.trajectory());
    expect(t0.mode).toBe('wire-speed');
    expect(t0.window).toBe(3);
    expect(t0.transport, "'auto' keeps adk's small frames on the socket").toBe('websocket');
    expect(await page.evaluate(() => { try { window.vizstream.setMode('wire-speed', { transport: 'carrier-pigeon' as never }); return null; } catch (e) { return (e as Error).message; } })).toMatch(/transport must be auto, http, websocket, got carrier-pigeon/);
    expect(await page.evaluate(() => { try { window.vizstream.setMode('wire-speed', { window: 99 }); return null; } catch (e) { return (e as Error).message; } })).toMatch(/window must be an integer in \[1, 8\], got 99/);
    expect(await page.evaluate(() => { try { window.vizstream.setMode('fast' as never); return null; } catch (e) { return (e as Error).message; } })).toMatch(/mode must be every-frame or wire-speed, got fast/);
    await page.evaluate(() => window.vizstream.setMode('wire-speed', { window: 4 }));
    expect((await page.evaluate(() => window.vizstream.trajectory())).window).toBe(4);
    expect(t0.frames).toBe(adk.frames);
    await expect(page.getByTestId('tmode-wire-speed')).toBeChecked();
    const url = new URL(await page.evaluate(() => window.vizstream.url()));
    expect(url.searchParams.get('mode')).toBe('wire-speed');
    expect(url.searchParams.get('top')).toBe('adk.psf');

    const run = await page.evaluate(async () => {
      const v = window.vizstream;
      v.setLoop(true);
      v.setRate(0);
      v.play();
      const samples: number[] = [];
      const t = performance.now();
      while (performance.now() - t < 4000) {
        samples.push(v.trajectory().frame);
        await new Promise((r) => requestAnimationFrame(r));
      }
      return { samples, stats: v.trajectory(), seconds: (performance.now() - t) / 1000 };
    });
    mkdirSync(shotDir, { recursive: true });
    const shot = join(shotDir, 'adk-wire-speed-playing.png');
    await page.screenshot({ path: shot });
    const playing = await canvasImage(page);
    expect(fraction(foreground(playing)), 'molecule on screen while playing').toBeGreaterThan(0.05);
    const s = run.stats;
    console.log(
      `adk wire speed: ${(s.framesDecoded / run.seconds).toFixed(1)} frames/s received+decoded+uploaded (deliveredFps ${s.deliveredFps.toFixed(1)}, drawnFps ${s.drawnFps.toFixed(1)}), ` +
        `drawn ${s.framesDrawn} of ${s.framesDecoded}, longest main-thread task ${s.longestTaskMs.toFixed(1)} ms (player's own frame work ${s.longestFrameWorkMs.toFixed(1)} ms)`,
    );
    expect(s.playing).toBe(true);
    expect(s.framesDecoded, 'frames advance').toBeGreaterThan(20);
    expect(new Set(run.samples).size, 'the frame on screen changes').toBeGreaterThan(5);

    await page.evaluate(() => window.vizstream.pause());
    const paused = await settle(page);
    expect(paused.playing).toBe(false);
    expect(paused.framesReceived, 'every frame received is decoded').toBe(paused.framesDecoded);
    expect(paused.framesDrawn).toBeLessThanOrEqual(paused.framesDecoded);
    expect(paused.framesDrawn).toBeGreaterThan(0);
    expect(paused.framesUploaded).toBeLessThanOrEqual(paused.framesDecoded);
    expect(paused.bytesReceived).toBeGreaterThan(paused.framesReceived * 6 * adk.atoms);
    // Measured, not timed here: the 50 ms bound at ~1 M atoms is the benchmark's (suites/trajectories.ts).
    expect(Number.isFinite(paused.longestTaskMs) && paused.longestTaskMs > 0, 'longest main-thread task is measured').toBe(true);
    // Paused: no requests, so nothing arrives over a bounded wait.
    await page.waitForTimeout(1200);
    expect((await page.evaluate(() => window.vizstream.trajectory())).framesReceived, 'no frames while paused').toBe(paused.framesReceived);

    // The same playback with the frames streamed over HTTP (GET /api/trajectory-frames), then back.
    const overHttp = await page.evaluate(async () => {
      const v = window.vizstream;
      v.setMode('wire-speed', { transport: 'http' });
      const before = v.trajectory().framesDecoded;
      v.play();
      await new Promise((r) => setTimeout(r, 1500));
      v.pause();
      const s = v.trajectory();
      v.setMode('wire-speed', { transport: 'auto' });
      return { transport: s.transport, decoded: s.framesDecoded - before, received: s.framesReceived, decodedAll: s.framesDecoded, error: v.lastError() };
    });
    expect(overHttp.transport).toBe('http');
    expect(overHttp.error).toBeNull();
    expect(overHttp.decoded, 'frames advance over the HTTP stream').toBeGreaterThan(3);
    expect(overHttp.received, 'every frame received is decoded').toBe(overHttp.decodedAll);
    await settle(page);

    // Draws held (diagnostic): playback goes on, every frame decoded and uploaded, none drawn;
    // released, the newest frame is drawn.
    expect(await page.evaluate(() => { try { window.vizstream.holdDraws('yes' as never); return null; } catch (e) { return (e as Error).message; } })).toMatch(/holdDraws\(on\): on must be true or false, got yes/);
    const held = await page.evaluate(async () => {
      const v = window.vizstream;
      v.holdDraws(true);
      const before = v.trajectory();
      v.play();
      await new Promise((r) => setTimeout(r, 1500));
      v.pause();
      const during = v.trajectory();
      v.holdDraws(false);
      const t = performance.now();
      while (v.trajectory().framesDrawn === during.framesDrawn && performance.now() - t < 5000) await new Promise((r) => setTimeout(r, 50));
      return { before, during, after: v.trajectory() };
    });
    expect(held.during.drawsHeld).toBe(true);
    expect(held.during.framesUploaded - held.before.framesUploaded, 'frames still go up while draws are held').toBeGreaterThan(3);
    expect(held.during.framesDrawn, 'no frame drawn while held').toBe(held.before.framesDrawn);
    expect(held.after.drawsHeld).toBe(false);
    expect(held.after.framesDrawn, 'released: the newest frame is drawn').toBe(held.during.framesDrawn + 1);
    await settle(page);

    // Seek while playing at wire speed lands on the asked frame, the file's frame.
    await page.evaluate(() => window.vizstream.play());
    await page.waitForTimeout(500);
    // Frames in flight at the seek are dropped: when the seek resolves, its frame is on screen,
    // and playing goes on from there (no loop, so the frames after it only grow).
    const sought = await page.evaluate(async () => {
      const v = window.vizstream;
      v.setLoop(false);
      await v.seek(20);
      const rb = v.trajectoryFrame();
      const seen: number[] = [];
      const t = performance.now();
      while (performance.now() - t < 400) {
        seen.push(v.trajectory().frame);
        await new Promise((r) => requestAnimationFrame(r));
      }
      v.pause();
      return { rb, seen };
    });
    const rb = sought.rb;
    expect(rb.frame).toBe(20);
    for (let i = 1; i < sought.seen.length; i++) expect(sought.seen[i]!, 'frames after the seek in order').toBeGreaterThanOrEqual(sought.seen[i - 1]!);
    expect(sought.seen[0]!, 'first frame after the seek').toBeGreaterThanOrEqual(20);
    expect(Math.max(...sought.seen), 'playing continued after the seek').toBeGreaterThan(20);
    await settle(page);
    const file20 = await adkFrameInNode(20);
    let worst = 0;
    for (let i = 0; i < file20.length; i++) worst = Math.max(worst, Math.abs(rb.positions[i]! - file20[i]!) - rb.step[i % 3]! / 2);
    expect(worst, 'frame 20 positions within the quantization bound').toBeLessThanOrEqual(1e-3);

    // The mode switch goes back to every frame, and the URL follows.
    await page.getByTestId('tmode-every-frame').check();
    expect((await page.evaluate(() => window.vizstream.trajectory())).mode).toBe('every-frame');
    expect(new URL(await page.evaluate(() => window.vizstream.url())).searchParams.get('mode')).toBe('every-frame');
    expect(errors).toEqual([]);
    expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
  });

  test('a bad topology name shows a clear error and the scene on screen stays', async ({ page }) => {
    const adk = await adkId();
    await openLink(page, adk.id, 2);
    await page.evaluate(() => window.vizstream.seek(30));
    const before = await canvasImage(page);
    const failure = await page.evaluate(async (id) => {
      try {
        await window.vizstream.openTrajectory({ trajectory: id, top: 'nope.psf' });
        return null;
      } catch (e) {
        return (e as Error).message;
      }
    }, adk.id);
    expect(failure).toMatch(/unknown topology "nope\.psf"/);
    expect(await page.evaluate(() => window.vizstream.lastError())).toMatch(/unknown topology "nope\.psf"/);
    await expect(page.locator('#banner')).toBeVisible();
    await expect(page.locator('#banner-text')).toContainText('unknown topology "nope.psf"');
    const after = await canvasImage(page);
    expect(fraction(foreground(after)), 'molecule still on screen').toBeGreaterThan(0.05);
    expect(imageDifference(before, after).bigShare, 'the previous scene stays').toBeLessThan(0.001);
    // A topology with the wrong atom count is refused with both counts.
    const wrong = await page.evaluate(async (id) => window.vizstream.openTrajectory({ trajectory: id, top: 'ala3.psf' }).then(() => null, (e: Error) => e.message), adk.id);
    expect(wrong).toMatch(/topology "ala3\.psf" has \d+ atoms, trajectory ".*adk_dims\.dcd" has 3341/);
    // The page carries on: a good topology opens.
    await page.evaluate((id) => window.vizstream.openTrajectory({ trajectory: id, top: 'adk.psf' }), adk.id);
    expect((await page.evaluate(() => window.vizstream.trajectory())).frame).toBe(0);

    // The same through the address bar.
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ trajectory: adk.id, top: 'missing.psf' }).toString()}`);
    await page.waitForFunction(() => typeof window.vizstream !== 'undefined' && window.vizstream.lastError() !== null, undefined, { timeout: 30_000 });
    expect(await page.evaluate(() => window.vizstream.lastError())).toMatch(/unknown topology "missing\.psf"/);
    await expect(page.locator('#banner-text')).toContainText('missing.psf');
    // The page's `loaded` rejects with that message (the link asked for nothing else).
    const loaded = await page.evaluate(() => Promise.race([
      window.vizstream.loaded.then(() => 'resolved', (e: Error) => e.message),
      new Promise<string>((r) => setTimeout(() => r('still pending'), 10_000)),
    ]));
    expect(loaded).toMatch(/unknown topology "missing\.psf"/);
  });

  test('md (GRO + XTC) at wire speed: every frame decoded, screenshot with the mode switch', async ({ page }) => {
    test.skip(!existsSync(join(trajectoryDir, 'md.xtc')), 'md.xtc is absent');
    const res = await fetch(`${baseUrl()}/api/trajectories`);
    const md = ((await res.json()) as Listed[]).find((t) => t.trajectory.endsWith('md.xtc'));
    if (!md) throw new Error('md.xtc is not listed');
    await page.setViewportSize({ width: 1000, height: 760 });
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ trajectory: md.id, mode: 'wire-speed' }).toString()}`);
    await page.waitForFunction(() => typeof window.vizstream !== 'undefined' && window.vizstream.trajectory().frame === 0, undefined, { timeout: 60_000 });
    const run = await page.evaluate(async () => {
      const v = window.vizstream;
      const long: number[] = [];
      const obs = new PerformanceObserver((l) => l.getEntries().forEach((e) => long.push(Math.round(e.duration))));
      obs.observe({ type: 'longtask' });
      v.setLoop(true);
      v.setRate(0);
      v.play();
      const t = performance.now();
      const start = v.trajectory();
      while (performance.now() - t < 4000) await new Promise((r) => requestAnimationFrame(r));
      const end = v.trajectory();
      obs.disconnect();
      return { start, end, seconds: (performance.now() - t) / 1000, long: long.sort((a, b) => b - a).slice(0, 8) };
    });
    mkdirSync(shotDir, { recursive: true });
    await page.screenshot({ path: join(shotDir, 'md-wire-speed-playing.png') });
    await page.evaluate(() => window.vizstream.pause());
    const s = await settle(page);
    const rate = (run.end.framesDecoded - run.start.framesDecoded) / run.seconds;
    console.log(
      `md (${md.atoms} atoms) wire speed: ${rate.toFixed(1)} frames/s received+decoded+uploaded, ${((run.end.framesDrawn - run.start.framesDrawn) / run.seconds).toFixed(1)} drawn/s, ` +
        `${((run.end.bytesReceived - run.start.bytesReceived) / run.seconds / 1e6).toFixed(1)} MB/s, longest main-thread task ${run.end.longestTaskMs.toFixed(1)} ms (player's own frame work ${run.end.longestFrameWorkMs.toFixed(1)} ms)`,
    );
    console.log(`md: longest main-thread tasks while playing (ms): ${run.long.join(', ') || 'none over 50 ms'}`);
    expect(s.mode).toBe('wire-speed');
    expect(s.framesReceived).toBe(s.framesDecoded);
    expect(s.framesDrawn).toBeLessThanOrEqual(s.framesDecoded);
    expect(rate, 'frames advance').toBeGreaterThan(5);
    expect(fraction(foreground(await canvasImage(page)))).toBeGreaterThan(0.02);
    expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
  });
});
