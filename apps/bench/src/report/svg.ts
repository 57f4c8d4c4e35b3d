/** Inline SVG plots (no script, no network): log/linear line plots with min–max bars, grouped bars. */
import type { BarPlot, LinePlot } from '../suite.ts';

const W = 760, H = 380, L = 70, R = 200, T = 34, B = 56;
const COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf', '#393b79', '#ad494a'];
const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

function scale(lo: number, hi: number, log: boolean, a: number, b: number): (v: number) => number {
  if (log) { const l0 = Math.log10(lo), l1 = Math.log10(hi); return (v) => a + ((Math.log10(v) - l0) / (l1 - l0 || 1)) * (b - a); }
  return (v) => a + ((v - lo) / (hi - lo || 1)) * (b - a);
}

function ticks(lo: number, hi: number, log: boolean): number[] {
  if (log) {
    const out: number[] = [];
    for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)) && out.length < 20; e++) out.push(10 ** e);
    return out.filter((t) => t >= lo * 0.999 && t <= hi * 1.001);
  }
  const step = 10 ** Math.floor(Math.log10((hi - lo) / 5 || 1));
  const s = [1, 2, 5, 10].map((m) => m * step).find((x) => (hi - lo) / x <= 6) ?? step * 10;
  const out: number[] = [];
  for (let v = Math.ceil(lo / s) * s; v <= hi && out.length < 20; v += s) out.push(v);
  return out;
}

const label = (v: number) => (v >= 1e6 ? `${v / 1e6}M` : v >= 1e3 ? `${v / 1e3}k` : String(+v.toPrecision(3)));

function bounds(vals: number[], log: boolean): [number, number] {
  const v = vals.filter((x) => Number.isFinite(x) && (!log || x > 0));
  if (!v.length) return [log ? 1 : 0, 10];
  let lo = Math.min(...v), hi = Math.max(...v);
  if (log) { lo = 10 ** Math.floor(Math.log10(lo)); hi = 10 ** Math.ceil(Math.log10(hi)); }
  else { lo = Math.min(0, lo); hi = hi * 1.1 || 1; }
  return [lo, hi];
}

function frame(title: string, xLabel: string, yLabel: string): string {
  return `<text x="${W / 2}" y="18" text-anchor="middle" font-size="14" font-weight="600">${esc(title)}</text>` +
    `<text x="${L + (W - L - R) / 2}" y="${H - 12}" text-anchor="middle" font-size="12">${esc(xLabel)}</text>` +
    `<text x="16" y="${T + (H - T - B) / 2}" text-anchor="middle" font-size="12" transform="rotate(-90 16 ${T + (H - T - B) / 2})">${esc(yLabel)}</text>`;
}

export function linePlotSvg(p: LinePlot): string {
  const pts = p.series.flatMap((s) => s.points);
  const [x0, x1] = bounds(pts.map((q) => q.x), !!p.xLog);
  const [y0, y1] = bounds(pts.flatMap((q) => [q.y, q.yMin ?? q.y, q.yMax ?? q.y]), !!p.yLog);
  const sx = scale(x0, x1, !!p.xLog, L, W - R), sy = scale(y0, y1, !!p.yLog, H - B, T);
  let g = frame(p.title, p.xLabel, p.yLabel);
  g += `<rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}" fill="none" stroke="#999"/>`;
  for (const t of ticks(x0, x1, !!p.xLog)) g += `<line x1="${sx(t)}" x2="${sx(t)}" y1="${T}" y2="${H - B}" stroke="#eee"/><text x="${sx(t)}" y="${H - B + 16}" text-anchor="middle" font-size="11">${label(t)}</text>`;
  for (const t of ticks(y0, y1, !!p.yLog)) g += `<line x1="${L}" x2="${W - R}" y1="${sy(t)}" y2="${sy(t)}" stroke="#eee"/><text x="${L - 6}" y="${sy(t) + 4}" text-anchor="end" font-size="11">${label(t)}</text>`;
  p.series.forEach((s, i) => {
    const c = COLORS[i % COLORS.length]!;
    const ok = s.points.filter((q) => Number.isFinite(q.y) && (!p.yLog || q.y > 0));
    if (ok.length > 1) g += `<polyline fill="none" stroke="${c}" stroke-width="1.6" points="${ok.map((q) => `${sx(q.x).toFixed(1)},${sy(q.y).toFixed(1)}`).join(' ')}"/>`;
    for (const q of ok) {
      if (q.yMin !== undefined && q.yMax !== undefined && q.yMax > q.yMin && (!p.yLog || q.yMin > 0)) g += `<line x1="${sx(q.x)}" x2="${sx(q.x)}" y1="${sy(q.yMin)}" y2="${sy(q.yMax)}" stroke="${c}"/>`;
      g += `<circle cx="${sx(q.x).toFixed(1)}" cy="${sy(q.y).toFixed(1)}" r="3" fill="${c}"><title>${esc(`${s.name} — ${q.label ?? ''}: ${+q.y.toPrecision(4)}`)}</title></circle>`;
    }
    g += `<rect x="${W - R + 10}" y="${T + i * 17}" width="10" height="10" fill="${c}"/><text x="${W - R + 25}" y="${T + i * 17 + 9}" font-size="11">${esc(s.name)}</text>`;
  });
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" font-family="system-ui, sans-serif">${g}</svg>`;
}

