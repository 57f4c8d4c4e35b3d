/** Which structure a page without (or with a name in) the `structure` parameter opens. */
import type { StructureEntry } from './api.ts';

/** URL parameter → server id: an id as listed, else a listed name (case-insensitive), else as given (pdb:/upload: ids). */
export function resolveStructureParam(param: string, list: StructureEntry[]): string {
  if (list.some((e) => e.id === param)) return param;
  const lower = param.toLowerCase();
  const byName =
    list.find((e) => e.name.toLowerCase() === lower) ??
    list.find((e) => e.name.toLowerCase().replace(/\.gz$/, '').replace(/\.[^.]+$/, '') === lower);
  return byName ? byName.id : param;
}

/** A name containing "crambin" or "1CRN", else the first listed. */
export function pickDefaultStructure(list: StructureEntry[]): string | null {
  const hit = list.find((e) => /crambin|1crn/i.test(e.name) || /crambin|1crn/i.test(e.id));
  return hit?.id ?? list[0]?.id ?? null;
}
