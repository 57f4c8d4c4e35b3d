/**
 * The control panel: structure list, PDB-id box, file picker, assembly / colour / renderer
 * selects, preprocessing toggle, fit and spin buttons. It only reflects the view and reports the
 * user's intent through callbacks; the app decides what happens.
 */
import type { RendererKind } from '@vizstream/render';
import type { StructureEntry } from './api.ts';
import { byId, formatBytes } from './dom.ts';
import {
  isColorScheme,
  isPreprocess,
  isRenderer,
  parseAssembly,
  pdbIdToStructure,
  type AssemblyId,
  type ColorScheme,
  type Preprocess,
  type ViewParams,
} from './view-state.ts';

export interface ControlHandlers {
  structure(id: string): void;
  pdbId(structure: string): void;
  file(file: File): void;
  assembly(a: AssemblyId): void;
  color(c: ColorScheme): void;
  renderer(r: RendererKind): void;
  pre(p: Preprocess): void;
  fit(): void;
  spin(on: boolean): void;
  /** Invalid input the controls caught themselves (e.g. a malformed PDB id). */
  invalid(message: string): void;
}

export class Controls {
  private readonly structureSelect = byId<HTMLSelectElement>('structure-select');
  private readonly pdbForm = byId<HTMLFormElement>('pdb-form');
  private readonly pdbInput = byId<HTMLInputElement>('pdb-input');
  private readonly fileInput = byId<HTMLInputElement>('file-input');
  private readonly assemblySelect = byId<HTMLSelectElement>('assembly-select');
  private readonly colorSelect = byId<HTMLSelectElement>('color-select');
  private readonly rendererSelect = byId<HTMLSelectElement>('renderer-select');
  private readonly fitButton = byId<HTMLButtonElement>('fit-button');
  private readonly spinButton = byId<HTMLButtonElement>('spin-button');
  private readonly preRadios = [...document.querySelectorAll<HTMLInputElement>('input[name="pre"]')];
  private entries: StructureEntry[] = [];
  /** Names of structures that are not in the server list (uploads, PDB ids). */
  private readonly extraNames = new Map<string, string>();

  constructor(h: ControlHandlers) {
    this.structureSelect.addEventListener('change', () => {
      if (this.structureSelect.value) h.structure(this.structureSelect.value);
    });
    this.pdbForm.addEventListener('submit', (e) => {
      e.preventDefault();
      const id = pdbIdToStructure(this.pdbInput.value);
      if (!id) {
        h.invalid(`"${this.pdbInput.value.trim()}" is not a PDB id (four characters, starting with a digit, e.g. 1CRN)`);
        return;
      }
      h.pdbId(id);
    });
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      this.fileInput.value = '';
      if (f) h.file(f);
    });
    this.assemblySelect.addEventListener('change', () => {
      const a = parseAssembly(this.assemblySelect.value);
      if (a) h.assembly(a);
    });
    this.colorSelect.addEventListener('change', () => {
      const c = this.colorSelect.value;
      if (isColorScheme(c)) h.color(c);
    });
    this.rendererSelect.addEventListener('change', () => {
      const r = this.rendererSelect.value;
      if (isRenderer(r)) h.renderer(r);
    });
    for (const r of this.preRadios) {
      r.addEventListener('change', () => {
        if (r.checked && isPreprocess(r.value)) h.pre(r.value);
      });
    }
    this.fitButton.addEventListener('click', () => h.fit());
    this.spinButton.addEventListener('click', () => h.spin(this.spinButton.getAttribute('aria-pressed') !== 'true'));
  }

  setStructures(entries: StructureEntry[]): void {
    this.entries = entries;
    this.rebuildStructureOptions(this.structureSelect.value || null);
  }

  /** Name shown for a structure that the server list does not hold. */
  nameStructure(id: string, name: string): void {
    if (!this.entries.some((e) => e.id === id)) this.extraNames.set(id, name);
  }

  setView(v: ViewParams): void {
    this.rebuildStructureOptions(v.structure);
    this.assemblySelect.value = v.assembly;
    this.colorSelect.value = v.color;
    this.rendererSelect.value = v.renderer;
    for (const r of this.preRadios) r.checked = r.value === v.pre;
    if (v.structure?.startsWith('pdb:')) this.pdbInput.value = v.structure.slice(4);
  }

  setSpinning(on: boolean): void {
    this.spinButton.setAttribute('aria-pressed', String(on));
  }

  private rebuildStructureOptions(current: string | null): void {
    const sel = this.structureSelect;
    sel.replaceChildren();
    if (current && !this.entries.some((e) => e.id === current)) {
      const o = new Option(this.extraNames.get(current) ?? current, current);
      sel.add(o);
    }
    for (const e of this.entries) {
      const label = `${e.name}${e.bytes ? `  (${formatBytes(e.bytes)})` : ''}`;
      sel.add(new Option(label, e.id));
    }
    if (sel.options.length === 0) sel.add(new Option('no structures on the server', ''));
    else if (!current) {
      // No structure in the view (a volume on its own): say so, rather than showing the first
      // entry as if it were loaded, and so that choosing that entry is a change too.
      const none = new Option('— none (choose a structure) —', '');
      sel.add(none, 0);
      sel.value = '';
    }
    if (current) sel.value = current;
  }
}
