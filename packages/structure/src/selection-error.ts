/** A selection string that does not parse (or names something that cannot exist, e.g. `element Qq`). */
export class SelectionError extends Error {
  /** The selection text as given. */
  readonly selection: string;
  /** 0-based character offset of the problem in `selection`. */
  readonly position: number;
  /** What the parser expected there ("a selection keyword", "')'", "a number range such as 10-200", ...). */
  readonly expected: string;
  /** What it found ("end of input", "'and'", ...). */
  readonly found: string;

  constructor(selection: string, position: number, expected: string, found: string) {
    super(`bad selection "${selection}": at position ${position}: expected ${expected}, got ${found}`);
    this.name = 'SelectionError';
    this.selection = selection;
    this.position = position;
    this.expected = expected;
    this.found = found;
  }
}
