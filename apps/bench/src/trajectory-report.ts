/** The trajectory suite's section: Tables 5.2–5.4, wire speed, real MD files, plots, summary, targets. */
import { bytesText, fmt } from './stats.ts';
import type { BenchContext, Cell, LinePlot, Section, Table } from './suite.ts';
import { WIRE_SPEED_KEY } from './trajectory-ladder.ts';
import { NETWORKS, type PlaybackResult, type WireSpeedResult } from './trajectory-measure.ts';
import { thesisTrajectoryRow } from './thesis-reference.ts';
import type { OffscreenRun } from './offscreen-check.ts';
import { CONFIGS, isPlayback, isWireMeasured, median, type ProbeSummary, type RealResult, type SizeResult, WIRE_SMALL_CANVAS } from './trajectory-results.ts';

const n = (x: number | undefined | null): Cell => (x === undefined || x === null || !Number.isFinite(x) ? null : x);

/** A playback figure as median (min–max) over its repeated windows (one window: the value). */
function runsCell(p: PlaybackResult | null, key: 'fps' | 'msPerFrame'): Cell {
  if (!p || !Number.isFinite(p[key])) return null;
  const values = (p.runs ?? [{ fps: p.fps, msPerFrame: p.msPerFrame }]).map((r) => r[key]).filter(Number.isFinite);
  if (values.length === 0) return null;
  return { median: median(values), min: Math.min(...values), max: Math.max(...values), n: values.length, values, unit: key === 'fps' ? 'fps' : 'ms' };
}

/** Per-frame transfer times as median (min–max) over the frames measured. */
function msCell(p: ProbeSummary | undefined): Cell {
  if (!p || !Number.isFinite(p.msMedian)) return null;
  return { median: p.msMedian, min: p.msMin, max: p.msMax, n: p.frames, values: [], unit: 'ms' };
}

function bytesTable(results: SizeResult[]): Table {
  return {
    id: 'trajectory-bytes', title: 'Bytes per frame (Table 5.2, memory column)',
    note: 'Mean size of the binary frame message over frames 0… of the trajectory (a key frame every 10 in format 2; format 1 frames are all self-contained and also carry radius and colour per atom). "best delta" = the smaller of delta + zigzag-varint with and without Snappy. DCD = the source file\'s own bytes/atom/frame. thesis = Table 5.2\'s memory per frame for its system of the same size in its optimized layout (as printed), which our format 1 reproduces.',
    columns: [
      { key: 'atoms', label: 'atoms', digits: 0 }, { key: 'frames', label: 'frames measured', digits: 0 },
      { key: 'f1', label: 'format 1 B/frame', digits: 0 }, { key: 'f1a', label: 'f1 B/atom', digits: 2 },
      { key: 'raw', label: 'f2 raw B/frame', digits: 0 }, { key: 'rawa', label: 'raw B/atom', digits: 2 },
      { key: 'chain', label: 'best delta chain' }, { key: 'best', label: 'best B/frame', digits: 0 }, { key: 'besta', label: 'best B/atom', digits: 3 },
      { key: 'dcd', label: 'DCD B/atom', digits: 2 },
      { key: 'thesis', label: 'thesis optimized (f1 layout) B/frame' },
    ],
    rows: results.map((r) => {
      const best = r.best ? r.bytes[r.best] : undefined;
      return {
        atoms: r.atoms, frames: r.bytes.f1?.frames ?? null,
        f1: n(r.bytes.f1?.bytesMean), f1a: n(r.bytes.f1?.bytesPerAtom), raw: n(r.bytes.f2raw?.bytesMean), rawa: n(r.bytes.f2raw?.bytesPerAtom),
        chain: best?.chains.find((c) => c.includes('delta')) ?? best?.chains[0] ?? null, best: n(best?.bytesMean), besta: n(best?.bytesPerAtom),
        dcd: r.dcdBytes / (r.atoms * r.frames),
        thesis: thesisTrajectoryRow(r.atoms)?.bytesOptimized ?? null,
      };
    }),
  };
}

