/**
 * Figures published in the seed thesis (../shared/seed-thesis.txt), typed in once so the report can
 * print them beside ours. They were measured on 2014–2017 desktop GPUs and browsers (hardware
 * below), not on this machine: read them as the shape to reproduce, not as a same-machine ratio.
 *
 * Tables 5.2–5.4 use a size ladder (100 … 1,356,840 atoms) that our trajectory ladder follows, so
 * `thesisTrajectoryRow(atoms)` finds the thesis row for one of our sizes (within 5 % of the atom count).
 */

export const THESIS_STATIC_PLATFORM = 'Windows 7 PC, Intel Core i7-2600 (3.4 GHz), 8 GB, NVIDIA GeForce GTX 560 Ti; Tomcat 7 server (Java); Firefox 27.0.1, WebGL 1.0 without ANGLE; canvas 768×768; server and client on one gigabit LAN';

/** Table 4.1: grid density 5; times in ms; bytes as printed. */
export interface ThesisStaticRow {
  pdb: string; atoms: number;
  clientPreprocMs: number; clientBytes: string; clientLoadingMs: number;
  serverPreprocMs: number; serverBytes: string; serverLoadingMs: number;
  webglFps: number; openglFps: number; grid: [number, number, number];
}

export const THESIS_TABLE_4_1: readonly ThesisStaticRow[] = [
  { pdb: '1CCN', atoms: 327, clientPreprocMs: 17, clientBytes: '37 kB', clientLoadingMs: 8, serverPreprocMs: 2, serverBytes: '65 kB', serverLoadingMs: 10, webglFps: 427, openglFps: 452, grid: [11, 13, 10] },
  { pdb: '1OGZ', atoms: 944, clientPreprocMs: 35, clientBytes: '49 kB', clientLoadingMs: 12, serverPreprocMs: 2, serverBytes: '185 kB', serverLoadingMs: 20, webglFps: 291, openglFps: 376, grid: [18, 14, 17] },
  { pdb: '1M40', atoms: 5712, clientPreprocMs: 248, clientBytes: '291 kB', clientLoadingMs: 49, serverPreprocMs: 7, serverBytes: '1.7 MB', serverLoadingMs: 108, webglFps: 122, openglFps: 156, grid: [28, 26, 37] },
  { pdb: '1AF6', atoms: 10050, clientPreprocMs: 309, clientBytes: '526 kB', clientLoadingMs: 68, serverPreprocMs: 12, serverBytes: '2.3 MB', serverLoadingMs: 140, webglFps: 126, openglFps: 159, grid: [38, 39, 32] },
  { pdb: '1N8R', atoms: 90418, clientPreprocMs: 2240, clientBytes: '5.4 MB', clientLoadingMs: 345, serverPreprocMs: 65, serverBytes: '20 MB', serverLoadingMs: 1800, webglFps: 30, openglFps: 47, grid: [65, 82, 82] },
];

export const THESIS_TRAJECTORY_PLATFORM = 'server: Intel Core i7-2600 (3.4 GHz), 8 GB, GTX 560 Ti, Windows 7; PC client: i7-2600, 16 GB, GTX 660 Ti, Windows 8.1, gigabit LAN; laptop client: i7-3520M (2.9 GHz), 8 GB, Intel HD 4000 and GeForce GT 640M LE, Windows 8.1, Wi-Fi rated 65 Mbit/s or gigabit LAN; Chrome 41 (ANGLE on D3D11)';

/**
 * One size of Tables 5.2–5.4. "plain" = float data; "optimized" = the quantized layout of Figure 5.2
 * (our format 1). Transfer ms are the laptop client's means over 100 transfers; fps include the
 * upload to the GPU. null = not given (the largest system did not run on the Intel GPU).
 */
export interface ThesisTrajectoryRow {
  name: string; atoms: number;
  /** Table 5.2: bytes per frame, as printed. */
  bytesPlain: string; bytesOptimized: string;
  /** Table 5.2: laptop transfer ms per frame. */
  lanMsPlain: number; lanMsOptimized: number; wifiMsPlain: number; wifiMsOptimized: number;
  /** Table 5.3 (plain layout): PC over LAN; laptop over LAN and Wi-Fi with the Intel GPU and with the NVIDIA GPU. */
  fpsPlainPcLan: number; fpsPlainLaptopLanIntel: number | null; fpsPlainLaptopLanNvidia: number; fpsPlainLaptopWifiIntel: number | null; fpsPlainLaptopWifiNvidia: number;
  /** Table 5.4 (optimized layout): PC over LAN; laptop (NVIDIA) over LAN and Wi-Fi. */
  fpsOptimizedPcLan: number; fpsOptimizedLaptopLan: number; fpsOptimizedLaptopWifi: number;
}

