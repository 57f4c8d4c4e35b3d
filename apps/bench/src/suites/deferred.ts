/**
 * Deferred shading: the time of each pass of a frame (spheres into the G-buffer, SSAO, the two
 * blur passes, silhouettes, composite, meshes) for every lighting mode, with the AO loop bounded
 * by a uniform ('loop') and by per-count program variants ('variant'), on the issue's structures;
 * and the size of server meshes per vertex and per index.
 *
 * Each configuration is drawn still (same camera) a few times with `frame()`: a synchronous frame
 * whose pass timer closes every pass with gl.finish() on SwiftShader (GPU timer queries where the
 * browser has them), so each pass's figure includes its GPU work. Medians over the frames.
 */
import { existsSync } from 'node:fs';
import type { BrowserContext, Page } from '@playwright/test';
import { decodeMesh } from '@vizstream/codec';
import { startServer } from '../../../../e2e/server-process.ts';
import { coverage, guardedContext, viewImage, within } from '../browser.ts';
import { DATASETS, datasetPath, structureRoots, type Dataset } from '../datasets.ts';
import { openOurs, ourChange } from '../ours.ts';
import { figure, fmt } from '../stats.ts';
import type { BenchContext, BenchSuite, Cell, Figure, Section, Table } from '../suite.ts';

const MODES = ['phong', 'ssao', 'toon', 'toon-ssao'] as const;
type Mode = (typeof MODES)[number];
type Program = 'loop' | 'variant';
const PASSES = ['spheres', 'meshes', 'ssao', 'blurX', 'blurY', 'edges', 'composite'] as const;
const AO_PASSES = ['ssao', 'blurX', 'blurY'] as const;

interface PassRun { dataset: string; atoms: number; renderer: string; mode: Mode; program: Program | '–'; samples: number; frames: number; frameMs: Figure; passMs: Record<string, Figure> }
interface MeshRun { structure: string; select: string; vertices: number; indices: number; bytes: number; perVertex: number; perIndex: number; budget: number }

const median = (xs: number[]) => figure(xs, 'ms').median;

/** Draw `frames` finished frames of the current configuration (after `warm` unmeasured ones). */
async function timeFrames(page: Page, warm: number, frames: number, capMs: number): Promise<{ frameMs: number[]; passMs: Record<string, number>[] }> {
  return within(capMs, 'deferred frames', page.evaluate(async ({ warm, frames }) => {
    const v = window.vizstream;
    for (let i = 0; i < warm; i++) await v.frame();
    const frameMs: number[] = [];
    const passMs: Record<string, number>[] = [];
    for (let i = 0; i < frames; i++) {
      frameMs.push((await v.frame()).frameMs);
      passMs.push(v.stats().passMs);
    }
    return { frameMs, passMs };
  }, { warm, frames }));
}