function transferTable(results: SizeResult[]): Table {
  const rows: Record<string, Cell>[] = [];
  for (const r of results) for (const net of NETWORKS) {
    const t = r.transfer[net.id];
    if (!t) continue;
    // What the emulated link alone would give (RTT + bytes / throughput): a yardstick for the emulation, not a measurement.
    const model = net.bytesPerSecond > 0 && t.f2best ? net.latencyMs + (1000 * t.f2best.bytesMean) / net.bytesPerSecond : null;
    const th = thesisTrajectoryRow(r.atoms);
    const thesis = th === null ? null : net.id === 'lan' ? th.lanMsOptimized : net.id === 'wifi' ? th.wifiMsOptimized : null;
    rows.push({ atoms: r.atoms, network: net.label, f1: msCell(t.f1), raw: msCell(t.f2raw), best: msCell(t.f2best), model: n(model), rate: n(t.f2raw?.mbps), thesis });
  }
  return {
    id: 'trajectory-transfer', title: 'Transfer ms per frame (Table 5.2, transfer columns)',
    note: 'Median (min–max) over the frames of request (`next`) → binary frame message received, from a raw WebSocket client in the page (server read + encode + transfer; no decode, no draw). LAN and Wi-Fi are Chromium\'s CDP `Network.emulateNetworkConditions` (latency per round trip, throughput both ways), which in this Chromium also throttles WebSocket traffic; loopback is unthrottled. "link model" = RTT + bytes / throughput of the emulated link for the f2 best frame, computed, not measured: where the measured time is far above it, Chromium\'s WebSocket throttling (which paces the socket\'s reads) is the bottleneck, not the link it emulates. MB/s = raw-format bytes over request→receipt time. thesis = Table 5.2\'s laptop transfer of the optimized layout (format 1\'s) for its system of the same size, mean of 100 transfers over its real gigabit LAN or 65 Mbit/s Wi-Fi.',
    columns: [
      { key: 'atoms', label: 'atoms', digits: 0 }, { key: 'network', label: 'network' },
      { key: 'f1', label: 'format 1 ms', digits: 1 }, { key: 'raw', label: 'f2 raw ms', digits: 1 }, { key: 'best', label: 'f2 best delta ms', digits: 1 },
      { key: 'model', label: 'link model ms (f2 best)', digits: 1 }, { key: 'rate', label: 'f2 raw MB/s', digits: 1 },
      { key: 'thesis', label: 'thesis ms (optimized layout, laptop)', digits: 1 },
    ],
    rows,
  };
}

function httpTable(results: SizeResult[]): Table | null {
  const h = results.find((r) => r.http)?.http;
  if (!h) return null;
  return {
    id: 'trajectory-emulation', title: 'Emulation check: HTTP fetch under the same conditions',
    note: 'The app\'s module script fetched with `cache: \'no-store\'` (median of 3) under each emulated network, beside the link model (RTT + bytes / throughput): how faithfully CDP emulates the link for plain HTTP, to read the WebSocket rows above against.',
    columns: [{ key: 'network', label: 'network' }, { key: 'bytes', label: 'bytes', digits: 0 }, { key: 'ms', label: 'fetch ms', digits: 1 }, { key: 'model', label: 'link model ms', digits: 1 }, { key: 'mbs', label: 'MB/s', digits: 1 }],
    rows: NETWORKS.filter((net) => h[net.id]).map((net) => {
      const x = h[net.id]!;
      return { network: net.label, bytes: x.bytes, ms: n(x.msMedian), model: net.bytesPerSecond > 0 ? net.latencyMs + (1000 * x.bytes) / net.bytesPerSecond : null, mbs: n(x.bytes / 1000 / x.msMedian) };
    }),
  };
}

