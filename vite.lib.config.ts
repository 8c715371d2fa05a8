import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

// The library: one ES module, dist/shading-viewer.js, gl-matrix and the CSS inside, no worker file
// (its workers run the same file), no eval, so it runs under a strict Content-Security-Policy.
// Built after the app (same dist/).
export default defineConfig({
  // no worker file: the module that starts workers is swapped for one that starts this file (see start-worker.ts)
  resolve: { alias: [{ find: /^\.\/start-worker$/, replacement: fileURLToPath(new URL('src/load/start-worker.lib.ts', import.meta.url)) }] },
  build: {
    target: 'es2022',
    emptyOutDir: false,
    copyPublicDir: false,
    lib: { entry: 'src/lib.ts', formats: ['es'], fileName: () => 'shading-viewer.js' },
  },
});
