/**
 * Molecular surface of a selection, drawn as a triangle mesh together with the spheres: the
 * server computes it (Gaussian density + marching cubes) and sends a mesh message that goes to
 * the GPU as it arrived. The surface belongs to the structure it was computed for and is removed
 * when another structure is shown. A failed request leaves the current view as it was.
 */
import { decodeMesh } from '@vizstream/codec';
import { fetchSurface } from './api.ts';
import { byId } from './dom.ts';

export interface SurfaceInfo { structure: string; select: string; vertices: number; triangles: number; bytes: number }

export interface SurfaceDeps {
  /** The structure on screen and its colour scheme, or null when none is shown. */
  current(): { structure: string; color: string } | null;
  setMeshes(meshes: ReturnType<typeof decodeMesh>[]): void;
  /** Resolves once the next frame is drawn. */
  redraw(): Promise<unknown>;
  error(message: string): void;
}

export class SurfaceMode {
  private shown: SurfaceInfo | null = null;
  private readonly input = byId('surface-select') as HTMLInputElement;
  private readonly info = byId('surface-info');

  constructor(private readonly deps: SurfaceDeps) {
    byId('surface-form').addEventListener('submit', (e) => {
      e.preventDefault();
      void this.show(this.input.value).catch(() => undefined);
    });
    byId('surface-clear').addEventListener('click', () => void this.clear());
  }

  get current(): SurfaceInfo | null {
    return this.shown;
  }

  async show(select: string): Promise<SurfaceInfo> {
    const on = this.deps.current();
    const text = select.trim();
    try {
      if (!on) throw new Error('Open a structure before asking for its surface');
      if (!text) throw new Error('Type a selection for the surface, e.g. "ligand" or "chain A"');
      this.info.textContent = 'computing surface…';
      const bytes = await fetchSurface(on.structure, text, on.color);
      const mesh = decodeMesh(bytes);
      this.deps.setMeshes([mesh]);
      const triangles = Math.floor((mesh.indices ? mesh.indices.length : mesh.vertexCount) / 3);
      this.shown = { structure: on.structure, select: text, vertices: mesh.vertexCount, triangles, bytes: bytes.byteLength };
      this.input.value = text;
      this.info.textContent = `${mesh.vertexCount.toLocaleString()} vertices · ${triangles.toLocaleString()} triangles`;
      await this.deps.redraw();
      return this.shown;
    } catch (e) {
      this.info.textContent = this.shown ? `showing "${this.shown.select}"` : '';
      this.deps.error((e as Error).message);
      throw e;
    }
  }

  async clear(): Promise<void> {
    if (!this.shown) return;
    this.deps.setMeshes([]);
    this.shown = null;
    this.info.textContent = '';
    await this.deps.redraw();
  }

  /** Called whenever a structure is shown: a surface of another structure is removed. */
  structureShown(structure: string): void {
    if (this.shown && this.shown.structure !== structure) {
      this.deps.setMeshes([]);
      this.shown = null;
      this.info.textContent = '';
    }
  }
}
