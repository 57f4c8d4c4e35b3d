/**
 * Shared steps of the e2e suite: open a view, wait for its first finished frame, read back the
 * canvas as the user sees it (a screenshot, decoded), and rebuild the page's camera in Node so
 * the frame checks can compare against CPU references.
 */
import { expect, type Page } from '@playwright/test';
import { decodeMolecule } from '@vizstream/codec';
import { OrbitCamera } from '../packages/render/src/camera.ts';
import { spheresOfMolecule, type Camera, type Spheres } from './analytic.ts';
import { decodePng, type Image } from './png.ts';

export function baseUrl(): string {
  const url = process.env.VIZSTREAM_E2E_URL;
  if (!url) throw new Error('VIZSTREAM_E2E_URL is not set: the global setup did not start the server');
  return url;
}

export interface ListedStructure { id: string; name: string; format: string; bytes: number }

export async function listStructures(): Promise<ListedStructure[]> {
  const res = await fetch(`${baseUrl()}/api/structures`);
  expect(res.status).toBe(200);
  return (await res.json()) as ListedStructure[];
}

/** The id of the listed structure whose file name is `name` (case-insensitive). */
export async function structureId(name: string): Promise<string> {
  const all = await listStructures();
  const hit = all.find((s) => s.name.toLowerCase() === name.toLowerCase());
  if (!hit) throw new Error(`${name} is not listed by the server (listed: ${all.map((s) => s.name).join(', ')})`);
  return hit.id;
}

/** Opens `/?params` and waits until the requested data has been drawn; fails with the page's error otherwise. */
export async function openView(page: Page, params: Record<string, string>): Promise<void> {
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(`${baseUrl()}/?${new URLSearchParams(params).toString()}`);
  await waitLoaded(page);
  expect(pageErrors, 'uncaught page errors').toEqual([]);
}

export async function waitLoaded(page: Page): Promise<void> {
  await page.waitForFunction(() => typeof window.vizstream !== 'undefined', undefined, { timeout: 60_000 });
  const outcome = await page.evaluate(async () => {
    try { await window.vizstream.whenLoaded(); return null; } catch (e) { return String((e as Error).message ?? e); }
  });
  expect(outcome, 'window.vizstream.loaded rejected').toBeNull();
}

/**
 * The canvas as the user sees it, without the overlays drawn over it (status line, stats.js
 * panel, banner), which are hidden for the instant of the screenshot.
 */
export async function canvasImage(page: Page): Promise<Image> {
  await page.evaluate(() => window.vizstream.frame());
  const canvas = page.locator('#viewport canvas:visible').first();
  const style = await page.addStyleTag({ content: '#stage *:not(canvas):not(#viewport) { visibility: hidden !important; }' });
  try {
    return decodePng(await canvas.screenshot({ animations: 'disabled' }));
  } finally {
    await style.evaluate((el) => (el as Element).remove());
  }
}

/** The page's camera rebuilt in Node for an image of the given size. */
export async function pageCamera(page: Page, image: Image): Promise<Camera> {
  const text = await page.evaluate(() => window.vizstream.camera());
  if (!text) throw new Error('page has no camera');
  const cam = OrbitCamera.fromString(text);
  const vs = cam.viewState(image.width, image.height);
  return { view: Array.from(vs.view), projection: Array.from(vs.projection), width: image.width, height: image.height };
}

/** Every sphere the server sends for a structure, operators applied (positions dequantized as the GPU does). */
export async function serverSpheres(id: string, assembly: string): Promise<Spheres> {
  const res = await fetch(`${baseUrl()}/api/structures/${encodeURIComponent(id)}?assembly=${assembly}&grid=0`);
  expect(res.status).toBe(200);
  return spheresOfMolecule(decodeMolecule(new Uint8Array(await res.arrayBuffer())));
}

/** Pixels that differ from the background colour (read at the top-left corner). */
export function foreground(img: Image, tolerance = 12): Uint8Array {
  const d = img.data;
  const br = d[0]!, bg = d[1]!, bb = d[2]!;
  const mask = new Uint8Array(img.width * img.height);
  for (let i = 0; i < mask.length; i++) {
    const dr = Math.abs(d[i * 4]! - br), dg = Math.abs(d[i * 4 + 1]! - bg), db = Math.abs(d[i * 4 + 2]! - bb);
    mask[i] = Math.max(dr, dg, db) > tolerance ? 1 : 0;
  }
  return mask;
}

export function intersectionOverUnion(a: Uint8Array, b: Uint8Array): number {
  let inter = 0, union = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i] && b[i]) inter++;
    if (a[i] || b[i]) union++;
  }
  return union === 0 ? 0 : inter / union;
}

export function fraction(mask: Uint8Array): number {
  let n = 0;
  for (const v of mask) n += v;
  return n / mask.length;
}

/** Mean absolute difference per channel and the share of pixels differing by more than `big` in any channel. */
export function imageDifference(a: Image, b: Image, big = 48): { mean: number; bigShare: number } {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let sum = 0, bigCount = 0;
  const n = a.width * a.height;
  for (let i = 0; i < n; i++) {
    let m = 0;
    for (let c = 0; c < 3; c++) {
      const dv = Math.abs(a.data[i * 4 + c]! - b.data[i * 4 + c]!);
      sum += dv;
      m = Math.max(m, dv);
    }
    if (m > big) bigCount++;
  }
  return { mean: sum / (n * 3), bigShare: bigCount / n };
}
