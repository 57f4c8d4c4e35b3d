/**
 * Parser of the selection language (syntax: packages/structure/README.md, "Selections"):
 *
 *   expr    := and ('or' and)*
 *   and     := not ('and' not)*
 *   not     := 'not' not | primary
 *   primary := '(' expr ')' | FLAG | VALUE_KEYWORD value (('+' | ',') value)*
 *
 * Keywords are case-insensitive. Values are runs of characters other than whitespace, parentheses,
 * '+' and ','. The result is a small tree evaluated by selection-eval.ts.
 */
import { elementFromSymbol } from './elements.ts';
import { SelectionError } from './selection-error.ts';

export const SELECTION_FLAGS = ['all', 'none', 'hetero', 'ligand', 'protein', 'nucleic', 'water', 'ion', 'solvent', 'hydrogen'] as const;
export type SelectionFlag = (typeof SELECTION_FLAGS)[number];

export const SELECTION_VALUE_KEYWORDS = ['chain', 'resname', 'name', 'element', 'index', 'resid', 'serial'] as const;
export type SelectionValueKeyword = (typeof SELECTION_VALUE_KEYWORDS)[number];

export interface NumberRange {
  lo: number;
  hi: number;
}

export type SelectionNode =
  | { op: 'flag'; flag: SelectionFlag }
  | { op: 'chain' | 'resname' | 'name'; values: string[] }
  | { op: 'element'; values: number[] }
  | { op: 'index' | 'resid' | 'serial'; ranges: NumberRange[] }
  | { op: 'not'; arg: SelectionNode }
  | { op: 'and' | 'or'; args: [SelectionNode, SelectionNode] };

type TokenKind = 'word' | '(' | ')' | 'sep' | 'end';
interface Token {
  kind: TokenKind;
  text: string;
  pos: number;
}

const OPERATORS = new Set(['and', 'or', 'not']);
const FLAGS = new Set<string>(SELECTION_FLAGS);
const VALUE_KEYWORDS = new Set<string>(SELECTION_VALUE_KEYWORDS);
const RANGE = /^(-?\d+)(?:(?:-|:|\.\.)(-?\d+))?$/;

function tokenize(text: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const c = text[i]!;
    if (/\s/.test(c)) {
      i++;
      continue;
    }
    if (c === '(' || c === ')') {
      out.push({ kind: c, text: c, pos: i });
      i++;
      continue;
    }
    if (c === '+' || c === ',') {
      out.push({ kind: 'sep', text: c, pos: i });
      i++;
      continue;
    }
    const start = i;
    while (i < text.length && !/[\s()+,]/.test(text[i]!)) i++;
    out.push({ kind: 'word', text: text.slice(start, i), pos: start });
  }
  out.push({ kind: 'end', text: '', pos: text.length });
  return out;
}

function describe(t: Token): string {
  return t.kind === 'end' ? 'end of input' : `'${t.text}'`;
}

class Parser {
  private readonly tokens: Token[];
  private at = 0;

  constructor(private readonly text: string) {
    this.tokens = tokenize(text);
  }

  parse(): SelectionNode {
    if (this.peek().kind === 'end') this.fail(this.peek(), 'a selection (e.g. "chain A", "ligand", "all")');
    const node = this.or();
    const t = this.peek();
    if (t.kind !== 'end') this.fail(t, t.kind === ')' ? "no ')' without a matching '('" : "'and', 'or' or end of input");
    return node;
  }

  private peek(): Token {
    return this.tokens[this.at]!;
  }

  private next(): Token {
    return this.tokens[this.at++]!;
  }

  private isOperator(t: Token, op: string): boolean {
    return t.kind === 'word' && t.text.toLowerCase() === op;
  }

  private fail(t: Token, expected: string): never {
    throw new SelectionError(this.text, t.pos, expected, describe(t));
  }

  private or(): SelectionNode {
    let left = this.and();
    while (this.isOperator(this.peek(), 'or')) {
      this.next();
      left = { op: 'or', args: [left, this.and()] };
    }
    return left;
  }

  private and(): SelectionNode {
    let left = this.not();
    while (this.isOperator(this.peek(), 'and')) {
      this.next();
      left = { op: 'and', args: [left, this.not()] };
    }
    return left;
  }

  private not(): SelectionNode {
    if (this.isOperator(this.peek(), 'not')) {
      this.next();
      return { op: 'not', arg: this.not() };
    }
    return this.primary();
  }

  private primary(): SelectionNode {
    const t = this.next();
    if (t.kind === '(') {
      if (this.peek().kind === ')') this.fail(this.peek(), "a selection inside '( )'");
      const inner = this.or();
      const close = this.peek();
      if (close.kind !== ')') this.fail(close, `')' to close the '(' at position ${t.pos}`);
      this.next();
      return inner;
    }
    if (t.kind !== 'word' || OPERATORS.has(t.text.toLowerCase())) {
      this.fail(t, `a selection keyword (${[...SELECTION_FLAGS, ...SELECTION_VALUE_KEYWORDS].join(', ')}) or '('`);
    }
    const word = t.text.toLowerCase();
    if (FLAGS.has(word)) return { op: 'flag', flag: word as SelectionFlag };
    if (!VALUE_KEYWORDS.has(word)) {
      this.fail(t, `a selection keyword (${[...SELECTION_FLAGS, ...SELECTION_VALUE_KEYWORDS].join(', ')}) or '('`);
    }
    const keyword = word as SelectionValueKeyword;
    const values = this.values(keyword);
    switch (keyword) {
      case 'chain':
      case 'resname':
      case 'name':
        return { op: keyword, values: values.map((v) => v.text) };
      case 'element':
        return { op: 'element', values: values.map((v) => this.element(v)) };
      default:
        return { op: keyword, ranges: values.map((v) => this.range(keyword, v)) };
    }
  }

  private values(keyword: SelectionValueKeyword): Token[] {
    const what = VALUE_DESCRIPTION[keyword];
    const out: Token[] = [];
    for (;;) {
      const v = this.peek();
      if (v.kind !== 'word' || OPERATORS.has(v.text.toLowerCase())) this.fail(v, `${what} after '${keyword}'`);
      out.push(this.next());
      if (this.peek().kind !== 'sep') return out;
      this.next();
    }
  }

  private element(v: Token): number {
    const z = elementFromSymbol(v.text);
    if (z === 0) this.fail(v, 'an element symbol (C, N, O, Fe, ...)');
    return z;
  }

  private range(keyword: 'index' | 'resid' | 'serial', v: Token): NumberRange {
    const m = RANGE.exec(v.text);
    if (!m) this.fail(v, `${VALUE_DESCRIPTION[keyword]}`);
    const lo = Number(m[1]);
    const hi = m[2] === undefined ? lo : Number(m[2]);
    if (keyword === 'index' && lo < 0) this.fail(v, 'a non-negative atom index (0-based)');
    if (lo > hi) this.fail(v, `a range whose start is not above its end (${lo} > ${hi})`);
    return { lo, hi };
  }
}

const VALUE_DESCRIPTION: Record<SelectionValueKeyword, string> = {
  chain: 'a chain id',
  resname: 'a residue name',
  name: 'an atom name',
  element: 'an element symbol',
  index: 'an atom index or range such as 10-200',
  resid: 'a residue number or range such as 5-20',
  serial: 'an atom serial number or range such as 1-500',
};

/** Parses a selection string; throws `SelectionError` (with the position and what was expected). */
export function parseSelection(text: string): SelectionNode {
  return new Parser(text).parse();
}
