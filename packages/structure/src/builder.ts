/**
 * Accumulates atoms into geometrically grown typed arrays and interns repeated strings; each
 * parser fills one and calls `finish()` to get a `Structure`.
 */
import type { Assembly, Structure, StructureFormat, UnitCell } from './model.ts';

/** Interned string table: each distinct string once, referenced by index. */
export class Interner {
  readonly values: string[] = [];
  private readonly index = new Map<string, number>();
  private lastValue = '';
  private lastIndex = -1;

  get(value: string): number {
    if (value === this.lastValue && this.lastIndex >= 0) return this.lastIndex;
    let i = this.index.get(value);
    if (i === undefined) {
      i = this.values.length;
      this.values.push(value);
      this.index.set(value, i);
    }
    this.lastValue = value;
    this.lastIndex = i;
    return i;
  }

  /**
   * Intern `text[start, end)` without a substring when it repeats the previous value (the common
   * case for residue names and chains in consecutive atoms).
   */
  getRange(text: string, start: number, end: number): number {
    const last = this.lastValue;
    if (this.lastIndex >= 0 && last.length === end - start && text.startsWith(last, start)) return this.lastIndex;
    return this.get(text.slice(start, end));
  }

  has(value: string): boolean {
    return this.index.has(value);
  }
}

const MAX_WARNINGS = 50;

/** Warnings with a cap, so a file with a million blank element columns does not keep a million strings. */
export class Warnings {
  readonly list: string[] = [];
  private dropped = 0;
  add(message: string): void {
    if (this.list.length < MAX_WARNINGS) this.list.push(message);
    else this.dropped++;
  }
  finish(): string[] {
    if (this.dropped > 0) this.list.push(`... and ${this.dropped} more warnings`);
    return this.list;
  }
}

export class StructureBuilder {
  count = 0;
  private cap: number;
  x: Float32Array;
  y: Float32Array;
  z: Float32Array;
  element: Uint8Array;
  atomNameIndex: Uint32Array;
  residueNameIndex: Uint32Array;
  residueSeq: Int32Array;
  insertionCode: Uint8Array;
  altLoc: Uint8Array;
  chainIndex: Uint32Array;
  authChainIndex: Uint32Array;
  serial: Int32Array;
  bFactor: Float32Array;
  occupancy: Float32Array;
  isHetero: Uint8Array;

  readonly atomNames = new Interner();
  readonly residueNames = new Interner();
  readonly chains = new Interner();
  /** Author chains; null when the format has one chain kind only (then = `chains`). */
  readonly authChains: Interner | null;
  readonly warnings = new Warnings();

  constructor(
    readonly name: string,
    readonly format: StructureFormat,
    opts: { capacityHint?: number; separateAuthChains?: boolean } = {},
  ) {
    this.cap = Math.max(64, Math.min(opts.capacityHint ?? 1024, 1 << 24));
    this.authChains = opts.separateAuthChains ? new Interner() : null;
    const n = this.cap;
    this.x = new Float32Array(n);
    this.y = new Float32Array(n);
    this.z = new Float32Array(n);
    this.element = new Uint8Array(n);
    this.atomNameIndex = new Uint32Array(n);
    this.residueNameIndex = new Uint32Array(n);
    this.residueSeq = new Int32Array(n);
    this.insertionCode = new Uint8Array(n);
    this.altLoc = new Uint8Array(n);
    this.chainIndex = new Uint32Array(n);
    this.authChainIndex = opts.separateAuthChains ? new Uint32Array(n) : this.chainIndex;
    this.serial = new Int32Array(n);
    this.bFactor = new Float32Array(n);
    this.occupancy = new Float32Array(n);
    this.isHetero = new Uint8Array(n);
  }

  /** Reserve the next atom slot and return its index; every array is then written at that index. */
  next(): number {
    if (this.count === this.cap) this.grow();
    return this.count++;
  }

  private grow(): void {
    const n = this.cap * 2;
    const g = <T extends Float32Array | Uint8Array | Uint32Array | Int32Array>(a: T): T => {
      const b = new (a.constructor as new (n: number) => T)(n);
      b.set(a);
      return b;
    };
    this.x = g(this.x);
    this.y = g(this.y);
    this.z = g(this.z);
    this.element = g(this.element);
    this.atomNameIndex = g(this.atomNameIndex);
    this.residueNameIndex = g(this.residueNameIndex);
    this.residueSeq = g(this.residueSeq);
    this.insertionCode = g(this.insertionCode);
    this.altLoc = g(this.altLoc);
    const shared = this.authChainIndex === this.chainIndex;
    this.chainIndex = g(this.chainIndex);
    this.authChainIndex = shared ? this.chainIndex : g(this.authChainIndex);
    this.serial = g(this.serial);
    this.bFactor = g(this.bFactor);
    this.occupancy = g(this.occupancy);
    this.isHetero = g(this.isHetero);
    this.cap = n;
  }

  finish(extra: { modelCount: number; cell: UnitCell | null; assemblies: Assembly[] }): Structure {
    const n = this.count;
    const cut = <T extends Float32Array | Uint8Array | Uint32Array | Int32Array>(a: T): T =>
      (a.length === n ? a : a.slice(0, n)) as T;
    const chainIndex = cut(this.chainIndex);
    const authChainIndex = this.authChainIndex === this.chainIndex ? chainIndex : cut(this.authChainIndex);
    const residueSeq = cut(this.residueSeq);
    const insertionCode = cut(this.insertionCode);
    let residues = 0;
    for (let i = 0; i < n; i++) {
      if (
        i === 0 ||
        authChainIndex[i] !== authChainIndex[i - 1] ||
        residueSeq[i] !== residueSeq[i - 1] ||
        insertionCode[i] !== insertionCode[i - 1]
      )
        residues++;
    }
    const chainIds = this.chains.values;
    const authChainIds = this.authChains ? this.authChains.values : chainIds;
    return {
      name: this.name,
      format: this.format,
      modelCount: Math.max(1, extra.modelCount),
      atomCount: n,
      x: cut(this.x),
      y: cut(this.y),
      z: cut(this.z),
      element: cut(this.element),
      atomNameIndex: cut(this.atomNameIndex),
      atomNames: this.atomNames.values,
      residueNameIndex: cut(this.residueNameIndex),
      residueNames: this.residueNames.values,
      residueSeq,
      insertionCode,
      altLoc: cut(this.altLoc),
      chainIndex,
      chainIds,
      authChainIndex,
      authChainIds,
      serial: cut(this.serial),
      bFactor: cut(this.bFactor),
      occupancy: cut(this.occupancy),
      isHetero: cut(this.isHetero),
      residueCount: residues,
      chainCount: authChainIds.length,
      cell: extra.cell,
      assemblies: extra.assemblies,
      warnings: this.warnings.finish(),
    };
  }
}

/** True for the 1 Å cubic P 1 cell that EM/NMR entries write in place of a real cell. */
export function isPlaceholderCell(c: UnitCell): boolean {
  return c.a === 1 && c.b === 1 && c.c === 1 && c.alpha === 90 && c.beta === 90 && c.gamma === 90;
}
