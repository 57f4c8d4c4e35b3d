/**
 * Lighting modes end to end (SwiftShader WebGL2, 480×360 page): the deferred pipeline's SSAO
 * darkens creases and leaves the background alone, toon mode outlines the depth
 * discontinuities of the analytic sphere silhouettes, sliders act on the next frame, phong comes
 * back bit for bit, and `stats().passMs` times every pass that ran.
 */
import { writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { coverageMask, nearestSphereLabels } from './analytic.ts';
import { hasSharedData } from './server-process.ts';
import { canvasImage, imageDifference, openView, pageCamera, serverSpheres, structureId } from './page-helpers.ts';
import { encodePng, type Image } from './png.ts';

type Mode = 'phong' | 'ssao' | 'toon' | 'toon-ssao';

async function shot(page: Page, mode: Mode, extra: Record<string, unknown> = {}): Promise<Image> {
  await page.evaluate((c) => window.vizstream.setLighting(c), { mode, ...extra });
  const img = await canvasImage(page);
  if (process.env.VIZSTREAM_E2E_SHOTS) writeFileSync(`${process.env.VIZSTREAM_E2E_SHOTS}/lighting-${mode}.png`, encodePng(img));
  return img;
}

const luminance = (img: Image, i: number) => 0.299 * img.data[4 * i]! + 0.587 * img.data[4 * i + 1]! + 0.114 * img.data[4 * i + 2]!;

/** Pixels whose (2r+1)² neighbourhood holds a different value of `labels`. */
function nearChange(labels: ArrayLike<number>, w: number, h: number, r: number): Uint8Array {
  const out = new Uint8Array(w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const l = labels[y * w + x]!;
      search: for (let dy = -r; dy <= r; dy++) {
        for (let dx = -r; dx <= r; dx++) {
          const xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          if (labels[yy * w + xx] !== l) { out[y * w + x] = 1; break search; }
        }
      }
    }
  }
  return out;
}

test('passMs has an entry per pass of each mode, and phong comes back bit for bit', async ({ page }) => {
  await openView(page, {});
  const phong = await shot(page, 'phong');
  const expected: Record<Mode, string[]> = {
    phong: ['spheres'],
    ssao: ['spheres', 'ssao', 'blurX', 'blurY', 'composite'],
    toon: ['spheres', 'edges', 'composite'],
    'toon-ssao': ['spheres', 'ssao', 'blurX', 'blurY', 'edges', 'composite'],
  };
  for (const mode of ['ssao', 'toon', 'toon-ssao', 'phong'] as const) {
    await page.evaluate((m) => window.vizstream.setLighting({ mode: m }), mode);
    await page.evaluate(() => window.vizstream.frame()); // GPU timer queries arrive a frame late
    const s = await page.evaluate(() => window.vizstream.stats());
    expect(s.lightingMode, 'mode drawn (float render targets present)').toBe(mode);
    expect(Object.keys(s.passMs).sort(), `${mode} passes`).toEqual([...expected[mode]].sort());
    for (const [k, v] of Object.entries(s.passMs)) expect(Number.isFinite(v) && v >= 0, `${mode} ${k} = ${v}`).toBe(true);
  }
  const back = await canvasImage(page);
  expect(Buffer.from(back.data).equals(Buffer.from(phong.data)), 'phong after ssao/toon equals the first phong image').toBe(true);
  await expect(page.evaluate(() => window.vizstream.setLighting({ mode: 'bogus' as never }))).rejects.toThrow(/mode must be one of/);
  await expect(page.evaluate(() => window.vizstream.setLighting({ aoSamples: 0 }))).rejects.toThrow(/aoSamples/);
});

test('SSAO is the default; grid ray casting writes the same G-buffer as the impostors; loop and per-count programs draw the same image', async ({ page }) => {
  await openView(page, { renderer: 'impostor' });
  const s0 = await page.evaluate(() => window.vizstream.stats());
  expect(s0.lighting.mode, 'default lighting').toBe('ssao');
  expect(s0.lightingMode, 'drawn with SSAO (float render targets present)').toBe('ssao');
  const impostorAo = await shot(page, 'ssao', { aoSamples: 16, blur: 2 });
  const impostorPhong = await shot(page, 'phong');
  expect(imageDifference(impostorAo, impostorPhong).mean, 'AO changes the image').toBeGreaterThan(0.5);

  await page.evaluate(() => window.vizstream.setRenderer('grid'));
  const gridAo = await shot(page, 'ssao', { aoSamples: 16, blur: 2 });
  const sg = await page.evaluate(() => window.vizstream.stats());
  expect(sg.renderer).toBe('grid');
  expect(sg.lightingMode, 'grid draws through the deferred pipeline').toBe('ssao');
  expect(Object.keys(sg.passMs).sort()).toEqual(['blurX', 'blurY', 'composite', 'spheres', 'ssao']);
  const gridPhong = await shot(page, 'phong');
  expect(imageDifference(gridAo, gridPhong).mean, 'AO changes the grid image').toBeGreaterThan(0.5);
  // Same spheres, same G-buffer layout: the two renderers' AO images agree except along silhouettes.
  const cross = imageDifference(gridAo, impostorAo);
  expect(cross.mean, 'grid vs impostor SSAO, mean channel difference').toBeLessThan(4);
  expect(cross.bigShare, 'grid vs impostor SSAO, share of very different pixels').toBeLessThan(0.03);

  for (const samples of [4, 16, 40]) {
    const loop = await shot(page, 'ssao', { aoSamples: samples, aoProgram: 'loop' });
    const variant = await shot(page, 'ssao', { aoSamples: samples, aoProgram: 'variant' });
    const d = imageDifference(loop, variant, 8);
    expect(d.mean, `${samples} samples: loop vs variant`).toBeLessThan(0.05);
    expect(d.bigShare).toBe(0);
  }
  const few = await shot(page, 'ssao', { aoSamples: 2, aoProgram: 'variant' });
  const many = await shot(page, 'ssao', { aoSamples: 40, aoProgram: 'variant' });
  expect(imageDifference(few, many).mean, 'the variant follows the sample count').toBeGreaterThan(0.2);
  await expect(page.evaluate(() => window.vizstream.setLighting({ aoProgram: 'fast' as never }))).rejects.toThrow(/aoProgram must be one of loop, variant/);
});

