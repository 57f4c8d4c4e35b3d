/**
 * The volume part of the address bar: `volume` (server id), `vmode` (mip|tf), `step` (voxels),
 * `importance` (entropy|variance|gradient), `scheme` (thesis|mip), `variant` (e.g. 64-thesis),
 * `tf` (preset), `vbits` (16: 16-bit voxels on the GPU; absent = 8). Other parameters are kept.
 */
import { replaceSearch } from './url-writer.ts';
import { isTransferFunctionPreset, RESIDENCY_SCHEMES, type ResidencyScheme, type TransferFunctionPreset } from '@vizstream/render/volume-core';
import { isImportanceMeasure, type ImportanceMeasure } from './volume-meta.ts';

export interface VolumeLink {
  volume: string;
  mode: 'mip' | 'tf';
  step: number;
  importance: ImportanceMeasure;
  scheme: ResidencyScheme;
  variant: string;
  tf: TransferFunctionPreset | null;
  bits: 8 | 16;
}

export const DEFAULT_VARIANT = '64-thesis';
const KEYS = ['volume', 'vmode', 'step', 'importance', 'scheme', 'variant', 'tf', 'vbits'] as const;
const VARIANT_RE = /^(32|64|128|256|512)-(thesis|u8|u16|native)(-snappy)?$/;

export function isVariant(s: unknown): s is string {
  return typeof s === 'string' && VARIANT_RE.test(s);
}

export function readVolumeFromUrl(search: string = location.search): VolumeLink | null {
  const q = new URLSearchParams(search);
  const volume = q.get('volume')?.trim();
  if (!volume) return null;
  const step = Number(q.get('step') ?? '0.5');
  const scheme = q.get('scheme');
  const importance = q.get('importance');
  const variant = q.get('variant');
  const tf = q.get('tf');
  return {
    volume,
    mode: q.get('vmode') === 'mip' ? 'mip' : 'tf',
    step: step >= 0.05 && step <= 8 ? step : 0.5,
    importance: isImportanceMeasure(importance) ? importance : 'entropy',
    scheme: (RESIDENCY_SCHEMES as readonly string[]).includes(scheme ?? '') ? (scheme as ResidencyScheme) : 'thesis',
    variant: isVariant(variant) ? variant : DEFAULT_VARIANT,
    tf: isTransferFunctionPreset(tf) ? tf : null,
    bits: q.get('vbits') === '16' ? 16 : 8,
  };
}

export function writeVolumeToUrl(link: VolumeLink | null): void {
  const q = new URLSearchParams(location.search);
  for (const k of KEYS) q.delete(k);
  if (link) {
    q.set('volume', link.volume);
    q.set('vmode', link.mode);
    q.set('step', String(link.step));
    q.set('importance', link.importance);
    q.set('scheme', link.scheme);
    q.set('variant', link.variant);
    if (link.tf) q.set('tf', link.tf);
    if (link.bits === 16) q.set('vbits', '16');
  }
  const s = q.toString();
  const search = s ? `?${s}` : '';
  replaceSearch(search);
}

/** The u16 variant of the same brick size for a thesis / u8 one (16-bit voxels need 16-bit bricks); others unchanged. */
export function sixteenBitVariant(variant: string): string {
  return variant.replace(/^(\d+)-(thesis|u8)(-snappy)?$/, '$1-u16$3');
}