function playbackTable(results: SizeResult[], reps: { reps: number; repsLarge: number }): Table {
  return {
    id: 'trajectory-playback', title: 'Playback in every-frame mode (Tables 5.3–5.4)',
    note: `Loopback. Thesis mode: the player requests frame k+1 once frame k's draw call is issued; no rate limit, no frame skipped; looping. fps = frames received per second over the window, median (min–max) over ${reps.reps} window(s) below 500 k atoms and ${reps.repsLarge} from 500 k; ms = the player's mean request → draw call (same windows); longest = longest main-thread task (PerformanceObserver) in any window. thesis = Table 5.4 (optimized layout; GTX 660 Ti PC over LAN, GT 640M laptop over Wi-Fi) for the system of the same size; its small systems sit at the 60 Hz display rate.`,
    columns: [
      { key: 'atoms', label: 'atoms', digits: 0 },
      { key: 'f1', label: 'format 1 fps', digits: 1 }, { key: 'f1ms', label: 'f1 ms', digits: 1 },
      { key: 'raw', label: 'f2 raw fps', digits: 1 }, { key: 'rawms', label: 'raw ms', digits: 1 },
      { key: 'best', label: 'f2 best delta fps', digits: 1 }, { key: 'bestms', label: 'best ms', digits: 1 },
      { key: 'long', label: 'longest task ms', digits: 0 }, { key: 'cov', label: 'screen covered %', digits: 1 },
      { key: 'thPc', label: 'thesis 5.4 PC LAN fps', digits: 1 }, { key: 'thLaptop', label: 'thesis 5.4 laptop Wi-Fi fps', digits: 1 },
    ],
    rows: results.map((r) => {
      const p = r.playback;
      const ok = (k: 'f1' | 'f2raw' | 'f2best') => (isPlayback(p[k]) ? p[k] : null);
      return {
        atoms: r.atoms, f1: runsCell(ok('f1'), 'fps'), f1ms: runsCell(ok('f1'), 'msPerFrame'), raw: runsCell(ok('f2raw'), 'fps'), rawms: runsCell(ok('f2raw'), 'msPerFrame'),
        best: runsCell(ok('f2best'), 'fps'), bestms: runsCell(ok('f2best'), 'msPerFrame'),
        long: n(Math.max(...(['f1', 'f2raw', 'f2best'] as const).map((k) => ok(k)?.longestTaskMs ?? NaN).filter(Number.isFinite))),
        cov: r.coverage === null ? null : r.coverage * 100,
        thPc: thesisTrajectoryRow(r.atoms)?.fpsOptimizedPcLan ?? null, thLaptop: thesisTrajectoryRow(r.atoms)?.fpsOptimizedLaptopWifi ?? null,
      };
    }),
  };
}

