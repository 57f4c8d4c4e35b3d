/**
 * The lighting part of the address bar: `lighting` (phong, ssao, toon, toon-ssao) and its
 * parameters `aoRadius`, `aoSamples`, `blur`, `outlineWidth`, `outlineThreshold`, `colors` (0/1),
 * `aoProgram` (loop, variant).
 * Unknown or out-of-range values are ignored (a hand-edited link never breaks the page); only
 * values that differ from the defaults are written.
 */
import { DebouncedUrlWriter } from './url-writer.ts';
import { DEFAULT_LIGHTING, mergeLighting, type LightingSettings } from '@vizstream/render';

const NUMERIC = ['aoRadius', 'aoSamples', 'blur', 'outlineWidth', 'outlineThreshold'] as const;
const KEYS = ['lighting', ...NUMERIC, 'colors', 'aoProgram'] as const;

export function readLightingFromUrl(search: string = location.search): LightingSettings {
  const q = new URLSearchParams(search);
  let s: LightingSettings = { ...DEFAULT_LIGHTING };
  const tryMerge = (change: Partial<LightingSettings>) => {
    try {
      s = mergeLighting(s, change);
    } catch {
      // ignored: keep the default for that field
    }
  };
  const mode = q.get('lighting');
  if (mode) tryMerge({ mode: mode as LightingSettings['mode'] });
  for (const k of NUMERIC) {
    const v = q.get(k);
    if (v !== null && v.trim() !== '') tryMerge({ [k]: Number(v) });
  }
  const colors = q.get('colors');
  if (colors === '0' || colors === '1') tryMerge({ colors: colors === '1' });
  const program = q.get('aoProgram');
  if (program) tryMerge({ aoProgram: program as LightingSettings['aoProgram'] });
  return s;
}

export function lightingToSearch(s: LightingSettings, base: string = location.search): string {
  const q = new URLSearchParams(base);
  for (const k of KEYS) q.delete(k);
  if (s.mode !== DEFAULT_LIGHTING.mode) q.set('lighting', s.mode);
  for (const k of NUMERIC) if (s[k] !== DEFAULT_LIGHTING[k]) q.set(k, String(s[k]));
  if (s.colors !== DEFAULT_LIGHTING.colors) q.set('colors', s.colors ? '1' : '0');
  if (s.aoProgram !== DEFAULT_LIGHTING.aoProgram) q.set('aoProgram', s.aoProgram);
  const out = q.toString();
  return out ? `?${out}` : '';
}

/** The lighting part of the address bar, debounced (see url-writer.ts). */
export class LightingUrlSync extends DebouncedUrlWriter<LightingSettings> {
  constructor(delayMs = 250) {
    super((s) => lightingToSearch(s), (s) => ({ ...s }), delayMs);
  }
}
