/**
 * @vizstream/volume — volumes for streaming: readers (raw, MRC/CCP4, OpenDX, NRRD), the 2×2×2
 * pyramid, bricking, importance, brick messages and the pack layout. Pure TypeScript (no DOM, no
 * Node built-ins). Byte layouts: docs/wire-format.md ("Volumes").
 */
export { VolumeError, DTYPE_SIZE, DTYPES, DEFAULT_MAX_VOXELS, checkDims, valueRangeOf, makeVolume, dtypeOf, isDType, allocate, type Volume, type VolumeData, type VolumeDType, type Vec3, type Affine3x4 } from './model.ts';
export { cellMatrix, cellAffine, orthogonalAffine, volumeAffine, isAxisAligned, applyAffine, type Mat3 } from './cell.ts';
export { decodeSamples, type StoredType } from './samples.ts';
export { isGzip, gunzipChecked, gzipClaimedSize, crc32 } from './gzip.ts';
export { readRaw, rawLayout, rawLayoutFromName, type RawOptions, type RawLayout } from './raw.ts';
export { readMrc, readMrcHeader, type MrcHeader, type MrcOptions } from './mrc.ts';
export { readDx, type DxOptions } from './dx.ts';
export { readNrrd, parseNrrdHeader, type NrrdHeader, type NrrdOptions } from './nrrd.ts';
export { readVolume, volumeExtension, volumeFormatOf, VOLUME_EXTENSIONS_TEXT, type VolumeFormat, type ReadVolumeOptions } from './read.ts';
export { normalize, normalizationRange, type NormalizeBits } from './normalize.ts';
export { buildPyramid, downsample, halfDims, type Pyramid, type Level } from './pyramid.ts';
export { brickLayout, brickRegion, brickOrdinal, extractBrick, allBricks, isBrickSize, type BrickLayout, type LevelLayout, type BrickRegion } from './bricking.ts';
export { brickMeasures, measureBricks, sortByImportance, IMPORTANCE_MEASURES, type BrickImportance, type ImportanceMeasure } from './importance.ts';
export { parseVariant, variantName, checkVariant, DEFAULT_VARIANT, BRICK_SIZES, BRICK_ENCODINGS, type Variant, type BrickEncoding } from './variant.ts';
export { encodeBrickRegion, encodingInfo, checkEncodable, type EncodingInfo } from './encode.ts';
export { volumeMeta, metaJson, importanceDoc, importanceJson, packEntries, brickPath, PACK_FORMAT, PACK_VERSION, type VolumeMeta, type ImportanceDoc, type PackEntry } from './pack.ts';
export { syntheticVolume, fillSyntheticSlab, prng, type SyntheticSpec } from './synthetic.ts';
export { fillTurbulentSlab, turbulentValue, type TurbulentSpec } from './turbulent.ts';
export { AtomDensity, type DensityAtoms, type AtomDensityOptions, type AtomDensityGrid } from './atom-density.ts';
