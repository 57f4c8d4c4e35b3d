/**
 * The volume panel: volume list, MIP / transfer function, preset and PNG file, step size,
 * importance measure, residency scheme, shading / skipping / early termination, and the
 * progress readout. It reflects the volume mode's state and reports the user's intent.
 */
import { TF_PRESETS, type ResidencyScheme, type TransferFunctionPreset } from '@vizstream/render/volume-core';
import { byId, formatBytes, formatMs } from './dom.ts';
import type { VolumeEntry } from './volume-api.ts';
import type { ImportanceMeasure } from './volume-meta.ts';
import type { VolumeStats } from './volume-stats.ts';

export interface VolumeHandlers {
  select(id: string): void;
  mode(mode: 'mip' | 'tf'): void;
  preset(p: TransferFunctionPreset): void;
  file(f: File): void;
  step(step: number): void;
  importance(m: ImportanceMeasure): void;
  scheme(s: ResidencyScheme): void;
  flags(f: { shading: boolean; skipping: boolean; earlyTermination: boolean }): void;
  /** Show / hide the volume of a combined molecule + volume scene. */
  visible(v: boolean): void;
  bits(b: 8 | 16): void;
}

export interface VolumeControlsView {
  volume: string | null;
  mode: 'mip' | 'tf';
  preset: TransferFunctionPreset | null;
  step: number;
  importance: ImportanceMeasure;
  scheme: ResidencyScheme;
  shading: boolean;
  skipping: boolean;
  earlyTermination: boolean;
  /** The volume is in the molecule's scene (the show checkbox applies). */
  combined: boolean;
  visible: boolean;
  bits: 8 | 16;
}

export class VolumeControls {
  private readonly select = byId<HTMLSelectElement>('volume-select');
  private readonly modes = Array.from(document.querySelectorAll<HTMLInputElement>('input[name="vmode"]'));
  private readonly preset = byId<HTMLSelectElement>('tf-select');
  private readonly file = byId<HTMLInputElement>('tf-file');
  private readonly stepInput = byId<HTMLInputElement>('step-input');
  private readonly importanceSel = byId<HTMLSelectElement>('importance-select');
  private readonly schemeSel = byId<HTMLSelectElement>('scheme-select');
  private readonly shading = byId<HTMLInputElement>('shading-check');
  private readonly skipping = byId<HTMLInputElement>('skipping-check');
  private readonly ert = byId<HTMLInputElement>('ert-check');
  private readonly readout = byId('volume-readout');
  private readonly visibleCheck = byId<HTMLInputElement>('volume-visible-check');
  private readonly bits16 = byId<HTMLInputElement>('bits16-check');

  constructor(h: VolumeHandlers) {
    this.preset.replaceChildren(...TF_PRESETS.map((p) => new Option(p, p)));
    this.select.addEventListener('change', () => h.select(this.select.value));
    for (const r of this.modes) r.addEventListener('change', () => r.checked && h.mode(r.value === 'mip' ? 'mip' : 'tf'));
    this.preset.addEventListener('change', () => h.preset(this.preset.value as TransferFunctionPreset));
    this.file.addEventListener('change', () => {
      const f = this.file.files?.[0];
      if (f) h.file(f);
      this.file.value = '';
    });
    this.stepInput.addEventListener('change', () => {
      const v = Number(this.stepInput.value);
      if (v >= 0.05 && v <= 8) h.step(v);
    });
    this.importanceSel.addEventListener('change', () => h.importance(this.importanceSel.value as ImportanceMeasure));
    this.schemeSel.addEventListener('change', () => h.scheme(this.schemeSel.value as ResidencyScheme));
    const flags = () => h.flags({ shading: this.shading.checked, skipping: this.skipping.checked, earlyTermination: this.ert.checked });
    for (const c of [this.shading, this.skipping, this.ert]) c.addEventListener('change', flags);
    this.visibleCheck.addEventListener('change', () => h.visible(this.visibleCheck.checked));
    this.bits16.addEventListener('change', () => h.bits(this.bits16.checked ? 16 : 8));
    this.setEntries([]);
  }

  setEntries(entries: VolumeEntry[], current: string | null = this.select.value || null): void {
    const sel = this.select;
    sel.replaceChildren(new Option(entries.length ? '— none (structure view) —' : 'no volumes on the server', ''));
    if (current && !entries.some((e) => e.id === current)) sel.add(new Option(current, current));
    for (const e of entries) sel.add(new Option(`${e.name}  (${formatBytes(e.bytes)})`, e.id));
    sel.value = current ?? '';
  }

  show(v: VolumeControlsView): void {
    if (v.volume && !Array.from(this.select.options).some((o) => o.value === v.volume)) this.select.add(new Option(v.volume, v.volume));
    this.select.value = v.volume ?? '';
    for (const r of this.modes) r.checked = r.value === v.mode;
    if (v.preset) this.preset.value = v.preset;
    if (document.activeElement !== this.stepInput) this.stepInput.value = String(v.step);
    this.importanceSel.value = v.importance;
    this.schemeSel.value = v.scheme;
    this.shading.checked = v.shading;
    this.skipping.checked = v.skipping;
    this.ert.checked = v.earlyTermination;
    this.preset.disabled = v.mode === 'mip';
    this.visibleCheck.disabled = !v.combined;
    this.visibleCheck.checked = v.visible;
    this.bits16.checked = v.bits === 16;
  }

  readoutStats(s: VolumeStats | null): void {
    if (!s) {
      this.readout.replaceChildren();
      return;
    }
    const rows: [string, string, string][] = [
      ['bricks', 'bricks', `${s.bricksLoaded} / ${s.bricksTotal}`],
      ['full resolution', 'fullres', `${(s.fullResolutionFraction * 100).toFixed(1)} %`],
      ['first image', 'first', formatMs(s.firstImageMs)],
      ['refined', 'refined', formatMs(s.refinementMs)],
      ['received', 'bytes', formatBytes(s.bytesReceived)],
      ['frame', 'frame', formatMs(s.frameMs)],
    ];
    const frag = document.createDocumentFragment();
    for (const [k, id, val] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = val;
      dd.dataset.testid = `volume-${id}`;
      frag.append(dt, dd);
    }
    this.readout.replaceChildren(frag);
  }
}
