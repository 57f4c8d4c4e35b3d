/**
 * mmCIF (PDBx) reader: atom_site streamed into a `StructureBuilder`; assemblies from
 * pdbx_struct_assembly / _gen / pdbx_struct_oper_list; cell and symmetry.
 *
 * Chains: `chainIds`/`chainIndex` hold label_asym_id (what asym_id_list refers to, so assemblies
 * select exactly the listed atoms); `authChainIds`/`authChainIndex` hold auth_asym_id. Residue
 * numbers are auth_seq_id (label_seq_id when the author number is absent), names label_atom_id /
 * label_comp_id (auth_* when the label column is absent).
 */
import { StructureBuilder, isPlaceholderCell } from './builder.ts';
import { readCifBlock, type CifRowSink, type CifTable } from './cif-reader.ts';
import { VALUE_INAPPLICABLE, VALUE_UNKNOWN, type CifValueRef } from './cif-tokenizer.ts';
import { elementFromSymbol, guessElementFromAtomName } from './elements.ts';
import {
  StructureParseError,
  type Assembly,
  type AssemblyGenerator,
  type Operator,
  type Structure,
  type UnitCell,
} from './model.ts';
import { OperatorExpressionError, operatorCombinations, parseOperatorExpression } from './operator-expression.ts';
import { composeOperators } from './operators.ts';
import { excerpt, parseInteger, parseNumber } from './text.ts';

// Slots of the atom_site columns we read.
const S_X = 0;
const S_Y = 1;
const S_Z = 2;
const S_TYPE = 3;
const S_LABEL_ATOM = 4;
const S_AUTH_ATOM = 5;
const S_LABEL_COMP = 6;
const S_AUTH_COMP = 7;
const S_LABEL_ASYM = 8;
const S_AUTH_ASYM = 9;
const S_AUTH_SEQ = 10;
const S_LABEL_SEQ = 11;
const S_INS = 12;
const S_ALT = 13;
const S_B = 14;
const S_OCC = 15;
const S_GROUP = 16;
const S_MODEL = 17;
const S_ID = 18;
const N_SLOTS = 19;

const COLUMN_SLOTS: Record<string, number> = {
  cartn_x: S_X,
  cartn_y: S_Y,
  cartn_z: S_Z,
  type_symbol: S_TYPE,
  label_atom_id: S_LABEL_ATOM,
  auth_atom_id: S_AUTH_ATOM,
  label_comp_id: S_LABEL_COMP,
  auth_comp_id: S_AUTH_COMP,
  label_asym_id: S_LABEL_ASYM,
  auth_asym_id: S_AUTH_ASYM,
  auth_seq_id: S_AUTH_SEQ,
  label_seq_id: S_LABEL_SEQ,
  pdbx_pdb_ins_code: S_INS,
  label_alt_id: S_ALT,
  b_iso_or_equiv: S_B,
  occupancy: S_OCC,
  group_pdb: S_GROUP,
  pdbx_pdb_model_num: S_MODEL,
  id: S_ID,
};

/** Column names as the PDBx dictionary spells them, for messages. */
const SLOT_NAMES: Record<number, string> = Object.fromEntries(
  [
    'Cartn_x', 'Cartn_y', 'Cartn_z', 'type_symbol', 'label_atom_id', 'auth_atom_id', 'label_comp_id', 'auth_comp_id',
    'label_asym_id', 'auth_asym_id', 'auth_seq_id', 'label_seq_id', 'pdbx_PDB_ins_code', 'label_alt_id',
    'B_iso_or_equiv', 'occupancy', 'group_PDB', 'pdbx_PDB_model_num', 'id',
  ].map((name) => [COLUMN_SLOTS[name.toLowerCase()]!, name]),
);

/** Streams atom_site rows into the builder, first model only. */
class AtomSiteSink implements CifRowSink {
  private slotOfColumn = new Int16Array(0);
  private readonly present = new Uint8Array(N_SLOTS);
  private readonly start = new Int32Array(N_SLOTS);
  private readonly end = new Int32Array(N_SLOTS);
  private readonly kind = new Uint8Array(N_SLOTS);
  private firstModel = Number.NaN;
  readonly models = new Set<number>();
  rows = 0;
  private readonly elementCache = new Map<string, number>();
  private guessed = 0;

