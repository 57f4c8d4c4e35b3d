export * from './model.ts';
export { parseStructure, type ParseOptions } from './parse.ts';
export { parsePDB } from './pdb.ts';
export { parseMmCIF } from './mmcif.ts';
export { parseGRO } from './gro.ts';
export { isGzip, formatFromName, formatFromContent } from './sniff.ts';
export {
  elementFromSymbol,
  elementSymbol,
  vdwRadius,
  vdwRadii,
  cpkColor,
  guessElementFromAtomName,
  MAX_ATOMIC_NUMBER,
  DEFAULT_VDW_RADIUS,
  UNKNOWN_COLOR,
} from './elements.ts';
export {
  assemblyAtomCount,
  assemblyOperatorCount,
  assemblyInstances,
  expandAssembly,
  resolveAssembly,
  isAsymmetricUnitId,
  AssemblyTooLargeError,
  type InstanceGroup,
  type ExpandedAssembly,
  type ResolvedAssembly,
} from './assembly.ts';
export {
  residueKind,
  residueKinds,
  colorAtoms,
  blueWhiteRed,
  CHAIN_PALETTE,
  RESIDUE_KIND_COLORS,
  ResidueKind,
  type ColorScheme,
  type ColorAttributes,
  type ResidueKindValue,
} from './color.ts';
export { summarize, boundingBox, type StructureSummary, type AssemblySummary } from './summary.ts';
export { decodeHybrid36 } from './hybrid36.ts';
export { parseOperatorExpression, operatorCombinations } from './operator-expression.ts';
export { composeOperators, identityOperator, isIdentityOperator } from './operators.ts';
export * from './trajectory/index.ts';
export { parsePSF, elementFromMass, type PSFStructure } from './psf.ts';
export * from './selection.ts';
