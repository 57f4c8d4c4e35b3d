/**
 * Vite config of the web app. Used three ways: `vite build --config apps/web/vite.config.ts`
 * (root script `build`, output apps/web/dist served by `vizstream serve`), mounted in middleware
 * mode by `vizstream dev`, and standalone (`vite --config apps/web/vite.config.ts`) where
 * VIZSTREAM_API can point /api at a running server.
 */
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';

const webRoot = fileURLToPath(new URL('.', import.meta.url));
const repoRoot = resolve(webRoot, '../..');
const apiTarget = process.env.VIZSTREAM_API;

/** /api, and the trajectory WebSocket, forwarded to a running server. */
function apiProxy(target: string) {
  return {
    '/api': { target, changeOrigin: true },
    '/ws/trajectory': { target, changeOrigin: true, ws: true },
  };
}

export default defineConfig({
  root: webRoot,
  base: './',
  publicDir: false,
  build: {
    outDir: resolve(webRoot, 'dist'),
    emptyOutDir: true,
    target: 'es2022',
    sourcemap: true,
    // three.js (polygon baseline renderer) alone is ~500 kB.
    chunkSizeWarningLimit: 1024,
  },
  worker: { format: 'es' },
  server: {
    // packages/render imports /shaders/*.frag?raw from the repository root.
    fs: { allow: [repoRoot] },
    ...(apiTarget ? { proxy: apiProxy(apiTarget) } : {}),
  },
  preview: apiTarget ? { proxy: apiProxy(apiTarget) } : {},
});
