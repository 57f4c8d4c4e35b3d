/**
 * Malformed input never crashes, hangs or yields garbage: every cut and every random corruption of
 * the fixtures either parses into a structure with finite coordinates or throws a
 * StructureParseError (never a TypeError/RangeError).
 */
import fc from 'fast-check';
import { gzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { StructureParseError, parseStructure, type Structure } from '../src/index.ts';
import { FILE as CIF_FILE, GRO_FILE, PDB_FILE } from './fixtures.ts';

function outcome(input: Uint8Array | string, name: string): Structure | StructureParseError {
  try {
    return parseStructure(input, name);
  } catch (e) {
    if (e instanceof StructureParseError) return e;
    throw new Error(`${name}: non-parse error ${String(e)} for input ${JSON.stringify(String(input).slice(0, 200))}`);
  }
}

function checkSane(s: Structure, maxAtoms: number): void {
  expect(s.atomCount).toBeGreaterThan(0);
  expect(s.atomCount).toBeLessThanOrEqual(maxAtoms);
  for (let i = 0; i < s.atomCount; i++) {
    if (!Number.isFinite(s.x[i]!) || !Number.isFinite(s.y[i]!) || !Number.isFinite(s.z[i]!)) expect.fail(`atom ${i} not finite`);
    if (s.chainIndex[i]! >= s.chainIds.length || s.atomNameIndex[i]! >= s.atomNames.length) expect.fail('index out of table');
  }
}

const CASES: [string, string, number][] = [
  ['fixture.pdb', PDB_FILE, 5],
  ['fixture.cif', CIF_FILE, 6],
  ['fixture.gro', GRO_FILE, 3],
];

describe('robustness', () => {
  it.each(CASES)('%s cut at every offset', (name, text, atoms) => {
    let errors = 0;
    for (let cut = 0; cut <= text.length; cut++) {
      const r = outcome(text.slice(0, cut), name);
      if (r instanceof StructureParseError) errors++;
      else checkSane(r, atoms);
    }
    expect(errors).toBeGreaterThan(0);
    const full = outcome(text, name);
    expect(full).not.toBeInstanceOf(StructureParseError);
    expect((full as Structure).atomCount).toBe(atoms);
  });

  it.each(CASES)('%s with random corruption', (name, text, atoms) => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.nat(text.length), fc.string({ maxLength: 4 }), fc.nat(3)), { minLength: 1, maxLength: 4 }),
        (edits) => {
          let t = text;
          for (const [pos, ins, del] of edits) t = t.slice(0, pos) + ins + t.slice(pos + del);
          const r = outcome(t, name);
          if (!(r instanceof StructureParseError)) checkSane(r, atoms + 4);
        },
      ),
      { numRuns: 400, seed: 42 },
    );
  });

  it('corrupted gzip streams are parse errors', () => {
    const gz = gzipSync(new TextEncoder().encode(CIF_FILE));
    fc.assert(
      fc.property(fc.nat(gz.length - 1), fc.integer({ min: 0, max: 255 }), (pos, byte) => {
        const b = gz.slice();
        b[pos] = byte;
        const r = outcome(b, 'fixture.cif.gz');
        if (!(r instanceof StructureParseError)) checkSane(r, 10);
      }),
      { numRuns: 200, seed: 7 },
    );
  });
});
