/**
 * 1D transfer functions: 256 RGBA u8 entries (byte layout of the 256 × 1 RGBA8 texture: entry i
 * = bytes 4i … 4i+3, R G B A, indexed by the u8 voxel value). Presets are piecewise linear
 * between control points; PNG transfer functions (Inviwo-style, 256 × 1 or wider/taller) are
 * read from the first row of their pixels.
 */
export type TransferFunctionPreset = 'grey' | 'hot' | 'cryo-em' | 'ct-bone' | 'ct-soft' | 'rainbow';
export const TF_PRESETS: readonly TransferFunctionPreset[] = ['grey', 'hot', 'cryo-em', 'ct-bone', 'ct-soft', 'rainbow'];

/** Control point: value in [0, 255], RGBA in [0, 255]. */
type Point = [number, number, number, number, number];

const POINTS: Record<TransferFunctionPreset, Point[]> = {
  grey: [[0, 0, 0, 0, 0], [40, 40, 40, 40, 0], [255, 255, 255, 255, 160]],
  hot: [[0, 0, 0, 0, 0], [50, 120, 0, 0, 0], [110, 230, 40, 0, 40], [180, 255, 200, 40, 120], [255, 255, 255, 255, 220]],
  'cryo-em': [[0, 0, 0, 0, 0], [90, 40, 90, 200, 0], [120, 60, 140, 230, 30], [170, 120, 210, 240, 120], [255, 250, 250, 255, 255]],
  'ct-bone': [[0, 0, 0, 0, 0], [100, 0, 0, 0, 0], [120, 190, 80, 60, 12], [150, 220, 150, 110, 20], [170, 240, 230, 210, 120], [255, 255, 255, 250, 255]],
  'ct-soft': [[0, 0, 0, 0, 0], [70, 0, 0, 0, 0], [95, 180, 90, 70, 25], [125, 230, 150, 120, 60], [160, 250, 230, 210, 140], [255, 255, 255, 255, 255]],
  rainbow: [[0, 0, 0, 0, 0], [30, 40, 0, 160, 0], [80, 0, 120, 255, 30], [130, 0, 220, 80, 70], [180, 240, 230, 0, 130], [255, 255, 40, 0, 220]],
};

export function isTransferFunctionPreset(s: unknown): s is TransferFunctionPreset {
  return typeof s === 'string' && (TF_PRESETS as readonly string[]).includes(s);
}

export function transferFunctionPreset(name: TransferFunctionPreset): Uint8Array {
  const pts = POINTS[name];
  const out = new Uint8Array(1024);
  for (let i = 0; i < 256; i++) {
    let k = 0;
    while (k < pts.length - 2 && pts[k + 1]![0] < i) k++;
    const a = pts[k]!;
    const b = pts[k + 1]!;
    const t = b[0] === a[0] ? 0 : Math.min(1, Math.max(0, (i - a[0]) / (b[0] - a[0])));
    for (let c = 0; c < 4; c++) out[4 * i + c] = Math.round(a[c + 1]! + t * (b[c + 1]! - a[c + 1]!));
  }
  return out;
}

/**
 * 256 entries from the first row of an RGBA image (`width` pixels, 4 bytes each), resampled with
 * linear interpolation when the width is not 256.
 */
export function transferFunctionFromRow(rgba: Uint8Array | Uint8ClampedArray, width: number): Uint8Array {
  if (!(width >= 2) || rgba.length < 4 * width) throw new Error(`a transfer function image needs at least 2 pixels in its first row (got ${width})`);
  const out = new Uint8Array(1024);
  for (let i = 0; i < 256; i++) {
    const x = (i / 255) * (width - 1);
    const x0 = Math.floor(x);
    const x1 = Math.min(width - 1, x0 + 1);
    const t = x - x0;
    for (let c = 0; c < 4; c++) out[4 * i + c] = Math.round(rgba[4 * x0 + c]! * (1 - t) + rgba[4 * x1 + c]! * t);
  }
  return out;
}
