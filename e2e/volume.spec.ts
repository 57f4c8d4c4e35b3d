/**
 * Bricked volumes end to end: the real server bricks the volumes, the page's worker fetches them
 * in importance order and the VolumeRenderer ray-marches what is resident. Checks what a user
 * sees: an image after the first (coarsest) brick, a final image equal to a render of the
 * full-resolution volume fed as one brick (both residency schemes), MIP vs transfer function, a
 * transfer function loaded from a PNG through the file input, and an error banner — with the
 * previous image kept — for a volume the server cannot read and for a brick that does not decode.
 */
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { baseUrl, canvasImage, foreground, fraction, imageDifference, pageCamera, structureId, waitLoaded } from './page-helpers.ts';
import { encodePng, type Image } from './png.ts';
import { sharedData } from './server-process.ts';
import { OrbitCamera } from '../packages/render/src/camera.ts';
import { CORRUPT_VOLUME, LIDC_CT, LIDC_SPACING, PROBE_BEHIND, PROBE_FRONT, PROBE_STRUCTURE, STEPS16_VOLUME, SYNTHETIC_VOLUME } from './volume-fixtures.ts';

const SHOTS = join(import.meta.dirname, 'test-results', 'volume-scene');

function saveShot(name: string, img: Image): string {
  mkdirSync(SHOTS, { recursive: true });
  const file = join(SHOTS, name);
  writeFileSync(file, encodePng(img));
  return file;
}

/** Window pixel (x right, y down) and view-space depth of a world point under the page's camera. */
async function project(page: Page, img: Image, p: readonly number[]): Promise<{ x: number; y: number; viewZ: number }> {
  const cam = await pageCamera(page, img);
  const v = cam.view;
  const P = cam.projection;
  const e = [0, 1, 2, 3].map((r) => v[r]! * p[0]! + v[4 + r]! * p[1]! + v[8 + r]! * p[2]! + v[12 + r]!);
  const c = [0, 1, 2, 3].map((r) => P[r]! * e[0]! + P[4 + r]! * e[1]! + P[8 + r]! * e[2]! + P[12 + r]! * e[3]!);
  return { x: ((c[0]! / c[3]! + 1) / 2) * img.width, y: ((1 - c[1]! / c[3]!) / 2) * img.height, viewZ: e[2]! };
}

/** Mean RGB over a (2r+1)² block around a pixel. */
function blockRgb(img: Image, x: number, y: number, r = 2): [number, number, number] {
  const s = [0, 0, 0];
  let n = 0;
  for (let dy = -r; dy <= r; dy++)
    for (let dx = -r; dx <= r; dx++) {
      const i = 4 * (Math.round(y) + dy) * img.width + 4 * (Math.round(x) + dx);
      for (let c = 0; c < 3; c++) s[c]! += img.data[i + c]!;
      n++;
    }
  return [s[0]! / n, s[1]! / n, s[2]! / n];
}

const maxDiff = (a: number[], b: number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));

/** Pixels that are background in `without` and not in `with_` (the volume's own pixels). */
function addedPixels(with_: Image, without: Image): Uint8Array {
  const a = foreground(with_);
  const b = foreground(without);
  return a.map((v, i) => (v && !b[i] ? 1 : 0));
}

const sharedVolumes = join(sharedData, 'volumes');
const has = (name: string) => existsSync(join(sharedVolumes, name));
const SKIP_SHARED = `${sharedVolumes} lacks the file: shared-volume check skipped`;

async function volumeId(name: string): Promise<string> {
  const res = await fetch(`${baseUrl()}/api/volumes`);
  expect(res.status).toBe(200);
  const list = (await res.json()) as { id: string; name: string }[];
  const hit = list.find((v) => v.name === name);
  if (!hit) throw new Error(`${name} is not listed by the server (listed: ${list.map((v) => v.name).join(', ')})`);
  return hit.id;
}

function stats(page: Page) {
  return page.evaluate(() => window.vizstream.volume());
}

