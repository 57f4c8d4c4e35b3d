import { describe, expect, it } from 'vitest';
import {
  CifTokenizer,
  TOKEN_DATA,
  TOKEN_EOF,
  TOKEN_LOOP,
  TOKEN_TAG,
  TOKEN_VALUE,
  VALUE_BARE,
  VALUE_INAPPLICABLE,
  VALUE_QUOTED,
  VALUE_TEXT,
  VALUE_UNKNOWN,
} from '../src/cif-tokenizer.ts';
import { expectParseError } from './helpers.ts';

interface Tok {
  type: number;
  value: string;
  kind?: number;
  line: number;
}

function tokens(text: string): Tok[] {
  const t = new CifTokenizer(text, 'x.cif');
  const out: Tok[] = [];
  for (;;) {
    const type = t.next();
    if (type === TOKEN_EOF) break;
    out.push(type === TOKEN_VALUE ? { type, value: t.value(), kind: t.kind, line: t.line } : { type, value: t.value(), line: t.line });
  }
  return out;
}

describe('CifTokenizer', () => {
  it('splits tags, values, loop_ and data_ with line numbers', () => {
    const toks = tokens('data_1ABC\n# comment\n_cell.length_a 40.96 # trailing\nloop_\n_a.x\n_a.y\n1 ?\n. 2\n');
    expect(toks.map((t) => [t.type, t.value, t.line])).toEqual([
      [TOKEN_DATA, '1ABC', 1],
      [TOKEN_TAG, '_cell.length_a', 3],
      [TOKEN_VALUE, '40.96', 3],
      [TOKEN_LOOP, 'loop_', 4],
      [TOKEN_TAG, '_a.x', 5],
      [TOKEN_TAG, '_a.y', 6],
      [TOKEN_VALUE, '1', 7],
      [TOKEN_VALUE, '?', 7],
      [TOKEN_VALUE, '.', 8],
      [TOKEN_VALUE, '2', 8],
    ]);
    expect(toks.filter((t) => t.type === TOKEN_VALUE).map((t) => t.kind)).toEqual([
      VALUE_BARE,
      VALUE_BARE,
      VALUE_UNKNOWN,
      VALUE_INAPPLICABLE,
      VALUE_BARE,
    ]);
  });

  it('handles quotes, embedded quotes not followed by whitespace, and quoted ? / .', () => {
    const toks = tokens(`_a 'O5'' _b "C1"'" _c 'it''s' _d '?' _e "." _f 'a "b" c' _g ''`);
    const values = toks.filter((t) => t.type === TOKEN_VALUE);
    expect(values.map((t) => t.value)).toEqual([`O5'`, `C1"'`, `it''s`, '?', '.', 'a "b" c', '']);
    expect(values.every((t) => t.kind === VALUE_QUOTED)).toBe(true);
  });

  it('reads multi-line text fields and keeps counting lines', () => {
    const text = '_a.desc\n;first line\n  second; line\n;\n_b.x 5\n';
    const toks = tokens(text);
    expect(toks[1]).toEqual({ type: TOKEN_VALUE, value: 'first line\n  second; line', kind: VALUE_TEXT, line: 2 });
    expect(toks[2]).toMatchObject({ type: TOKEN_TAG, value: '_b.x', line: 5 });
    expect(toks[3]).toMatchObject({ value: '5', line: 5 });
  });

  it('treats ; inside a line as an ordinary character', () => {
    expect(tokens('_a x;y ;z').map((t) => t.value)).toEqual(['_a', 'x;y', ';z']);
  });

  it('handles CRLF line ends', () => {
    const toks = tokens('_a.x 1\r\n_a.y\r\n;text\r\n;\r\n_a.z 3\r\n');
    expect(toks.map((t) => t.value)).toEqual(['_a.x', '1', '_a.y', 'text', '_a.z', '3']);
    expect(toks[4]!.line).toBe(5);
  });

  it('reports unterminated quotes and text fields with their line', () => {
    expectParseError(() => tokens("_a 1\n_b 'open\n_c 2"), 'x.cif', 2, /unterminated single-quoted/);
    expectParseError(() => tokens('_a 1\n_b\n;text\nmore text\n'), 'x.cif', 3, /unterminated text field/);
  });
});
