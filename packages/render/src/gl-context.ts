/** Canvas and WebGL context creation shared by the raw-WebGL renderers. */

export interface RendererOptions {
  /** Draw into this canvas instead of creating one. */
  canvas?: HTMLCanvasElement;
  /** Keep the drawing buffer after compositing (screenshots, late readPixels); slower. Default false. */
  preserveDrawingBuffer?: boolean;
  /** Multisampled default framebuffer. Default false (SwiftShader pays per sample). */
  antialias?: boolean;
  /** Clear colour, RGBA in [0, 1]. */
  background?: [number, number, number, number];
}

export const DEFAULT_BACKGROUND: [number, number, number, number] = [0.07, 0.07, 0.09, 1];

export function createCanvas(opts: RendererOptions): HTMLCanvasElement {
  const canvas = opts.canvas ?? document.createElement('canvas');
  if (!opts.canvas) {
    canvas.width = 512;
    canvas.height = 512;
  }
  return canvas;
}

function contextAttributes(opts: RendererOptions): WebGLContextAttributes {
  return {
    alpha: false,
    depth: true,
    stencil: false,
    antialias: opts.antialias ?? false,
    premultipliedAlpha: true,
    preserveDrawingBuffer: opts.preserveDrawingBuffer ?? false,
    powerPreference: 'high-performance',
  };
}

export function createWebGL2Context(canvas: HTMLCanvasElement, opts: RendererOptions, who: string): WebGL2RenderingContext {
  const gl = canvas.getContext('webgl2', contextAttributes(opts));
  if (!gl) throw new Error(`${who}: WebGL2 is not available in this browser`);
  return gl;
}
