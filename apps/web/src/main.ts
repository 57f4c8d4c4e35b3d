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
import { RenderLoop, type FrameInfo } from './render-loop.ts';
import { StatsOverlay } from './stats-overlay.ts';
import { Banner, ProgressBar, StatusLine, TimingTable } from './ui-feedback.ts';
import { Controls } from './ui-controls.ts';
import { readViewFromUrl, UrlSync } from './url-state.ts';
import { readGridOptions } from './grid-options.ts';
import { ViewerHost } from './viewer-host.ts';
import { installGlobal } from './vizstream-global.ts';
import { pickDefaultStructure, resolveStructureParam } from './default-structure.ts';
import { TrajectoryMode } from './trajectory-mode.ts';
import { VolumeMode } from './volume-mode.ts';
import { SurfaceMode } from './surface-mode.ts';
import { needsGrid } from './view-state.ts';
import { LightingControls } from './lighting-controls.ts';
import { LightingUrlSync, readLightingFromUrl } from './lighting-url.ts';
import type { LightingSettings } from '@vizstream/render';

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
  overlayLost: () => volumes.overlayLost(),
});
const loop = new RenderLoop(
  {
    advance(dt, dps) {
      if (volumes.active) volumes.spin((dps * dt * Math.PI) / 180);
      else host.spin((dps * dt * Math.PI) / 180);
    },
    draw(sync): FrameInfo | null {
      statsOverlay.begin();
      try {
        if (volumes.active) return volumes.draw(sync);
        // A trajectory frame that arrived is uploaded before the draw call; the next one is
        // requested right after it (trajectory-player.ts).
        trajectories.beforeDraw();
        const info = host.draw(sync);
        trajectories.afterDraw();
        return info;
      } finally {
        statsOverlay.end();
      }
    },
    ready: (): boolean => volumes.active || trajectories.player.readyToDraw(),
    drawn(info) {
      if (volumes.active) return;
      atomsDrawn = info.atomsDrawn;
      const live = { renderer: host.kind ?? app.view.renderer, atomsDrawn, fps: loop.spinning ? loop.fps() : null, frameMs: info.frameMs };
      if (trajectories.active) presenter.liveTrajectory(trajectories.player.view(), live);
      else presenter.live(app.shown, live);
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
    surfaces.structureShown(s.structure);
    controls.nameStructure(s.structure, s.name);
    presenter.timings(s, upload && upload.id === s.structure ? upload : null);
    presenter.live(s, { renderer: host.kind ?? app.view.renderer, atomsDrawn, fps: null, frameMs: loop.lastFrameMs }, true);
    volumes.structureShown();
  },
});

app.gridOptions = readGridOptions(location.search);

const trajectories = new TrajectoryMode({
  host,
  loop,
  app,
  error: (message) => app.reportError(message),
  installed() {
    volumes.exit();
    banner.hide();
    presenter.timings(null, null);
    if (pendingTrajectoryCamera !== null) {
      try {
        host.setCamera(pendingTrajectoryCamera);
      } catch (e) {
        app.reportError(`Camera in the link ignored: ${(e as Error).message}`);
      }
      pendingTrajectoryCamera = null;
    }
    if (host.kind && host.kind !== app.view.renderer) {
      app.view.renderer = host.kind;
      controls.setView(app.view);
    }
    cameraChanged();
  },
  status(v) {
    presenter.liveTrajectory(v, { renderer: host.kind ?? app.view.renderer, atomsDrawn, fps: loop.spinning ? loop.fps() : null, frameMs: loop.lastFrameMs }, true);
  },
  left() {
    const structure = app.view.structure ?? pickDefaultStructure(entries);
    if (structure) void app.load(structure);
  },
});
let pendingTrajectoryCamera: string | null = null;

/** Structure requests leave trajectory mode first; a volume joins the structure's scene. */
function structureMode(): void {
  trajectories.exit();
  volumes.structureRequested();
}

