import { describe, expect, it } from 'vitest';
import { AO_MAX_SAMPLES, AO_PROGRAMS, DEFAULT_LIGHTING, LightingError, mergeLighting } from '../src/index.ts';
import { buildShaderSource } from '../src/shader-source.ts';
import ssaoFrag from '../../../shaders/ssao.frag?raw';
import blurFrag from '../../../shaders/blur.frag?raw';

describe('lighting settings', () => {
  it('defaults to SSAO with the uniform-bound loop', () => {
    expect(DEFAULT_LIGHTING.mode).toBe('ssao');
    expect(AO_PROGRAMS).toContain(DEFAULT_LIGHTING.aoProgram);
  });

  it('merges valid changes field by field and leaves the base alone', () => {
    const base = { ...DEFAULT_LIGHTING };
    const out = mergeLighting(base, { mode: 'toon', aoSamples: 8, aoProgram: 'variant' });
    expect(out).toMatchObject({ mode: 'toon', aoSamples: 8, aoProgram: 'variant', aoRadius: DEFAULT_LIGHTING.aoRadius });
    expect(base).toEqual(DEFAULT_LIGHTING);
  });

  it.each([
    [{ mode: 'flat' }, /mode must be one of phong, ssao, toon, toon-ssao/],
    [{ aoSamples: 0 }, /aoSamples must be in \[1, 64\]/],
    [{ aoSamples: AO_MAX_SAMPLES + 1 }, /aoSamples/],
    [{ aoSamples: 2.5 }, /aoSamples must be an integer/],
    [{ blur: -1 }, /blur/],
    [{ aoRadius: Number.NaN }, /aoRadius must be a number/],
    [{ colors: 'yes' }, /colors must be true or false/],
    [{ aoProgram: 'unrolled' }, /aoProgram must be one of loop, variant, got "unrolled"/],
  ])('rejects %j naming the field', (change, message) => {
    expect(() => mergeLighting(DEFAULT_LIGHTING, change as never)).toThrow(LightingError);
    expect(() => mergeLighting(DEFAULT_LIGHTING, change as never)).toThrow(message);
  });
});

describe('AO program variants', () => {
  it('the variant programs bound their loops by a constant and never read the uniform count', () => {
    const ssao = buildShaderSource('ssao.frag', ssaoFrag, { PERSPECTIVE: true, AO_MAX_SAMPLES: 64, AO_FIXED_SAMPLES: 12 });
    expect(ssao).toContain('#define AO_FIXED_SAMPLES 12');
    const active = ssao.replace(/#else[\s\S]*?#endif/g, ''); // the branch the preprocessor keeps
    expect(active).toMatch(/for \(int i = 0; i < AO_FIXED_SAMPLES; \+\+i\)/);
    expect(active).not.toMatch(/i >= uSamples/);
    const blur = buildShaderSource('blur.frag', blurFrag, { BLUR_MAX_RADIUS: 8, BLUR_FIXED_RADIUS: 3 });
    expect(blur.replace(/#else[\s\S]*?#endif/g, '')).not.toMatch(/i > uRadius/);
  });

  it('the loop programs keep the uniform exit', () => {
    const ssao = buildShaderSource('ssao.frag', ssaoFrag, { PERSPECTIVE: true, AO_MAX_SAMPLES: 64, AO_FIXED_SAMPLES: false });
    expect(ssao).not.toContain('#define AO_FIXED_SAMPLES');
    expect(ssao).toMatch(/if \(i >= uSamples\) break;/);
  });
});
