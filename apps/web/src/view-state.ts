/**
 * The view the URL holds: which structure, which assembly, which renderer and colouring, where
 * the grid is built, and the camera. Parsing is strict: unknown values fall back to defaults so a
 * hand-edited link never breaks the page.
 */
import type { RendererKind } from '@vizstream/render';

export type ColorScheme = 'element' | 'chain' | 'residue' | 'bfactor';
export type Preprocess = 'server' | 'client';
/** "0" is the asymmetric unit, "1" biological assembly 1. */
export type AssemblyId = '0' | '1';

export const RENDERERS: readonly RendererKind[] = ['impostor', 'grid', 'grid-webgl1', 'polygon'];
export const COLOR_SCHEMES: readonly ColorScheme[] = ['element', 'chain', 'residue', 'bfactor'];
export const PREPROCESS: readonly Preprocess[] = ['server', 'client'];

export interface ViewParams {
  /** Structure id as the server knows it (`GET /api/structures` id, upload id or `pdb:XXXX`); null = server default. */
  structure: string | null;
  assembly: AssemblyId;
  renderer: RendererKind;
  color: ColorScheme;
  pre: Preprocess;
  /** OrbitCamera.toString(); null = fit to the molecule. */
  camera: string | null;
}

export const DEFAULT_VIEW: Readonly<ViewParams> = {
  structure: null,
  assembly: '0',
  renderer: 'impostor',
  color: 'element',
  pre: 'server',
  camera: null,
};

export function isRenderer(v: unknown): v is RendererKind {
  return typeof v === 'string' && (RENDERERS as readonly string[]).includes(v);
}
export function isColorScheme(v: unknown): v is ColorScheme {
  return typeof v === 'string' && (COLOR_SCHEMES as readonly string[]).includes(v);
}
export function isPreprocess(v: unknown): v is Preprocess {
  return typeof v === 'string' && (PREPROCESS as readonly string[]).includes(v);
}

/** Accepts "0", "asym", "au" for the asymmetric unit and "1" for assembly 1. */
export function parseAssembly(v: unknown): AssemblyId | null {
  if (typeof v !== 'string' && typeof v !== 'number') return null;
  const s = String(v).trim().toLowerCase();
  if (s === '0' || s === 'asym' || s === 'au' || s === '') return '0';
  if (s === '1') return '1';
  return null;
}

/** Renderers that ray cast through a uniform grid and so need one in the scene. */
export function needsGrid(kind: RendererKind): boolean {
  return kind === 'grid' || kind === 'grid-webgl1';
}

/** A 4-character PDB id typed by the user, normalized to the server id `pdb:XXXX`; null if malformed. */
export function pdbIdToStructure(text: string): string | null {
  const t = text.trim().replace(/^pdb:/i, '');
  return /^[0-9][A-Za-z0-9]{3}$/.test(t) ? `pdb:${t.toUpperCase()}` : null;
}
