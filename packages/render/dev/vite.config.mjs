// Dev server for the renderer dev pages (packages/render/dev/*.html). The shaders live in
// /shaders at the repository root, outside this root, hence fs.allow.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = fileURLToPath(new URL('../../../', import.meta.url));

export default defineConfig({
  root: here,
  logLevel: 'warn',
  clearScreen: false,
  server: { fs: { allow: [repo] }, hmr: false },
  optimizeDeps: { noDiscovery: true, include: [] },
});
