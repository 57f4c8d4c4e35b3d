/**
 * Emulated links for the volume suite, through CDP `Network.emulateNetworkConditions` on the page's
 * session. In this Chromium the throttle applies to the page's fetches and to those of its
 * dedicated workers (the brick worker), which the suite checks against bytes ÷ rate each run.
 * Rates are bits per second on the wire as Chromium models them (bytes/s = bit rate / 8);
 * latency is added once per request (the round-trip time). Bricks are immutable (`?v=`), so the
 * worker would take a repeated variant from the HTTP cache, unthrottled, and
 * `Network.setCacheDisabled` does not reach the worker: `clearCache` empties the browser's cache
 * before each load instead.
 */
import type { CDPSession, Page } from '@playwright/test';

export interface NetworkProfile {
  id: string;
  label: string;
  /** Download rate, bit/s (0 = unthrottled). */
  downBits: number;
  upBits: number;
  /** Round-trip latency, ms. */
  rttMs: number;
}

export const NETWORKS: NetworkProfile[] = [
  { id: 'lan', label: 'gigabit LAN (1000 Mbit/s, 0.5 ms)', downBits: 1e9, upBits: 1e9, rttMs: 0.5 },
  { id: 'wifi', label: 'Wi-Fi (72 Mbit/s, 20 ms)', downBits: 72e6, upBits: 72e6, rttMs: 20 },
  { id: 'lte', label: 'LTE-like (20 Mbit/s down, 5 up, 50 ms)', downBits: 20e6, upBits: 5e6, rttMs: 50 },
];

export async function cdpSession(page: Page): Promise<CDPSession> {
  const s = await page.context().newCDPSession(page);
  await s.send('Network.enable');
  return s;
}

/** Applies a profile (null: no emulation). */
export async function emulate(s: CDPSession, p: NetworkProfile | null): Promise<void> {
  if (p === null) {
    await s.send('Network.emulateNetworkConditions', { offline: false, latency: 0, downloadThroughput: -1, uploadThroughput: -1 });
    return;
  }
  await s.send('Network.emulateNetworkConditions', { offline: false, latency: p.rttMs, downloadThroughput: p.downBits / 8, uploadThroughput: p.upBits / 8 });
}

/** Seconds to move `bytes` at the profile's download rate. */
export function idealMs(p: NetworkProfile, bytes: number): number {
  return ((bytes * 8) / p.downBits) * 1000;
}

/** Empties the browser's HTTP cache (worker fetches included). */
export async function clearCache(s: CDPSession): Promise<void> {
  await s.send('Network.clearBrowserCache');
}
