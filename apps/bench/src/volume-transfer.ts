/**
 * Thesis Figures 6.6 / 6.7: total transfer + decompression time and time per brick against the
 * brick size, Snappy off and on, per emulated link. One page (small canvas: the rendering that
 * follows each brick's upload must not compete with the worker more than it has to) loads each
 * variant through the real brick worker with the per-level scheme (no upsampling); the browser
 * cache is emptied before each load and the server has encoded every brick beforehand. Every
 * variant is loaded `reps` times per link and reported as the median load with every load's total.
 */
import type { Page } from '@playwright/test';
import type { CDPSession } from '@playwright/test';
import type { VolumeStats } from '../../web/src/volume-stats.ts';
import { clearCache, emulate, idealMs, type NetworkProfile } from './network.ts';
import { loadVolume, quiesceVolume, type CurvePoint } from './volume-page.ts';
import { medianBy } from './stats.ts';
import { warmVariant } from './volume-server.ts';

/** The head-brick load after switching the emulation on uses this variant (its head is one small brick at every size). */
const PRIME_VARIANT = '64-thesis-snappy';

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
  /** Each load's total, ms (`reps` of them). */
  samples: number[];
  perBrickMs: number;
  firstImageMs: number | null;
  firstBrickMs: number | null;
  /** bytes ÷ link rate, ms. */
  idealMs: number;
  /** Where the client's time went (VolumeStats.work): worker decode and planning, main-thread uploads, refinement frames. */
  work: VolumeStats['work'];
  curve: CurvePoint[];
}

export interface TransferOptions {
  server: string;
  id: string;
  sizes: number[];
  networks: NetworkProfile[];
  capMs: number;
  /** Loads per variant and link. */
  reps: number;
  log(m: string): void;
}

/** The load with the median total (lower middle for an even count), carrying every load's total. */
function medianLoad(loads: TransferRun[]): TransferRun {
  return { ...medianBy(loads, (l) => l.totalMs), samples: loads.map((l) => l.totalMs) };
}

export async function measureTransfer(page: Page, cdp: CDPSession, o: TransferOptions): Promise<TransferRun[]> {
  const runs: TransferRun[] = [];
  for (const size of o.sizes) {
    for (const snappy of [false, true]) {
      const variant = `${size}-thesis${snappy ? '-snappy' : ''}`;
      const info = await warmVariant(o.server, o.id, variant, true);
      o.log(`${o.id} ${variant}: ${info.bricks} bricks, ${(info.bytes / 1e6).toFixed(2)} MB encoded on the server in ${(info.warmMs / 1000).toFixed(1)} s`);
      for (const net of o.networks) {
        // Bounded by the link (four times bytes ÷ rate plus one round trip per 6 bricks) and by the
        // client's work per brick (30 ms each: decode, upload, a frame), over the base cap.
        const capMs = o.capMs + 4 * (idealMs(net, info.bytes) + (info.bricks * net.rttMs) / 6) + 30 * info.bricks;
        const reps = Math.max(1, o.reps);
        const loads: TransferRun[] = [];
        // Emulated once for all the loads on this link, and one unmeasured load of the head brick
        // after switching it on: a load that starts right after the emulation was switched off and
        // on is now and then throttled far below the link rate for seconds to minutes (measured,
        // 6 LAN loads each: 4 took 16–199 s instead of ~3 s when switched before each; none when
        // kept on, none when switched with this head-brick load in between).
        await emulate(cdp, net);
        try {
          await quiesceVolume(page, o.id, PRIME_VARIANT, capMs);
          for (let rep = 0; rep < reps; rep++) {
            await clearCache(cdp);
            const r = await loadVolume(page, { volume: o.id, variant, scheme: 'mip', mode: 'mip' }, capMs);
            const s = r.stats;
            if (s.bricksLoaded !== info.bricks) throw new Error(`${s.bricksLoaded} of ${info.bricks} bricks delivered`);
            const totalMs = s.refinementMs ?? NaN;
            loads.push({
              network: net.id, brickSize: size, snappy, variant, bricks: s.bricksLoaded, bytes: s.bytesReceived, totalMs, samples: [totalMs], perBrickMs: totalMs / s.bricksLoaded,
              firstImageMs: s.firstImageMs, firstBrickMs: s.firstBrickMs, idealMs: idealMs(net, s.bytesReceived), work: s.work, curve: r.curve,
            });
            o.log(`  ${net.id}${reps > 1 ? ` (load ${rep + 1} of ${reps})` : ''}: ${totalMs.toFixed(0)} ms total (ideal ${idealMs(net, s.bytesReceived).toFixed(0)} ms), ${(totalMs / s.bricksLoaded).toFixed(2)} ms/brick, first image ${s.firstImageMs?.toFixed(0)} ms`);
          }
        } finally {
          await emulate(cdp, null);
        }
        runs.push(medianLoad(loads));
      }
    }
  }
  return runs;
}
