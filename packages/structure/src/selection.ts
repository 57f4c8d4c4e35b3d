/**
 * Atom selections: `chain A+B and not water`, `ligand`, `resname ATP+ADP or (protein and resid 5-20)`.
 * Syntax and the molecule-class rules: packages/structure/README.md ("Selections").
 *
 *   selectionMask(s, text)    -> Uint8Array, 1 per selected atom
 *   selectAtoms(s, text)      -> Uint32Array of atom indices, ascending
 *   parseSelection(text)      -> the tree (throws SelectionError with position and what was expected)
 *
 * An empty result is not an error here: callers decide (the surface route answers 422).
 */
import type { Structure } from './model.ts';
import { evaluateSelection } from './selection-eval.ts';
import { parseSelection, type SelectionNode } from './selection-parser.ts';

export { SelectionError } from './selection-error.ts';
export { parseSelection, SELECTION_FLAGS, SELECTION_VALUE_KEYWORDS } from './selection-parser.ts';
export type { SelectionNode, SelectionFlag, SelectionValueKeyword, NumberRange } from './selection-parser.ts';
export { evaluateSelection } from './selection-eval.ts';
export { moleculeClasses, residueStarts, MoleculeClass } from './selection-classes.ts';

/** 1 per selected atom; `selection` is a string or an already parsed tree. */
export function selectionMask(s: Structure, selection: string | SelectionNode): Uint8Array {
  return evaluateSelection(s, typeof selection === 'string' ? parseSelection(selection) : selection);
}

/** Indices of the set bytes of a mask, ascending. */
export function maskToIndices(mask: Uint8Array): Uint32Array {
  let n = 0;
  for (let i = 0; i < mask.length; i++) n += mask[i]! !== 0 ? 1 : 0;
  const out = new Uint32Array(n);
  for (let i = 0, k = 0; i < mask.length; i++) if (mask[i] !== 0) out[k++] = i;
  return out;
}

/** Atom indices (ascending) matching `selection`. */
export function selectAtoms(s: Structure, selection: string | SelectionNode): Uint32Array {
  return maskToIndices(selectionMask(s, selection));
}
