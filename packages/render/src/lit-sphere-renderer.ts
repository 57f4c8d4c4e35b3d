/**
 * What the WebGL2 sphere renderers (impostor, grid) share: their frame goes through one
 * `LitFrame` (lighting modes, meshes, pass timing, an overlay such as a volume in the same scene),
 * so lighting, meshes and overlays are delegated to it in one place.
 */
import type { MeshMessage } from '@vizstream/codec';
import type { LitFrame } from './lighting/lit-frame.ts';
import type { LightingMode, LightingSettings } from './lighting/lighting-settings.ts';
import type { SceneOverlay } from './scene-renderer.ts';

export abstract class LitSphereRenderer {
  protected abstract readonly gl: WebGL2RenderingContext;
  protected abstract readonly frame: LitFrame;

  setLighting(change: Partial<LightingSettings>): void {
    this.frame.setLighting(change);
  }

  get lighting(): LightingSettings {
    return this.frame.lighting;
  }

  get effectiveLightingMode(): LightingMode {
    return this.frame.effectiveMode;
  }

  get passMs(): Record<string, number> {
    return this.frame.passMs;
  }

  setMeshes(meshes: readonly MeshMessage[]): void {
    this.frame.meshes.set(meshes);
  }

  get context(): WebGL2RenderingContext {
    return this.gl;
  }

  /** Drawn after the spheres and meshes of every frame, over the finished image (volume in the same scene). */
  setOverlay(overlay: SceneOverlay | null): void {
    this.frame.overlay = overlay;
  }
}
