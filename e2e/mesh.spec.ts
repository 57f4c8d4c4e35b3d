/**
 * Triangle meshes with ray-cast spheres: a square mesh through the middle of 4E43, facing the
 * camera, must cut the spheres exactly where their analytic depth crosses the plane, in forward
 * (phong) and deferred (ssao) lighting, through drawElements (u16 indices) and drawArrays alike,
 * with impostors and with grid ray casting (which writes no depth while nothing else needs it).
 */
import { writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { encodeMesh } from '@vizstream/codec';
import { nearestSphereHits, pixelRay, type Camera } from './analytic.ts';
import { hasSharedData } from './server-process.ts';
import { canvasImage, openView, pageCamera, serverSpheres, structureId } from './page-helpers.ts';
import { encodePng, type Image } from './png.ts';

/** View-space point → world (the view matrix is rigid). */
function toWorld(m: number[], q: [number, number, number]): number[] {
  const d = [q[0] - m[12]!, q[1] - m[13]!, q[2] - m[14]!];
  return [0, 1, 2].map((j) => m[j * 4]! * d[0]! + m[j * 4 + 1]! * d[1]! + m[j * 4 + 2]! * d[2]!);
}

function planeMesh(cam: Camera, z: number, x0: number, x1: number, y0: number, y1: number, indexed: boolean): Uint8Array {
  const corners = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map(([x, y]) => toWorld(cam.view, [x!, y!, z]));
  const order = indexed ? [0, 1, 2, 3] : [0, 1, 2, 0, 2, 3];
  const m = cam.view;
  const n = [m[2]!, m[6]!, m[10]!]; // world direction of view +z (towards the eye)
  return encodeMesh({
    positions: new Float32Array(order.flatMap((i) => corners[i]!)),
    normals: new Float32Array(order.flatMap(() => n)),
    colors: new Uint8Array(order.flatMap(() => [255, 230, 0, 255])),
    ...(indexed ? { indices: new Uint16Array([0, 1, 2, 0, 2, 3]) } : {}),
  });
}

const yellow = (img: Image, i: number) => img.data[4 * i]! > 120 && img.data[4 * i + 1]! > 100 && img.data[4 * i + 2]! < 40;

test.describe('meshes', () => {
  test.skip(!hasSharedData, '../shared/data is absent: mesh + sphere depth checks on 4E43 skipped');

  for (const renderer of ['impostor', 'grid'] as const) test(`${renderer}: a plane mesh and the spheres cut each other at the analytic depth (phong and ssao, indexed and not)`, async ({ page }) => {
    const id = await structureId('4E43.pdb');
    await openView(page, { structure: id, assembly: '0', renderer, color: 'element', lighting: 'phong' });
    const first = await canvasImage(page);
    const cam = await pageCamera(page, first);
    const spheres = await serverSpheres(id, '0');
    const { labels, depth } = nearestSphereHits(cam, spheres);
    // The plane: 30 % of the way into the atoms from the front, over the middle half of their extent.
    let zn = -Infinity, zf = Infinity, xl = Infinity, xh = -Infinity, yl = Infinity, yh = -Infinity;
    for (let i = 0; i < spheres.count; i++) {
      const q = [0, 1, 2].map((r) => cam.view[r]! * spheres.x[i]! + cam.view[4 + r]! * spheres.y[i]! + cam.view[8 + r]! * spheres.z[i]! + cam.view[12 + r]!);
      zn = Math.max(zn, q[2]!); zf = Math.min(zf, q[2]!);
      xl = Math.min(xl, q[0]!); xh = Math.max(xh, q[0]!); yl = Math.min(yl, q[1]!); yh = Math.max(yh, q[1]!);
    }
    const z = zn - 0.3 * (zn - zf); // nearer than the middle, so both plane and spheres show
    const [cx, cy, hx, hy] = [(xl + xh) / 2, (yl + yh) / 2, (xh - xl) / 4, (yh - yl) / 4];
    const images: Image[] = [];
    for (const indexed of [true, false]) {
      await page.evaluate((b) => window.vizstream.setMeshes([b]), Array.from(planeMesh(cam, z, cx - hx, cx + hx, cy - hy, cy + hy, indexed)));
      for (const mode of ['phong', 'ssao'] as const) {
        await page.evaluate((m) => window.vizstream.setLighting({ mode: m }), mode);
        const img = await canvasImage(page);
        images.push(img);
        if (process.env.VIZSTREAM_E2E_SHOTS) writeFileSync(`${process.env.VIZSTREAM_E2E_SHOTS}/mesh-${renderer}-${mode}-${indexed ? 'elements' : 'arrays'}.png`, encodePng(img));
        let n = 0, agree = 0, planeShown = 0, sphereShown = 0;
        for (let py = 0; py < img.height; py++) {
          for (let px = 0; px < img.width; px++) {
            const { dir } = pixelRay(cam, px, py);
            const t = z / dir[2]; // perspective ray from the eye
            const hitX = t * dir[0], hitY = t * dir[1];
            const margin = 0.02 * hx;
            if (Math.abs(hitX - cx) > hx - margin || Math.abs(hitY - cy) > hy - margin) continue;
            const i = py * img.width + px;
            const planeDepth = -z;
            if (labels[i]! >= 0 && Math.abs(depth[i]! - planeDepth) < 0.3) continue; // on the cut itself
            const sphereInFront = labels[i]! >= 0 && depth[i]! < planeDepth;
            n++;
            if (yellow(img, i) !== sphereInFront) agree++;
            if (sphereInFront) sphereShown++;
            else planeShown++;
          }
        }
        expect(planeShown, 'plane pixels expected').toBeGreaterThan(200);
        expect(sphereShown, 'sphere pixels in front of the plane expected').toBeGreaterThan(200);
        expect(agree / n, `${renderer}, ${mode}, ${indexed ? 'drawElements' : 'drawArrays'}: plane vs sphere in front, per pixel`).toBeGreaterThan(0.95);
      }
    }
    // drawArrays and drawElements draw the same triangles.
    expect(Buffer.from(images[0]!.data).equals(Buffer.from(images[2]!.data))).toBe(true);
    await page.evaluate(() => window.vizstream.setMeshes([]));
    await page.evaluate(() => window.vizstream.setLighting({ mode: 'phong' }));
    const cleared = await canvasImage(page);
    expect(Buffer.from(cleared.data).equals(Buffer.from(first.data)), 'no mesh, phong: the original image').toBe(true);
  });
});
