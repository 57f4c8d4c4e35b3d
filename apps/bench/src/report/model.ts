import type { BenchConfig, Section } from '../suite.ts';

export interface Environment {
  cpuModel: string;
  cores: number;
  hardwareConcurrency: number | null;
  memoryGiB: number;
  os: string;
  node: string;
  browser: string;
  userAgent: string | null;
  webglRenderer: string | null;
  webgl1Renderer: string | null;
  chromiumPath: string;
  chromiumFlags: string[];
  gitCommit: string | null;
  /** os.loadavg() when the run started (1, 5, 15 min): other work on a shared machine shows here. */
  loadAverage?: [number, number, number];
}

export interface Report {
  version: 1;
  date: string;
  mode: 'quick' | 'full';
  durationS: number;
  config: BenchConfig;
  environment: Environment;
  sections: Section[];
  failures: string[];
}
