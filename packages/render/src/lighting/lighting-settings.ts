/**
 * Lighting modes of the WebGL2 sphere renderers: 'phong' is forward Blinn-Phong (the default);
 * the others go through the deferred pipeline (G-buffer, SSAO + blur, silhouettes, composite).
 */
export type LightingMode = 'phong' | 'ssao' | 'toon' | 'toon-ssao';

export const LIGHTING_MODES: readonly LightingMode[] = ['phong', 'ssao', 'toon', 'toon-ssao'];

export interface LightingSettings {
  mode: LightingMode;
  /** AO hemisphere radius in Å (world units). */
  aoRadius: number;
  /** AO samples per pixel, 1..AO_MAX_SAMPLES. */
  aoSamples: number;
  /** Gaussian blur radius of the AO term in pixels (taps each side), 0..BLUR_MAX_RADIUS; 0 = no blur. */
  blur: number;
  /** Outline width in pixels (neighbour distance of the depth-gradient test), toon modes. */
  outlineWidth: number;
  /** Relative depth jump (fraction of the pixel's depth) that makes a silhouette, toon modes. */
  outlineThreshold: number;
  /** Toon with the atoms' colours (true) or uniform grey (false). */
  colors: boolean;
}

export const AO_MAX_SAMPLES = 64;
export const BLUR_MAX_RADIUS = 8;

export const DEFAULT_LIGHTING: Readonly<LightingSettings> = {
  mode: 'phong',
  aoRadius: 3,
  aoSamples: 16,
  blur: 2,
  outlineWidth: 1.5,
  outlineThreshold: 0.02,
  colors: true,
};

export function isLightingMode(v: unknown): v is LightingMode {
  return typeof v === 'string' && (LIGHTING_MODES as readonly string[]).includes(v);
}

export class LightingError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'LightingError';
  }
}

function num(v: unknown, name: string, lo: number, hi: number, integer: boolean): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new LightingError(`${name} must be a number, got ${String(v)}`);
  if (integer && !Number.isInteger(v)) throw new LightingError(`${name} must be an integer, got ${v}`);
  if (v < lo || v > hi) throw new LightingError(`${name} must be in [${lo}, ${hi}], got ${v}`);
  return v;
}

/** `base` with the given fields changed, every field checked (throws LightingError naming the field). */
export function mergeLighting(base: LightingSettings, change: Partial<LightingSettings>): LightingSettings {
  const out: LightingSettings = { ...base };
  if (change.mode !== undefined) {
    if (!isLightingMode(change.mode)) throw new LightingError(`mode must be one of ${LIGHTING_MODES.join(', ')}, got "${String(change.mode)}"`);
    out.mode = change.mode;
  }
  if (change.aoRadius !== undefined) out.aoRadius = num(change.aoRadius, 'aoRadius', 0.05, 100, false);
  if (change.aoSamples !== undefined) out.aoSamples = num(change.aoSamples, 'aoSamples', 1, AO_MAX_SAMPLES, true);
  if (change.blur !== undefined) out.blur = num(change.blur, 'blur', 0, BLUR_MAX_RADIUS, true);
  if (change.outlineWidth !== undefined) out.outlineWidth = num(change.outlineWidth, 'outlineWidth', 0.5, 8, false);
  if (change.outlineThreshold !== undefined) out.outlineThreshold = num(change.outlineThreshold, 'outlineThreshold', 0.0005, 1, false);
  if (change.colors !== undefined) {
    if (typeof change.colors !== 'boolean') throw new LightingError(`colors must be true or false, got ${String(change.colors)}`);
    out.colors = change.colors;
  }
  return out;
}

export const usesAo = (m: LightingMode): boolean => m === 'ssao' || m === 'toon-ssao';
export const usesToon = (m: LightingMode): boolean => m === 'toon' || m === 'toon-ssao';