function wireTable(results: SizeResult[], wireKey: string, canvas: { width: number; height: number }): Table {
  const r = results.find((x) => x.key === wireKey);
  const range = (xs: number[] | undefined) => (xs && xs.length > 1 ? `${Math.min(...xs).toFixed(1)}–${Math.max(...xs).toFixed(1)} (${xs.length})` : null);
  const row = (where: string, w: WireSpeedResult | null) => isWireMeasured(w)
    ? { atoms: r!.atoms, where, status: `measured (${w.mode}${w.transport ? `, ${w.transport}` : ''}${w.window !== null ? `, window ${w.window}` : ''})`, rec: w.receivedFps, range: range(w.samples), dec: w.decodedFps, drawn: w.drawnFps, mbs: w.bytes / 1000 / w.ms, long: w.longestTaskMs }
    : { atoms: r!.atoms, where, status: w ? `skipped: ${w.skipped}` : 'not run', rec: null, range: null, dec: null, drawn: null, mbs: null, long: null };
  const sock = r?.wireSocket ?? null;
  const socketRow = sock === null
    ? null
    : 'error' in sock
      ? { atoms: r!.atoms, where: 'server + socket alone (Node client)', status: `failed: ${sock.error}`, rec: null, range: null, dec: null, drawn: null, mbs: null, long: null }
      : { atoms: r!.atoms, where: 'server + socket alone (Node client)', status: `measured (window ${sock.window}, ${sock.frames} frames)`, rec: sock.fps, range: range(sock.samples), dec: null, drawn: null, mbs: sock.mbs, long: null };
  return {
    id: 'trajectory-wire', title: 'Wire speed (format 2 raw u16, loopback)',
    note: `Page mode \`wire-speed\` (\`/?trajectory=&top=&mode=wire-speed\`, \`setMode\`, \`trajectory()\`): frames requested as fast as they are delivered (the player's window of frames in flight), each received, decoded and uploaded; the newest frame drawn whenever the rasterizer is free. The player's transport is \`auto\` (HTTP stream of GET /api/trajectory-frames from 1 MB frames, socket requests below; docs/wire-format.md); the default canvas is measured again with the frames as socket requests for the comparison. Measured on the default canvas (the target's row) and on a ${WIRE_SMALL_CANVAS.width}×${WIRE_SMALL_CANVAS.height} canvas, where SwiftShader's draws take less of the 2 cores that the server, the socket and the upload share; "server + socket alone" is a WebSocket client in the bench's Node process (no browser) on the same session type and window: server read + quantize + encode + send over loopback, the ceiling of the end-to-end figure on this machine. "Draws held" (diagnostic, not the target's row) is the default canvas with \`holdDraws(true)\`: every frame received, decoded and uploaded in the browser, none drawn, which shows the pipeline apart from SwiftShader, whose multi-second draw of ~1 M spheres holds the GPU process, and every upload behind it, for its whole length (a GPU draws it in milliseconds). Each row is the median of the repeated windows (min–max of received /s beside it); the longest task is the longest in any window. Target: ≥ 30 frames/s received + decoded + uploaded with the longest main-thread task < 50 ms.`,
    columns: [
      { key: 'atoms', label: 'atoms', digits: 0 }, { key: 'where', label: 'measured where' }, { key: 'status', label: 'status' },
      { key: 'rec', label: 'received /s', digits: 1 }, { key: 'range', label: 'min–max (windows)' }, { key: 'dec', label: 'decoded /s', digits: 1 }, { key: 'drawn', label: 'drawn /s', digits: 1 },
      { key: 'mbs', label: 'MB/s', digits: 1 }, { key: 'long', label: 'longest task ms', digits: 0 },
    ],
    rows: r ? [row(`browser, ${canvas.width}×${canvas.height}`, r.wireSpeed), ...(r.wireSpeedSocket ? [row(`browser, ${canvas.width}×${canvas.height}, frames as socket requests`, r.wireSpeedSocket)] : []), ...(r.wireSpeedSmall ? [row(`browser, ${WIRE_SMALL_CANVAS.width}×${WIRE_SMALL_CANVAS.height}`, r.wireSpeedSmall)] : []), ...(r.wireSpeedHeld ? [row(`browser, ${canvas.width}×${canvas.height}, draws held (diagnostic)`, r.wireSpeedHeld)] : []), ...(socketRow ? [socketRow] : [])] : [],
  };
}

function realTable(real: RealResult[]): Table {
  return {
    id: 'trajectory-real', title: 'Real MD: format 2 bytes/atom/frame beside the file\'s own',
    note: 'Every frame of the file over loopback through the real server (a key frame every 10). File = file bytes / (atoms × frames): DCD is float32, XTC is GROMACS\'s own lossy compression (0.001 nm precision).',
    columns: [
      { key: 'name', label: 'trajectory' }, { key: 'atoms', label: 'atoms', digits: 0 }, { key: 'frames', label: 'frames', digits: 0 },
      { key: 'raw', label: 'f2 raw', digits: 3 }, { key: 'delta', label: 'f2 delta', digits: 3 }, { key: 'snappy', label: 'f2 delta + Snappy', digits: 3 },
      { key: 'file', label: 'file B/atom', digits: 3 }, { key: 'fmt', label: 'file format' },
    ],
    rows: real.map((r) => ({
      name: r.name, atoms: r.atoms, frames: r.frames, raw: n(r.bytes.f2raw?.bytesPerAtom), delta: n(r.bytes.f2delta?.bytesPerAtom), snappy: n(r.bytes.f2deltaSnappy?.bytesPerAtom),
      file: r.fileBytes / (r.atoms * r.frames), fmt: r.format,
    })),
  };
}

function line(id: string, title: string, yLabel: string, series: { name: string; pts: [number, number][] }[]): LinePlot {
  return { kind: 'line', id, title, xLabel: 'atoms', yLabel, xLog: true, yLog: true, series: series.map((s) => ({ name: s.name, points: s.pts.filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y) && y > 0).map(([x, y]) => ({ x, y })) })) };
}

