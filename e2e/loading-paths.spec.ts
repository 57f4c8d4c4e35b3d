/**
 * The other ways in: a gzipped file dropped on the page, client-side (worker) grid preprocessing
 * against the server's, and the 16-million-atom virus drawn as GPU instances.
 */
import { expect, test } from '@playwright/test';
import { gzipSync } from 'node:zlib';
import { coverageMask } from './analytic.ts';
import { MIRROR_CIF } from './fixtures-inline.ts';
import { hasSharedData } from './server-process.ts';
import {
  canvasImage, foreground, imageDifference, intersectionOverUnion, openView, pageCamera, serverSpheres, structureId, waitLoaded,
} from './page-helpers.ts';

test('a gzipped mmCIF dropped on the page is uploaded, parsed and drawn', async ({ page }) => {
  await openView(page, {});
  const bytes = [...gzipSync(Buffer.from(MIRROR_CIF))];
  await page.evaluate((data) => {
    const file = new File([new Uint8Array(data)], 'dropped.cif.gz', { type: 'application/gzip' });
    const dt = new DataTransfer();
    dt.items.add(file);
    const target = document.getElementById('viewport')!;
    for (const type of ['dragenter', 'dragover', 'drop']) {
      target.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  }, bytes);
  await page.waitForFunction(() => window.vizstream.stats().atomsDrawn === 6, undefined, { timeout: 60_000 });
  await waitLoaded(page);
  expect((await page.evaluate(() => window.vizstream.stats())).structure).toMatch(/^upload:/);
});

test.describe('real structures', () => {
  test.skip(!hasSharedData, '../shared/data is absent: real-structure checks skipped');

  test('client-side grid preprocessing in the worker gives the same image as the server grid, with both timings', async ({ page }) => {
    const id = await structureId('3sn6.pdb');
    await openView(page, { structure: id, renderer: 'grid', pre: 'server' });
    const server = await page.evaluate(() => window.vizstream.stats());
    expect(server.gridSource).toBe('server');
    expect(server.preprocessMs).toBeGreaterThan(0);
    const serverImage = await canvasImage(page);

    await page.getByTestId('pre-client').check();
    await page.waitForFunction(() => window.vizstream.stats().gridSource === 'client', undefined, { timeout: 60_000 });
    await waitLoaded(page);
    const client = await page.evaluate(() => window.vizstream.stats());
    expect(client.clientGridMs).toBeGreaterThan(0);
    expect(client.atomsDrawn).toBe(10274);
    await expect(page.getByTestId('timings')).toContainText('client grid');
    const diff = imageDifference(await canvasImage(page), serverImage);
    expect(diff.bigShare, 'client and server grids draw the same molecule').toBeLessThan(0.01);
  });

  test('1M4X assembly 1: 1680 operators, 16,284,240 atoms drawn as instances of one asymmetric unit', async ({ page }) => {
    test.setTimeout(400_000);
    const id = await structureId('1M4X.pdb');
    await openView(page, { structure: id, assembly: '1', renderer: 'impostor', color: 'chain' });
    const stats = await page.evaluate(() => window.vizstream.stats());
    expect(stats.atomsDrawn).toBe(16_284_240);
    expect(stats.atomCount, 'only the asymmetric unit travels and lives in memory').toBe(9693);
    const heap = await page.evaluate(() => (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory?.usedJSHeapSize ?? 0);
    expect(heap, 'page heap stays far below what 16 M materialized atoms would need').toBeLessThan(300 * 1024 * 1024);
    const img = await canvasImage(page);
    const expected = coverageMask(await pageCamera(page, img), await serverSpheres(id, '1'));
    expect(intersectionOverUnion(foreground(img), expected)).toBeGreaterThan(0.97);
  });
});
