/** start-worker.ts in the one-file library build: no workers, meshes are parsed on the page's thread. */
export const startWorker: (() => Worker) | null = null;
