/**
 * Static molecules end to end: the real server, the built app, real Chromium (SwiftShader WebGL2).
 * Every check reads the pixels the user sees and compares them with a CPU reference computed
 * from the page's own camera and the server's own payload. Coverage checks draw with phong: the
 * default SSAO darkens deep creases to near the background colour, which a pixel-coverage test
 * cannot tell from background (lighting.spec.ts checks the AO image itself).
 */
import { expect, test, type Page } from '@playwright/test';
import { coverageMask } from './analytic.ts';
import { hasSharedData } from './server-process.ts';
import { LATTICE_ATOMS, LATTICE_FILE } from './lattice-fixture.ts';
import {
  canvasImage, foreground, fraction, imageDifference, intersectionOverUnion, openView, pageCamera,
  serverSpheres, structureId,
} from './page-helpers.ts';

test('the default page shows the shipped protein as ray-cast spheres', async ({ page }) => {
  await openView(page, {});
  const stats = await page.evaluate(() => window.vizstream.stats());
  expect(stats.renderer).toBe('impostor');
  expect(stats.atomsDrawn).toBeGreaterThan(300);
  expect(stats.frames).toBeGreaterThan(0);
  const img = await canvasImage(page);
  const fg = fraction(foreground(img));
  expect(fg, 'share of the canvas covered by the molecule').toBeGreaterThan(0.05);
  expect(fg).toBeLessThan(0.95);
});

/** Until the grid renderer has put the octant distances into its cell texture (a task after the first frame). */
async function octantSkipping(page: Page): Promise<void> {
  await page.waitForFunction(async () => { await window.vizstream.frame(); return window.vizstream.stats().gridSkip === 'octant'; }, undefined, { timeout: 60_000, polling: 200 });
}

test('grid ray casting of the shipped protein: first frame with chessboard skipping, later frames with octant skipping, both the projected spheres and the impostor image; the worker-packed grid the same from its first frame', async ({ page }) => {
  await openView(page, { renderer: 'impostor', lighting: 'phong' });
  const id = (await page.evaluate(() => window.vizstream.stats())).structure!;
  const impostor = await canvasImage(page);
  const camera = await page.evaluate(() => window.vizstream.camera());
  const expected = coverageMask(await pageCamera(page, impostor), await serverSpheres(id, '0'));
  await page.evaluate(() => window.vizstream.setRenderer('grid'));
  // The frame that answered the switch skipped empty cells by chessboard distances.
  const server = await page.evaluate(() => window.vizstream.stats());
  expect(server.gridSkip).toBe('chessboard');
  expect(server.gridPairsAhead, 'a server grid is packed and uploaded in one piece').toBe(false);
  await octantSkipping(page);
  await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
  const grid = await canvasImage(page);
  expect((await page.evaluate(() => window.vizstream.stats())).gridSkip).toBe('octant');
  expect(intersectionOverUnion(foreground(grid), expected), 'grid (octant skipping) coverage').toBeGreaterThan(0.97);
  const diff = imageDifference(grid, impostor);
  expect(diff.mean, 'grid (octant skipping) vs impostor mean difference').toBeLessThan(4);
  expect(diff.bigShare, 'grid (octant skipping) vs impostor share of strongly different pixels').toBeLessThan(0.02);

  // The grid built in the page's worker comes with its textures packed there and the octant
  // distances already in: the first frame of that view skips by octant, and shows the same image.
  await page.evaluate(() => window.vizstream.setPreprocess('client'));
  const client = await page.evaluate(() => window.vizstream.stats());
  expect(client.gridSource).toBe('client');
  expect(client.gridSkip).toBe('octant');
  // Its sphere pairs were uploaded while the worker still wrote the cells, and the grid took them.
  expect(client.gridPairsAhead).toBe(true);
  await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
  const clientDiff = imageDifference(await canvasImage(page), grid);
  expect(clientDiff.mean, 'grid from the worker-packed textures vs the page-packed ones').toBeLessThan(1);
  expect(clientDiff.bigShare).toBeLessThan(0.002);
});

test('a 213,696-atom assembly from a small file: the client grid is built on two threads and drawn from its unmerged slabs as the server grid is; after a renderer round trip the page packs the merged slabs to the same image', async ({ page }) => {
  test.setTimeout(180_000);
  const id = await structureId(LATTICE_FILE);
  await openView(page, { structure: id, assembly: '1', renderer: 'grid', pre: 'client', lighting: 'phong' });
  const client = await page.evaluate(() => window.vizstream.stats());
  expect(client.atomsDrawn).toBe(LATTICE_ATOMS);
  expect(LATTICE_ATOMS, 'large enough for the two-thread build').toBeGreaterThanOrEqual(200_000);
  expect(client.gridSource).toBe('client');
  expect(client.gridSkip).toBe('octant');
  expect(client.gridPairsAhead).toBe(true);
  const camera = await page.evaluate(() => window.vizstream.camera());
  const first = await canvasImage(page);
  expect(fraction(foreground(first)), 'share of the canvas covered').toBeGreaterThan(0.2);
  // Back from the impostors, the grid renderer packs on the page: from the slabs merged there.
  await page.evaluate(() => window.vizstream.setRenderer('impostor'));
  await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
  const impostor = await canvasImage(page);
  await page.evaluate(() => window.vizstream.setRenderer('grid'));
  await octantSkipping(page);
  expect((await page.evaluate(() => window.vizstream.stats())).gridPairsAhead).toBe(false);
  await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
  const repacked = await canvasImage(page);
  const same = imageDifference(repacked, first);
  expect(same.mean, 'grid packed on the page from the merged slabs vs the worker-packed grid').toBeLessThan(1);
  expect(same.bigShare).toBeLessThan(0.002);
  // The grid built on the server (one piece) draws the same molecule.
  await page.evaluate(() => window.vizstream.setPreprocess('server'));
  await octantSkipping(page);
  expect((await page.evaluate(() => window.vizstream.stats())).gridSource).toBe('server');
  await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
  const server = await canvasImage(page);
  for (const [what, img] of [['server grid', server], ['impostors', impostor]] as const) {
    const diff = imageDifference(first, img);
    expect(diff.mean, `client grid vs ${what}: mean difference`).toBeLessThan(4);
    expect(diff.bigShare, `client grid vs ${what}: share of strongly different pixels`).toBeLessThan(0.02);
  }
});

