/**
 * The report's building blocks. A suite is a module in src/suites/ whose default export is a
 * `BenchSuite`; run.ts loads every such module (sorted by `order`), so a new section (trajectories,
 * volumes, ...) is added by dropping in a new file. A suite returns one `Section`: tables and plots
 * the HTML and Markdown writers render generically, a few summary lines for the CI log, and its raw
 * data for perf.json.
 */
import type { Browser } from '@playwright/test';

/** A figure over repeated runs. */
export interface Figure { median: number; min: number; max: number; n: number; values: number[]; unit: string }

export type Cell = string | number | Figure | null;

export interface Column { key: string; label: string; /** digits after the point for numbers and figures */ digits?: number }

export interface Table { id: string; title: string; note?: string; columns: Column[]; rows: Record<string, Cell>[] }

export interface SeriesPoint { x: number; y: number; yMin?: number; yMax?: number; label?: string }

export interface LinePlot {
  kind: 'line';
  id: string;
  title: string;
  xLabel: string;
  yLabel: string;
  xLog?: boolean;
  yLog?: boolean;
  series: { name: string; points: SeriesPoint[] }[];
}

export interface BarPlot {
  kind: 'bar';
  id: string;
  title: string;
  yLabel: string;
  yLog?: boolean;
  groups: { label: string; bars: { name: string; value: number; min?: number; max?: number }[] }[];
}

export type Plot = LinePlot | BarPlot;

export interface SectionImage { caption: string; pngBase64: string; width: number; height: number }

export interface Section {
  id: string;
  title: string;
  description: string;
  tables: Table[];
  plots: Plot[];
  images: SectionImage[];
  /** Short lines for the CI log's summary table: one row per item, same columns within a section. */
  summary: { columns: string[]; rows: string[][] };
  /** Targets reported, never gated. */
  targets?: { name: string; value: string; met: boolean | null }[];
  skipped?: string;
  /** Figures typed in from elsewhere (the thesis), not measured: labelled so in the report. */
  reference?: boolean;
  data: unknown;
}

export interface BenchConfig {
  mode: 'quick' | 'full';
  width: number;
  height: number;
  reps: number;
  /** Repetitions for structures of 500 k atoms and more. */
  repsLarge: number;
  /** Frame-rate window: at least this long and this many frames, at most capMs. */
  minMs: number;
  minFrames: number;
  capMs: number;
  /** Bound on one load (request to first frame), ms. */
  loadCapMs: number;
  spinDps: number;
  structures: string[];
  peers: boolean;
}

export interface BenchContext {
  config: BenchConfig;
  browser: Browser;
  repoRoot: string;
  /** Data roots the server and the peer file server share. */
  dataRoots: string[];
  hasSharedData: boolean;
  log(message: string): void;
  /** A broken measurement (NaN, zero frames, blank canvas, harness error): the bench exits non-zero. */
  fail(message: string): void;
}

export interface BenchSuite {
  id: string;
  title: string;
  order: number;
  run(ctx: BenchContext): Promise<Section>;
}
