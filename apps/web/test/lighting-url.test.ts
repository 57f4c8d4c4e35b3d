import { describe, expect, it } from 'vitest';
import { DEFAULT_LIGHTING } from '@vizstream/render';
import { lightingToSearch, readLightingFromUrl } from '../src/lighting-url.ts';

describe('lighting in the address bar', () => {
  it('no parameters give the defaults (SSAO), and the defaults write nothing', () => {
    expect(readLightingFromUrl('')).toEqual(DEFAULT_LIGHTING);
    expect(lightingToSearch(DEFAULT_LIGHTING, '?structure=x')).toBe('?structure=x');
  });

  it('round-trips a non-default setting, phong included', () => {
    const s = { ...DEFAULT_LIGHTING, mode: 'phong' as const, aoSamples: 32, colors: false, aoProgram: 'variant' as const };
    const search = lightingToSearch(s, '?structure=x&lighting=toon');
    expect(new URLSearchParams(search).get('lighting')).toBe('phong');
    expect(readLightingFromUrl(search)).toEqual(s);
  });

  it('ignores bad values field by field', () => {
    const s = readLightingFromUrl('?lighting=neon&aoSamples=999&blur=3&aoProgram=fast');
    expect(s).toEqual({ ...DEFAULT_LIGHTING, blur: 3 });
  });
});
