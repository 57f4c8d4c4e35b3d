/**
 * The Lighting section of the panel: mode select, AO radius / samples / blur and outline width /
 * threshold sliders, toon colours checkbox. Every input reports the changed field at once (the
 * app draws the next frame with it); `show` reflects the settings without firing.
 */
import { isLightingMode, type LightingSettings } from '@vizstream/render';
import { byId } from './dom.ts';

type NumericField = 'aoRadius' | 'aoSamples' | 'blur' | 'outlineWidth' | 'outlineThreshold';

const SLIDERS: readonly [NumericField, string][] = [
  ['aoRadius', 'ao-radius'],
  ['aoSamples', 'ao-samples'],
  ['blur', 'ao-blur'],
  ['outlineWidth', 'outline-width'],
  ['outlineThreshold', 'outline-threshold'],
];

export class LightingControls {
  private readonly mode = byId<HTMLSelectElement>('lighting-select');
  private readonly colors = byId<HTMLInputElement>('toon-colors');
  private readonly sliders = SLIDERS.map(([field, id]) => ({ field, input: byId<HTMLInputElement>(id), out: byId<HTMLElement>(`${id}-value`) }));

  constructor(changed: (change: Partial<LightingSettings>) => void) {
    this.mode.addEventListener('change', () => {
      if (isLightingMode(this.mode.value)) changed({ mode: this.mode.value });
    });
    this.colors.addEventListener('change', () => changed({ colors: this.colors.checked }));
    for (const s of this.sliders) {
      s.input.addEventListener('input', () => {
        const v = Number(s.input.value);
        s.out.textContent = s.input.value;
        changed({ [s.field]: v });
      });
    }
  }

  show(l: LightingSettings): void {
    this.mode.value = l.mode;
    this.colors.checked = l.colors;
    for (const s of this.sliders) {
      s.input.value = String(l[s.field]);
      s.out.textContent = String(l[s.field]);
    }
  }
}
