/**
 * Reads the first data block of a CIF text into categories. Big loops (atom_site) are streamed
 * row by row into a sink without being stored; small categories asked for in `keep` are stored as
 * value references into the text; everything else is tokenized (so errors are still found) and
 * dropped. Category and field names are lower-cased; the leading "_" is removed.
 */
import {
  CifTokenizer,
  TOKEN_DATA,
  TOKEN_EOF,
  TOKEN_LOOP,
  TOKEN_SAVE,
  TOKEN_TAG,
  TOKEN_VALUE,
  VALUE_INAPPLICABLE,
  VALUE_UNKNOWN,
  type CifValueRef,
} from './cif-tokenizer.ts';

/** A stored category: row-major value references. */
export class CifTable {
  readonly fields: string[] = [];
  rowCount = 0;
  private readonly starts: number[] = [];
  private readonly ends: number[] = [];
  private readonly kinds: number[] = [];
  private readonly lines: number[] = [];

  constructor(
    readonly name: string,
    readonly text: string,
    readonly loop: boolean,
    /** Line of the first tag. */
    readonly line: number,
  ) {}

  push(v: CifValueRef): void {
    this.starts.push(v.start);
    this.ends.push(v.end);
    this.kinds.push(v.kind);
    this.lines.push(v.line);
  }

  column(field: string): number {
    return this.fields.indexOf(field);
  }

  /** Value text, or null for `?`, `.`, or a missing column (col < 0). */
  get(row: number, col: number): string | null {
    if (col < 0) return null;
    const k = row * this.fields.length + col;
    const kind = this.kinds[k]!;
    if (kind === VALUE_UNKNOWN || kind === VALUE_INAPPLICABLE) return null;
    return this.text.slice(this.starts[k]!, this.ends[k]!);
  }

  /** Value by field name (null when absent or `?`/`.`). */
  value(row: number, field: string): string | null {
    return this.get(row, this.column(field));
  }

  /** Line on which the row's first value sits. */
  rowLine(row: number): number {
    return this.lines[row * this.fields.length] ?? this.line;
  }

  ref(row: number, col: number): CifValueRef {
    const k = row * this.fields.length + col;
    return { start: this.starts[k]!, end: this.ends[k]!, kind: this.kinds[k]!, line: this.lines[k]! };
  }
}

/** Receives a streamed category, row by row. */
export interface CifRowSink {
  begin(fields: string[], line: number): void;
  cell(column: number, v: CifValueRef): void;
  endRow(line: number): void;
}

export interface CifBlock {
  name: string;
  tables: Map<string, CifTable>;
  /** Categories that were seen (stored, streamed or dropped). */
  seen: Set<string>;
}

function splitTag(tag: string): [string, string] {
  const t = tag.slice(1).toLowerCase();
  const dot = t.indexOf('.');
  return dot < 0 ? [t, ''] : [t.slice(0, dot), t.slice(dot + 1)];
}

export function readCifBlock(
  text: string,
  file: string,
  opts: { sinks?: Map<string, CifRowSink>; keep?: Set<string> } = {},
): CifBlock {
  const sinks = opts.sinks ?? new Map<string, CifRowSink>();
  const keep = opts.keep ?? new Set<string>();
  const tok = new CifTokenizer(text, file);
  const tables = new Map<string, CifTable>();
  const seen = new Set<string>();
  let blockName = '';
  let inBlock = false;

  for (;;) {
    const t = tok.next();
    if (t === TOKEN_EOF) break;
    if (t === TOKEN_DATA) {
      if (inBlock) break; // only the first data block
      inBlock = true;
      blockName = tok.value();
      continue;
    }
    if (t === TOKEN_TAG) {
      const tagLine = tok.line;
      const tag = tok.value();
      const [cat, fieldName] = splitTag(tag);
      if (tok.next() !== TOKEN_VALUE) throw tok.error(`expected a value for ${tag}`, tok.type === TOKEN_EOF ? tagLine : tok.line);
      seen.add(cat);
      if (!keep.has(cat) && !sinks.has(cat)) continue;
      let table = tables.get(cat);
      if (!table) {
        table = new CifTable(cat, text, false, tagLine);
        table.rowCount = 1;
        tables.set(cat, table);
      } else if (table.loop) {
        throw tok.error(`category _${cat} given both as a loop (line ${table.line}) and as a tag/value pair`, tagLine);
      }
      if (table.fields.includes(fieldName)) throw tok.error(`duplicate tag ${tag}`, tagLine);
      table.fields.push(fieldName);
      table.push(tok);
      continue;
    }
    if (t === TOKEN_LOOP) {
      readLoop(tok, text, tables, seen, sinks, keep);
      continue;
    }
    if (t === TOKEN_SAVE) {
      // Save frames (dictionaries) carry no model data: skip to the closing save_.
      const open = tok.line;
      for (;;) {
        const u = tok.next();
        if (u === TOKEN_EOF) throw tok.error(`unterminated save frame (opened on line ${open})`);
        if (u === TOKEN_SAVE && tok.start === tok.end) break;
      }
      continue;
    }
    if (t === TOKEN_VALUE) throw tok.error(`unexpected value ${JSON.stringify(tok.value().slice(0, 40))} (expected a tag, loop_ or data_)`);
    // global_ / stop_: nothing to do in a data file
  }

  // A streamed category written as tag/value pairs (a single row): replay it into its sink.
  for (const [cat, sink] of sinks) {
    const table = tables.get(cat);
    if (!table || table.loop) continue;
    sink.begin(table.fields, table.line);
    for (let c = 0; c < table.fields.length; c++) sink.cell(c, table.ref(0, c));
    sink.endRow(table.rowLine(0));
    tables.delete(cat);
  }
  return { name: blockName, tables, seen };
}

function readLoop(
  tok: CifTokenizer,
  text: string,
  tables: Map<string, CifTable>,
  seen: Set<string>,
  sinks: Map<string, CifRowSink>,
  keep: Set<string>,
): void {
  const loopLine = tok.line;
  const fields: string[] = [];
  let cat = '';
  while (tok.next() === TOKEN_TAG) {
    const tag = tok.value();
    const [c, f] = splitTag(tag);
    if (fields.length === 0) cat = c;
    else if (c !== cat) throw tok.error(`loop_ mixes categories _${cat} and _${c}`);
    fields.push(f);
  }
  tok.unread();
  if (fields.length === 0) throw tok.error('loop_ without tags', loopLine);
  seen.add(cat);
  if (tables.has(cat)) throw tok.error(`category _${cat} appears twice (first on line ${tables.get(cat)!.line})`, loopLine);

  const ncols = fields.length;
  const sink = sinks.get(cat);
  const table = !sink && keep.has(cat) ? new CifTable(cat, text, true, loopLine) : null;
  if (table) {
    table.fields.push(...fields);
    tables.set(cat, table);
  }
  sink?.begin(fields, loopLine);

  let col = 0;
  let count = 0;
  let lastLine = loopLine;
  while (tok.next() === TOKEN_VALUE) {
    lastLine = tok.line;
    if (sink) sink.cell(col, tok);
    else if (table) table.push(tok);
    count++;
    if (++col === ncols) {
      col = 0;
      sink?.endRow(tok.line);
    }
  }
  tok.unread();
  if (col !== 0)
    throw tok.error(
      `loop _${cat} (line ${loopLine}) has ${count} values, not a multiple of its ${ncols} columns (truncated or missing value)`,
      lastLine,
    );
  if (table) table.rowCount = count / ncols;
}
