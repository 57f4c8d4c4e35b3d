/**
 * Renderer factories by kind, so the Viewer can create any renderer without knowing its class.
 * The WebGL1 grid renderer lives in ./grid-webgl1/ (another module): it is picked up from
 * ./grid-webgl1/index.ts when that exports `GridWebGL1Renderer`, or registered explicitly with
 * `registerRenderer('grid-webgl1', ...)`.
 */
import type { RendererKind, SceneRenderer } from './scene-renderer.ts';
import type { RendererOptions } from './gl-context.ts';
import { ImpostorRenderer } from './impostor-renderer.ts';
import { GridRenderer } from './grid-renderer.ts';
import { PolygonRenderer } from './polygon-renderer.ts';

export type RendererFactory = (opts: RendererOptions) => SceneRenderer;

const factories = new Map<RendererKind, RendererFactory>([
  ['impostor', (o) => new ImpostorRenderer(o)],
  ['grid', (o) => new GridRenderer(o)],
  ['polygon', (o) => new PolygonRenderer(o)],
]);

type WebGL1Module = { GridWebGL1Renderer?: new (opts: RendererOptions) => SceneRenderer };
for (const mod of Object.values(import.meta.glob<WebGL1Module>('./grid-webgl1/index.ts', { eager: true }))) {
  const Ctor = mod.GridWebGL1Renderer;
  if (Ctor) factories.set('grid-webgl1', (o) => new Ctor(o));
}

export const RENDERER_KINDS: readonly RendererKind[] = ['impostor', 'grid', 'grid-webgl1', 'polygon'];

export function isRendererKind(s: string): s is RendererKind {
  return (RENDERER_KINDS as readonly string[]).includes(s);
}

export function registerRenderer(kind: RendererKind, factory: RendererFactory): void {
  factories.set(kind, factory);
}

export function createRenderer(kind: RendererKind, opts: RendererOptions = {}): SceneRenderer {
  const f = factories.get(kind);
  if (!f) throw new Error(`renderer "${kind}" is not available (registered: ${[...factories.keys()].join(', ')})`);
  return f(opts);
}