async function measureDataset(ctx: BenchContext, context: BrowserContext, base: string, id: string, d: Dataset, renderers: string[]): Promise<PassRun[]> {
  const c = ctx.config;
  const frames = c.mode === 'quick' ? 3 : 7;
  const out: PassRun[] = [];
  const { page, errors } = await openOurs(context, base, { structure: id, assembly: d.assembly, renderer: 'impostor', color: 'element', lighting: 'phong' }, c.width, c.height, c.loadCapMs);
  try {
    for (const renderer of renderers) {
      if (renderer !== 'impostor') await ourChange(page, 'renderer', renderer, c.loadCapMs);
      const configs: { mode: Mode; program: Program | '–'; samples: number }[] = [];
      for (const mode of MODES) {
        if (mode === 'ssao' || mode === 'toon-ssao') for (const program of ['loop', 'variant'] as const) configs.push({ mode, program, samples: 16 });
        else configs.push({ mode, program: '–', samples: 16 });
      }
      // The loop-versus-variant question at other sample counts (SSAO only).
      for (const samples of c.mode === 'quick' ? [8] : [8, 32]) for (const program of ['loop', 'variant'] as const) configs.push({ mode: 'ssao', program, samples });
      for (const cfg of configs) {
        const tag = `${d.key} ${renderer} ${cfg.mode}${cfg.program !== '–' ? ` ${cfg.program} ${cfg.samples}` : ''}`;
        const err = await page.evaluate(async (x) => {
          try {
            await window.vizstream.setLighting({ mode: x.mode, aoSamples: x.samples, blur: 2, ...(x.program !== '–' ? { aoProgram: x.program } : {}) });
            return null;
          } catch (e) { return String((e as Error).message ?? e); }
        }, cfg);
        if (err !== null) { ctx.fail(`${tag}: setLighting: ${err}`); continue; }
        const drawn = await page.evaluate(() => window.vizstream.stats().lightingMode);
        if (drawn !== cfg.mode) { ctx.fail(`${tag}: drawn as ${drawn} (float render targets missing?)`); continue; }
        const r = await timeFrames(page, 2, frames, c.capMs * 2);
        if (!r.frameMs.every(Number.isFinite) || r.frameMs.length === 0) { ctx.fail(`${tag}: no finished frames`); continue; }
        const passMs: Record<string, Figure> = {};
        for (const p of PASSES) {
          const xs = r.passMs.map((m) => m[p]).filter((x): x is number => typeof x === 'number');
          if (xs.length) passMs[p] = figure(xs, 'ms');
        }
        if (!passMs.spheres) ctx.fail(`${tag}: no spheres pass time`);
        out.push({ dataset: d.label, atoms: d.atoms, renderer, mode: cfg.mode, program: cfg.program, samples: cfg.samples, frames: r.frameMs.length, frameMs: figure(r.frameMs, 'ms'), passMs });
        ctx.log(`${tag}: frame ${fmt(median(r.frameMs), 1)} ms; ${Object.entries(passMs).map(([k, f]) => `${k} ${fmt(f.median, 1)}`).join(', ')}`);
      }
      await page.evaluate(() => window.vizstream.setLighting({ mode: 'ssao', aoSamples: 16, aoProgram: 'loop' }));
      const { image } = await viewImage(page, c.width, c.height);
      if (coverage(image).share < 0.002) ctx.fail(`${d.key} ${renderer}: blank canvas with SSAO`);
    }
    if (errors.length) ctx.fail(`${d.key}: page errors: ${errors.join('; ')}`);
  } finally {
    await page.close();
  }
  return out;
}

/** Bytes of server meshes: at most 17 B per vertex + 4 B per index (the issue's budget) before compression. */
async function meshSizes(ctx: BenchContext, base: string, list: { id: string; name: string }[]): Promise<MeshRun[]> {
  const cases = [{ file: '1hvr.pdb', select: 'ligand' }, { file: '4E43.pdb', select: 'chain A' }, { file: '3sn6.pdb', select: 'chain R' }];
  const out: MeshRun[] = [];
  for (const k of cases) {
    const id = list.find((s) => s.name === k.file)?.id;
    if (!id) continue;
    const res = await fetch(`${base}/api/structures/${encodeURIComponent(id)}/surface?select=${encodeURIComponent(k.select)}`);
    if (res.status !== 200) { ctx.fail(`surface of ${k.file} ${k.select}: HTTP ${res.status} ${(await res.text()).slice(0, 200)}`); continue; }
    const bytes = new Uint8Array(await res.arrayBuffer());
    const m = decodeMesh(bytes);
    const vertices = m.vertexCount, indices = m.indices ? m.indices.length : 0;
    if (vertices === 0) { ctx.fail(`surface of ${k.file} ${k.select}: no vertices`); continue; }
    const indexBytes = m.indices ? m.indices.byteLength : 0;
    out.push({ structure: k.file, select: k.select, vertices, indices, bytes: bytes.byteLength, perVertex: m.vertices.byteLength / vertices, perIndex: indices ? indexBytes / indices : 0, budget: 17 * vertices + 4 * indices });
  }
  return out;
}