  constructor(
    private readonly text: string,
    private readonly b: StructureBuilder,
  ) {}

  begin(fields: string[], line: number): void {
    this.slotOfColumn = new Int16Array(fields.length).fill(-1);
    this.present.fill(0);
    fields.forEach((f, i) => {
      const slot = COLUMN_SLOTS[f];
      if (slot !== undefined) {
        this.slotOfColumn[i] = slot;
        this.present[slot] = 1;
      }
    });
    for (const s of [S_X, S_Y, S_Z])
      if (!this.present[s])
        throw new StructureParseError(this.b.name, line, `_atom_site lacks the column _atom_site.${SLOT_NAMES[s]}`);
  }

  cell(column: number, v: CifValueRef): void {
    const slot = this.slotOfColumn[column]!;
    if (slot < 0) return;
    this.start[slot] = v.start;
    this.end[slot] = v.end;
    this.kind[slot] = v.kind;
  }

  private isNull(slot: number): boolean {
    const k = this.kind[slot]!;
    return !this.present[slot] || k === VALUE_UNKNOWN || k === VALUE_INAPPLICABLE;
  }

  private num(slot: number): number {
    return this.isNull(slot) ? Number.NaN : parseNumber(this.text, this.start[slot]!, this.end[slot]!);
  }

  private coordinate(slot: number, line: number): number {
    const v = this.num(slot);
    if (!Number.isFinite(v)) {
      const got = this.text.slice(this.start[slot]!, this.end[slot]!);
      throw new StructureParseError(this.b.name, line, `expected a number for _atom_site.${SLOT_NAMES[slot]}, got ${excerpt(got)}`);
    }
    return v;
  }

  /** Slot `a` when present and not null, else `b` (or -1). */
  private pick(a: number, b: number): number {
    if (!this.isNull(a)) return a;
    if (!this.isNull(b)) return b;
    return -1;
  }

  endRow(line: number): void {
    this.rows++;
    const t = this.text;
    if (!this.isNull(S_MODEL)) {
      const m = parseInteger(t, this.start[S_MODEL]!, this.end[S_MODEL]!);
      if (Number.isNaN(m)) throw new StructureParseError(this.b.name, line, 'expected an integer for _atom_site.pdbx_PDB_model_num');
      if (!this.models.has(m)) this.models.add(m);
      if (Number.isNaN(this.firstModel)) this.firstModel = m;
      else if (m !== this.firstModel) return;
    }
    const b = this.b;
    const x = this.coordinate(S_X, line);
    const y = this.coordinate(S_Y, line);
    const z = this.coordinate(S_Z, line);
    const i = b.next();
    b.x[i] = x;
    b.y[i] = y;
    b.z[i] = z;

    const nameSlot = this.pick(S_LABEL_ATOM, S_AUTH_ATOM);
    const compSlot = this.pick(S_LABEL_COMP, S_AUTH_COMP);
    const atomName = nameSlot < 0 ? '' : t.slice(this.start[nameSlot]!, this.end[nameSlot]!);
    b.atomNameIndex[i] = b.atomNames.get(atomName);
    b.residueNameIndex[i] = compSlot < 0 ? b.residueNames.get('') : b.residueNames.getRange(t, this.start[compSlot]!, this.end[compSlot]!);

    const labelAsym = this.pick(S_LABEL_ASYM, S_AUTH_ASYM);
    const authAsym = this.pick(S_AUTH_ASYM, S_LABEL_ASYM);
    b.chainIndex[i] = labelAsym < 0 ? b.chains.get('') : b.chains.getRange(t, this.start[labelAsym]!, this.end[labelAsym]!);
    const auth = b.authChains!;
    b.authChainIndex[i] = authAsym < 0 ? auth.get('') : auth.getRange(t, this.start[authAsym]!, this.end[authAsym]!);

    const seqSlot = this.pick(S_AUTH_SEQ, S_LABEL_SEQ);
    let seq = 0;
    if (seqSlot >= 0) {
      seq = parseInteger(t, this.start[seqSlot]!, this.end[seqSlot]!);
      if (Number.isNaN(seq)) {
        b.warnings.add(`line ${line}: residue number ${excerpt(t.slice(this.start[seqSlot]!, this.end[seqSlot]!))} is not an integer, using 0`);
        seq = 0;
      }
    }
    b.residueSeq[i] = seq;
    b.insertionCode[i] = this.isNull(S_INS) ? 0 : t.charCodeAt(this.start[S_INS]!);
    b.altLoc[i] = this.isNull(S_ALT) ? 0 : t.charCodeAt(this.start[S_ALT]!);

    const bf = this.num(S_B);
    b.bFactor[i] = Number.isNaN(bf) ? 0 : bf;
    const occ = this.num(S_OCC);
    b.occupancy[i] = Number.isNaN(occ) ? 1 : occ;
    if (!this.isNull(S_B) && Number.isNaN(bf)) b.warnings.add(`line ${line}: B_iso_or_equiv is not a number, using 0`);
    if (!this.isNull(S_OCC) && Number.isNaN(occ)) b.warnings.add(`line ${line}: occupancy is not a number, using 1`);

    b.isHetero[i] = !this.isNull(S_GROUP) && t.startsWith('HETATM', this.start[S_GROUP]!) ? 1 : 0;
    const serial = this.isNull(S_ID) ? -1 : parseInteger(t, this.start[S_ID]!, this.end[S_ID]!);
    b.serial[i] = Number.isNaN(serial) || serial > 0x7fffffff ? -1 : serial;

    let el = 0;
    if (!this.isNull(S_TYPE)) {
      const sym = t.slice(this.start[S_TYPE]!, this.end[S_TYPE]!);
      let cached = this.elementCache.get(sym);
      if (cached === undefined) {
        cached = elementFromSymbol(sym);
        this.elementCache.set(sym, cached);
      }
      el = cached;
    }
    if (el === 0) {
      const res = b.residueNames.values[b.residueNameIndex[i]!]!;
      el = guessElementFromAtomName(atomName, res);
      if (this.guessed++ === 0 || this.present[S_TYPE])
        b.warnings.add(`line ${line}: no usable type_symbol, guessed ${el === 0 ? 'unknown' : `element ${el}`} from atom name ${excerpt(atomName)}`);
    }
    b.element[i] = el;
  }
}

