/**
 * Lighting modes of the WebGL2 sphere renderers: 'phong' is forward Blinn-Phong; the others go
 * through the deferred pipeline (G-buffer, SSAO + blur, silhouettes, composite). The default is
 * 'ssao': ambient occlusion on, at interactive rates (docs/benchmarks.md, "Deferred shading").
 * Renderers without lighting passes (polygon, WebGL1 grid) and contexts without float render
 * targets draw phong whatever is set.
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
  /**
   * How the AO and blur passes bound their loops: 'loop' — one program, loop to a uniform count
   * under a constant maximum; 'variant' — one program per sample count / blur radius, compiled on
   * first use, with the count as the loop's constant bound. Same image; the benchmark compares
   * their speed (docs/benchmarks.md, "Deferred shading").
   */
  aoProgram: AoProgram;
}

export type AoProgram = 'loop' | 'variant';
export const AO_PROGRAMS: readonly AoProgram[] = ['loop', 'variant'];

export const AO_MAX_SAMPLES = 64;
export const BLUR_MAX_RADIUS = 8;

export const DEFAULT_LIGHTING: Readonly<LightingSettings> = {
  mode: 'ssao',
  aoRadius: 3,
  aoSamples: 16,
  blur: 2,
  outlineWidth: 1.5,
  outlineThreshold: 0.02,
  colors: true,
  aoProgram: 'loop',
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
  if (change.aoProgram !== undefined) {
    if (!(AO_PROGRAMS as readonly unknown[]).includes(change.aoProgram)) throw new LightingError(`aoProgram must be one of ${AO_PROGRAMS.join(', ')}, got "${String(change.aoProgram)}"`);
    out.aoProgram = change.aoProgram;
  }
  return out;
}

export const usesAo = (m: LightingMode): boolean => m === 'ssao' || m === 'toon-ssao';
export const usesToon = (m: LightingMode): boolean => m === 'toon' || m === 'toon-ssao';