test.describe('4E43', () => {
  test.skip(!hasSharedData, '../shared/data is absent: 4E43 lighting frame checks skipped');

  test('SSAO darkens creases, keeps the background; toon outlines the silhouettes; sliders act on the next frame', async ({ page }) => {
    const id = await structureId('4E43.pdb');
    await openView(page, { structure: id, assembly: '0', renderer: 'impostor', color: 'element' });
    const phong = await shot(page, 'phong');
    const cam = await pageCamera(page, phong);
    const spheres = await serverSpheres(id, '0');
    const { width: w, height: h } = phong;
    const cover = coverageMask(cam, spheres);
    const labels = nearestSphereLabels(cam, spheres);

    // Creases: covered pixels within 2 px of a change of nearest sphere, at least 3 px inside the silhouette.
    const sphereChange = nearChange(labels, w, h, 2);
    const silhouette = nearChange(cover, w, h, 3);
    const ssao = await shot(page, 'ssao', { aoRadius: 3, aoSamples: 16, blur: 2 });
    let creaseN = 0, creasePhong = 0, creaseAo = 0, bgN = 0, bgMax = 0;
    for (let i = 0; i < w * h; i++) {
      if (cover[i] && labels[i]! >= 0 && sphereChange[i] && !silhouette[i]) {
        creaseN++;
        creasePhong += luminance(phong, i);
        creaseAo += luminance(ssao, i);
      }
      if (!cover[i] && !silhouette[i]) {
        bgN++;
        for (let c = 0; c < 3; c++) bgMax = Math.max(bgMax, Math.abs(phong.data[4 * i + c]! - ssao.data[4 * i + c]!));
      }
    }
    expect(creaseN, 'crease pixels found').toBeGreaterThan(500);
    expect(bgN, 'background pixels found').toBeGreaterThan(1000);
    expect(creaseAo / creaseN, 'mean crease luminance with SSAO vs phong').toBeLessThan(0.85 * (creasePhong / creaseN));
    expect(bgMax, 'background unchanged by SSAO').toBeLessThanOrEqual(1);

    // Slider: a larger AO radius changes the next frame.
    await page.getByTestId('ao-radius').fill('8');
    const wider = await canvasImage(page);
    expect((await page.evaluate(() => window.vizstream.stats())).lighting.aoRadius).toBe(8);
    expect(imageDifference(wider, ssao).mean, 'AO radius slider changed the image').toBeGreaterThan(0.5);

    // Toon: black outline pixels sit on the analytic silhouettes and on depth discontinuities.
    const toon = await shot(page, 'toon', { outlineWidth: 1.5, outlineThreshold: 0.02 });
    const dark = (img: Image, i: number) => Math.max(img.data[4 * i]!, img.data[4 * i + 1]!, img.data[4 * i + 2]!) <= 8;
    const nearDark = (img: Image) => {
      const m = new Uint8Array(w * h);
      for (let i = 0; i < w * h; i++) if (dark(img, i)) m[i] = 1;
      return nearChange(m, w, h, 1).map((v, i) => v | m[i]!);
    };
    const toonNear = nearDark(toon);
    const phongNear = nearDark(phong);
    const labelChange = nearChange(labels, w, h, 3);
    let boundary = 0, boundaryToon = 0, boundaryPhong = 0, darkN = 0, darkOnChange = 0, darkCovered = 0;
    for (let y = 1; y < h - 1; y++) {
      for (let x = 1; x < w - 1; x++) {
        const i = y * w + x;
        if (cover[i] && (!cover[i - 1] || !cover[i + 1] || !cover[i - w] || !cover[i + w])) {
          boundary++;
          boundaryToon += toonNear[i]!;
          boundaryPhong += phongNear[i]!;
        }
        if (dark(toon, i)) {
          darkN++;
          darkOnChange += labelChange[i]!;
          darkCovered += cover[i]!;
        }
      }
    }
    expect(boundary).toBeGreaterThan(300);
    expect(boundaryToon / boundary, 'silhouette pixels with an outline within 1 px (toon)').toBeGreaterThan(0.85);
    expect(boundaryPhong / boundary, 'same without outlines (phong)').toBeLessThan(0.2);
    expect(darkOnChange / darkN, 'outline pixels on depth discontinuities').toBeGreaterThan(0.9);
    expect(darkCovered / darkN, 'outline pixels on the near (covered) side').toBeGreaterThan(0.9);

    const timings: Record<string, Record<string, number>> = {};
    for (const mode of ['phong', 'ssao', 'toon', 'toon-ssao'] as const) {
      await page.evaluate((m) => window.vizstream.setLighting({ mode: m, aoRadius: 3 }), mode);
      const frames: number[] = [];
      for (let k = 0; k < 3; k++) frames.push((await page.evaluate(() => window.vizstream.frame())).frameMs);
      const s = await page.evaluate(() => window.vizstream.stats());
      timings[mode] = { frameMs: Math.min(...frames), ...s.passMs };
    }
    console.log(`4E43 ${w}×${h} lighting timings (ms): ${JSON.stringify(timings)}`);
  });
});
