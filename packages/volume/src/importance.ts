/**
 * Importance of bricks (thesis §6.2.4). Three measures per brick, all on the samples normalized
 * to t = (v − lo) / (hi − lo) with [lo, hi] the volume's value range (t = 0 when hi = lo):
 *
 *   entropy   Shannon entropy (bits, 0…8) of the 256-bin histogram of t (bin = ⌊256·t⌋, clamped)
 *   variance  variance of t (0…0.25)
 *   gradient  gradient energy: mean over the brick's neighbouring voxel pairs of (Δt)², summed over
 *             the three axes (pairs inside the brick only)
 *
 * The list is sorted by the chosen measure, most important first; the single brick of the
 * coarsest level always comes first whatever its value (the thesis gives it the maximum
 * importance). Ties: coarser level first, then the global brick order.
 */
import { allBricks, brickOrdinal, extractBrick, type BrickLayout } from './bricking.ts';
import type { VolumeData } from './model.ts';
import type { Pyramid } from './pyramid.ts';

export type ImportanceMeasure = 'entropy' | 'variance' | 'gradient';
export const IMPORTANCE_MEASURES: readonly ImportanceMeasure[] = ['entropy', 'variance', 'gradient'];

export interface BrickImportance {
  level: number;
  brick: [number, number, number];
  entropy: number;
  variance: number;
  gradient: number;
}

export function brickMeasures(data: VolumeData, size: readonly number[], lo: number, hi: number): { entropy: number; variance: number; gradient: number } {
  const n = data.length;
  const scale = hi > lo ? 1 / (hi - lo) : 0;
  const hist = new Uint32Array(256);
  let sum = 0;
  let sum2 = 0;
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let v = (data[i]! - lo) * scale;
    if (!(v >= 0)) v = 0; // also NaN
    else if (v > 1) v = 1;
    t[i] = v;
    const b = Math.min(255, Math.floor(v * 256));
    hist[b]!++;
    sum += v;
    sum2 += v * v;
  }
  let entropy = 0;
  for (let b = 0; b < 256; b++) {
    const c = hist[b]!;
    if (c > 0) {
      const p = c / n;
      entropy -= p * Math.log2(p);
    }
  }
  const mean = n > 0 ? sum / n : 0;
  const variance = n > 0 ? Math.max(0, sum2 / n - mean * mean) : 0;
  const [sx, sy, sz] = size as [number, number, number];
  let g = 0;
  let pairs = 0;
  for (let z = 0; z < sz; z++) {
    for (let y = 0; y < sy; y++) {
      const row = sx * (y + sy * z);
      for (let x = 0; x < sx; x++) {
        const i = row + x;
        const v = t[i]!;
        if (x + 1 < sx) {
          const d = t[i + 1]! - v;
          g += d * d;
          pairs++;
        }
        if (y + 1 < sy) {
          const d = t[i + sx]! - v;
          g += d * d;
          pairs++;
        }
        if (z + 1 < sz) {
          const d = t[i + sx * sy]! - v;
          g += d * d;
          pairs++;
        }
      }
    }
  }
  // pairs counts axis pairs; ×3/pairs·… normalizes to "per voxel, summed over axes".
  const gradient = pairs > 0 ? (3 * g) / pairs : 0;
  return { entropy, variance, gradient };
}

/** The measures of every brick of the layout, in the global brick order. */
export function measureBricks(pyramid: Pyramid, layout: BrickLayout): BrickImportance[] {
  const [lo, hi] = pyramid.volume.valueRange;
  const out: BrickImportance[] = [];
  for (const r of allBricks(layout)) {
    const m = brickMeasures(extractBrick(pyramid, r), r.size, lo, hi);
    out.push({ level: r.level, brick: r.brick, ...m });
  }
  return out;
}

/** Sorted copy: coarsest brick first, then by `measure` descending (ties: coarser level, brick order). */
export function sortByImportance(layout: BrickLayout, list: readonly BrickImportance[], measure: ImportanceMeasure = 'entropy'): BrickImportance[] {
  const top = layout.levels.length - 1;
  const ord = (b: BrickImportance) => brickOrdinal(layout, b);
  return [...list].sort((a, b) => {
    if ((a.level === top) !== (b.level === top)) return a.level === top ? -1 : 1;
    const d = b[measure] - a[measure];
    if (d !== 0 && !Number.isNaN(d)) return d;
    if (a.level !== b.level) return b.level - a.level;
    return ord(a) - ord(b);
  });
}