function offscreenTable(o: { atoms: number; runs: OffscreenRun[] | string }): Table {
  const rows = typeof o.runs === 'string' ? [] : (['main', 'worker'] as const).map((where) => {
    const runs = (o.runs as OffscreenRun[]).filter((r) => r.where === where);
    const fps = runs.map((r) => r.fps).filter(Number.isFinite);
    return {
      where: where === 'main' ? 'main thread (the player\'s design)' : 'OffscreenCanvas in a dedicated worker',
      fps: fps.length ? { median: median(fps), min: Math.min(...fps), max: Math.max(...fps), n: fps.length, values: fps, unit: 'fps' } : null,
      long: runs.length ? Math.max(...runs.map((r) => r.longestTaskMs)) : null,
      runs: runs.length,
    };
  });
  const ratio = rows.length === 2 && rows[0]!.fps && rows[1]!.fps ? rows[1]!.fps.median / rows[0]!.fps.median : null;
  return {
    id: 'trajectory-offscreen', title: 'Main thread or OffscreenCanvas worker (the issue\'s "do it if it measures better")',
    note: `${typeof o.runs === 'string' ? `Not measured: ${o.runs}. ` : ''}The same loop both ways, alternated in one browser: upload a new frame of ${o.atoms.toLocaleString('en-US')} u16 positions (bufferSubData), draw them as 2-pixel points, fence, and poll the fence without blocking, as the player's wire-speed mode does; frames/s median (min–max) over the runs, and the main thread's longest task in any run (PerformanceObserver 'longtask'). Worker ÷ main: ${ratio === null ? '–' : ratio.toFixed(2)}. The player keeps rendering on the main thread unless the worker row is clearly faster: its main thread already stays free of long tasks (wire-speed table), and on SwiftShader the draws run in the GPU process either way.`,
    columns: [{ key: 'where', label: 'renderer runs on' }, { key: 'fps', label: 'frames/s', digits: 2 }, { key: 'long', label: 'longest main-thread task ms', digits: 0 }, { key: 'runs', label: 'runs', digits: 0 }],
    rows,
  };
}