function matrixFromRow(t: CifTable, row: number, file: string): Operator {
  const m = new Float64Array(12);
  for (let r = 1; r <= 3; r++) {
    for (let c = 1; c <= 4; c++) {
      const field = c === 4 ? `vector[${r}]` : `matrix[${r}][${c}]`;
      const col = t.column(field);
      if (col < 0) throw new StructureParseError(file, t.line, `_pdbx_struct_oper_list lacks ${field}`);
      const s = t.get(row, col);
      const v = s === null ? Number.NaN : Number(s);
      if (s === null || s.trim() === '' || !Number.isFinite(v))
        throw new StructureParseError(file, t.rowLine(row), `expected a number for _pdbx_struct_oper_list.${field}, got ${excerpt(s ?? '?')}`);
      m[(r - 1) * 4 + (c - 1)] = v;
    }
  }
  return m;
}

function readAssemblies(tables: Map<string, CifTable>, file: string): Assembly[] {
  const gen = tables.get('pdbx_struct_assembly_gen');
  if (!gen) return [];
  const opers = new Map<string, Operator>();
  const operTable = tables.get('pdbx_struct_oper_list');
  if (operTable) {
    const idCol = operTable.column('id');
    if (idCol < 0) throw new StructureParseError(file, operTable.line, '_pdbx_struct_oper_list lacks id');
    for (let r = 0; r < operTable.rowCount; r++) {
      const id = operTable.get(r, idCol);
      if (id === null) throw new StructureParseError(file, operTable.rowLine(r), '_pdbx_struct_oper_list.id is missing');
      opers.set(id, matrixFromRow(operTable, r, file));
    }
  }

  const byId = new Map<string, Assembly>();
  const assemblyTable = tables.get('pdbx_struct_assembly');
  if (assemblyTable) {
    for (let r = 0; r < assemblyTable.rowCount; r++) {
      const id = assemblyTable.value(r, 'id');
      if (id === null) continue;
      byId.set(id, { id, details: assemblyTable.value(r, 'details') ?? '', generators: [] });
    }
  }

  const aCol = gen.column('assembly_id');
  const eCol = gen.column('oper_expression');
  const lCol = gen.column('asym_id_list');
  if (aCol < 0 || eCol < 0 || lCol < 0)
    throw new StructureParseError(file, gen.line, '_pdbx_struct_assembly_gen needs assembly_id, oper_expression and asym_id_list');
  for (let r = 0; r < gen.rowCount; r++) {
    const line = gen.rowLine(r);
    const id = gen.get(r, aCol);
    const expr = gen.get(r, eCol);
    const list = gen.get(r, lCol);
    if (id === null || expr === null || list === null)
      throw new StructureParseError(file, line, '_pdbx_struct_assembly_gen row with a missing assembly_id, oper_expression or asym_id_list');
    let combos: string[][];
    try {
      combos = operatorCombinations(parseOperatorExpression(expr));
    } catch (e) {
      if (e instanceof OperatorExpressionError) throw new StructureParseError(file, line, e.message);
      throw e;
    }
    const operators: Operator[] = [];
    const operatorIds: string[] = [];
    for (const combo of combos) {
      let m: Operator | undefined;
      for (const oid of combo) {
        const o = opers.get(oid);
        if (!o) throw new StructureParseError(file, line, `operator "${oid}" of expression "${expr}" is not in _pdbx_struct_oper_list`);
        m = m ? composeOperators(m, o) : o;
      }
      operators.push(m!);
      operatorIds.push(combo.join('x'));
    }
    const chains = [...new Set(list.split(',').map((c) => c.trim()).filter((c) => c.length > 0))];
    let a = byId.get(id);
    if (!a) {
      a = { id, details: '', generators: [] };
      byId.set(id, a);
    }
    const g: AssemblyGenerator = { chains, operators, operatorIds };
    a.generators.push(g);
  }
  return [...byId.values()].filter((a) => a.generators.length > 0);
}

