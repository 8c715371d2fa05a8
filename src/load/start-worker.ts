/**
 * Starts a mesh worker (mesh-worker.ts), or null where there are none. The one-file library build
 * (vite.lib.config.ts) puts start-worker.lib.ts in this module's place, which starts the library's
 * own file as the worker, so that it neither needs nor emits a worker file (a second file to
 * serve, which a page's policy may refuse).
 */
// written out in full: that is the form the bundler finds workers by
export const startWorker: (() => Worker) | null = () => new Worker(new URL('./mesh-worker.ts', import.meta.url), { type: 'module' });

/** Why there is no worker to start, where there is none (see start-worker.lib.ts). */
export const noWorkerWhy: string | null = null;

/**
 * Whether a model's URL is downloaded by a worker whatever its size: in the app, where the page's
 * entry starts that worker before the app's code has come (early-load.ts). The library reads a
 * small file on the page's thread (see start-worker.lib.ts).
 */
export const downloadsInWorker = true;
