/**
 * Keeps the address bar in sync with the view (`history.replaceState`, debounced so dragging the
 * camera does not flood the history API) and reads it back on page load.
 */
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

export class UrlSync {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: ViewParams | null = null;

  constructor(private readonly delayMs = 200) {
    // A link copied right after a drag must hold the final camera.
    window.addEventListener('pagehide', () => this.flush());
    document.addEventListener('visibilitychange', () => this.flush());
  }

  /** Schedule the address bar update; repeated calls within the delay collapse into one. */
  write(view: ViewParams): void {
    this.pending = { ...view };
    if (this.timer === null) this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Write the pending view now. */
  flush(): void {
    if (this.timer !== null) {
      clearTimeout(this.timer);
      this.timer = null;
    }
    if (!this.pending) return;
    const search = viewToSearch(this.pending);
    this.pending = null;
    if (search !== location.search) {
      history.replaceState(history.state, '', `${location.pathname}${search}${location.hash}`);
    }
  }
}
