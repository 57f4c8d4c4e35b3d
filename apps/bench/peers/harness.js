// Measuring hooks shared by the peer pages (NGL, Mol*, 3Dmol.js). Each page supplies an adapter:
//   init(container, size, variant)  create the viewer (variant: options fixed at creation)
//   load(url, format, assembly)     load the structure as spacefill and fit it to the canvas
//   frame(radians)                  turn the scene about the screen's vertical axis and draw one
//                                   frame through the viewer's own drawing path; resolves once drawn
//   canvas()                        the WebGL canvas
//   setVariant(name)                optional: change runtime options (idle work, post-processing)
//   saveCamera()/restoreCamera()    optional: back to the fitted view for still images
// The harness exposes window.bench to the benchmark: every counted frame is followed by a
// 1-pixel readPixels (a synchronous round trip), so a frame counts only once it has finished.

const params = new URLSearchParams(location.search);
const width = Number(params.get('w') || 480);
const height = Number(params.get('h') || 360);

function glOf(canvas) {
  return canvas.getContext('webgl2') || canvas.getContext('webgl') || canvas.getContext('experimental-webgl');
}

function finish(adapter) {
  const gl = adapter.gl ? adapter.gl() : glOf(adapter.canvas());
  if (!gl) throw new Error('no WebGL context on the viewer canvas');
  const px = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return gl;
}

const nextAnimationFrame = () => new Promise((ok) => requestAnimationFrame(() => ok()));

export function installHarness(adapter) {
  const container = document.getElementById('viewport');
  container.style.width = `${width}px`;
  container.style.height = `${height}px`;
  let loaded = false;
  const errors = [];
  window.addEventListener('error', (e) => errors.push(String(e.message || e)));
  window.addEventListener('unhandledrejection', (e) => errors.push(String(e.reason && e.reason.message || e.reason)));

  const ready = (async () => {
    await adapter.init(container, { width, height }, params.get('variant') || 'default');
  })();

  window.bench = {
    ready: ready.then(() => true),
    errors: () => errors.slice(),
    info() {
      const canvas = adapter.canvas();
      const gl = adapter.gl ? adapter.gl() : glOf(canvas);
      let renderer = null;
      if (gl) {
        const ext = gl.getExtension('WEBGL_debug_renderer_info');
        renderer = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      }
      return {
        peer: adapter.name,
        version: adapter.version(),
        webgl: typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext ? 2 : 1,
        renderer,
        cssWidth: canvas.clientWidth,
        cssHeight: canvas.clientHeight,
        bufferWidth: canvas.width,
        bufferHeight: canvas.height,
        devicePixelRatio,
      };
    },
    /** Request to first finished frame of the structure (library already loaded). */
    async load(url, format, assembly) {
      await ready;
      const t0 = performance.now();
      await adapter.load(url, format, assembly);
      await adapter.frame(0);
      finish(adapter);
      const t1 = performance.now();
      loaded = true;
      if (adapter.saveCamera) adapter.saveCamera();
      return { loadMs: t1 - t0, atoms: adapter.atomCount ? adapter.atomCount() : null };
    },
    async setVariant(name) {
      if (!adapter.setVariant) throw new Error(`${adapter.name}: no runtime variants`);
      await adapter.setVariant(name);
      await adapter.frame(0);
      finish(adapter);
    },
    /** Back to the fitted camera and draw one finished frame (for the screenshot). */
    async still() {
      if (!loaded) throw new Error('nothing loaded');
      if (adapter.restoreCamera) adapter.restoreCamera();
      await adapter.frame(0);
      finish(adapter);
    },
    /**
     * Spin at `dps` degrees per second (angle from the time between frames, as a user's spin) until
     * at least `minMs` and `minFrames`, or `capMs` has passed. Frames are driven one per animation
     * frame and each is finished with a readPixels before the next one is asked for.
     */
    async spinFor({ minMs, minFrames, capMs, dps }) {
      if (!loaded) throw new Error('nothing loaded');
      await nextAnimationFrame();
      const frameMs = [];
      const t0 = performance.now();
      let last = t0;
      let frames = 0;
      for (;;) {
        const now = performance.now();
        const dt = Math.min(0.25, (now - last) / 1000);
        const a = performance.now();
        await adapter.frame((dps * Math.PI / 180) * Math.max(dt, 1 / 240));
        finish(adapter);
        const b = performance.now();
        last = b;
        frames++;
        frameMs.push(b - a);
        const elapsed = b - t0;
        if ((elapsed >= minMs && frames >= minFrames) || elapsed >= capMs) break;
        // Viewers that draw in their own animation frame already pace themselves; a synchronous one is paced here.
        if (!adapter.drawsInOwnFrame) await nextAnimationFrame();
      }
      const ms = performance.now() - t0;
      return { frames, ms, fps: (frames * 1000) / ms, frameMs };
    },
  };
}

/** Rotate point p about the line through `target` with direction `axis` (unit) by `angle` (Rodrigues). */
export function rotateAbout(p, target, axis, angle) {
  const v = [p[0] - target[0], p[1] - target[1], p[2] - target[2]];
  const c = Math.cos(angle), s = Math.sin(angle);
  const d = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  const x = [axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2], axis[0] * v[1] - axis[1] * v[0]];
  return [0, 1, 2].map((i) => target[i] + v[i] * c + x[i] * s + axis[i] * d * (1 - c));
}

export const background = params.get('bg') || '#000000';