export const THESIS_TABLES_5_2_TO_5_4: readonly ThesisTrajectoryRow[] = [
  { name: 'peptide simulation', atoms: 100, bytesPlain: '2.8 kB', bytesOptimized: '1.3 kB', lanMsPlain: 6.16, lanMsOptimized: 6.83, wifiMsPlain: 7.5, wifiMsOptimized: 8.39,
    fpsPlainPcLan: 59.24, fpsPlainLaptopLanIntel: 59.0, fpsPlainLaptopLanNvidia: 60.5, fpsPlainLaptopWifiIntel: 59.0, fpsPlainLaptopWifiNvidia: 60.4, fpsOptimizedPcLan: 59.95, fpsOptimizedLaptopLan: 59.80, fpsOptimizedLaptopWifi: 59.84 },
  { name: 'lipase simulation (2VEO + H)', atoms: 6626, bytesPlain: '185.5 kB', bytesOptimized: '86.2 kB', lanMsPlain: 15.94, lanMsOptimized: 8.05, wifiMsPlain: 45.11, wifiMsOptimized: 22.9,
    fpsPlainPcLan: 58.99, fpsPlainLaptopLanIntel: 37.5, fpsPlainLaptopLanNvidia: 60.3, fpsPlainLaptopWifiIntel: 37.97, fpsPlainLaptopWifiNvidia: 60.1, fpsOptimizedPcLan: 59.95, fpsOptimizedLaptopLan: 59.80, fpsOptimizedLaptopWifi: 59.80 },
  { name: 'lipase + solvent simulation', atoms: 38789, bytesPlain: '1.09 MB', bytesOptimized: '0.5 MB', lanMsPlain: 55.89, lanMsOptimized: 12.49, wifiMsPlain: 234.66, wifiMsOptimized: 96.31,
    fpsPlainPcLan: 58.17, fpsPlainLaptopLanIntel: 15.17, fpsPlainLaptopLanNvidia: 51.8, fpsPlainLaptopWifiIntel: 15.33, fpsPlainLaptopWifiNvidia: 59.9, fpsOptimizedPcLan: 59.95, fpsOptimizedLaptopLan: 59.48, fpsOptimizedLaptopWifi: 58.07 },
  { name: 'mottle virus simulation', atoms: 214440, bytesPlain: '6.0 MB', bytesOptimized: '2.8 MB', lanMsPlain: 234.94, lanMsOptimized: 45.6, wifiMsPlain: 1212, wifiMsOptimized: 407.47,
    fpsPlainPcLan: 44.88, fpsPlainLaptopLanIntel: 2.52, fpsPlainLaptopLanNvidia: 10.8, fpsPlainLaptopWifiIntel: 2.50, fpsPlainLaptopWifiNvidia: 40.0, fpsOptimizedPcLan: 44.40, fpsOptimizedLaptopLan: 43.02, fpsOptimizedLaptopWifi: 40.43 },
  { name: 'simian virus (1SVA × 60)', atoms: 958980, bytesPlain: '26.8 MB', bytesOptimized: '12.5 MB', lanMsPlain: 1039, lanMsOptimized: 191.1, wifiMsPlain: 5598, wifiMsOptimized: 2242,
    fpsPlainPcLan: 41.33, fpsPlainLaptopLanIntel: 1.31, fpsPlainLaptopLanNvidia: 4.3, fpsPlainLaptopWifiIntel: 1.31, fpsPlainLaptopWifiNvidia: 15.6, fpsOptimizedPcLan: 19.93, fpsOptimizedLaptopLan: 20.50, fpsOptimizedLaptopWifi: 24.82 },
  { name: 'papillomavirus (3IYJ × 60)', atoms: 1356840, bytesPlain: '38.0 MB', bytesOptimized: '17.6 MB', lanMsPlain: 2121.9, lanMsOptimized: 284.4, wifiMsPlain: 6976, wifiMsOptimized: 3179,
    fpsPlainPcLan: 38.62, fpsPlainLaptopLanIntel: null, fpsPlainLaptopLanNvidia: 3.6, fpsPlainLaptopWifiIntel: null, fpsPlainLaptopWifiNvidia: 14.9, fpsOptimizedPcLan: 7.41, fpsOptimizedLaptopLan: 13.32, fpsOptimizedLaptopWifi: 19.17 },
];

/** The thesis row for one of our ladder sizes: the nearest atom count within 5 %, else null. */
export function thesisTrajectoryRow(atoms: number): ThesisTrajectoryRow | null {
  let best: ThesisTrajectoryRow | null = null;
  for (const r of THESIS_TABLES_5_2_TO_5_4) {
    if (Math.abs(r.atoms - atoms) > 0.05 * r.atoms) continue;
    if (!best || Math.abs(r.atoms - atoms) < Math.abs(best.atoms - atoms)) best = r;
  }
  return best;
}

export const THESIS_VOLUME_PLATFORM = 'a custom-built workstation, a Microsoft Surface Book laptop and a Samsung Galaxy S7 phone (specifications in the thesis\'s Figure 6.6); canvas 1024×768; frame rates from stats.js';

/**
 * Chapter 6 publishes Figures 6.6 and 6.7 as plots; the text states these figures and findings,
 * which are all a reader can compare against without the plots.
 */
export const THESIS_VOLUME_FINDINGS: readonly { figure: string; finding: string }[] = [
  { figure: '6.6', finding: 'hazelnuts 512³ (128 MB u8), bricks from one 512³ brick down to 64³ (585 bricks over all levels)' },
  { figure: '6.6', finding: 'Snappy roughly halves the bytes; on wired LAN it does not shorten the total (decompression costs about what the shorter transfer saves)' },
  { figure: '6.6', finding: 'on the slower links (Wi-Fi, LTE) compression cuts the total to under 50 %, and decompression is negligible beside the transfer' },
  { figure: '6.6', finding: 'the extra levels of detail add so few bytes that the total hardly changes with brick size' },
  { figure: '6.6', finding: 'recommended: 64³ bricks compressed, about 20 ms per brick on the phone; on Wi-Fi 128³ bricks give a comparable 19 ms per brick' },
  { figure: '6.7', finding: 'engine 256×256×128 (8 MB), aneurism 256³ (16 MB), hazelnuts 512³, zoomed to the largest fully visible size; MIP about twice as fast as the transfer function on both PCs, little difference on the phone, which is not interactive on the largest volume' },
];
