/**
 * What a user does: open local files, fetch a PDB id, recover from a bad file, share a link.
 * Frame checks compare the screenshot with a CPU ray cast from the page's camera.
 */
import { expect, test, type Page } from '@playwright/test';
import { nearestSphereLabels } from './analytic.ts';
import { MALFORMED_PDB, MIRROR_ID, TWO_SPHERES_PDB } from './fixtures-inline.ts';
import { canvasImage, foreground, fraction, imageDifference, openView, pageCamera, serverSpheres, waitLoaded } from './page-helpers.ts';
import type { Image } from './png.ts';

async function uploadFile(page: Page, name: string, text: string): Promise<void> {
  await page.setInputFiles('[data-testid=file-input]', { name, mimeType: 'chemical/x-pdb', buffer: Buffer.from(text) });
}

/** Index of the dominant chromaticity of a pixel among the given colours (cosine similarity of RGB). */
function nearestHue(img: Image, i: number, colours: number[][]): number {
  const r = img.data[i * 4]!, g = img.data[i * 4 + 1]!, b = img.data[i * 4 + 2]!;
  const n = Math.hypot(r, g, b) || 1;
  let best = -1, bestCos = -2;
  colours.forEach((c, k) => {
    const cos = (r * c[0]! + g * c[1]! + b * c[2]!) / (n * (Math.hypot(c[0]!, c[1]!, c[2]!) || 1));
    if (cos > bestCos) { bestCos = cos; best = k; }
  });
  return best;
}

test('two overlapping spheres meet along the analytic intersection curve', async ({ page }) => {
  await openView(page, { renderer: 'impostor', color: 'chain' });
  await uploadFile(page, 'two-spheres.pdb', TWO_SPHERES_PDB);
  await waitLoaded(page);
  expect((await page.evaluate(() => window.vizstream.stats())).atomsDrawn).toBe(2);

  // Turn the pair so the intersection circle projects to a curve, not a straight line.
  const box = (await page.locator('#viewport canvas:visible').first().boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 35, { steps: 6 });
  await page.mouse.up();

  const img = await canvasImage(page);
  const cam = await pageCamera(page, img);
  const spheres = await serverSpheres((await page.evaluate(() => window.vizstream.stats())).structure!, '0');
  expect(spheres.count).toBe(2);
  const labels = nearestSphereLabels(cam, spheres);

  // The two chain colours, sampled where each sphere is certainly alone and facing the viewer.
  const fg = foreground(img);
  const sample = (label: number): number[] => {
    const acc = [0, 0, 0];
    let n = 0;
    for (let i = 0; i < labels.length; i++) {
      if (labels[i] !== label || !fg[i]) continue;
      const x = i % img.width, y = Math.floor(i / img.width);
      if (x < 2 || y < 2 || labels[i - 2] !== label || labels[i + 2] !== label || labels[i - 2 * img.width] !== label || labels[i + 2 * img.width] !== label) continue;
      for (let c = 0; c < 3; c++) acc[c] += img.data[i * 4 + c]!;
      n++;
    }
    expect(n, `pixels of sphere ${label}`).toBeGreaterThan(100);
    return acc.map((v) => v / n);
  };
  const colours = [sample(0), sample(1)];

  let agree = 0, total = 0;
  for (let i = 0; i < labels.length; i++) {
    if (labels[i] === -1 && !fg[i]) continue;
    total++;
    const seen = fg[i] ? nearestHue(img, i, colours) : -1;
    if (seen === labels[i]) agree++;
  }
  expect(agree / total, 'pixels showing the sphere the analytic ray cast hits first').toBeGreaterThan(0.97);

  // Row by row, the colour change along the intersection curve sits where the analytic curve is.
  let rows = 0, close = 0;
  for (let y = 0; y < img.height; y++) {
    let expectedX = -1, seenX = -1;
    for (let x = 1; x < img.width; x++) {
      const i = y * img.width + x;
      if (expectedX < 0 && labels[i - 1]! >= 0 && labels[i]! >= 0 && labels[i - 1] !== labels[i]) expectedX = x;
      if (seenX < 0 && fg[i - 1] && fg[i] && nearestHue(img, i - 1, colours) !== nearestHue(img, i, colours)) seenX = x;
    }
    if (expectedX < 0) continue;
    rows++;
    if (seenX >= 0 && Math.abs(seenX - expectedX) <= 2) close++;
  }
  expect(rows, 'rows crossing the intersection curve').toBeGreaterThan(20);
  expect(close / rows, 'rows whose colour boundary lies on the analytic curve (±2 px)').toBeGreaterThan(0.9);
});

test('a malformed file shows an error naming the line while the previous molecule stays', async ({ page }) => {
  await openView(page, {});
  const before = await canvasImage(page);
  const statsBefore = await page.evaluate(() => window.vizstream.stats());

  await uploadFile(page, 'broken.pdb', MALFORMED_PDB);
  const banner = page.getByTestId('error-banner');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('broken.pdb');
  await expect(banner).toContainText('3');

  const statsAfter = await page.evaluate(() => window.vizstream.stats());
  expect(statsAfter.structure).toBe(statsBefore.structure);
  expect(statsAfter.atomsDrawn).toBe(statsBefore.atomsDrawn);
  const after = await canvasImage(page);
  expect(imageDifference(after, before).mean, 'the previous molecule is still drawn').toBeLessThan(1);
});

test('a PDB id is fetched through the configured mirror', async ({ page }) => {
  await openView(page, {});
  await page.getByTestId('pdb-input').fill(MIRROR_ID.toLowerCase());
  await page.getByTestId('pdb-fetch').click();
  await page.waitForFunction(() => window.vizstream.stats().structure?.toLowerCase().includes('9zzz'), undefined, { timeout: 60_000 });
  await waitLoaded(page);
  const stats = await page.evaluate(() => window.vizstream.stats());
  expect(stats.atomsDrawn).toBe(6);
  expect(fraction(foreground(await canvasImage(page)))).toBeGreaterThan(0.01);

  // Assembly 1 of the mirrored entry has two operators: twice the atoms.
  await page.getByTestId('assembly-select').selectOption('1');
  await page.waitForFunction(() => window.vizstream.stats().atomsDrawn === 12, undefined, { timeout: 60_000 });
});

test('a copied link reopens exactly the same view', async ({ page, context }) => {
  await openView(page, {});
  await page.getByTestId('color-select').selectOption('chain');
  await page.getByTestId('renderer-select').selectOption('grid');
  await waitLoaded(page);
  const box = (await page.locator('#viewport canvas:visible').first().boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 50, box.y + box.height / 2 + 20, { steps: 5 });
  await page.mouse.up();
  await page.mouse.wheel(0, -200);
  const original = await canvasImage(page);
  const url = await page.evaluate(() => window.vizstream.url());
  expect(url).toContain('renderer=grid');
  expect(url).toContain('color=chain');
  expect(url).toContain('camera=');

  const second = await context.newPage();
  await second.goto(url);
  await waitLoaded(second);
  const stats = await second.evaluate(() => window.vizstream.stats());
  expect(stats.renderer).toBe('grid');
  expect(stats.color).toBe('chain');
  const reopened = await canvasImage(second);
  const diff = imageDifference(reopened, original);
  expect(diff.mean).toBeLessThan(1);
  expect(diff.bigShare).toBeLessThan(0.002);
});