export function barPlotSvg(p: BarPlot): string {
  const names = [...new Set(p.groups.flatMap((g) => g.bars.map((b) => b.name)))];
  const vals = p.groups.flatMap((g) => g.bars.flatMap((b) => [b.value, b.max ?? b.value]));
  const [y0, y1] = bounds(vals, !!p.yLog);
  const h = H + 60;
  const sy = scale(y0, y1, !!p.yLog, h - B - 60, T);
  const gw = (W - L - R) / Math.max(1, p.groups.length);
  const bw = Math.max(2, (gw * 0.8) / Math.max(1, names.length));
  let g = `<text x="${W / 2}" y="18" text-anchor="middle" font-size="14" font-weight="600">${esc(p.title)}</text>`;
  g += `<text x="16" y="${T + (h - T - B - 60) / 2}" text-anchor="middle" font-size="12" transform="rotate(-90 16 ${T + (h - T - B - 60) / 2})">${esc(p.yLabel)}</text>`;
  g += `<rect x="${L}" y="${T}" width="${W - L - R}" height="${h - T - B - 60}" fill="none" stroke="#999"/>`;
  for (const t of ticks(y0, y1, !!p.yLog)) g += `<line x1="${L}" x2="${W - R}" y1="${sy(t)}" y2="${sy(t)}" stroke="#eee"/><text x="${L - 6}" y="${sy(t) + 4}" text-anchor="end" font-size="11">${label(t)}</text>`;
  const base = sy(p.yLog ? y0 : 0);
  p.groups.forEach((grp, gi) => {
    const gx = L + gi * gw + gw * 0.1;
    grp.bars.forEach((b) => {
      const i = names.indexOf(b.name);
      const c = COLORS[i % COLORS.length]!;
      if (!Number.isFinite(b.value) || (p.yLog && b.value <= 0)) return;
      const x = gx + i * bw, y = sy(b.value);
      g += `<rect x="${x.toFixed(1)}" y="${Math.min(y, base).toFixed(1)}" width="${(bw - 1).toFixed(1)}" height="${Math.abs(base - y).toFixed(1)}" fill="${c}"><title>${esc(`${grp.label} — ${b.name}: ${+b.value.toPrecision(4)}`)}</title></rect>`;
      if (b.min !== undefined && b.max !== undefined && b.max > b.min && (!p.yLog || b.min > 0)) g += `<line x1="${x + bw / 2}" x2="${x + bw / 2}" y1="${sy(b.min)}" y2="${sy(b.max)}" stroke="#000"/>`;
    });
    const lx = gx + (gw * 0.8) / 2;
    g += `<text x="${lx}" y="${h - B - 60 + 14}" font-size="10" text-anchor="end" transform="rotate(-35 ${lx} ${h - B - 60 + 14})">${esc(grp.label.length > 34 ? `${grp.label.slice(0, 33)}…` : grp.label)}</text>`;
  });
  names.forEach((n, i) => { g += `<rect x="${W - R + 10}" y="${T + i * 17}" width="10" height="10" fill="${COLORS[i % COLORS.length]}"/><text x="${W - R + 25}" y="${T + i * 17 + 9}" font-size="11">${esc(n)}</text>`; });
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${h}" width="${W}" height="${h}" font-family="system-ui, sans-serif">${g}</svg>`;
}
