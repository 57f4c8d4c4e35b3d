/** Structure files under the data roots (see rooted-files.ts for ids, listing and the jail). */
import type { StructureFormat } from '@vizstream/structure';
import { formatOf } from './formats.ts';
import { DEFAULT_LIST_LIMITS, RootedFiles, type ListedFile, type ListLimits } from './rooted-files.ts';

export { DEFAULT_LIST_LIMITS, type ListLimits, type ResolvedFile } from './rooted-files.ts';

export type ListedStructure = ListedFile<StructureFormat>;

export class DataRoots extends RootedFiles<StructureFormat> {
  constructor(roots: readonly string[], limits: ListLimits = DEFAULT_LIST_LIMITS) {
    super(roots, { formatOf }, limits);
  }
}
