import { describe, expect, it } from 'vitest';
import { DEFAULT_GRID_ASSIGN, readGridOptions } from '../src/grid-options.ts';

describe('readGridOptions', () => {
  it('defaults to the exact sphere–box assignment and the package density', () => {
    expect(DEFAULT_GRID_ASSIGN).toBe('sphere');
    expect(readGridOptions('')).toEqual({ density: undefined, assign: 'sphere' });
  });

  it('reads density and assign from the page URL', () => {
    expect(readGridOptions('?structure=x&density=12.5&assign=bbox')).toEqual({ density: 12.5, assign: 'bbox' });
    expect(readGridOptions('?assign=sphere&density=1000')).toEqual({ density: 1000, assign: 'sphere' });
  });

  it('ignores malformed or out-of-range values instead of breaking the page', () => {
    for (const d of ['0', '-3', '1001', 'abc', '1e9', '', ' ', 'NaN', 'Infinity']) {
      expect(readGridOptions(`?density=${encodeURIComponent(d)}`).density, d).toBeUndefined();
    }
    expect(readGridOptions('?assign=octree').assign).toBe('sphere');
  });
});
