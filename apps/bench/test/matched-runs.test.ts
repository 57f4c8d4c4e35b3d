import { describe, expect, it } from 'vitest';
import { matchedRunsFor, peerRunName } from '../src/matched-runs.ts';

describe('matchedRunsFor', () => {
  // adk ×15, 2026-12-24: repetition 2 lost 3Dmol.js 1x (timeout) and was framed like NGL instead.
  const ours = [
    { rep: 0, matched: { peer: '3dmol 1x', fps: 4.75, coverage: 0.189 } },
    { rep: 1, matched: { peer: 'ngl default', fps: 5.0, coverage: 0.251 } },
    { rep: 2, matched: null },
  ];

  it('keeps only the repetitions framed like the given peer', () => {
    expect(matchedRunsFor(ours, '3dmol 1x')).toEqual([{ peer: '3dmol 1x', fps: 4.75, coverage: 0.189 }]);
    expect(matchedRunsFor(ours, 'ngl default').map((m) => m.fps)).toEqual([5.0]);
  });

  it('gives nothing for a peer no repetition was framed like', () => {
    expect(matchedRunsFor(ours, 'molstar default')).toEqual([]);
  });

  it('names peer runs as the report rows do', () => {
    expect(peerRunName({ peer: '3dmol', variant: '1x' })).toBe('3dmol 1x');
  });
});
