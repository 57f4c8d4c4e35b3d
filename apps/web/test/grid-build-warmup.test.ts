import { describe, expect, it } from 'vitest';
import { gridLayout } from '@vizstream/grid';
import { gridBuildWarmupSteps, runSteps, slabBuildWarmupSteps, warmupAtoms } from '../src/grid-build-warmup.ts';

describe('grid build warm-up', () => {
  it('builds through the real functions on a grid wide enough for the WebAssembly kernel, the same atoms every time', () => {
    const a = warmupAtoms();
    const b = warmupAtoms();
    expect(Array.from(a.x.subarray(0, 50))).toEqual(Array.from(b.x.subarray(0, 50)));
    for (let i = 0; i < a.x.length; i++) expect(Number.isFinite(a.x[i]! + a.y[i]! + a.z[i]!) && a.radii[i]! > 0).toBe(true);
    const layout = gridLayout(a.x, a.y, a.z, a.radii, {});
    expect(Math.min(...layout.dims)).toBeGreaterThanOrEqual(16);
    // Every step runs without throwing (a throw would end the warm-up silently in the page).
    for (const step of [...gridBuildWarmupSteps(), ...slabBuildWarmupSteps()]) expect(step).not.toThrow();
  });

  it('runSteps runs the steps in order, one task each, and stops at the first error', async () => {
    const seen: string[] = [];
    runSteps([() => seen.push('a'), () => { seen.push('b'); throw new Error('x'); }, () => seen.push('c')]);
    expect(seen, 'nothing runs synchronously').toEqual([]);
    await new Promise((r) => setTimeout(r, 20));
    expect(seen).toEqual(['a', 'b']);
  });
});
