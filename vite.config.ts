import { defineConfig } from 'vite';

// Relative asset URLs: dist/ works from any folder of a web server (e.g. /courses/tp4/).
export default defineConfig({
  base: './',
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
  build: { target: 'es2022' },
  worker: { format: 'es' },
  // the dev server's dependency scan starts from the app page only (not bench/ or public/ pages)
  optimizeDeps: { entries: ['index.html'] },
});