const volumes: VolumeMode = new VolumeMode({
  container: viewport,
  molecule: {
    overlayContext: () => (app.shown && !trajectories.active ? host.overlayContext : null),
    setOverlay: (overlay, bounds) => {
      host.setOverlay(overlay, bounds);
      loop.request();
    },
    fit: () => {
      host.fit();
      cameraChanged();
    },
  },
  loop,
  error: (message) => app.reportError(message),
  ok: () => banner.hide(),
  entered(handover) {
    trajectories.exit();
    app.releaseScreen('a volume replaced the structure', handover);
    presenter.timings(null, null);
    byId('status').textContent = '';
  },
  left() {
    const structure = app.view.structure ?? pickDefaultStructure(entries);
    if (structure) void app.load(structure);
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
  structure: (id) => {
    structureMode();
    void app.load(id);
  },
  pdbId: (id) => {
    structureMode();
    void app.load(id);
  },
  file: (f) => {
    structureMode();
    openFile(f);
  },
  assembly: (a) => {
    structureMode();
    void app.setAssembly(a);
  },
  color: (c) => {
    if (!trajectories.active) {
      void app.setColor(c);
      return;
    }
    // The server colours the atom table: reopen at the frame on screen.
    app.view.color = c;
    urlSync.write(app.view);
    void trajectories.player.reopen({ color: c }).catch(() => undefined);
  },
  renderer: (r) => {
    if (!trajectories.active) {
      void app.setRenderer(r);
      return;
    }
    if (needsGrid(r)) {
      app.reportError('Trajectories need the impostor or polygon renderer (the grid ray casters index static atoms)');
      controls.setView(app.view);
      return;
    }
    try {
      host.setRenderer(r);
      app.view.renderer = r;
    } catch (e) {
      app.reportError((e as Error).message);
    }
    controls.setView(app.view);
    urlSync.write(app.view);
    loop.request();
  },
  pre: (p) => {
    structureMode();
    void app.setPreprocess(p);
  },
  fit() {
    if (volumes.active) volumes.fit();
    else host.fit();
    cameraChanged();
  },
  spin: (on) => setSpin(on ? 30 : 0),
  invalid: (msg) => app.reportError(msg),
});
controls.setView(initial);

const surfaces = new SurfaceMode({
  current: () => (app.shown && !trajectories.active && !volumes.active ? { structure: app.shown.structure, color: app.shown.color } : null),
  setMeshes: (meshes) => host.setMeshes(meshes),
  redraw: () => loop.nextFrame(),
  error: (message) => app.reportError(message),
});

const lightingUrl = new LightingUrlSync();
host.setLighting(readLightingFromUrl());
/** Lighting change from the panel or window.vizstream: validated by the host (throws), drawn on the next frame. */
function setLighting(change: Partial<LightingSettings>): void {
  host.setLighting(change);
  lightingControls.show(host.lighting);
  lightingUrl.write(host.lighting);
  loop.request();
}
const lightingControls = new LightingControls((change) => {
  try {
    setLighting(change);
  } catch (e) {
    app.reportError((e as Error).message);
  }
});
lightingControls.show(host.lighting);

installInteraction(viewport, {
  rotate: (dx, dy) => (volumes.active ? volumes.rotate(dx, dy) : host.rotate(dx, dy)),
  pan: (dx, dy) => (volumes.active ? volumes.pan(dx, dy) : host.pan(dx, dy)),
  zoom: (f) => (volumes.active ? volumes.zoom(f) : host.zoom(f)),
  fit: () => (volumes.active ? volumes.fit() : host.fit()),
  changed: () => (volumes.active ? loop.request() : cameraChanged()),
});
installDropTarget(openFile, (msg) => app.reportError(msg));
installGlobal({
  app,
  host,
  loop,
  atomsDrawn: () => atomsDrawn,
  spin: setSpin,
  cameraChanged,
  flushUrl: () => {
    urlSync.flush();
    trajectories.flushUrl();
    lightingUrl.flush();
  },
  trajectories,
  volumes,
  setLighting,
  surfaces,
});

async function start(): Promise<void> {
  const volumeLink = volumes.linked();
  void volumes.refreshList().catch((e: unknown) => {
    if (volumeLink) app.reportError((e as Error).message);
  });
  if (volumeLink && initial.structure) {
    // The link names a structure and a volume: the volume joins the structure's scene once shown.
    if (volumeLink.tf) volumes.setPreset(volumeLink.tf);
    volumes.openWithStructure(volumeLink);
  } else if (volumeLink) {
    // The link names a volume: show it instead of a structure (the molecule viewer is created
    // when a structure is picked).
    if (volumeLink.tf) volumes.setPreset(volumeLink.tf);
    void volumes.open(volumeLink).catch(() => undefined);
    void refreshList().catch(() => undefined);
    // the trajectory list too: its picker would otherwise say the server has none
    void trajectories.refreshList().catch(() => undefined);
    return;
  }
  try {
    host.ensure(initial.renderer);
    loop.request();
  } catch (e) {
    app.reportError(`Cannot start the ${initial.renderer} renderer: ${(e as Error).message}`);
  }
  const link = trajectories.linked();
  void trajectories.refreshList().catch((e: unknown) => {
    if (link) app.reportError((e as Error).message);
  });
  let list: StructureEntry[] = [];
  try {
    list = await refreshList();
  } catch (e) {
    app.reportError((e as Error).message);
  }
  if (link) {
    // The link names a trajectory: play that instead of a structure.
    pendingTrajectoryCamera = initial.camera;
    for (const problem of link.problems) app.reportError(problem);
    const l = link.link;
    void trajectories.open({ trajectory: l.trajectory, format: l.format, mode: l.mode, ...(l.top !== null ? { top: l.top } : {}) }, l.frame).catch(() => undefined);
    return;
  }
  const structure = initial.structure ? resolveStructureParam(initial.structure, list) : pickDefaultStructure(list);
  if (!structure) {
    void app.loadAfter(() => Promise.reject(new Error('The server lists no structures; open a file or type a PDB id')));
    return;
  }
  void app.load(structure, initial.assembly, initial.camera);
}

void start();