function cifNumber(s: string | null): number {
  if (s === null) return Number.NaN;
  // Tolerate a standard uncertainty suffix: "40.960(5)".
  const t = s.replace(/\(\d+\)$/, '');
  return parseNumber(t, 0, t.length);
}

function readCell(tables: Map<string, CifTable>): UnitCell | null {
  const cell = tables.get('cell');
  if (!cell) return null;
  const c: UnitCell = {
    a: cifNumber(cell.value(0, 'length_a')),
    b: cifNumber(cell.value(0, 'length_b')),
    c: cifNumber(cell.value(0, 'length_c')),
    alpha: cifNumber(cell.value(0, 'angle_alpha')),
    beta: cifNumber(cell.value(0, 'angle_beta')),
    gamma: cifNumber(cell.value(0, 'angle_gamma')),
    spaceGroup:
      tables.get('symmetry')?.value(0, 'space_group_name_h-m') ?? tables.get('space_group')?.value(0, 'name_h-m_alt') ?? '',
  };
  if (![c.a, c.b, c.c, c.alpha, c.beta, c.gamma].every(Number.isFinite)) return null;
  return isPlaceholderCell(c) ? null : c;
}

export function parseMmCIF(text: string, fileName: string): Structure {
  const b = new StructureBuilder(fileName, 'mmcif', {
    capacityHint: Math.ceil(text.length / 110),
    separateAuthChains: true,
  });
  const sink = new AtomSiteSink(text, b);
  const block = readCifBlock(text, fileName, {
    sinks: new Map([['atom_site', sink]]),
    keep: new Set(['pdbx_struct_assembly', 'pdbx_struct_assembly_gen', 'pdbx_struct_oper_list', 'cell', 'symmetry', 'space_group']),
  });
  if (!block.seen.has('atom_site')) {
    const lines = text.length === 0 ? 0 : text.split('\n').length;
    throw new StructureParseError(fileName, lines, 'no _atom_site category (expected an mmCIF coordinate file)');
  }
  if (b.count === 0) throw new StructureParseError(fileName, 0, '_atom_site has no atoms');
  const assemblies = readAssemblies(block.tables, fileName);
  const cell = readCell(block.tables);
  return b.finish({ modelCount: sink.models.size, cell, assemblies });
}
