import { describe, expect, it } from 'vitest';
import { mergeMarkdown } from '../src/report/text.ts';
import type { Report } from '../src/report/model.ts';
import type { Section } from '../src/suite.ts';

function section(title: string, value: number): Section {
  return {
    id: title.toLowerCase(), title, description: `${title} description`, plots: [], images: [], data: null,
    summary: { columns: [], rows: [] },
    tables: [{ id: 't', title: `${title} table`, columns: [{ key: 'a', label: 'a' }, { key: 'v', label: 'v', digits: 1 }], rows: [{ a: 'row', v: value }] }],
  };
}

function report(sections: Section[]): Report {
  return {
    version: 1, date: '2026-12-14T20:00:00.000Z', mode: 'full', durationS: 10, failures: [], sections,
    config: { mode: 'full', width: 1280, height: 720, reps: 3, repsLarge: 1, minMs: 5000, minFrames: 3, capMs: 60000, loadCapMs: 1000, spinDps: 30, structures: [], peers: false },
    environment: { cpuModel: 'cpu', cores: 2, hardwareConcurrency: 2, memoryGiB: 24, os: 'Linux', node: 'v20', browser: 'Chromium 1', userAgent: null, webglRenderer: 'SwiftShader', webgl1Renderer: null, chromiumPath: '/usr/bin/chromium', chromiumFlags: [], gitCommit: 'abcdef0123456789' },
  };
}

const previous = '# vizstream benchmarks\n\nLast full run: **old**.\n\n## Static molecules\n\nold static table\n\n## Codecs\n\nold codec table\n';

describe('mergeMarkdown', () => {
  it('replaces re-measured sections in place, keeps the others, appends new ones', () => {
    const out = mergeMarkdown(previous, report([section('Codecs', 1.5), section('Deferred shading', 2.5)]));
    expect(out).toContain('old static table');
    expect(out).not.toContain('old codec table');
    expect(out.indexOf('## Static molecules')).toBeLessThan(out.indexOf('## Codecs'));
    expect(out.indexOf('## Codecs')).toBeLessThan(out.indexOf('## Deferred shading'));
    expect(out).toMatch(/## Codecs\n\n_Measured 2026-12-14T20:00:00.000Z \(full run, default canvas 1280×720, commit abcdef0123\)\._/);
    expect(out).toContain('| row | 2.5 |');
    expect(out).toContain('Sections re-measured on 2026-12-14T20:00:00.000Z (Chromium 1, 2 cores): Codecs, Deferred shading.');
    expect(out.match(/^## /gm)).toHaveLength(3);
    expect(out).not.toMatch(/\n{3,}/);
  });

  it('merging the same run twice gives the same text', () => {
    const r = report([section('Codecs', 1.5)]);
    const once = mergeMarkdown(previous, r);
    expect(mergeMarkdown(once, r).replace(/Sections re-measured[^\n]*\n\n/g, '')).toBe(once.replace(/Sections re-measured[^\n]*\n\n/g, ''));
  });
});
