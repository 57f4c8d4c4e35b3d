import { describe, expect, it } from 'vitest';
import { composeOperators, operatorCombinations, parseOperatorExpression } from '../src/index.ts';

const range = (a: number, b: number): string[] => Array.from({ length: b - a + 1 }, (_, i) => String(a + i));

describe('parseOperatorExpression', () => {
  it('reads single ids, lists and ranges', () => {
    expect(parseOperatorExpression('1')).toEqual([['1']]);
    expect(parseOperatorExpression('1,2,5')).toEqual([['1', '2', '5']]);
    expect(parseOperatorExpression('(1-60)')).toEqual([range(1, 60)]);
    expect(parseOperatorExpression('(1-5,7)')).toEqual([[...range(1, 5), '7']]);
    expect(parseOperatorExpression('P')).toEqual([['P']]);
    expect(parseOperatorExpression('(X0)(1-3)')).toEqual([['X0'], ['1', '2', '3']]);
    expect(parseOperatorExpression(' ( 1 - 2 ) ( 3 ) ')).toEqual([['1', '2'], ['3']]);
  });
  it('expands products into every combination, first factor slowest', () => {
    const f = parseOperatorExpression('(1-5)(6-10)');
    expect(f).toEqual([range(1, 5), range(6, 10)]);
    const c = operatorCombinations(f);
    expect(c).toHaveLength(25);
    expect(c[0]).toEqual(['1', '6']);
    expect(c[1]).toEqual(['1', '7']);
    expect(c[24]).toEqual(['5', '10']);
    expect(operatorCombinations(parseOperatorExpression('(1,2)(3)(4,5)')).map((x) => x.join('x'))).toEqual([
      '1x3x4',
      '1x3x5',
      '2x3x4',
      '2x3x5',
    ]);
  });
  it('rejects malformed and oversized expressions', () => {
    expect(() => parseOperatorExpression('')).toThrow(/empty/);
    expect(() => parseOperatorExpression('(1-3')).toThrow(/unbalanced/);
    expect(() => parseOperatorExpression('1-3)')).toThrow(/unbalanced/);
    expect(() => parseOperatorExpression('(5-1)')).toThrow(/backwards/);
    expect(() => parseOperatorExpression('(A-C)')).toThrow(/not numeric/);
    expect(() => parseOperatorExpression('(1,,2)')).toThrow(/empty operator id/);
    expect(() => parseOperatorExpression('(1-1000000000)')).toThrow(/too large/);
    expect(() => parseOperatorExpression('(1-1000)(1-1000)')).toThrow(/more than/);
  });
});

describe('composeOperators', () => {
  it('applies the right operator first', () => {
    const rotZ = Float64Array.of(0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0);
    const shiftX = Float64Array.of(1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0);
    // rotate after shifting: (x+5, y) -> (-y, x+5)
    expect(Array.from(composeOperators(rotZ, shiftX))).toEqual([0, -1, 0, 0, 1, 0, 0, 5, 0, 0, 1, 0]);
    // shift after rotating: (-y + 5, x)
    expect(Array.from(composeOperators(shiftX, rotZ))).toEqual([0, -1, 0, 5, 1, 0, 0, 0, 0, 0, 1, 0]);
  });
});