function summarize(ctx: BenchContext, runs: PassRun[], meshes: MeshRun[]): Section {
  const c = ctx.config;
  const aoShare = (r: PassRun) => {
    const ao = AO_PASSES.reduce((s, p) => s + (r.passMs[p]?.median ?? 0), 0);
    return r.passMs.spheres ? ao / r.passMs.spheres.median : NaN;
  };
  const passCols = PASSES.map((p) => ({ key: p, label: `${p} ms`, digits: 1 }));
  const rows: Record<string, Cell>[] = runs.filter((r) => r.samples === 16).map((r) => ({
    dataset: r.dataset, atoms: r.atoms, renderer: r.renderer, mode: r.mode, program: r.program,
    ...Object.fromEntries(PASSES.map((p) => [p, r.passMs[p] ?? null])),
    frameMs: r.frameMs, aoShare: r.mode.includes('ssao') ? aoShare(r) * 100 : null,
  }));
  const passTable: Table = {
    id: 'deferred-passes', title: `Time of each pass (${c.width}×${c.height}, 16 AO samples, blur radius 2)`,
    note: `Still frames drawn with frame(): each pass timed by a GPU timer query where the browser has EXT_disjoint_timer_query_webgl2, else as CPU time closed by gl.finish() (SwiftShader); medians over ${runs[0]?.frames ?? 0} frames after 2 unmeasured ones. AO + blur = (ssao + blurX + blurY) ÷ spheres. Program: how the AO and blur loops are bounded (loop = uniform count under a constant maximum; variant = one program per count).`,
    columns: [{ key: 'dataset', label: 'structure' }, { key: 'atoms', label: 'atoms', digits: 0 }, { key: 'renderer', label: 'renderer' }, { key: 'mode', label: 'mode' }, { key: 'program', label: 'program' }, ...passCols, { key: 'frameMs', label: 'frame ms', digits: 1 }, { key: 'aoShare', label: 'AO + blur % of spheres', digits: 0 }],
    rows,
  };
  // Loop against variant: the SSAO pass alone, per sample count.
  const keyOf = (r: PassRun) => `${r.dataset}\u0000${r.renderer}\u0000${r.samples}`;
  const pairs = new Map<string, { loop?: PassRun; variant?: PassRun }>();
  for (const r of runs) if (r.mode === 'ssao' && r.program !== '–') {
    const e = pairs.get(keyOf(r)) ?? {};
    e[r.program] = r;
    pairs.set(keyOf(r), e);
  }
  const ratios: number[] = [];
  const variantRows: Record<string, Cell>[] = [...pairs.values()].filter((p) => p.loop && p.variant).map(({ loop, variant }) => {
    const l = (loop!.passMs.ssao?.median ?? NaN) + (loop!.passMs.blurX?.median ?? 0) + (loop!.passMs.blurY?.median ?? 0);
    const v = (variant!.passMs.ssao?.median ?? NaN) + (variant!.passMs.blurX?.median ?? 0) + (variant!.passMs.blurY?.median ?? 0);
    if (Number.isFinite(l / v)) ratios.push(l / v);
    return { dataset: loop!.dataset, renderer: loop!.renderer, samples: loop!.samples, loopSsao: loop!.passMs.ssao ?? null, variantSsao: variant!.passMs.ssao ?? null, loopAo: l, variantAo: v, ratio: l / v };
  });
  const variantTable: Table = {
    id: 'deferred-variants', title: 'AO loop bounded by a uniform against per-count program variants (SSAO mode)',
    note: 'ratio = loop ÷ variant time of SSAO + blur (> 1: the variants are faster). The default (LightingSettings.aoProgram) follows this measurement.',
    columns: [{ key: 'dataset', label: 'structure' }, { key: 'renderer', label: 'renderer' }, { key: 'samples', label: 'samples', digits: 0 }, { key: 'loopSsao', label: 'ssao ms (loop)', digits: 1 }, { key: 'variantSsao', label: 'ssao ms (variant)', digits: 1 }, { key: 'loopAo', label: 'AO + blur ms (loop)', digits: 1 }, { key: 'variantAo', label: 'AO + blur ms (variant)', digits: 1 }, { key: 'ratio', label: 'loop ÷ variant', digits: 2 }],
    rows: variantRows,
  };
  const meshTable: Table = {
    id: 'deferred-mesh-bytes', title: 'Server surfaces: bytes per vertex and per index as sent (before optional compression)',
    note: 'Budget = 17 B per vertex + 4 B per index (the thesis\'s vertex); the message adds an 80-byte header. Vertices upload to one WebGL buffer as received (no per-vertex JavaScript).',
    columns: [{ key: 'structure', label: 'structure' }, { key: 'select', label: 'selection' }, { key: 'vertices', label: 'vertices', digits: 0 }, { key: 'indices', label: 'indices', digits: 0 }, { key: 'bytes', label: 'message bytes', digits: 0 }, { key: 'perVertex', label: 'B / vertex', digits: 1 }, { key: 'perIndex', label: 'B / index', digits: 1 }, { key: 'budget', label: 'budget bytes', digits: 0 }],
    rows: meshes.map((m) => ({ ...m })),
  };
  const targets: NonNullable<Section['targets']> = [];
  for (const r of runs.filter((x) => x.mode === 'ssao' && x.samples === 16 && x.atoms >= 900_000)) {
    const share = aoShare(r);
    targets.push({ name: `${r.dataset} ${r.renderer}: SSAO + blur ≤ 40 % of the sphere pass (${r.program})`, value: `${fmt(share * 100, 0)} % (${fmt(r.passMs.spheres?.median, 1)} ms spheres)`, met: Number.isFinite(share) ? share <= 0.4 : null });
  }
  for (const m of meshes) targets.push({ name: `${m.structure} ${m.select}: mesh ≤ 17 B/vertex + 4 B/index`, value: `${fmt(m.perVertex, 1)} B/vertex, ${fmt(m.perIndex, 1)} B/index, ${m.bytes} bytes vs budget ${m.budget}`, met: m.bytes - 80 <= m.budget });
  const byDataset = new Map<string, PassRun[]>();
  for (const r of runs) if (r.samples === 16) byDataset.set(`${r.dataset} ${r.renderer}`, [...(byDataset.get(`${r.dataset} ${r.renderer}`) ?? []), r]);
  return {
    id: 'deferred', title: 'Deferred shading',
    description: `Per-pass frame times for every lighting mode on ${[...new Set(runs.map((r) => r.dataset))].join(', ')} at ${c.width}×${c.height}; AO on and off; loop-bounded against per-count program variants; mesh sizes from the server.`,
    tables: [passTable, variantTable, meshTable],
    plots: [{
      kind: 'bar', id: 'deferred-pass-bars', title: 'Frame time per lighting mode (stacked passes shown as separate bars)', yLabel: 'ms', yLog: true,
      groups: [...byDataset.entries()].flatMap(([label, rs]) => rs.filter((r) => r.program !== 'variant').map((r) => ({
        label: `${label} ${r.mode}`,
        bars: PASSES.filter((p) => r.passMs[p]).map((p) => ({ name: p, value: r.passMs[p]!.median, min: r.passMs[p]!.min, max: r.passMs[p]!.max })),
      }))),
    }],
    images: [],
    summary: {
      columns: ['structure', 'renderer', 'phong ms', 'ssao ms', 'AO+blur %', 'toon ms', 'loop÷variant'],
      rows: [...byDataset.entries()].map(([label, rs]) => {
        const get = (m: Mode, p: Program | '–') => rs.find((r) => r.mode === m && r.program === p);
        const ssao = get('ssao', 'loop');
        const pair = pairs.get(ssao ? keyOf(ssao) : '');
        const ratio = pair?.loop && pair.variant ? (pair.loop.passMs.ssao?.median ?? NaN) / (pair.variant.passMs.ssao?.median ?? NaN) : NaN;
        return [label.split(' ').slice(0, -1).join(' '), label.split(' ').at(-1)!, fmt(get('phong', '–')?.frameMs.median, 1), fmt(ssao?.frameMs.median, 1), ssao ? fmt(aoShare(ssao) * 100, 0) : '–', fmt(get('toon', '–')?.frameMs.median, 1), fmt(ratio, 2)];
      }),
    },
    targets,
    data: { runs, meshes, loopOverVariant: ratios },
  };
}

