/**
 * Starts a mesh worker (mesh-worker.ts), or null where there are none: the one-file library build
 * (vite.lib.config.ts) puts start-worker.none.ts in this module's place, so that it neither needs
 * nor emits a worker file (a second file to fetch, which a strict CSP may refuse).
 */
// written out in full: that is the form the bundler finds workers by
export const startWorker: (() => Worker) | null = () => new Worker(new URL('./mesh-worker.ts', import.meta.url), { type: 'module' });
