/** Refinement frames while bricks stream (refinement-pacer.ts): at most `duty` of the renderer's time. */
import { describe, expect, it } from 'vitest';
import { REFINEMENT_DUTY, RefinementPacer } from '../src/refinement-pacer.ts';

describe('refinement pacer', () => {
  it('lets the first frame go at once and waits while a frame is on the GPU', () => {
    const p = new RefinementPacer(0.25);
    expect(p.nextAt(100)).toBe(100);
    p.drawn(100);
    expect(p.waiting).toBe(true);
    expect(p.nextAt(120)).toBeNull();
  });

  it('after a frame of cost c, the next waits c × (1/duty − 1) after it finished', () => {
    const p = new RefinementPacer(0.25);
    p.drawn(100);
    p.finished(140); // 40 ms on the GPU
    expect(p.lastCostMs).toBe(40);
    expect(p.nextAt(141)).toBe(140 + 120);
    // Later than that: at once.
    expect(p.nextAt(500)).toBe(500);
  });

  it('a fast GPU is hardly held back; duty 1 never waits after a frame has finished', () => {
    const p = new RefinementPacer(0.25);
    p.drawn(0);
    p.finished(2);
    expect(p.nextAt(2)).toBe(8);
    const q = new RefinementPacer(1);
    q.drawn(0);
    q.finished(50);
    expect(q.nextAt(50)).toBe(50);
  });

  it('only the first sighting of an idle GPU counts, and a new frame starts a new measurement', () => {
    const p = new RefinementPacer(0.5);
    p.drawn(0);
    p.finished(10);
    p.finished(90);
    expect(p.lastCostMs).toBe(10);
    p.drawn(100);
    expect(p.lastCostMs).toBeNull();
    p.finished(130);
    expect(p.nextAt(130)).toBe(160);
    p.reset();
    expect(p.nextAt(131)).toBe(131);
  });

  it('rejects a duty outside (0, 1]', () => {
    expect(() => new RefinementPacer(0)).toThrow(/duty/);
    expect(() => new RefinementPacer(1.5)).toThrow(/duty/);
    expect(REFINEMENT_DUTY).toBeGreaterThan(0);
  });
});
