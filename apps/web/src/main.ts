/**
 * Entry point: wires controls, viewer, worker loader, render loop, URL state and the
 * `window.vizstream` API together, then opens the structure the URL names (or the default).
 */
import { App } from './app.ts';
import { listStructures, uploadFile, type StructureEntry } from './api.ts';
import { byId } from './dom.ts';
import { installDropTarget } from './drop-target.ts';
import { installInteraction } from './interaction.ts';
import { LoaderClient } from './loader-client.ts';
import { Presenter } from './presenter.ts';
import { RenderLoop } from './render-loop.ts';
import { StatsOverlay } from './stats-overlay.ts';
import { Banner, ProgressBar, StatusLine, TimingTable } from './ui-feedback.ts';
import { Controls } from './ui-controls.ts';
import { readViewFromUrl, UrlSync } from './url-state.ts';
import { ViewerHost } from './viewer-host.ts';
import { installGlobal } from './vizstream-global.ts';
import { pickDefaultStructure, resolveStructureParam } from './default-structure.ts';

const initial = readViewFromUrl();
const banner = new Banner();
const progress = new ProgressBar();
const presenter = new Presenter(new StatusLine(), new TimingTable());
const urlSync = new UrlSync();
const statsOverlay = new StatsOverlay(byId('stage'));
const viewport = byId('viewport');

let atomsDrawn = 0;
let upload: { ms: number; bytes: number; id: string } | null = null;

const host = new ViewerHost(viewport, {
  resized: () => loop.request(),
  error: (message) => app.reportError(message),
  restored: () => loop.request(),
});
const loop = new RenderLoop(
  {
    advance(dt, dps) {
      host.spin((dps * dt * Math.PI) / 180);
    },
    draw(sync) {
      statsOverlay.begin();
      try {
        return host.draw(sync);
      } finally {
        statsOverlay.end();
      }
    },
    drawn(info) {
      atomsDrawn = info.atomsDrawn;
      presenter.live(app.shown, { renderer: host.kind ?? app.view.renderer, atomsDrawn, fps: loop.spinning ? loop.fps() : null, frameMs: info.frameMs });
    },
  },
  (e) => app.reportError(`Rendering failed: ${e.message}`),
);

const app = new App(initial, host, new LoaderClient(), loop, {
  viewChanged(v) {
    controls.setView(v);
    urlSync.write(v);
  },
  progress: (label, fraction) => progress.set(label, fraction),
  progressDone: () => progress.hide(),
  error: (message) => banner.show(message),
  ok: () => banner.hide(),
  shownChanged(s) {
    controls.nameStructure(s.structure, s.name);
    presenter.timings(s, upload && upload.id === s.structure ? upload : null);
    presenter.live(s, { renderer: host.kind ?? app.view.renderer, atomsDrawn, fps: null, frameMs: loop.lastFrameMs }, true);
  },
});

function cameraChanged(): void {
  const c = host.cameraString();
  if (c) app.view.camera = c;
  urlSync.write(app.view);
  loop.request();
}

function setSpin(dps: number): void {
  loop.setSpin(dps);
  controls.setSpinning(dps !== 0);
  if (dps === 0) cameraChanged();
}

function openFile(file: File): void {
  const t0 = performance.now();
  progress.set(ProgressBar.bytes(`Uploading ${file.name}:`, 0, file.size), 0);
  void app.loadAfter(async () => {
    const id = await uploadFile(file, (l, t) => progress.set(ProgressBar.bytes(`Uploading ${file.name}:`, l, t), t ? l / t : null)).promise;
    upload = { ms: performance.now() - t0, bytes: file.size, id };
    controls.nameStructure(id, file.name);
    void refreshList();
    return id;
  });
}

let entries: StructureEntry[] = [];
async function refreshList(): Promise<StructureEntry[]> {
  entries = await listStructures();
  controls.setStructures(entries);
  controls.setView(app.view);
  return entries;
}

const controls = new Controls({
  structure: (id) => void app.load(id),
  pdbId: (id) => void app.load(id),
  file: openFile,
  assembly: (a) => void app.setAssembly(a),
  color: (c) => void app.setColor(c),
  renderer: (r) => void app.setRenderer(r),
  pre: (p) => void app.setPreprocess(p),
  fit() {
    host.fit();
    cameraChanged();
  },
  spin: (on) => setSpin(on ? 30 : 0),
  invalid: (msg) => app.reportError(msg),
});
controls.setView(initial);

installInteraction(viewport, {
  rotate: (dx, dy) => host.rotate(dx, dy),
  pan: (dx, dy) => host.pan(dx, dy),
  zoom: (f) => host.zoom(f),
  fit: () => host.fit(),
  changed: cameraChanged,
});
installDropTarget(openFile, (msg) => app.reportError(msg));
installGlobal({
  app,
  host,
  loop,
  atomsDrawn: () => atomsDrawn,
  spin: setSpin,
  cameraChanged,
  flushUrl: () => urlSync.flush(),
});

async function start(): Promise<void> {
  try {
    host.ensure(initial.renderer);
    loop.request();
  } catch (e) {
    app.reportError(`Cannot start the ${initial.renderer} renderer: ${(e as Error).message}`);
  }
  let list: StructureEntry[] = [];
  try {
    list = await refreshList();
  } catch (e) {
    app.reportError((e as Error).message);
  }
  const structure = initial.structure ? resolveStructureParam(initial.structure, list) : pickDefaultStructure(list);
  if (!structure) {
    void app.loadAfter(() => Promise.reject(new Error('The server lists no structures; open a file or type a PDB id')));
    return;
  }
  void app.load(structure, initial.assembly, initial.camera);
}

void start();
