import { describe, expect, it } from 'vitest';
import { markPartialDraws } from '../src/partial-draws.ts';

describe('markPartialDraws', () => {
  it('marks a run covering a small fraction of what the other viewers cover (the tiled 1 M run)', () => {
    const runs = [0.528, 0.523, 0.004, 0.004, 0.237, 0.236].map((coverage) => ({ status: 'ok', coverage }));
    const marked = markPartialDraws(runs);
    expect(marked.length).toBe(2);
    expect(runs.map((r) => r.status)).toEqual(['ok', 'ok', 'partial', 'partial', 'ok', 'ok']);
    expect(runs[2]!).toMatchObject({ message: expect.stringMatching(/0\.4 % of the screen covered against a median 23\.[67] %/) });
  });

  it('keeps loose and tight fits alike (3J6R: NGL 26 %, Mol* 35 %, 3Dmol.js 44 %) and ignores runs that failed', () => {
    const runs = [
      { status: 'ok', coverage: 0.265 }, { status: 'ok', coverage: 0.347 }, { status: 'ok', coverage: 0.436 },
      { status: 'timeout' }, { status: 'ok', coverage: 0.05 },
    ];
    expect(markPartialDraws(runs)).toEqual([]);
    expect(runs.map((r) => r.status)).toEqual(['ok', 'ok', 'ok', 'timeout', 'ok']);
  });

  it('needs at least three successful runs to judge', () => {
    const runs = [{ status: 'ok', coverage: 0.5 }, { status: 'ok', coverage: 0.001 }];
    expect(markPartialDraws(runs)).toEqual([]);
  });
});
