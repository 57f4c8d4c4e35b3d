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
