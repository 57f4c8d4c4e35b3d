import { describe, expect, it } from 'vitest';
import { parseGRO } from '../src/index.ts';
import { expectParseError } from './helpers.ts';

function groAtom(resnr: number, res: string, name: string, nr: number, x: number, y: number, z: number, w = 8, d = 3): string {
  return (
    String(resnr).padStart(5) +
    res.padEnd(5) +
    name.padStart(5) +
    String(nr).padStart(5) +
    x.toFixed(d).padStart(w) +
    y.toFixed(d).padStart(w) +
    z.toFixed(d).padStart(w)
  );
}

const FRAME = [
  'Test system t= 0.0',
  '    5',
  groAtom(1, 'ALA', 'N', 1, 0.1, 0.2, 0.3) + '  0.1000 -0.2000  0.3000',
  groAtom(1, 'ALA', 'CA', 2, 0.15, 0.2, 0.3),
  groAtom(2, 'SOL', 'OW', 3, 1, 1, 1),
  groAtom(2, 'SOL', 'HW1', 4, 1.1, 1, 1),
  groAtom(3, 'CL', 'CL', 5, 2, 2, 2),
  '   3.00000   4.00000   5.00000',
];

describe('parseGRO', () => {
  it('reads atoms in nm as Å, guesses elements, reads the box', () => {
    const s = parseGRO(FRAME.join('\n') + '\n', 't.gro');
    expect(s.format).toBe('gro');
    expect(s.atomCount).toBe(5);
    expect(s.modelCount).toBe(1);
    expect(s.x[0]).toBeCloseTo(1);
    expect(s.y[0]).toBeCloseTo(2);
    expect(s.z[4]).toBeCloseTo(20);
    expect(Array.from(s.element)).toEqual([7, 6, 8, 1, 17]);
    expect(Array.from(s.serial)).toEqual([1, 2, 3, 4, 5]);
    expect(Array.from(s.residueSeq)).toEqual([1, 1, 2, 2, 3]);
    expect(s.residueCount).toBe(3);
    expect(s.chainIds).toEqual(['']);
    expect(Array.from(s.isHetero)).toEqual([0, 0, 1, 1, 1]);
    expect(s.cell).toMatchObject({ a: 30, b: 40, c: 50, alpha: 90, beta: 90, gamma: 90 });
  });

  it('counts frames as models, keeps the first', () => {
    const two = [...FRAME, ...FRAME.map((l) => l.replace('  0.100  0.200', '  9.100  0.200'))].join('\n');
    const s = parseGRO(two, 'two.gro');
    expect(s.modelCount).toBe(2);
    expect(s.atomCount).toBe(5);
    expect(s.x[0]).toBeCloseTo(1);
  });

  it('detects the coordinate precision from the decimal points', () => {
    const text = ['hi-res', '    2', groAtom(1, 'ALA', 'N', 1, 0.12345, 1, 2, 10, 5), groAtom(1, 'ALA', 'CA', 2, 3, 4, 5, 10, 5), '1 1 1'].join('\n');
    const s = parseGRO(text, 'p.gro');
    expect(s.x[0]).toBeCloseTo(1.2345, 4);
    expect(s.z[1]).toBeCloseTo(50);
  });

  it('rejects truncated files and bad lines with their line number', () => {
    expectParseError(() => parseGRO(FRAME.slice(0, 5).join('\n'), 'cut.gro'), 'cut.gro', 2, /declares 5 atoms/);
    expectParseError(() => parseGRO(FRAME.slice(0, 7).join('\n') + '\n' + ' '.repeat(200), 'cut.gro'), 'cut.gro', 8, /box line/);
    const cutLine = [...FRAME.slice(0, 4), FRAME[4]!.slice(0, 30), ...FRAME.slice(5)].join('\n');
    expectParseError(() => parseGRO(cutLine, 'cut.gro'), 'cut.gro', 5, /truncated/);
    const nan = FRAME.join('\n').replace('   1.000   1.000   1.000', '   1.000   x.000   1.000');
    expectParseError(() => parseGRO(nan, 'nan.gro'), 'nan.gro', 5, /expected x, y, z numbers/);
    expectParseError(() => parseGRO('title\nlots\n', 'c.gro'), 'c.gro', 2, /positive atom count/);
    expectParseError(() => parseGRO('', 'e.gro'), 'e.gro', 0, /empty/);
    const badSecond = [...FRAME, 'frame 2', '    5', FRAME[2]!].join('\n');
    expectParseError(() => parseGRO(badSecond, 's.gro'), 's.gro', 10, /declares 5 atoms/);
  });

  it('rejects a huge declared atom count without allocating', () => {
    const text = ['big', '1000000000000', ...FRAME.slice(2)].join('\n');
    expectParseError(() => parseGRO(text, 'big.gro'), 'big.gro', 2, /declares 1000000000000 atoms/);
  });
});
