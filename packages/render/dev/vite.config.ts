/**
 * Dev page of packages/render: `pnpm vite --config packages/render/dev/vite.config.ts --port N --host 127.0.0.1`.
 * (No Node imports: this folder is type-checked with the browser-only render tsconfig.)
 */
import { defineConfig } from 'vite';

const devRoot = new URL('.', import.meta.url).pathname;
const repoRoot = new URL('../../../', import.meta.url).pathname;

export default defineConfig({
  root: devRoot,
  publicDir: false,
  // The renderers import /shaders/*?raw from the repository root.
  server: { fs: { allow: [repoRoot] } },
  logLevel: 'warn',
});
