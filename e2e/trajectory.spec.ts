/**
 * Trajectory playback end to end: the real server streams adk (PSF + DCD) over /ws/trajectory,
 * the page's worker decodes, the main thread draws. Checks what a user sees and what the player
 * reports: frames in order with none skipped, a seek that changes the picture, pause that stops
 * the requests, rotation while playing, both frame formats.
 */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { baseUrl, canvasImage, foreground, fraction, imageDifference } from './page-helpers.ts';
import { sharedData } from './server-process.ts';

const hasTrajectories = existsSync(join(sharedData, 'trajectories', 'adk_dims.dcd'));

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

  for (const o of [{ format: 1 as const, delta: false }, { format: 2 as const, delta: true }]) {
    test(`format ${o.format}${o.delta ? ' (delta)' : ''}: seeking to frame 50 shows the molecule moved`, async ({ page }) => {
      const adk = await adkId();
      await openLink(page, adk.id, 2);
      await page.evaluate((opts) => window.vizstream.openTrajectory({ trajectory: opts.id, format: opts.format, delta: opts.delta }), { id: adk.id, ...o });
      const s0 = await stats(page);
      expect(s0.frame).toBe(0);
      expect(s0.chain).toBe(o.format === 1 ? 'thesis' : 'quantize-u16'); // frame 0 is a key frame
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
      if (o.delta) expect(s51.chain).toContain('delta');
      // Back to frame 0: the same picture as at the start (same camera, same positions).
      await page.evaluate(() => window.vizstream.seek(0));
      expect(imageDifference(img0, await canvasImage(page)).bigShare).toBeLessThan(0.001);
      expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
    });
  }
});
