/**
 * Evaluation of a parsed selection over the Structure arrays: one byte per atom (1 selected,
 * 0 not), combined in place; string tests go through the interned tables (one test per distinct
 * chain / residue / atom name, then one lookup per atom).
 */
import type { Structure } from './model.ts';
import { MoleculeClass, moleculeClasses } from './selection-classes.ts';
import type { NumberRange, SelectionFlag, SelectionNode } from './selection-parser.ts';

const HYDROGEN = 1;

/** Lazily computed per-structure data shared by the nodes of one evaluation. */
class Context {
  private classes?: Uint8Array;
  constructor(readonly s: Structure) {}
  moleculeClasses(): Uint8Array {
    this.classes ??= moleculeClasses(this.s);
    return this.classes;
  }
}

/** Table over interned strings: exact matches, or case-insensitive ones when nothing matches exactly. */
function nameTable(names: readonly string[], values: readonly string[], caseInsensitive: boolean): Uint8Array {
  const table = new Uint8Array(names.length);
  for (const value of values) {
    const want = value.trim();
    let hit = false;
    if (!caseInsensitive) {
      for (let k = 0; k < names.length; k++) {
        if (names[k]!.trim() === want) {
          table[k] = 1;
          hit = true;
        }
      }
    }
    if (!hit) {
      const upper = want.toUpperCase();
      for (let k = 0; k < names.length; k++) if (names[k]!.trim().toUpperCase() === upper) table[k] = 1;
    }
  }
  return table;
}

function byTable(index: Uint32Array, table: Uint8Array, out: Uint8Array): void {
  for (let i = 0; i < out.length; i++) out[i] = table[index[i]!]!;
}

function byRanges(values: ArrayLike<number> | null, ranges: readonly NumberRange[], out: Uint8Array): void {
  for (let i = 0; i < out.length; i++) {
    const v = values === null ? i : values[i]!;
    let hit = 0;
    for (const r of ranges) {
      if (v >= r.lo && v <= r.hi) {
        hit = 1;
        break;
      }
    }
    out[i] = hit;
  }
}

function byClass(ctx: Context, bit: number, out: Uint8Array): void {
  const c = ctx.moleculeClasses();
  for (let i = 0; i < out.length; i++) out[i] = (c[i]! & bit) !== 0 ? 1 : 0;
}

function flag(ctx: Context, f: SelectionFlag, out: Uint8Array): void {
  const s = ctx.s;
  switch (f) {
    case 'all':
      out.fill(1);
      return;
    case 'none':
      out.fill(0);
      return;
    case 'hetero':
      out.set(s.isHetero.subarray(0, out.length));
      return;
    case 'hydrogen':
      for (let i = 0; i < out.length; i++) out[i] = s.element[i] === HYDROGEN ? 1 : 0;
      return;
    default:
      byClass(ctx, MoleculeClass[f], out);
  }
}

function evaluate(ctx: Context, node: SelectionNode, out: Uint8Array): void {
  const s = ctx.s;
  switch (node.op) {
    case 'flag':
      return flag(ctx, node.flag, out);
    case 'chain':
      return byTable(s.authChainIndex, nameTable(s.authChainIds, node.values, false), out);
    case 'resname':
      return byTable(s.residueNameIndex, nameTable(s.residueNames, node.values, true), out);
    case 'name':
      return byTable(s.atomNameIndex, nameTable(s.atomNames, node.values, false), out);
    case 'element': {
      const table = new Uint8Array(256);
      for (const z of node.values) table[z] = 1;
      for (let i = 0; i < out.length; i++) out[i] = table[s.element[i]!]!;
      return;
    }
    case 'index':
      return byRanges(null, node.ranges, out);
    case 'resid':
      return byRanges(s.residueSeq, node.ranges, out);
    case 'serial':
      return byRanges(s.serial, node.ranges, out);
    case 'not':
      evaluate(ctx, node.arg, out);
      for (let i = 0; i < out.length; i++) out[i] = out[i]! ^ 1;
      return;
    case 'and':
    case 'or': {
      evaluate(ctx, node.args[0], out);
      const other = new Uint8Array(out.length);
      evaluate(ctx, node.args[1], other);
      if (node.op === 'and') for (let i = 0; i < out.length; i++) out[i] = out[i]! & other[i]!;
      else for (let i = 0; i < out.length; i++) out[i] = out[i]! | other[i]!;
      return;
    }
  }
}

/** One byte per atom, 1 where the selection holds. */
export function evaluateSelection(s: Structure, node: SelectionNode): Uint8Array {
  const out = new Uint8Array(s.atomCount);
  evaluate(new Context(s), node, out);
  return out;
}
