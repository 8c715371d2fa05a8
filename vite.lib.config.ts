import { defineConfig } from 'vite';

// The library: one ES module, dist/shading-viewer.js, gl-matrix and the CSS inside, no worker file,
// no eval, so it runs under a strict Content-Security-Policy. Built after the app (same dist/).
export default defineConfig({
  define: { __SL_WORKERS__: 'false' },
  build: {
    target: 'es2022',
    emptyOutDir: false,
    copyPublicDir: false,
    lib: { entry: 'src/lib.ts', formats: ['es'], fileName: () => 'shading-viewer.js' },
  },
});
