/**
 * The in-memory molecular model: struct of arrays, one typed array per attribute, no object per
 * atom. Strings that repeat (atom names, residue names, chain ids) are interned into small tables
 * and referenced by index, so a 16-million-atom assembly never creates 16 million strings.
 *
 * Only the atoms of the first model are stored here; further models of a multi-model file are
 * counted in `modelCount` (trajectory readers read them frame by frame).
 */
export type StructureFormat = 'pdb' | 'mmcif' | 'gro' | 'psf';

/** A 3×4 affine operator, row-major: [r00 r01 r02 t0, r10 r11 r12 t1, r20 r21 r22 t2]. */
export type Operator = Float64Array;

/** One generator of a biological assembly: these operators applied to the atoms of these chains. */
export interface AssemblyGenerator {
  /**
   * Chain ids as they appear in `Structure.chainIds`: the PDB chain column (REMARK 350 lists author
   * chains) or the mmCIF label_asym_id (pdbx_struct_assembly_gen.asym_id_list lists label chains).
   */
  chains: string[];
  /** Operators in the order they are applied; for a product expression `(1-5)(6)` each entry is already the composed operator. */
  operators: Operator[];
  /** Operator ids as written in the file (e.g. "1", "X0", "1x6"), same order as `operators`. */
  operatorIds: string[];
}

export interface Assembly {
  /** Assembly id as written in the file ("1", "2", ...). */
  id: string;
  /** Free-text details (e.g. "author_and_software_defined_assembly"), may be empty. */
  details: string;
  generators: AssemblyGenerator[];
}

export interface UnitCell {
  a: number;
  b: number;
  c: number;
  alpha: number;
  beta: number;
  gamma: number;
  spaceGroup: string;
}

export interface Structure {
  /** File name (or PDB id) the structure came from; used in error messages and the UI. */
  name: string;
  format: StructureFormat;
  /** Number of models (MODEL records / distinct pdbx_PDB_model_num / GRO frames); at least 1. */
  modelCount: number;
  /** Atoms of the first model, every alternate location counted. */
  atomCount: number;

  /** Cartesian coordinates in ångström (GRO nm are converted to Å). */
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;

  /** Atomic number (0 = unknown, see elements.ts). */
  element: Uint8Array;
  /** Index into `atomNames`. */
  atomNameIndex: Uint32Array;
  atomNames: string[];
  /** Index into `residueNames`. */
  residueNameIndex: Uint32Array;
  residueNames: string[];
  /** Author residue sequence number. */
  residueSeq: Int32Array;
  /** Insertion code as a char code, 0 when blank. */
  insertionCode: Uint8Array;
  /** Alternate location indicator as a char code, 0 when blank. */
  altLoc: Uint8Array;
  /**
   * Index into `chainIds`. The chain the assemblies refer to: for PDB and GRO the chain column
   * (GRO has none: one chain ""), for mmCIF the label_asym_id, so that every ligand and water
   * block has its own chain and `pdbx_struct_assembly_gen.asym_id_list` selects atoms exactly.
   */
  chainIndex: Uint32Array;
  chainIds: string[];
  /**
   * Index into `authChainIds`: the author chain (PDB chain column, mmCIF auth_asym_id), the one a
   * user calls "chain A". For PDB and GRO these are the same arrays as `chainIndex`/`chainIds`.
   */
  authChainIndex: Uint32Array;
  authChainIds: string[];
  /** Atom serial number as written (hybrid-36 decoded; overflow past 99999 tolerated: -1 when unreadable). */
  serial: Int32Array;
  bFactor: Float32Array;
  occupancy: Float32Array;
  /** 1 for HETATM records (and mmCIF group_PDB HETATM), else 0. */
  isHetero: Uint8Array;

  /**
   * Number of residues (author chain, seq, insertion code) in the first model, counted as changes
   * of that key from one atom to the next (so alternate locations do not add residues).
   */
  residueCount: number;
  /** Number of distinct author chains in the first model (`authChainIds.length`). */
  chainCount: number;

  /**
   * Unit cell (PDB CRYST1, mmCIF cell/symmetry, GRO box converted to lengths/angles in Å). null when
   * absent, and for the 1 Å cubic "P 1" placeholder that EM and NMR entries write.
   */
  cell: UnitCell | null;
  assemblies: Assembly[];
  /** Non-fatal observations (e.g. "line 120: element column blank, guessed C from atom name"). */
  warnings: string[];
}

/** Raised for malformed or truncated input; `line` is 1-based (0 when not applicable). */
export class StructureParseError extends Error {
  readonly file: string;
  readonly line: number;
  constructor(file: string, line: number, what: string) {
    super(line > 0 ? `${file}:${line}: ${what}` : `${file}: ${what}`);
    this.name = 'StructureParseError';
    this.file = file;
    this.line = line;
  }
}
