/**
 * One picture per dataset of the other suites, made with `vizstream snapshot` (apps/server/src/
 * cli/snapshot.ts, puppeteer-core), so a reader of the HTML report sees what was measured: every
 * structure of the static suite (impostor, Phong, as measured), frame 0 of every trajectory size
 * already generated, and every generated volume at full refinement. The table lists the command
 * that remakes each picture (any running `vizstream serve` with the same data).
 *
 * Nothing is generated here (the static, trajectory and volume suites write their data): a
 * dataset whose file is missing is listed as skipped. Volumes above 2^28 voxels are skipped too:
 * refining 1 GiB takes minutes on SwiftShader. A blank picture (under 0.2 % of the canvas covered)
 * is a broken measurement.
 */
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startServer, type Running } from '../../../../e2e/server-process.ts';
import { decodePng } from '../../../../e2e/png.ts';
import { snapshot } from '../../../server/src/cli/snapshot.ts';
import { coverage } from '../browser.ts';
import { DATASETS, datasetPath, structureRoots } from '../datasets.ts';
import type { BenchContext, BenchSuite, Section, SectionImage } from '../suite.ts';
import { thumbnail } from '../thumbnail.ts';
import { ladderDir, ladderSizes, ladderSource } from '../trajectory-ladder.ts';
import { VOLUME_CACHE, dimsText, volumeDatasets } from '../volume-datasets.ts';
import { volumeFileName } from '../../../../fixtures/volume-generators.ts';

const WIDTH = 640;
const HEIGHT = 360;
const MAX_VOLUME_VOXELS = 2 ** 28;

interface Shot { kind: 'structure' | 'trajectory' | 'volume'; label: string; query: string; status: string; ms: number | null; covered: number | null }

async function shoot(ctx: BenchContext, server: Running, s: Omit<Shot, 'status' | 'ms' | 'covered'>, dir: string, images: SectionImage[], timeoutMs: number): Promise<Shot> {
  const out = join(dir, `${images.length}.png`);
  const t0 = performance.now();
  try {
    await snapshot({ url: `${server.url}/?${s.query}`, out, width: WIDTH, height: HEIGHT, timeoutMs });
    const ms = performance.now() - t0;
    const img = decodePng(readFileSync(out));
    const covered = coverage(img).share;
    if (covered < 0.002) ctx.fail(`snapshot ${s.label}: blank picture (${(covered * 100).toFixed(2)} % covered)`);
    images.push(thumbnail(`${s.kind} ${s.label} (vizstream snapshot)`, img));
    ctx.log(`snapshot ${s.kind} ${s.label}: ${(ms / 1000).toFixed(1)} s, ${(covered * 100).toFixed(1)} % covered`);
    return { ...s, status: 'ok', ms, covered };
  } catch (e) {
    const message = (e as Error).message.split('\n')[0]!;
    ctx.fail(`snapshot ${s.label}: ${message}`);
    return { ...s, status: `failed: ${message}`, ms: null, covered: null };
  }
}

async function withServer<T>(roots: string[], f: (s: Running) => Promise<T>): Promise<T> {
  const server = await startServer(roots);
  try {
    return await f(server);
  } finally {
    await server.stop();
  }
}

