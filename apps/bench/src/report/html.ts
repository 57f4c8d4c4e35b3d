/** e2e/report/index.html: one self-contained page (inline CSS, SVG and PNG data; nothing fetched at view time). */
import type { Report } from './model.ts';
import { cellText } from './cells.ts';
import { barPlotSvg, linePlotSvg } from './svg.ts';

const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

export function renderHtml(r: Report): string {
  const env = r.environment;
  let body = `<h1>vizstream performance report (${esc(r.mode)})</h1>
<p>${esc(r.date)} · ${esc(env.cpuModel)} × ${env.cores} cores · ${esc(env.os)} · Node ${esc(env.node)} · ${esc(env.browser)} · WebGL renderer: <code>${esc(env.webglRenderer ?? 'none')}</code> · canvas ${r.config.width}×${r.config.height}</p>
<p>Chromium flags: <code>${esc(env.chromiumFlags.join(' '))}</code></p>`;
  if (r.failures.length) body += `<div class="fail"><h2>Broken measurements</h2><ul>${r.failures.map((f) => `<li>${esc(f)}</li>`).join('')}</ul></div>`;
  body += `<nav>${r.sections.map((s) => `<a href="#${esc(s.id)}">${esc(s.title)}</a>`).join(' · ')}</nav>`;
  for (const s of r.sections) {
    body += `<section id="${esc(s.id)}"><h2>${esc(s.title)}</h2><p>${esc(s.description)}</p>`;
    if (s.skipped) body += `<p class="skip">${esc(s.skipped)}</p>`;
    if (s.targets?.length) {
      body += `<h3>Targets (reported, not gated)</h3><table><tr><th>target</th><th>measured</th><th>met</th></tr>${s.targets.map((t) => `<tr><td>${esc(t.name)}</td><td>${esc(t.value)}</td><td class="${t.met === null ? '' : t.met ? 'ok' : 'no'}">${t.met === null ? '–' : t.met ? 'yes' : 'no'}</td></tr>`).join('')}</table>`;
    }
    for (const t of s.tables) {
      body += `<h3 id="${esc(t.id)}">${esc(t.title)}</h3>${t.note ? `<p class="note">${esc(t.note)}</p>` : ''}<div class="scroll"><table><tr>${t.columns.map((c) => `<th>${esc(c.label)}</th>`).join('')}</tr>`;
      for (const row of t.rows) body += `<tr>${t.columns.map((c) => `<td>${esc(cellText(row[c.key] ?? null, c))}</td>`).join('')}</tr>`;
      body += '</table></div>';
    }
    for (const p of s.plots) body += `<figure>${p.kind === 'line' ? linePlotSvg(p) : barPlotSvg(p)}</figure>`;
    if (s.images.length) body += `<div class="images">${s.images.map((im) => `<figure><img alt="${esc(im.caption)}" width="${im.width}" height="${im.height}" src="data:image/png;base64,${im.pngBase64}"/><figcaption>${esc(im.caption)}</figcaption></figure>`).join('')}</div>`;
    body += '</section>';
  }
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"/><title>vizstream performance report</title>
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'"/>
<style>
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px; color: #222; max-width: 1400px; }
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 12.5px; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: right; white-space: nowrap; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
.scroll { overflow-x: auto; } .note { color: #555; font-size: 12.5px; max-width: 1100px; }
.ok { color: #0a7d22; font-weight: 600; } .no { color: #b3261e; font-weight: 600; }
.fail { border: 2px solid #b3261e; padding: 4px 12px; } .skip { color: #8a5a00; }
.images { display: flex; flex-wrap: wrap; gap: 10px; } figure { margin: 6px; } figcaption { font-size: 11px; color: #555; max-width: 320px; }
code { font-size: 12px; }
</style></head><body>${body}</body></html>
`;
}
