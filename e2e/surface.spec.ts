/**
 * A molecular surface for a selection, computed on the server, drawn with the spheres; a bad
 * selection is reported while the view stays; another structure removes the surface.
 */
import { expect, test } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { encodePng } from './png.ts';
import { hasSharedData } from './server-process.ts';
import { canvasImage, imageDifference, openView, structureId, waitLoaded } from './page-helpers.ts';

test.describe('surfaces of real structures', () => {
  test.skip(!hasSharedData, '../shared/data is absent: surface checks skipped');

  test('the surface of chain A of 1hvr is drawn with the spheres and follows the structure', async ({ page }) => {
    const id = await structureId('1hvr.pdb');
    await openView(page, { structure: id, color: 'element' });
    const before = await canvasImage(page);

    await page.getByTestId('surface-select').fill('chain A');
    await page.getByTestId('surface-show').click();
    await page.waitForFunction(() => window.vizstream.surface() !== null, undefined, { timeout: 60_000 });
    const surface = await page.evaluate(() => window.vizstream.surface());
    expect(surface!.vertices).toBeGreaterThan(500);
    expect(surface!.triangles).toBeGreaterThan(500);
    await expect(page.getByTestId('surface-info')).toContainText('triangles');
    const withSurface = await canvasImage(page);
    writeFileSync(test.info().outputPath('surface.png'), encodePng(withSurface));
    const diff = imageDifference(withSurface, before);
    // The smooth surface of chain A replaces the bumpy spheres of that chain in the picture.
    expect(diff.bigShare, 'the surface changes the picture').toBeGreaterThan(0.02);

    // A bad selection names the problem; the surface on screen stays.
    const bad = await page.evaluate(() => window.vizstream.showSurface({ select: 'chain A and (' }).then(() => null, (e: Error) => e.message));
    expect(bad).toMatch(/position/);
    await expect(page.getByTestId('error-banner')).toBeVisible();
    expect((await page.evaluate(() => window.vizstream.surface()))!.select).toBe('chain A');
    expect(imageDifference(await canvasImage(page), withSurface).mean).toBeLessThan(0.5);

    // Clearing restores the spheres-only picture exactly.
    await page.getByTestId('surface-clear').click();
    await page.waitForFunction(() => window.vizstream.surface() === null);
    expect(imageDifference(await canvasImage(page), before).mean).toBeLessThan(0.5);

    // A surface belongs to its structure: opening another one removes it.
    await page.evaluate(() => window.vizstream.showSurface({ select: 'ligand' }));
    const other = await structureId('4E43.pdb');
    await page.evaluate((s) => window.vizstream.load({ structure: s }), other);
    await waitLoaded(page);
    expect(await page.evaluate(() => window.vizstream.surface())).toBeNull();
  });
});