/** Opens `/?volume=...` and waits until every brick is drawn. */
async function openLink(page: Page, params: Record<string, string>): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${baseUrl()}/?${new URLSearchParams(params).toString()}`);
  await page.waitForFunction(() => typeof window.vizstream !== 'undefined' && (window.vizstream.volume().firstImageMs !== null || window.vizstream.volume().error !== null), undefined, { timeout: 30_000 });
  expect((await stats(page)).error).toBeNull();
  await page.evaluate(() => window.vizstream.volumeRefined());
  expect(errors, 'uncaught page errors').toEqual([]);
}

function reopen(page: Page, opts: Parameters<typeof window.vizstream.openVolume>[0]): Promise<string | null> {
  return page.evaluate(async (o) => {
    try {
      await window.vizstream.openVolume(o);
      return null;
    } catch (e) {
      return String((e as Error).message);
    }
  }, opts);
}

async function refined(page: Page): Promise<void> {
  await page.evaluate(() => window.vizstream.volumeRefined());
}

function meanRgb(img: Image): [number, number, number] {
  const s = [0, 0, 0];
  const n = img.width * img.height;
  for (let i = 0; i < n; i++) for (let c = 0; c < 3; c++) s[c]! += img.data[4 * i + c]!;
  return [s[0]! / n, s[1]! / n, s[2]! / n];
}

test.describe('volumes', () => {
  test('first image after one brick, refinement, final image = full-resolution reference, both schemes', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    // 48×40×36 in 32³ bricks: level 0 has 2×2×2 bricks, level 1 is one brick (9 in all).
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'tf', tf: 'rainbow' });
    const streamed = await stats(page);
    expect(streamed).toMatchObject({ bricksLoaded: 9, bricksTotal: 9, fullResolutionFraction: 1, mode: 'tf', scheme: 'thesis', levels: 2 });
    expect(streamed.firstImageMs).toBeGreaterThan(0);
    expect(streamed.bytesReceived).toBeGreaterThan(48 * 40 * 36);
    const final = await canvasImage(page);
    expect(fraction(foreground(final))).toBeGreaterThan(0.05);

    // Only the coarsest brick: an image at once, nothing at full resolution yet.
    expect(await reopen(page, { volume: id, variant: '32-thesis', holdAfter: 1 })).toBeNull();
    const coarse = await stats(page);
    expect(coarse.bricksLoaded).toBe(1);
    expect(coarse.fullResolutionFraction).toBe(0);
    const coarseImg = await canvasImage(page);
    expect(fraction(foreground(coarseImg)), 'the coarse image is not blank').toBeGreaterThan(0.05);
    expect((await stats(page)).bricksLoaded).toBe(1);
    expect(imageDifference(coarseImg, final).mean, 'coarse differs from full resolution').toBeGreaterThan(0.3);
    await page.evaluate(() => window.vizstream.releaseVolume());
    await refined(page);
    expect(await stats(page)).toMatchObject({ bricksLoaded: 9, fullResolutionFraction: 1 });
    const again = await canvasImage(page);
    expect(imageDifference(again, final).mean).toBeLessThan(0.5);

    // Reference: the same volume as one 64³ brick (one level = the full-resolution volume directly).
    expect(await reopen(page, { volume: id, variant: '64-thesis' })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ bricksLoaded: 1, bricksTotal: 1, levels: 1, fullResolutionFraction: 1 });
    const reference = await canvasImage(page);
    const d = imageDifference(final, reference, 24);
    expect(d.mean, 'streamed vs reference, mean |Δ| per channel').toBeLessThan(1.5);
    expect(d.bigShare).toBeLessThan(0.01);

    // The no-upsampling scheme (mip levels + indirection) converges to the same image.
    expect(await reopen(page, { volume: id, variant: '32-thesis', scheme: 'mip' })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ scheme: 'mip', bricksLoaded: 9, fullResolutionFraction: 1 });
    const mipScheme = await canvasImage(page);
    const dm = imageDifference(mipScheme, reference, 24);
    expect(dm.mean, 'mip scheme vs reference').toBeLessThan(1.5);
    expect(dm.bigShare).toBeLessThan(0.01);
  });

  test('MIP vs transfer function, settings, and a transfer function from a PNG file', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'tf', tf: 'grey' });
    const tf = await canvasImage(page);
    await page.evaluate(() => window.vizstream.setRendering({ mode: 'mip' }));
    expect((await stats(page)).mode).toBe('mip');
    const mip = await canvasImage(page);
    expect(imageDifference(mip, tf).mean, 'MIP and TF images differ').toBeGreaterThan(3);
    expect(page.url()).toContain('vmode=mip');
    await page.evaluate(() => window.vizstream.setRendering({ mode: 'tf', step: 1, importance: 'variance' }));
    expect(await stats(page)).toMatchObject({ mode: 'tf', step: 1, importance: 'variance' });
    expect(await page.evaluate(() => window.vizstream.setRendering({ mode: 'xray' as 'mip' }).then(() => null, (e: Error) => e.message))).toMatch(/mode must be mip or tf/);
    const before = await canvasImage(page);
    // A red ramp: transparent at 0, opaque red at 255.
    const row: Image = { width: 256, height: 1, data: new Uint8Array(1024) };
    for (let i = 0; i < 256; i++) row.data.set([255, 30, 20, i < 30 ? 0 : Math.min(255, (i - 30) * 2)], 4 * i);
    await page.getByTestId('tf-file').setInputFiles({ name: 'red.png', mimeType: 'image/png', buffer: encodePng(row) });
    await expect.poll(async () => imageDifference(await canvasImage(page), before).mean, { timeout: 10_000 }).toBeGreaterThan(3);
    const red = meanRgb(await canvasImage(page));
    expect(red[0], 'the PNG transfer function paints red').toBeGreaterThan(red[1] + 5);
    expect(await page.evaluate(() => window.vizstream.lastError())).toBeNull();
  });

  test('the first image comes from the coarsest brick alone (no full-size texture before it), both schemes', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'mip' });
    // 48×40×36 in 32³ bricks: the coarsest level is one 24×20×18 brick.
    const coarseBytes = 24 * 20 * 18;
    for (const scheme of ['thesis', 'mip'] as const) {
      expect(await reopen(page, { volume: id, variant: '32-thesis', scheme, holdAfter: 1 })).toBeNull();
      const first = await stats(page);
      expect(first.firstImage.textureBytes, `${scheme}: GPU bytes at the first image`).toBeLessThanOrEqual(coarseBytes + 16);
      expect(first.firstImage.metaMs).toBeGreaterThan(0);
      expect(first.firstImage.drawMs).toBeGreaterThan(0);
      expect(fraction(foreground(await canvasImage(page))), `${scheme}: the first image is not blank`).toBeGreaterThan(0.05);
      await page.evaluate(() => window.vizstream.releaseVolume());
      await refined(page);
      const done = await stats(page);
      expect(done).toMatchObject({ scheme, bricksLoaded: 9, fullResolutionFraction: 1 });
      expect(done.textureBytes, `${scheme}: full-size textures after the first image`).toBeGreaterThanOrEqual(48 * 40 * 36);
    }
  });

  test('no-upsampling scheme with level 0 in z slabs (what 1024³ needs) converges to the reference image', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    // Reference: the volume as one 64³ brick, one texture.
    await openLink(page, { volume: id, variant: '64-thesis', vmode: 'tf', tf: 'rainbow' });
    const reference = await canvasImage(page);
    // A texture budget below level 0 (48×40×36 u8 = 69120 bytes): two slabs of 32 and 4 planes (+ aprons).
    expect(await reopen(page, { volume: id, variant: '32-thesis', scheme: 'mip', textureBudget: 48 * 40 * 34 })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ scheme: 'mip', slabs: 2, bricksLoaded: 9, fullResolutionFraction: 1, error: null });
    const slabbed = await canvasImage(page);
    const d = imageDifference(slabbed, reference, 24);
    expect(d.mean, 'slabbed mip scheme vs reference').toBeLessThan(1.5);
    expect(d.bigShare).toBeLessThan(0.01);

    // Slabs are allocated by the first level-0 brick that reaches them: with only the coarsest
    // brick resident (applied after the first image), the GPU holds the coarse levels alone.
    const level0 = 48 * 40 * 36;
    expect(await reopen(page, { volume: id, variant: '32-thesis', scheme: 'mip', textureBudget: 48 * 40 * 34, holdAfter: 1 })).toBeNull();
    await page.evaluate(() => window.vizstream.frame());
    await expect.poll(async () => (await stats(page)).textureBytes, { timeout: 10_000 }).toBeGreaterThan(24 * 20 * 18);
    const coarse = await stats(page);
    expect(coarse).toMatchObject({ slabs: 2, bricksLoaded: 1 });
    expect(coarse.textureBytes, 'no level-0 slab before a level-0 brick').toBeLessThan(level0);
    await page.evaluate(() => window.vizstream.releaseVolume());
    await refined(page);
    expect((await stats(page)).textureBytes, 'both slabs once level 0 is in').toBeGreaterThanOrEqual(level0);
    const again = imageDifference(await canvasImage(page), reference, 24);
    expect(again.mean, 'lazily allocated slabs vs reference').toBeLessThan(1.5);
  });

  test('no-upsampling scheme while coarse: marched at the resident level’s step, the image matches the upsampled (thesis) one', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'tf', tf: 'rainbow' });
    const coarse: Image[] = [];
    for (const scheme of ['thesis', 'mip'] as const) {
      // Only the coarsest brick (level 1), applied to the full-size textures after the first image.
      expect(await reopen(page, { volume: id, variant: '32-thesis', scheme, holdAfter: 1 })).toBeNull();
      await expect.poll(async () => (await stats(page)).textureBytes, { timeout: 10_000 }).toBeGreaterThan(24 * 20 * 18 + 16);
      await page.evaluate(() => window.vizstream.frame());
      expect(await stats(page)).toMatchObject({ scheme, bricksLoaded: 1, fullResolutionFraction: 0 });
      coarse.push(await canvasImage(page));
    }
    expect(fraction(foreground(coarse[1]!)), 'the coarse mip-scheme image is not blank').toBeGreaterThan(0.05);
    // Same data, the mip scheme samples it every level-1 voxel instead of every half level-0 voxel.
    const d = imageDifference(coarse[1]!, coarse[0]!, 24);
    expect(d.mean, 'coarse mip scheme vs coarse thesis scheme').toBeLessThan(3);
    expect(d.bigShare).toBeLessThan(0.03);
  });

  test('a lost WebGL context: a clear message, and the next volume loads on a fresh context', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'mip', scheme: 'mip' });
    // What a GPU that cannot hold an allocation does (SwiftShader loses the context on a 1 GiB texture).
    await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('[data-testid=volume-canvas]')!;
      c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!.loseContext();
    });
    await page.waitForFunction(() => window.vizstream.volume().error !== null);
    expect((await stats(page)).error).toMatch(/WebGL context lost/);
    // Before: "exceeds this GPU's 3D texture limit of null per axis" for every later volume.
    expect(await reopen(page, { volume: id, variant: '32-thesis', scheme: 'mip' })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ scheme: 'mip', bricksLoaded: 9, fullResolutionFraction: 1, error: null });
    expect(await page.locator('[data-testid=volume-canvas]').count()).toBe(1);
    expect(fraction(foreground(await canvasImage(page))), 'the image on the new context').toBeGreaterThan(0.05);
  });

  test('a corrupt volume and a brick that does not decode show the error banner; the image stays', async ({ page }) => {
    const id = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: id, variant: '32-thesis', vmode: 'tf', tf: 'hot' });
    const good = await canvasImage(page);
    const banner = page.getByTestId('error-banner');
    await expect(banner).toBeHidden();
    const msg = await reopen(page, { volume: await volumeId(CORRUPT_VOLUME) });
    expect(msg).toMatch(/size mismatch/);
    await expect(banner).toBeVisible();
    await expect(banner).toContainText('size mismatch');
    expect(imageDifference(await canvasImage(page), good).mean, 'previous image kept').toBeLessThan(0.5);

    // Every full-resolution brick answered with garbage: the coarse image stays, the banner says why.
    // The worker asks for them in batches (bricks?list=…); a single brick URL would be caught too.
    const hits = { batch: 0, single: 0 };
    const garbage = { status: 200, contentType: 'application/octet-stream', body: Buffer.from('definitely not a brick message') };
    await page.route('**/bricks/0/**', (route) => { hits.single++; return route.fulfill(garbage); });
    await page.route(/\/bricks\?list=0\//, (route) => { hits.batch++; return route.fulfill(garbage); });
    expect(await reopen(page, { volume: id, variant: '32-u8', holdAfter: 1 })).toBeNull();
    const coarse = await canvasImage(page);
    await page.evaluate(() => window.vizstream.releaseVolume());
    await expect(banner).toContainText(/brick 0\/\d_\d_\d does not decode/);
    const st = await stats(page);
    expect(st.error).toMatch(/does not decode/);
    expect(st.bricksLoaded).toBe(1);
    expect(hits.batch, 'the full-resolution bricks were asked for in a batch').toBeGreaterThan(0);
    expect(hits.single).toBe(0);
    const after = await canvasImage(page);
    expect(fraction(foreground(after))).toBeGreaterThan(0.05);
    expect(imageDifference(after, coarse).mean).toBeLessThan(0.5);
  });

  test('shared volumes: betaGal MIP and TF, 3pqr, lidc CT with a CT preset (mip scheme)', async ({ page }) => {
    test.skip(!has('betaGal.mrc') || !has('3pqr.ccp4.gz') || !has('lidc2_256x256x133_uint8.raw.gz'), SKIP_SHARED);
    await openLink(page, { volume: await volumeId('betaGal.mrc'), vmode: 'mip' });
    expect(await stats(page)).toMatchObject({ bricksLoaded: 9, bricksTotal: 9, dims: [100, 100, 100], fullResolutionFraction: 1 });
    const mip = await canvasImage(page);
    await page.evaluate(() => window.vizstream.setRendering({ mode: 'tf' }));
    await page.evaluate(() => window.vizstream.setTransferPreset('cryo-em'));
    const tf = await canvasImage(page);
    expect(fraction(foreground(tf))).toBeGreaterThan(0.01);
    expect(imageDifference(mip, tf).mean).toBeGreaterThan(3);

    expect(await reopen(page, { volume: await volumeId('3pqr.ccp4.gz') })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ dims: [100, 69, 59], fullResolutionFraction: 1 });
    expect(fraction(foreground(await canvasImage(page)))).toBeGreaterThan(0.02);

    await page.evaluate(() => window.vizstream.setTransferPreset('ct-bone'));
    const lidc = await volumeId(LIDC_CT);
    // The server was given the CT's spacing (--raw-spacing): meta.json places the voxels in mm.
    const lidcMeta = (await (await fetch(`${baseUrl()}/api/volumes/${encodeURIComponent(lidc)}/64-thesis/meta.json`)).json()) as { spacing: number[]; voxelToWorld: number[] };
    expect(lidcMeta.spacing).toEqual(LIDC_SPACING);
    expect(lidcMeta.voxelToWorld).toEqual([LIDC_SPACING[0], 0, 0, 0, 0, LIDC_SPACING[1], 0, 0, 0, 0, LIDC_SPACING[2], 0]);
    expect(await reopen(page, { volume: lidc, scheme: 'mip' })).toBeNull();
    await refined(page);
    const ct = await stats(page);
    expect(ct).toMatchObject({ dims: [256, 256, 133], bricksLoaded: 57, bricksTotal: 57, scheme: 'mip', fullResolutionFraction: 1 });
    const ctImg = await canvasImage(page);
    saveShot('lidc-ct-spacing.png', ctImg);
    expect(fraction(foreground(ctImg))).toBeGreaterThan(0.02);
  });

  test('molecule and volume in one scene: rays stop at the spheres, the volume composites over them, toggling keeps the molecule', async ({ page }) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const probe = await structureId(PROBE_STRUCTURE);
    const vol = await volumeId(SYNTHETIC_VOLUME);
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ structure: probe, renderer: 'impostor' }).toString()}`);
    await waitLoaded(page);
    const moleculeOnly = await canvasImage(page);
    expect(fraction(foreground(moleculeOnly)), 'the probe spheres are drawn').toBeGreaterThan(0.002);
    // The reverse order: a structure on screen, then openVolume — both stay, in one scene.
    expect(await reopen(page, { volume: vol, variant: '32-thesis', mode: 'mip' })).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ combined: true, visible: true, bricksLoaded: 9, fullResolutionFraction: 1, mode: 'mip' });
    expect(await page.evaluate(() => window.vizstream.stats().atomCount)).toBe(18);
    // One fit for the union: the camera moved to frame the volume box as well (the front cluster stays in view).
    const both = await canvasImage(page);
    saveShot('probe-mip-combined.png', both);
    await page.evaluate(() => window.vizstream.setVolumeVisible(false));
    expect((await stats(page)).visible).toBe(false);
    const hidden = await canvasImage(page);
    saveShot('probe-mip-hidden.png', hidden);
    expect(fraction(foreground(hidden)), 'hiding the volume leaves the molecule').toBeGreaterThan(0.002);
    expect(fraction(addedPixels(both, hidden)), 'volume pixels around the spheres').toBeGreaterThan(0.02);

    const front = await project(page, both, PROBE_FRONT);
    const behind = await project(page, both, PROBE_BEHIND);
    expect(front.viewZ, 'the front cluster is nearer to the eye than the one behind').toBeGreaterThan(behind.viewZ);
    for (const p of [front, behind]) {
      expect(p.x).toBeGreaterThan(3);
      expect(p.x).toBeLessThan(both.width - 3);
      expect(p.y).toBeGreaterThan(3);
      expect(p.y).toBeLessThan(both.height - 3);
    }
    const bg = blockRgb(hidden, 2, 2, 1);
    expect(maxDiff(blockRgb(hidden, front.x, front.y), bg), 'a sphere is drawn at the front cluster').toBeGreaterThan(20);
    expect(maxDiff(blockRgb(hidden, behind.x, behind.y), bg), 'a sphere is drawn at the cluster behind').toBeGreaterThan(20);
    // In front of the volume's box: every ray stops at the sphere before entering, the pixel is the sphere's.
    expect(maxDiff(blockRgb(both, front.x, front.y), blockRgb(hidden, front.x, front.y)), 'the volume does not paint over a sphere in front of it').toBeLessThan(6);
    // Behind the box: the whole blob lies before the sphere and brightens it (MIP composited over).
    expect(maxDiff(blockRgb(both, behind.x, behind.y), blockRgb(hidden, behind.x, behind.y)), 'the volume composites over a sphere behind it').toBeGreaterThan(30);

    await page.evaluate(() => window.vizstream.setVolumeVisible(true));
    const again = await canvasImage(page);
    expect(imageDifference(again, both).mean, 'shown again without re-streaming').toBeLessThan(0.5);

    // The deferred lighting path reads the G-buffer's depth texture: the same depth behaviour.
    await page.evaluate(() => window.vizstream.setLighting({ mode: 'ssao' }));
    if ((await page.evaluate(() => window.vizstream.stats().lightingMode)) === 'ssao') {
      const lit = await canvasImage(page);
      await page.evaluate(() => window.vizstream.setVolumeVisible(false));
      const litHidden = await canvasImage(page);
      await page.evaluate(() => window.vizstream.setVolumeVisible(true));
      expect(maxDiff(blockRgb(lit, front.x, front.y), blockRgb(litHidden, front.x, front.y)), 'ssao: sphere in front unchanged').toBeLessThan(6);
      expect(maxDiff(blockRgb(lit, behind.x, behind.y), blockRgb(litHidden, behind.x, behind.y)), 'ssao: volume over the sphere behind').toBeGreaterThan(30);
    }

    // A volume the server cannot read: a clear error, and the combined scene on screen stays.
    const beforeBad = await canvasImage(page);
    expect(await reopen(page, { volume: await volumeId(CORRUPT_VOLUME) })).toMatch(/size mismatch/);
    expect(await stats(page)).toMatchObject({ combined: true, volume: vol });
    expect(imageDifference(await canvasImage(page), beforeBad).mean, 'the previous scene stays').toBeLessThan(0.5);

    // Closing the volume keeps the molecule; the address bar forgets the volume.
    await page.evaluate(() => window.vizstream.closeVolume());
    expect((await stats(page)).combined).toBe(false);
    await page.evaluate(() => window.vizstream.setLighting({ mode: 'phong' }));
    expect(fraction(foreground(await canvasImage(page)))).toBeGreaterThan(0.002);
    expect(await page.evaluate(() => window.vizstream.url())).not.toContain('volume=');
    expect(errors, 'uncaught page errors').toEqual([]);
  });

  test('3pqr with its map in one scene (γ = 120° cell): the map wraps the model', async ({ page }) => {
    test.skip(!has('3pqr.ccp4.gz') || !existsSync(join(sharedData, 'structures', '3pqr.pdb')), SKIP_SHARED);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const map = await volumeId('3pqr.ccp4.gz');
    const model = await structureId('3pqr.pdb');
    // The model first (the reference), then the link that names both.
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ structure: model, renderer: 'impostor' }).toString()}`);
    await waitLoaded(page);
    await page.goto(`${baseUrl()}/?${new URLSearchParams({ structure: model, renderer: 'impostor', volume: map, tf: 'cryo-em' }).toString()}`);
    await waitLoaded(page);
    await page.waitForFunction(() => window.vizstream.volume().firstImageMs !== null || window.vizstream.volume().error !== null, undefined, { timeout: 60_000 });
    expect((await stats(page)).error).toBeNull();
    await refined(page);
    expect(await stats(page)).toMatchObject({ combined: true, dims: [100, 69, 59], fullResolutionFraction: 1 });
    const both = await canvasImage(page);
    saveShot('3pqr-with-map.png', both);
    await page.evaluate(() => window.vizstream.setVolumeVisible(false));
    const molecule = await canvasImage(page);
    saveShot('3pqr-model-only.png', molecule);
    const mol = foreground(molecule);
    expect(fraction(mol), 'the model is drawn').toBeGreaterThan(0.05);
    const added = addedPixels(both, molecule);
    expect(fraction(added), 'map pixels beyond the model').toBeGreaterThan(0.01);
    expect(imageDifference(both, molecule).mean, 'the map changes the image').toBeGreaterThan(2);
    // The map wraps the model: most of its own pixels lie close to the model's silhouette on screen.
    const w = both.width;
    const near = (i: number, r: number) => {
      const x = i % w;
      const y = Math.floor(i / w);
      for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) if (mol[(y + dy) * w + x + dx]) return true;
      return false;
    };
    let total = 0;
    let close = 0;
    added.forEach((v, i) => {
      if (!v) return;
      total++;
      if (near(i, 12)) close++;
    });
    expect(close / total, 'map pixels next to the model').toBeGreaterThan(0.6);
    // Camera rotated: still wrapped (the overlay is not a screen-space coincidence).
    await page.evaluate(() => window.vizstream.setVolumeVisible(true));
    const cam = OrbitCamera.fromString((await page.evaluate(() => window.vizstream.camera()))!);
    cam.rotate(120, 60);
    await page.evaluate((t) => window.vizstream.setCamera(t), cam.toString());
    saveShot('3pqr-with-map-rotated.png', await canvasImage(page));
    expect(errors, 'uncaught page errors').toEqual([]);
  });

  test('16-bit voxels on the GPU: a step smaller than one 8-bit level shows at vbits=16, not at 8', async ({ page }) => {
    const id = await volumeId(STEPS16_VOLUME);
    // A transfer function that is black up to entry 61 and white from 62 on (opaque), transparent below 50.
    const row: Image = { width: 256, height: 1, data: new Uint8Array(1024) };
    for (let i = 0; i < 256; i++) row.data.set(i < 50 ? [0, 0, 0, 0] : i <= 61 ? [0, 0, 0, 255] : [255, 255, 255, 255], 4 * i);
    const halves = async (bits: 8 | 16, scheme: 'thesis' | 'mip' = 'thesis') => {
      await openLink(page, { volume: id, variant: '32-thesis', vmode: 'tf', scheme, ...(bits === 16 ? { vbits: '16' } : {}) });
      await page.getByTestId('tf-file').setInputFiles({ name: 'step.png', mimeType: 'image/png', buffer: encodePng(row) });
      await page.evaluate(() => window.vizstream.setRendering({ shading: false, jitter: false }));
      await expect.poll(async () => fraction(foreground(await canvasImage(page))), { timeout: 10_000 }).toBeGreaterThan(0.05);
      const img = await canvasImage(page);
      saveShot(`steps16-${bits}bit-${scheme}.png`, img);
      const fg = foreground(img);
      let x0 = img.width;
      let x1 = 0;
      let y0 = img.height;
      let y1 = 0;
      fg.forEach((v, i) => {
        if (!v) return;
        const x = i % img.width;
        const y = Math.floor(i / img.width);
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y);
      });
      const yc = (y0 + y1) / 2;
      const left = blockRgb(img, x0 + 0.25 * (x1 - x0), yc, 3);
      const right = blockRgb(img, x0 + 0.75 * (x1 - x0), yc, 3);
      return { st: await stats(page), left: left[0], right: right[0] };
    };
    const eight = await halves(8);
    expect(eight.st).toMatchObject({ bits: 8, voxelFormat: 'r8', variant: '32-thesis', fullResolutionFraction: 1 });
    expect(Math.abs(eight.left - eight.right), '8 bits: both halves land on entry 62').toBeLessThan(10);
    const sixteen = await halves(16);
    expect(sixteen.st).toMatchObject({ bits: 16, variant: '32-u16', fullResolutionFraction: 1 });
    expect(['r16-norm', 'r32f', 'r16f']).toContain(sixteen.st.voxelFormat);
    console.log(`16-bit path: ${String(sixteen.st.voxelFormat)}; halves 8-bit ${eight.left.toFixed(0)}/${eight.right.toFixed(0)}, 16-bit ${sixteen.left.toFixed(0)}/${sixteen.right.toFixed(0)}`);
    expect(page.url()).toContain('vbits=16');
    expect(sixteen.right - sixteen.left, '16 bits: the lower half sits between entries 61 and 62').toBeGreaterThan(40);
    // The no-upsampling scheme (mip levels of the 16-bit texture) too.
    const mip16 = await halves(16, 'mip');
    expect(mip16.st).toMatchObject({ bits: 16, scheme: 'mip', variant: '32-u16', fullResolutionFraction: 1 });
    expect(mip16.right - mip16.left, '16 bits, mip scheme').toBeGreaterThan(40);
  });

  test('a volume on its own, then a structure: both stay, in one scene', async ({ page }) => {
    const vol = await volumeId(SYNTHETIC_VOLUME);
    await openLink(page, { volume: vol, variant: '32-thesis', vmode: 'mip' });
    expect((await stats(page)).combined).toBe(false);
    // The page's `loaded` stands for the volume the link asked for: its first image, not an error.
    expect(await page.evaluate(async () => { const o = await window.vizstream.loaded; return o.structure; })).toBe(vol);
    const probe = await structureId(PROBE_STRUCTURE);
    // The structure picker says that no structure is shown, and choosing one from it loads it.
    const picker = page.getByTestId('structure-select');
    await expect(picker).toHaveValue('');
    await expect(picker.locator('option:checked')).toHaveText(/none/);
    await picker.selectOption(probe);
    await page.waitForFunction(() => window.vizstream.volume().combined && window.vizstream.volume().firstImageMs !== null, undefined, { timeout: 30_000 });
    await refined(page);
    expect(await stats(page)).toMatchObject({ combined: true, volume: vol, bricksLoaded: 9 });
    expect(await page.evaluate(() => window.vizstream.stats().atomCount)).toBe(18);
    const both = await canvasImage(page);
    // The panel's checkbox hides the volume of the combined scene.
    const show = page.getByTestId('volume-visible-check');
    await expect(show).toBeEnabled();
    await expect(show).toBeChecked();
    await show.uncheck();
    await expect.poll(async () => (await stats(page)).visible).toBe(false);
    const hidden = await canvasImage(page);
    expect(fraction(foreground(hidden)), 'the molecule').toBeGreaterThan(0.002);
    expect(fraction(addedPixels(both, hidden)), 'and the volume around it').toBeGreaterThan(0.02);
    await show.check();
    await expect.poll(async () => (await stats(page)).visible).toBe(true);
    expect(imageDifference(await canvasImage(page), both).mean).toBeLessThan(0.5);
    expect(await page.evaluate(() => window.vizstream.url())).toContain(`volume=${encodeURIComponent(vol)}`);
  });
});