const suite: BenchSuite = {
  id: 'snapshots',
  title: 'What was measured: one snapshot per dataset',
  order: 95,
  async run(ctx): Promise<Section> {
    const quick = ctx.config.mode === 'quick';
    const timeoutMs = quick ? 120_000 : 300_000;
    const dir = mkdtempSync(join(tmpdir(), 'vz-snapshots-'));
    const images: SectionImage[] = [];
    const shots: Shot[] = [];
    const skipped: string[] = [];
    try {
      // Structures: as the static suite measures them (impostor, Phong, fitted to the canvas).
      const roots = structureRoots(ctx.repoRoot);
      const structures = DATASETS.filter((d) => ctx.config.structures.includes(d.key));
      await withServer(ctx.dataRoots, async (server) => {
        for (const d of structures) {
          if (!existsSync(datasetPath(d, roots))) { skipped.push(`${d.label}: ${datasetPath(d, roots)} is absent`); continue; }
          const query = new URLSearchParams({ structure: d.file, assembly: d.assembly, renderer: 'impostor', lighting: 'phong' }).toString();
          shots.push(await shoot(ctx, server, { kind: 'structure', label: d.label, query }, dir, images, timeoutMs));
        }
      });
      // Trajectories: frame 0 of each generated ladder size, one server per size as the trajectory suite runs them.
      const source = ladderSource(ctx.repoRoot);
      for (const size of ladderSizes(quick)) {
        const sizeDir = ladderDir(size, source);
        if (!existsSync(join(sizeDir, `synthetic-${size.atoms}.dcd`))) { skipped.push(`trajectory ${size.key}: not generated yet (the trajectory suite writes ${sizeDir})`); continue; }
        await withServer([sizeDir], async (server) => {
          const list = (await (await fetch(`${server.url}/api/trajectories`)).json()) as { id: string; trajectory: string }[];
          const e = list.find((x) => x.trajectory.endsWith(`synthetic-${size.atoms}.dcd`));
          if (!e) { skipped.push(`trajectory ${size.key}: the server does not list it`); return; }
          const query = new URLSearchParams({ trajectory: e.id, lighting: 'phong' }).toString();
          shots.push(await shoot(ctx, server, { kind: 'trajectory', label: `${size.atoms.toLocaleString('en-US')} atoms, frame 0`, query }, dir, images, timeoutMs));
        });
      }
      // Volumes: at full refinement, as generated by the volume suite.
      const vols = volumeDatasets(quick ? 'quick' : 'full', source.file);
      await withServer([VOLUME_CACHE, join(ctx.repoRoot, 'fixtures', 'structures')], async (server) => {
        const list = (await (await fetch(`${server.url}/api/volumes`)).json()) as { id: string; name: string }[];
        for (const v of vols) {
          const dims = v.request.dims;
          const name = volumeFileName(v.request);
          const entry = list.find((x) => x.name === name);
          if (!entry) { skipped.push(`volume ${v.label}: not generated yet (the volume suite writes ${VOLUME_CACHE})`); continue; }
          if (dims[0] * dims[1] * dims[2] > MAX_VOLUME_VOXELS) { skipped.push(`volume ${v.label}: ${dimsText(dims)} takes minutes to refine on SwiftShader; snapshot it by hand with the command below`); continue; }
          const query = new URLSearchParams({ volume: entry.id }).toString();
          shots.push(await shoot(ctx, server, { kind: 'volume', label: `${v.label}, fully refined`, query }, dir, images, timeoutMs));
        }
      });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    return {
      id: 'snapshots',
      title: 'What was measured: one snapshot per dataset',
      description: `Made with \`pnpm -s vizstream snapshot "VIEW-URL" --out FILE.png --width ${WIDTH} --height ${HEIGHT}\` against a \`vizstream serve\` of the same data (the pictures are in the HTML report, e2e/report/index.html). Structures as the static suite measures them (impostor, Phong), trajectories at frame 0, volumes at full refinement.${skipped.length ? ` Skipped: ${skipped.join('; ')}.` : ''}`,
      tables: [{
        id: 'snapshots', title: 'Snapshots',
        note: 'command = what remakes the picture with any running `vizstream serve` on 127.0.0.1:PORT serving the same data; ms = the whole command (browser start, load, refinement, one finished frame); covered = share of the canvas that is not background.',
        columns: [{ key: 'kind', label: 'kind' }, { key: 'label', label: 'dataset' }, { key: 'status', label: 'status' }, { key: 'ms', label: 'ms', digits: 0 }, { key: 'covered', label: 'covered %', digits: 1 }, { key: 'command', label: 'command' }],
        rows: shots.map((s) => ({ kind: s.kind, label: s.label, status: s.status, ms: s.ms, covered: s.covered === null ? null : s.covered * 100, command: `\`pnpm -s vizstream snapshot "http://127.0.0.1:PORT/?${s.query}" --out ${s.kind}.png --width ${WIDTH} --height ${HEIGHT}\`` })),
      }],
      plots: [],
      images,
      summary: { columns: ['snapshot', 'status', 's', 'covered %'], rows: shots.map((s) => [`${s.kind} ${s.label}`, s.status.slice(0, 40), s.ms === null ? '–' : (s.ms / 1000).toFixed(1), s.covered === null ? '–' : (s.covered * 100).toFixed(1)]) },
      data: { shots, skipped, width: WIDTH, height: HEIGHT },
    };
  },
};

export default suite;
