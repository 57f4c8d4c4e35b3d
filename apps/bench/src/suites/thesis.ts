/**
 * The thesis's published figures (thesis-reference.ts), printed once so a reader can put them
 * beside the measured sections row by row: Table 4.1 next to "Static molecules", Tables 5.2–5.4
 * next to "Trajectories" (whose tables also carry the thesis row of the same size in their own
 * columns), and the findings stated for Figures 6.6–6.7 next to "Volumes". Nothing is measured
 * here; the section is regenerated with `pnpm -s bench --only thesis --merge-docs`.
 */
import type { BenchSuite, Section, Table } from '../suite.ts';
import {
  THESIS_STATIC_PLATFORM, THESIS_TABLE_4_1, THESIS_TABLES_5_2_TO_5_4, THESIS_TRAJECTORY_PLATFORM, THESIS_VOLUME_FINDINGS, THESIS_VOLUME_PLATFORM,
} from '../thesis-reference.ts';

function staticTable(): Table {
  return {
    id: 'thesis-4-1', title: 'Table 4.1 as published (grid density 5)',
    note: `${THESIS_STATIC_PLATFORM}. Client = grid built in the browser (JavaScript), server = grid built by the Java server; Mem. = bytes sent; Loading = download (server column: includes its preprocessing); WebGL fps from glFinish-bounded draws; OpenGL = the same ray caster as a desktop C++ program. Our "Table 4.1 reproduced" uses 1CRN (crambin, the same 327 atoms as 1CCN), 4E43, 3sn6, 4YVS, a tiled adk system and the 3J6R assembly, at 1280×720 on SwiftShader.`,
    columns: [
      { key: 'pdb', label: 'PDB' }, { key: 'atoms', label: 'atoms', digits: 0 },
      { key: 'cp', label: 'client preproc. ms', digits: 0 }, { key: 'cm', label: 'client mem.' }, { key: 'cl', label: 'client loading ms', digits: 0 },
      { key: 'sp', label: 'server preproc. ms', digits: 0 }, { key: 'sm', label: 'server mem.' }, { key: 'sl', label: 'server loading ms', digits: 0 },
      { key: 'webgl', label: 'WebGL fps', digits: 0 }, { key: 'gl', label: 'OpenGL fps', digits: 0 }, { key: 'grid', label: 'grid res.' },
    ],
    rows: THESIS_TABLE_4_1.map((r) => ({
      pdb: r.pdb, atoms: r.atoms, cp: r.clientPreprocMs, cm: r.clientBytes, cl: r.clientLoadingMs,
      sp: r.serverPreprocMs, sm: r.serverBytes, sl: r.serverLoadingMs, webgl: r.webglFps, gl: r.openglFps, grid: r.grid.join('×'),
    })),
  };
}

function trajectoryTable(): Table {
  return {
    id: 'thesis-5-2-5-4', title: 'Tables 5.2–5.4 as published (plain float layout, and the optimized quantized layout = our format 1)',
    note: `${THESIS_TRAJECTORY_PLATFORM}. Transfer = the laptop's mean over 100 transfers, request → data received; fps include the upload to the GPU (Table 5.3: plain layout, laptop with the Intel GPU and with the NVIDIA GPU; Table 5.4: optimized layout, laptop with the NVIDIA GPU). Our ladder (Trajectories section) uses the same sizes, and its tables repeat the optimized-layout figures in "thesis" columns.`,
    columns: [
      { key: 'name', label: 'system' }, { key: 'atoms', label: 'atoms', digits: 0 },
      { key: 'bp', label: 'plain B/frame' }, { key: 'bo', label: 'optimized B/frame' },
      { key: 'lp', label: 'LAN ms plain', digits: 1 }, { key: 'lo', label: 'LAN ms opt.', digits: 1 }, { key: 'wp', label: 'Wi-Fi ms plain', digits: 1 }, { key: 'wo', label: 'Wi-Fi ms opt.', digits: 1 },
      { key: 'f3pc', label: '5.3 PC LAN fps', digits: 1 }, { key: 'f3li', label: '5.3 laptop LAN fps Intel (NVIDIA)' }, { key: 'f3wi', label: '5.3 laptop Wi-Fi fps Intel (NVIDIA)' },
      { key: 'f4pc', label: '5.4 PC LAN fps', digits: 1 }, { key: 'f4l', label: '5.4 laptop LAN fps', digits: 1 }, { key: 'f4w', label: '5.4 laptop Wi-Fi fps', digits: 1 },
    ],
    rows: THESIS_TABLES_5_2_TO_5_4.map((r) => ({
      name: r.name, atoms: r.atoms, bp: r.bytesPlain, bo: r.bytesOptimized,
      lp: r.lanMsPlain, lo: r.lanMsOptimized, wp: r.wifiMsPlain, wo: r.wifiMsOptimized,
      f3pc: r.fpsPlainPcLan,
      f3li: `${r.fpsPlainLaptopLanIntel ?? '–'} (${r.fpsPlainLaptopLanNvidia})`, f3wi: `${r.fpsPlainLaptopWifiIntel ?? '–'} (${r.fpsPlainLaptopWifiNvidia})`,
      f4pc: r.fpsOptimizedPcLan, f4l: r.fpsOptimizedLaptopLan, f4w: r.fpsOptimizedLaptopWifi,
    })),
  };
}

function volumeTable(): Table {
  return {
    id: 'thesis-6-6-6-7', title: 'Figures 6.6–6.7: what the thesis states in numbers and words',
    note: `${THESIS_VOLUME_PLATFORM}. The figures themselves are plots; these are the statements the text makes about them, to read against our "Figures 6.6 / 6.7" and frame-rate tables (Volumes section).`,
    columns: [{ key: 'figure', label: 'figure' }, { key: 'finding', label: 'published finding' }],
    rows: THESIS_VOLUME_FINDINGS.map((f) => ({ figure: f.figure, finding: f.finding })),
  };
}

const suite: BenchSuite = {
  id: 'thesis',
  title: 'The thesis\'s published figures',
  order: 5,
  async run(): Promise<Section> {
    return {
      id: 'thesis',
      title: 'The thesis\'s published figures',
      description: 'Typed in from the seed thesis (chapters 4–6) so the measured sections can be read against them row by row. Different hardware, browsers and years: compare the shape (how figures scale with size, link and format), not the absolute values.',
      tables: [staticTable(), trajectoryTable(), volumeTable()],
      plots: [],
      images: [],
      summary: { columns: [], rows: [] },
      reference: true,
      data: { table41: THESIS_TABLE_4_1, tables52to54: THESIS_TABLES_5_2_TO_5_4, volume: THESIS_VOLUME_FINDINGS },
    };
  },
};

export default suite;
