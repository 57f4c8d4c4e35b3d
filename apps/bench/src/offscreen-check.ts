/**
 * The trajectory issue's open question: does rendering from an OffscreenCanvas in a worker measure
 * better than rendering on the main thread (the player's design: the worker owns the socket and
 * decoding, the main thread uploads and draws)? One loop, run both ways in the same browser and
 * alternated: upload a new frame of `atoms` u16 positions (bufferSubData, as the player's wire-speed
 * mode does), draw them as points, fence, and wait for the fence without blocking (clientWaitSync
 * with timeout 0, polled), as the player does; at least `ms` and 3 frames, at most 4 × `ms`.
 * Reported: frames/s and the main thread's longest task (PerformanceObserver 'longtask') while the loop runs.
 *
 * The page is served by a throwaway loopback server of its own; the bench's guarded context blocks
 * everything else.
 */
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Browser } from '@playwright/test';
import { guardedContext, within } from './browser.ts';

export interface OffscreenRun { where: 'main' | 'worker'; fps: number; frames: number; longestTaskMs: number }

/** Shared by both modes (a classic script and the worker's source). */
const LOOP = String.raw`
function setupLoop(gl, atoms) {
  if (!gl) throw new Error('no WebGL2 context');
  const vs = '#version 300 es\nin vec3 a; void main() { gl_Position = vec4(a * 2.0 - 1.0, 1.0); gl_PointSize = 2.0; }';
  const fs = '#version 300 es\nprecision highp float; out vec4 o; void main() { o = vec4(1.0, 0.5, 0.2, 1.0); }';
  const p = gl.createProgram();
  for (const [type, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
    const sh = gl.createShader(type); gl.shaderSource(sh, src); gl.compileShader(sh);
    if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(sh));
    gl.attachShader(p, sh);
  }
  gl.bindAttribLocation(p, 0, 'a'); gl.linkProgram(p); gl.useProgram(p);
  const buf = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, buf); gl.bufferData(gl.ARRAY_BUFFER, atoms * 6, gl.DYNAMIC_DRAW);
  gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 3, gl.UNSIGNED_SHORT, true, 0, 0);
  let seed = 12345;
  const frames = [0, 1].map(() => { const a = new Uint16Array(3 * atoms); for (let i = 0; i < a.length; i++) { seed = (seed * 1103515245 + 12345) >>> 0; a[i] = seed >>> 16; } return a; });
  return (k) => {
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, frames[k & 1]);
    gl.clear(gl.COLOR_BUFFER_BIT); gl.drawArrays(gl.POINTS, 0, atoms);
    const f = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0); gl.flush();
    return { gl, f };
  };
}
async function runLoop(step, ms) {
  // at least ms and 3 frames, at most 4 × ms
  let k = 0; const t0 = performance.now();
  while ((performance.now() - t0 < ms || k < 3) && performance.now() - t0 < 4 * ms) {
    const { gl, f } = step(k++);
    while (gl.clientWaitSync(f, 0, 0) === gl.TIMEOUT_EXPIRED) await new Promise((r) => setTimeout(r, 2));
    gl.deleteSync(f);
  }
  return { frames: k, ms: performance.now() - t0 };
}
`;

const PAGE = `<!doctype html><meta charset="utf-8"><body style="margin:0"><script>${LOOP}
let longest = 0;
new PerformanceObserver((l) => { for (const e of l.getEntries()) longest = Math.max(longest, e.duration); }).observe({ type: 'longtask' });
function canvas(w, h) { const c = document.createElement('canvas'); c.width = w; c.height = h; document.body.appendChild(c); return c; }
window.runMain = async (atoms, w, h, ms) => {
  const step = setupLoop(canvas(w, h).getContext('webgl2'), atoms);
  await new Promise((r) => setTimeout(r, 50));
  longest = 0;
  const r = await runLoop(step, ms);
  return { ...r, longest };
};
window.runWorker = (atoms, w, h, ms) => new Promise((ok, fail) => {
  const off = canvas(w, h).transferControlToOffscreen();
  const src = ${JSON.stringify(LOOP)} + 'onmessage = async (e) => { try { const step = setupLoop(e.data.c.getContext("webgl2"), e.data.atoms); postMessage("ready"); postMessage(await runLoop(step, e.data.ms)); } catch (err) { postMessage({ error: String(err) }); } };';
  const wk = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })));
  wk.onerror = (e) => fail(new Error(e.message));
  wk.onmessage = (e) => {
    if (e.data === 'ready') { longest = 0; return; }
    wk.terminate();
    if (e.data.error) fail(new Error(e.data.error)); else ok({ ...e.data, longest });
  };
  wk.postMessage({ c: off, atoms, ms }, [off]);
});
</script>`;

export async function offscreenCheck(browser: Browser, o: { atoms: number; width: number; height: number; ms: number; reps: number }): Promise<OffscreenRun[]> {
  const server = createServer((_req, res) => res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', 'cache-control': 'no-store' }).end(PAGE));
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
  const g = await guardedContext(browser, o.width, o.height);
  const out: OffscreenRun[] = [];
  try {
    for (let rep = 0; rep < o.reps; rep++) {
      for (const where of ['main', 'worker'] as const) {
        const page = await g.context.newPage();
        try {
          await page.goto(url);
          const r = await within(4 * o.ms + 120_000, `offscreen check (${where})`, page.evaluate(
            ([fn, a, w, h, ms]) => (window as unknown as Record<string, (...x: number[]) => Promise<{ frames: number; ms: number; longest: number }>>)[fn]!(a, w, h, ms),
            [where === 'main' ? 'runMain' : 'runWorker', o.atoms, o.width, o.height, o.ms] as const,
          ));
          out.push({ where, frames: r.frames, fps: (1000 * r.frames) / r.ms, longestTaskMs: r.longest });
        } finally {
          await page.close();
        }
      }
    }
  } finally {
    await g.context.close();
    server.close();
  }
  return out;
}