test.describe('real structures', () => {
  test.skip(!hasSharedData, '../shared/data is absent: real-structure frame checks skipped');

  test('4E43: covered pixels match the projected spheres for every renderer, and the renderers agree', async ({ page }) => {
    const id = await structureId('4E43.pdb');
    await openView(page, { structure: id, assembly: '0', renderer: 'impostor', color: 'element', lighting: 'phong' });
    const impostor = await canvasImage(page);
    const cam = await pageCamera(page, impostor);
    const expected = coverageMask(cam, await serverSpheres(id, '0'));
    const iou = intersectionOverUnion(foreground(impostor), expected);
    expect(iou, 'impostor coverage against the projected spheres').toBeGreaterThan(0.97);
    expect((await page.evaluate(() => window.vizstream.stats())).atomsDrawn).toBe(1877);

    const camera = await page.evaluate(() => window.vizstream.camera());
    for (const kind of ['grid', 'grid-webgl1'] as const) {
      await page.evaluate((k) => window.vizstream.setRenderer(k), kind);
      if (kind === 'grid') await octantSkipping(page);
      await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
      const img = await canvasImage(page);
      expect(intersectionOverUnion(foreground(img), expected), `${kind} coverage`).toBeGreaterThan(0.97);
      const diff = imageDifference(img, impostor);
      expect(diff.mean, `${kind} vs impostor mean difference`).toBeLessThan(4);
      expect(diff.bigShare, `${kind} vs impostor share of strongly different pixels`).toBeLessThan(0.02);
    }

    await page.evaluate(() => window.vizstream.setRenderer('polygon'));
    await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
    const poly = await canvasImage(page);
    expect(intersectionOverUnion(foreground(poly), expected), 'polygon baseline coverage').toBeGreaterThan(0.9);
  });

  test('3J6R assembly 1: 60 operators, 1,032,840 atoms drawn as instances and covering their projection', async ({ page }) => {
    test.setTimeout(300_000);
    const id = await structureId('3J6R.pdb');
    await openView(page, { structure: id, assembly: '1', renderer: 'impostor', lighting: 'phong' });
    const stats = await page.evaluate(() => window.vizstream.stats());
    // The fitted view shows the whole capsid: no operator is culled.
    expect(stats.atomsDrawn).toBe(1_032_840);
    const img = await canvasImage(page);
    const expected = coverageMask(await pageCamera(page, img), await serverSpheres(id, '1'));
    expect(intersectionOverUnion(foreground(img), expected)).toBeGreaterThan(0.97);
  });

  test('3J6R assembly 1, grid view with its grid built and packed in the page on two threads: octant skipping from the first frame, covers the projection and agrees with the impostors', async ({ page }) => {
    test.setTimeout(300_000);
    const id = await structureId('3J6R.pdb');
    await openView(page, { structure: id, assembly: '1', renderer: 'grid', pre: 'client', lighting: 'phong' });
    const stats = await page.evaluate(() => window.vizstream.stats());
    expect(stats.gridSource).toBe('client');
    expect(stats.atomsDrawn).toBe(1_032_840);
    // Packed in the workers with the octant distances: the first frame already skips by octant.
    expect(stats.gridSkip).toBe('octant');
    expect(stats.gridPairsAhead, 'sphere pairs uploaded while the worker wrote the cells').toBe(true);
    const grid = await canvasImage(page);
    const expected = coverageMask(await pageCamera(page, grid), await serverSpheres(id, '1'));
    expect(intersectionOverUnion(foreground(grid), expected), 'grid coverage against the projected spheres').toBeGreaterThan(0.97);
    // A slab merged wrongly (a shifted start, a lost reference) shows as wrong or missing spheres.
    const camera = await page.evaluate(() => window.vizstream.camera());
    await page.evaluate(() => window.vizstream.setRenderer('impostor'));
    await page.evaluate((c) => window.vizstream.setCamera(c!), camera);
    const impostor = await canvasImage(page);
    const diff = imageDifference(grid, impostor);
    expect(diff.mean, 'grid vs impostor mean difference').toBeLessThan(4);
    expect(diff.bigShare, 'grid vs impostor share of strongly different pixels').toBeLessThan(0.02);
  });
});
