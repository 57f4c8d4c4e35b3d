/**
 * Thesis Figures 6.6 / 6.7: total transfer + decompression time and time per brick against the
 * brick size, Snappy off and on, per emulated link. One page (small canvas: the rendering that
 * follows each brick's upload must not compete with the worker more than it has to) loads each
 * variant through the real brick worker with the per-level scheme (no upsampling); the browser
 * cache is emptied before each load and the server has encoded every brick beforehand. The brick
 * sizes of `repeat` (64³, the size the targets are judged on) are loaded several times per link
 * and reported as the median load with every load's total.
 */
import type { Page } from '@playwright/test';
import type { CDPSession } from '@playwright/test';
import { clearCache, emulate, idealMs, type NetworkProfile } from './network.ts';
import { loadVolume, type CurvePoint } from './volume-page.ts';
import { warmVariant } from './volume-server.ts';

export interface TransferRun {
  network: string;
  brickSize: number;
  snappy: boolean;
  variant: string;
  bricks: number;
  /** Brick message bytes the page received. */
  bytes: number;
  /** Request to last brick decoded and uploaded (page clock), ms: the median of `samples`. */
  totalMs: number;
  /** Each load's total, ms (several for the repeated brick sizes, one otherwise). */
  samples: number[];
  perBrickMs: number;
  firstImageMs: number | null;
  firstBrickMs: number | null;
  /** bytes ÷ link rate, ms. */
  idealMs: number;
  curve: CurvePoint[];
}

export interface TransferOptions {
  server: string;
  id: string;
  sizes: number[];
  networks: NetworkProfile[];
  capMs: number;
  /** Brick sizes whose loads are repeated `reps` times (the target's 64³); one load for the others. */
  repeat: { sizes: number[]; reps: number };
  log(m: string): void;
}

/** The load with the median total (lower middle for an even count), carrying every load's total. */
function medianLoad(loads: TransferRun[]): TransferRun {
  const sorted = [...loads].sort((a, b) => a.totalMs - b.totalMs);
  const mid = sorted[(sorted.length - 1) >> 1]!;
  return { ...mid, samples: loads.map((l) => l.totalMs) };
}

export async function measureTransfer(page: Page, cdp: CDPSession, o: TransferOptions): Promise<TransferRun[]> {
  const runs: TransferRun[] = [];
  for (const size of o.sizes) {
    for (const snappy of [false, true]) {
      const variant = `${size}-thesis${snappy ? '-snappy' : ''}`;
      const info = await warmVariant(o.server, o.id, variant, true);
      o.log(`${o.id} ${variant}: ${info.bricks} bricks, ${(info.bytes / 1e6).toFixed(2)} MB encoded on the server in ${(info.warmMs / 1000).toFixed(1)} s`);
      for (const net of o.networks) {
        await clearCache(cdp);
        // Bounded by the link (four times bytes ÷ rate plus one round trip per 6 bricks) and by the
        // client's work per brick (30 ms each: decode, upload, a frame), over the base cap.
        const capMs = o.capMs + 4 * (idealMs(net, info.bytes) + (info.bricks * net.rttMs) / 6) + 30 * info.bricks;
        const reps = o.repeat.sizes.includes(size) ? o.repeat.reps : 1;
        const loads: TransferRun[] = [];
        for (let rep = 0; rep < reps; rep++) {
          if (rep > 0) await clearCache(cdp);
          await emulate(cdp, net);
          try {
            const r = await loadVolume(page, { volume: o.id, variant, scheme: 'mip', mode: 'mip' }, capMs);
            const s = r.stats;
            if (s.bricksLoaded !== info.bricks) throw new Error(`${s.bricksLoaded} of ${info.bricks} bricks delivered`);
            const totalMs = s.refinementMs ?? NaN;
            loads.push({
              network: net.id, brickSize: size, snappy, variant, bricks: s.bricksLoaded, bytes: s.bytesReceived, totalMs, samples: [totalMs], perBrickMs: totalMs / s.bricksLoaded,
              firstImageMs: s.firstImageMs, firstBrickMs: s.firstBrickMs, idealMs: idealMs(net, s.bytesReceived), curve: r.curve,
            });
            o.log(`  ${net.id}${reps > 1 ? ` (load ${rep + 1} of ${reps})` : ''}: ${totalMs.toFixed(0)} ms total (ideal ${idealMs(net, s.bytesReceived).toFixed(0)} ms), ${(totalMs / s.bricksLoaded).toFixed(2)} ms/brick, first image ${s.firstImageMs?.toFixed(0)} ms`);
          } finally {
            await emulate(cdp, null);
          }
        }
        runs.push(medianLoad(loads));
      }
    }
  }
  return runs;
}
