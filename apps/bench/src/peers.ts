/**
 * Drives the peer pages (peers/*.html) through their `window.bench` hooks: the same structure file,
 * the same canvas, spacefill, each viewer's own fit; frame rate counted the same way as ours.
 */
import type { BrowserContext, Page } from '@playwright/test';
import { within } from './browser.ts';
import type { SpinOptions } from './ours.ts';

export interface PeerSpec {
  id: 'ngl' | 'molstar' | '3dmol';
  label: string;
  page: string;
  /** Variants applied in the loaded page (no reload), after the default measurement. */
  runtimeVariants: { id: string; label: string }[];
  /** Variants that need a viewer created with other options (a new page and load). */
  creationVariants: { id: string; label: string }[];
}

export const PEERS: PeerSpec[] = [
  { id: 'ngl', label: 'NGL', page: 'ngl.html', runtimeVariants: [{ id: 'no-idle', label: 'sampleLevel −1 (no idle still frame)' }], creationVariants: [] },
  { id: 'molstar', label: 'Mol*', page: 'molstar.html', runtimeVariants: [{ id: 'lean', label: 'multisample and post-processing off' }], creationVariants: [] },
  { id: '3dmol', label: '3Dmol.js', page: '3dmol.html', runtimeVariants: [], creationVariants: [{ id: '1x', label: 'upscale off (1× buffer)' }] },
];

export interface PeerInfo { peer: string; version: string; webgl: number; renderer: string | null; cssWidth: number; cssHeight: number; bufferWidth: number; bufferHeight: number; devicePixelRatio: number }

declare global {
  interface Window {
    bench: {
      ready: Promise<boolean>;
      errors(): string[];
      info(): PeerInfo;
      load(url: string, format: string, assembly: string): Promise<{ loadMs: number; atoms: number | null }>;
      setVariant(name: string): Promise<void>;
      still(): Promise<void>;
      spinFor(o: SpinOptions): Promise<{ frames: number; ms: number; fps: number; frameMs: number[] }>;
    };
  }
}

export async function openPeer(context: BrowserContext, fileServer: string, spec: PeerSpec, variant: string, width: number, height: number, capMs: number): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const q = new URLSearchParams({ w: String(width), h: String(height), variant, bg: '#000000' });
  await page.goto(`${fileServer}/peers/${spec.page}?${q.toString()}`);
  await within(capMs, `${spec.label} start`, page.waitForFunction(() => typeof window.bench !== 'undefined', undefined, { timeout: capMs }));
  await within(capMs, `${spec.label} start`, page.evaluate(() => window.bench.ready));
  return { page, errors };
}

export async function peerLoad(page: Page, label: string, url: string, format: string, assembly: string, capMs: number): Promise<{ loadMs: number; atoms: number | null }> {
  return within(capMs, `${label} load`, page.evaluate(([u, f, a]) => window.bench.load(u, f, a), [url, format, assembly] as const));
}

export async function peerSpin(page: Page, label: string, o: SpinOptions) {
  return within(o.capMs + 60_000, `${label} spin`, page.evaluate((opts) => window.bench.spinFor(opts), o));
}