export function buildSection(o: { ctx: BenchContext; quick: boolean; source: string; results: SizeResult[]; real: RealResult[] | string; wireKey: string; offscreen?: { atoms: number; runs: OffscreenRun[] | string } }): Section {
  const { results, real } = o;
  const fps = (r: SizeResult, k: 'f1' | 'f2raw' | 'f2best') => { const p = r.playback[k]; return isPlayback(p) ? p.fps : NaN; };
  const plots: LinePlot[] = [
    line('trajectory-bytes', 'Bytes per frame', 'bytes / frame', [
      { name: 'format 1', pts: results.map((r) => [r.atoms, r.bytes.f1?.bytesMean ?? NaN]) },
      { name: 'format 2 raw', pts: results.map((r) => [r.atoms, r.bytes.f2raw?.bytesMean ?? NaN]) },
      { name: 'format 2 best delta', pts: results.map((r) => [r.atoms, r.best ? r.bytes[r.best]?.bytesMean ?? NaN : NaN]) },
    ]),
    line('trajectory-transfer', 'Transfer ms per frame, format 2 best delta', 'ms / frame', NETWORKS.map((net) => ({ name: net.label, pts: results.map((r) => [r.atoms, r.transfer[net.id]?.f2best?.msMedian ?? NaN] as [number, number]) }))),
    line('trajectory-fps', 'Every-frame playback', 'frames / s', [
      { name: 'format 1', pts: results.map((r) => [r.atoms, fps(r, 'f1')]) },
      { name: 'format 2 raw', pts: results.map((r) => [r.atoms, fps(r, 'f2raw')]) },
      { name: 'format 2 best delta', pts: results.map((r) => [r.atoms, fps(r, 'f2best')]) },
    ]),
  ];
  const http = httpTable(results);
  const tables = [bytesTable(results), transferTable(results), ...(http ? [http] : []), playbackTable(results, o.ctx.config), wireTable(results, o.wireKey, o.ctx.config)];
  if (typeof real !== 'string') tables.push(realTable(real));
  if (o.offscreen) tables.push(offscreenTable(o.offscreen));
  const wr = results.find((r) => r.key === o.wireKey);
  const w = wr?.wireSpeed ?? null;
  const onTarget = o.wireKey === WIRE_SPEED_KEY;
  const targets: NonNullable<Section['targets']> = [];
  if (isWireMeasured(w)) {
    const rate = Math.min(w.receivedFps, w.decodedFps);
    const small = wr!.wireSpeedSmall;
    const sock = wr!.wireSocket;
    const held = wr!.wireSpeedHeld ?? null;
    const context = [
      isWireMeasured(small) ? `${WIRE_SMALL_CANVAS.width}×${WIRE_SMALL_CANVAS.height} canvas ${Math.min(small.receivedFps, small.decodedFps).toFixed(1)}` : null,
      isWireMeasured(held) ? `draws held ${Math.min(held.receivedFps, held.decodedFps).toFixed(1)}, longest task ${held.longestTaskMs.toFixed(0)} ms` : null,
      sock && !('error' in sock) ? `server + socket alone ${sock.fps.toFixed(1)}` : null,
    ].filter((x) => x !== null);
    targets.push({ name: `wire speed ≥ 30 frames/s received+decoded+uploaded, ${wr!.atoms.toLocaleString('en-US')} atoms, loopback`, value: `${rate.toFixed(1)} frames/s at ${o.ctx.config.width}×${o.ctx.config.height}${context.length ? ` (${context.join('; ')})` : ''}${onTarget ? '' : ' (not the ~1 M-atom case: target not judged)'}`, met: onTarget ? rate >= 30 : null });
    targets.push({ name: 'main thread\'s longest task during wire-speed playback < 50 ms', value: `${w.longestTaskMs.toFixed(0)} ms`, met: onTarget ? w.longestTaskMs < 50 : null });
  } else {
    targets.push({ name: 'wire speed ≥ 30 frames/s at ~1 M atoms with longest task < 50 ms', value: w ? `skipped: ${w.skipped}` : 'not run', met: null });
  }
  const summaryRows = results.map((r) => {
    const best = r.best ? r.bytes[r.best] : undefined;
    return [r.atoms.toLocaleString('en-US'), bytesText(r.bytes.f1?.bytesMean), bytesText(r.bytes.f2raw?.bytesMean), fmt(best?.bytesPerAtom, 3),
      fmt(r.transfer.loopback?.f2best?.msMedian, 1), fmt(r.transfer.wifi?.f2best?.msMedian, 1), fmt(fps(r, 'f1'), 1), fmt(fps(r, 'f2raw'), 1), fmt(fps(r, 'f2best'), 1)];
  });
  if (typeof real !== 'string') for (const r of real) summaryRows.push([`${r.name} (file ${fmt(r.fileBytes / (r.atoms * r.frames), 2)} B/atom)`, '', bytesText(r.bytes.f2raw?.bytesMean), fmt(Math.min(r.bytes.f2delta?.bytesPerAtom ?? NaN, r.bytes.f2deltaSnappy?.bytesPerAtom ?? NaN), 3), '', '', '', '', '']);
  return {
    id: 'trajectories',
    title: 'Trajectories (Tables 5.2–5.4)',
    description: `Synthetic trajectories from ${o.source}, truncated or tiled to each size, rigid motion per chain + 3 low-frequency modes + a per-atom oscillation (fixtures/generate-trajectory.ts; 0.1–0.5 Å between frames), written as CHARMM DCD + PDB and served by a fresh \`vizstream serve\` per size; pages draw with Phong shading (\`lighting=phong\`, as in the static suite; SSAO is the deferred suite's). ${o.quick ? 'Quick run: the small sizes only.' : 'Full ladder.'} Frame formats: ${Object.values(CONFIGS).map((c) => c.label).join('; ')}.${typeof real === 'string' ? ` Real MD: ${real}.` : ''}`,
    tables,
    plots,
    images: [],
    summary: { columns: ['atoms', 'f1 B/frame', 'f2 raw B/frame', 'best B/atom', 'loop ms', 'wifi ms', 'f1 fps', 'raw fps', 'best fps'], rows: summaryRows },
    targets,
    data: { results, real, offscreen: o.offscreen ?? null, wireKey: o.wireKey, networks: NETWORKS, quick: o.quick, configs: CONFIGS, mode: o.ctx.config.mode },
  };
}
