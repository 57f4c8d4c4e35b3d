/**
 * Volume files under the data roots (the same roots, ids and jail as structures; see
 * ../rooted-files.ts). A file is a volume when its name has a volume extension
 * (`volumeExtension` of @vizstream/volume: .raw .mrc .map .ccp4 .dx .nrrd, each optionally .gz, and .nhdr).
 * Resolution also returns the root, since detached NRRD data must stay inside it.
 */
import { volumeFormatOf, type VolumeFormat } from '@vizstream/volume';
import { DEFAULT_LIST_LIMITS, RootedFiles, type ListedFile, type ListLimits, type ResolvedFile } from '../rooted-files.ts';

export type ListedVolume = ListedFile<VolumeFormat>;
export type ResolvedVolume = ResolvedFile;

export class VolumeRoots extends RootedFiles<VolumeFormat> {
  constructor(roots: readonly string[], limits: ListLimits = DEFAULT_LIST_LIMITS) {
    super(roots, { formatOf: volumeFormatOf }, limits);
  }
}
