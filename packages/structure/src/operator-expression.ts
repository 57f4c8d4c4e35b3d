/**
 * pdbx_struct_assembly_gen.oper_expression: "1", "1,2,5", "(1-60)", "(1-5,7)", "P", "X0",
 * and products "(1-5)(6-10)" = every combination, where the left factor is applied last
 * (the operator for "(a)(b)" is Ma·Mb).
 */

/** Upper bound on the operators one expression may produce (a malformed range must not allocate). */
export const MAX_EXPRESSION_OPERATORS = 100_000;

export class OperatorExpressionError extends Error {}

/** Split an expression into factors, each a list of operator ids (ranges expanded). */
export function parseOperatorExpression(expression: string): string[][] {
  const src = expression.replace(/\s+/g, '');
  if (src.length === 0) throw new OperatorExpressionError('empty operator expression');
  const factors: string[][] = [];
  let i = 0;
  let total = 1;
  while (i < src.length) {
    let items: string;
    if (src[i] === '(') {
      const close = src.indexOf(')', i + 1);
      if (close < 0) throw new OperatorExpressionError(`unbalanced "(" in operator expression "${expression}"`);
      items = src.slice(i + 1, close);
      i = close + 1;
    } else {
      let j = i;
      while (j < src.length && src[j] !== '(') {
        if (src[j] === ')') throw new OperatorExpressionError(`unbalanced ")" in operator expression "${expression}"`);
        j++;
      }
      items = src.slice(i, j);
      i = j;
    }
    const ids = expandList(items, expression);
    total *= ids.length;
    if (total > MAX_EXPRESSION_OPERATORS)
      throw new OperatorExpressionError(
        `operator expression "${expression}" gives more than ${MAX_EXPRESSION_OPERATORS} operators`,
      );
    factors.push(ids);
  }
  return factors;
}

function expandList(list: string, expression: string): string[] {
  if (list.length === 0) throw new OperatorExpressionError(`empty operator list in "${expression}"`);
  const out: string[] = [];
  for (const item of list.split(',')) {
    if (item.length === 0) throw new OperatorExpressionError(`empty operator id in "${expression}"`);
    const dash = item.indexOf('-', 1);
    if (dash > 0) {
      const a = item.slice(0, dash);
      const b = item.slice(dash + 1);
      if (!/^\d+$/.test(a) || !/^\d+$/.test(b))
        throw new OperatorExpressionError(`range "${item}" in "${expression}" is not numeric`);
      const lo = Number(a);
      const hi = Number(b);
      if (hi < lo) throw new OperatorExpressionError(`range "${item}" in "${expression}" runs backwards`);
      if (hi - lo + 1 + out.length > MAX_EXPRESSION_OPERATORS)
        throw new OperatorExpressionError(`range "${item}" in "${expression}" is too large`);
      for (let k = lo; k <= hi; k++) out.push(String(k));
    } else {
      if (!/^[A-Za-z0-9_.'+]+$/.test(item))
        throw new OperatorExpressionError(`bad operator id "${item}" in "${expression}"`);
      out.push(item);
    }
  }
  return out;
}

/**
 * Every combination of one id per factor, first factor varying slowest: [["1","2"],["3","4"]]
 * -> [["1","3"],["1","4"],["2","3"],["2","4"]].
 */
export function operatorCombinations(factors: string[][]): string[][] {
  let combos: string[][] = [[]];
  for (const f of factors) {
    const next: string[][] = [];
    for (const c of combos) for (const id of f) next.push([...c, id]);
    combos = next;
  }
  return combos;
}
