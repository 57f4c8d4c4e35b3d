/** Variant names the page accepts (`openVolume({ variant })`, `?variant=`): every size the server offers. */
import { describe, expect, it } from 'vitest';
import { BRICK_ENCODINGS, BRICK_SIZES } from '../../../packages/volume/src/index.ts';
import { isVariant } from '../src/volume-url.ts';

describe('isVariant', () => {
  it('accepts every server brick size and encoding, with and without Snappy', () => {
    for (const s of BRICK_SIZES) for (const e of BRICK_ENCODINGS) {
      expect(isVariant(`${s}-${e}`)).toBe(true);
      expect(isVariant(`${s}-${e}-snappy`)).toBe(true);
    }
    expect(isVariant('512-thesis-snappy')).toBe(true);
  });
  it('refuses sizes the server does not offer and malformed names', () => {
    for (const v of ['16-thesis', '1024-thesis', '48-u8', '64-gzip', '64-thesis-lz4', '', 64]) expect(isVariant(v)).toBe(false);
  });
});