const suite: BenchSuite = {
  id: 'deferred',
  title: 'Deferred shading',
  order: 30,
  async run(ctx) {
    const c = ctx.config;
    const roots = structureRoots(ctx.repoRoot);
    const keys = c.mode === 'quick' ? ['default', '4E43'] : ['4E43', '3sn6', '3J6R-1'];
    const datasets = DATASETS.filter((d) => keys.includes(d.key) && existsSync(datasetPath(d, roots)));
    const empty: Section = { id: 'deferred', title: 'Deferred shading', description: '', tables: [], plots: [], images: [], summary: { columns: [], rows: [] }, data: null };
    if (datasets.length === 0) return { ...empty, skipped: 'none of the structures is present' };
    const server = await startServer(ctx.dataRoots);
    const pages = await guardedContext(ctx.browser, c.width, c.height);
    const runs: PassRun[] = [];
    let meshes: MeshRun[] = [];
    try {
      const list = (await (await fetch(`${server.url}/api/structures`)).json()) as { id: string; name: string }[];
      for (const d of datasets) {
        const id = list.find((s) => s.name === d.file)?.id;
        if (!id) { ctx.fail(`${d.file} is not listed by the server`); continue; }
        ctx.log(`— ${d.label}`);
        try {
          runs.push(...(await measureDataset(ctx, pages.context, server.url, id, d, ['impostor', 'grid'])));
        } catch (e) {
          ctx.fail(`deferred ${d.key}: ${(e as Error).message.split('\n').slice(0, 3).join(' ')}`);
        }
      }
      meshes = await meshSizes(ctx, server.url, list);
    } finally {
      await pages.context.close();
      await server.stop();
    }
    return summarize(ctx, runs, meshes);
  },
};

export default suite;
