// The thesis's published figures: every size of our trajectory ladder finds the thesis row of the
// same system size, and the typed-in tables keep the relations the thesis states.
import { describe, expect, it } from 'vitest';
import { LADDER } from '../src/trajectory-ladder.ts';
import { THESIS_TABLE_4_1, THESIS_TABLES_5_2_TO_5_4, thesisTrajectoryRow } from '../src/thesis-reference.ts';
import thesisSuite from '../src/suites/thesis.ts';

describe('thesisTrajectoryRow', () => {
  it('matches each ladder size to the thesis system of that size', () => {
    const matched = LADDER.map((s) => thesisTrajectoryRow(s.atoms)?.atoms ?? null);
    expect(matched).toEqual([100, 6626, 38789, 214440, 958980, 1356840]);
  });

  it('matches nothing more than 5 % away', () => {
    expect(thesisTrajectoryRow(500_000)).toBeNull();
    expect(thesisTrajectoryRow(120)).toBeNull();
    expect(thesisTrajectoryRow(0)).toBeNull();
  });
});

describe('typed-in tables', () => {
  it('keep the thesis\'s orderings: optimized transfers no slower on LAN from 6.6 k atoms up, Wi-Fi slower than LAN', () => {
    for (const r of THESIS_TABLES_5_2_TO_5_4) {
      expect(r.wifiMsOptimized).toBeGreaterThan(r.lanMsOptimized);
      if (r.atoms > 1000) expect(r.lanMsOptimized).toBeLessThan(r.lanMsPlain);
    }
    const atoms = THESIS_TABLE_4_1.map((r) => r.atoms);
    expect(atoms).toEqual([...atoms].sort((a, b) => a - b));
    for (const r of THESIS_TABLE_4_1) expect(r.openglFps).toBeGreaterThanOrEqual(r.webglFps);
  });

  it('become one report section without measuring anything', async () => {
    const s = await thesisSuite.run(undefined as never);
    expect(s.tables.map((t) => t.rows.length)).toEqual([5, 6, 6]);
    for (const t of s.tables) for (const row of t.rows) for (const c of t.columns) expect(row[c.key], `${t.id} ${c.key}`).not.toBeUndefined();
  });
});
