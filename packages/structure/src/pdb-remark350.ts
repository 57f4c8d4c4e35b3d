/**
 * REMARK 350 (biological assemblies) of a PDB file:
 *
 *   REMARK 350 BIOMOLECULE: 1
 *   REMARK 350 APPLY THE FOLLOWING TO CHAINS: A, B, C,
 *   REMARK 350                    AND CHAINS: D, E
 *   REMARK 350   BIOMT1   1  1.000000  0.000000  0.000000        0.00000
 *   REMARK 350   BIOMT2   1  0.000000  1.000000  0.000000        0.00000
 *   REMARK 350   BIOMT3   1  0.000000  0.000000  1.000000        0.00000
 *
 * Each "APPLY THE FOLLOWING" starts a generator; the BIOMT rows after it are its operators.
 */
import type { Warnings } from './builder.ts';
import { StructureParseError, type Assembly, type AssemblyGenerator, type Operator } from './model.ts';

/** Upper bound on operators in one file (1M4X has 1680); beyond it the file is taken as broken. */
const MAX_BIOMT = 100_000;

export class Remark350Reader {
  private readonly assemblies: Assembly[] = [];
  private current: Assembly | null = null;
  private generator: (AssemblyGenerator & { allChains?: boolean }) | null = null;
  /** Operator being read (rows 1..3) and the row expected next. */
  private op: Operator | null = null;
  private opId = '';
  private opRow = 0;
  private opLine = 0;
  private total = 0;

  constructor(
    private readonly file: string,
    private readonly warnings: Warnings,
  ) {}

  /** `rest` is the line after "REMARK 350". */
  line(rest: string, lineNo: number): void {
    const t = rest.trim();
    if (t.length === 0) return;
    if (t.startsWith('BIOMOLECULE:')) {
      this.checkNoOpenOperator(lineNo);
      const id = t.slice(12).trim();
      if (id.length === 0) throw new StructureParseError(this.file, lineNo, 'REMARK 350 BIOMOLECULE: without an id');
      this.current = { id, details: '', generators: [] };
      this.assemblies.push(this.current);
      this.generator = null;
      return;
    }
    const apply = t.match(/^APPLY THE FOLLOWING TO CHAINS:(.*)$/);
    if (apply) {
      this.checkNoOpenOperator(lineNo);
      const a = this.assembly(lineNo);
      this.generator = { chains: splitChains(apply[1]!), operators: [], operatorIds: [] };
      a.generators.push(this.generator);
      return;
    }
    const more = t.match(/^AND CHAINS:(.*)$/);
    if (more) {
      if (!this.generator || this.generator.operators.length > 0)
        throw new StructureParseError(this.file, lineNo, 'REMARK 350 "AND CHAINS:" without a preceding "APPLY THE FOLLOWING TO CHAINS:"');
      for (const c of splitChains(more[1]!)) if (!this.generator.chains.includes(c)) this.generator.chains.push(c);
      return;
    }
    if (t.startsWith('BIOMT')) {
      this.biomt(t, lineNo);
      return;
    }
    if (t.startsWith('AUTHOR DETERMINED') || t.startsWith('SOFTWARE DETERMINED')) {
      const a = this.current;
      if (a && a.details.length === 0) a.details = t.startsWith('AUTHOR') ? 'author_defined_assembly' : 'software_defined_assembly';
      else if (a && !a.details.includes(t.startsWith('AUTHOR') ? 'author' : 'software'))
        a.details = 'author_and_software_defined_assembly';
    }
  }

  private assembly(lineNo: number): Assembly {
    if (!this.current) {
      this.warnings.add(`line ${lineNo}: REMARK 350 without BIOMOLECULE:, taken as biomolecule 1`);
      this.current = { id: '1', details: '', generators: [] };
      this.assemblies.push(this.current);
    }
    return this.current;
  }

  private biomt(t: string, lineNo: number): void {
    const parts = t.split(/\s+/);
    const row = Number(parts[0]!.slice(5));
    if (!(row === 1 || row === 2 || row === 3) || parts.length < 6)
      throw new StructureParseError(this.file, lineNo, `expected "BIOMTn serial m1 m2 m3 t" in REMARK 350, got ${JSON.stringify(t.slice(0, 60))}`);
    const id = parts[1]!;
    const v = parts.slice(2, 6).map(Number);
    if (!v.every(Number.isFinite))
      throw new StructureParseError(this.file, lineNo, `expected four numbers after BIOMT${row} ${id}, got ${JSON.stringify(parts.slice(2, 6).join(' '))}`);
    if (row === 1) {
      this.checkNoOpenOperator(lineNo);
      if (++this.total > MAX_BIOMT) throw new StructureParseError(this.file, lineNo, `more than ${MAX_BIOMT} BIOMT operators`);
      this.op = new Float64Array(12);
      this.opId = id;
      this.opLine = lineNo;
    } else if (!this.op || this.opRow !== row - 1 || this.opId !== id) {
      throw new StructureParseError(
        this.file,
        lineNo,
        this.op ? `expected BIOMT${this.opRow + 1} ${this.opId}, got BIOMT${row} ${id}` : `BIOMT${row} ${id} without its BIOMT1 row`,
      );
    }
    const m = this.op!;
    for (let c = 0; c < 4; c++) m[(row - 1) * 4 + c] = v[c]!;
    this.opRow = row;
    if (row === 3) {
      let g = this.generator;
      if (!g) {
        const a = this.assembly(lineNo);
        this.warnings.add(`line ${lineNo}: BIOMT without "APPLY THE FOLLOWING TO CHAINS:", applied to all chains`);
        g = this.generator = { chains: [], operators: [], operatorIds: [], allChains: true };
        a.generators.push(g);
      }
      g.operators.push(m);
      g.operatorIds.push(this.opId);
      this.op = null;
      this.opRow = 0;
    }
  }

  private checkNoOpenOperator(lineNo: number): void {
    if (this.op)
      throw new StructureParseError(this.file, lineNo, `BIOMT operator ${this.opId} (line ${this.opLine}) is incomplete: expected BIOMT${this.opRow + 1}`);
  }

  /** Assemblies with at least one operator; generators without chains get every chain. */
  finish(allChains: string[], lastLine: number): Assembly[] {
    this.checkNoOpenOperator(lastLine);
    for (const a of this.assemblies) {
      for (const g of a.generators as (AssemblyGenerator & { allChains?: boolean })[]) {
        if (g.allChains) {
          g.chains = [...allChains];
          delete g.allChains;
        }
      }
      a.generators = a.generators.filter((g) => g.operators.length > 0);
    }
    return this.assemblies.filter((a) => a.generators.length > 0);
  }
}

function splitChains(s: string): string[] {
  const out: string[] = [];
  for (const c of s.split(/[\s,]+/)) if (c.length > 0 && !out.includes(c)) out.push(c);
  return out;
}
