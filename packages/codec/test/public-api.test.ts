import { expect, it } from 'vitest';
import * as api from '../src/index.ts';

/** The public surface: every export with its kind (and arity / codec kind). Update deliberately (semver). */
it('public API snapshot', () => {
  const surface = Object.keys(api)
    .sort()
    .map((k) => {
      const v = (api as Record<string, unknown>)[k];
      if (typeof v === 'function') return `${k}: ${/^class\s/.test(Function.prototype.toString.call(v)) ? 'class' : 'function'}(${(v as (...a: unknown[]) => unknown).length})`;
      if (v && typeof v === 'object' && 'kind' in v && 'encode' in v) return `${k}: codec ${(v as api.Codec<unknown, unknown, unknown>).kind} #${(v as api.Codec<unknown, unknown, unknown>).id}`;
      if (v && typeof v === 'object') return `${k}: ${JSON.stringify(v)}`;
      return `${k}: ${typeof v} ${String(v)}`;
    });
  expect(surface).toMatchSnapshot();
});
