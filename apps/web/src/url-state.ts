/**
 * Keeps the address bar in sync with the view (`history.replaceState`, debounced so dragging the
 * camera does not flood the history API) and reads it back on page load.
 */
import { DebouncedUrlWriter } from './url-writer.ts';
import {
  DEFAULT_VIEW,
  isColorScheme,
  isPreprocess,
  isRenderer,
  parseAssembly,
  type ViewParams,
} from './view-state.ts';

export function readViewFromUrl(search: string = location.search): ViewParams {
  const q = new URLSearchParams(search);
  const structure = q.get('structure');
  const camera = q.get('camera');
  const renderer = q.get('renderer');
  const color = q.get('color');
  const pre = q.get('pre');
  return {
    structure: structure && structure.trim() ? structure.trim() : null,
    assembly: parseAssembly(q.get('assembly') ?? '0') ?? DEFAULT_VIEW.assembly,
    renderer: isRenderer(renderer) ? renderer : DEFAULT_VIEW.renderer,
    color: isColorScheme(color) ? color : DEFAULT_VIEW.color,
    pre: isPreprocess(pre) ? pre : DEFAULT_VIEW.pre,
    camera: camera && camera.trim() ? camera : null,
  };
}

/** The query string for a view, parameters in a fixed order; other parameters of the page are kept. */
export function viewToSearch(view: ViewParams, base: string = location.search): string {
  const q = new URLSearchParams(base);
  for (const k of ['structure', 'assembly', 'renderer', 'color', 'pre', 'camera']) q.delete(k);
  const out = new URLSearchParams();
  if (view.structure) out.set('structure', view.structure);
  out.set('assembly', view.assembly);
  out.set('renderer', view.renderer);
  out.set('color', view.color);
  out.set('pre', view.pre);
  if (view.camera) out.set('camera', view.camera);
  for (const [k, v] of q) out.append(k, v);
  return `?${out.toString()}`;
}

/** The view part of the address bar, debounced (see url-writer.ts). */
export class UrlSync extends DebouncedUrlWriter<ViewParams> {
  constructor(delayMs = 200) {
    super((v) => viewToSearch(v), (v) => ({ ...v }), delayMs);
  }
}
