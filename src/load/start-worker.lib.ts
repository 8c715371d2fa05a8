/**
 * start-worker.ts in the one-file library build: the worker is the library's own file, which
 * serves mesh requests where it finds no document (lib.ts). There is still one file to serve, and
 * a page whose policy lets the library's script run lets its worker start (`worker-src` falls back
 * to `script-src`). A library loaded from another origin cannot start a worker from its file: the
 * constructor throws, and the work is done on the page's thread (workers.ts).
 *
 * Only a file named as the library is (`shading-viewer…js`) is started: a page's bundler that put
 * the library into a file of its own code would have that code run as the worker. Renamed or
 * bundled, the library reads every file on the page's thread, as it did before it had a worker.
 */
const ownFile = /(^|\/)shading-viewer[^/]*\.js$/.test(new URL(import.meta.url).pathname);

export const startWorker: (() => Worker) | null = ownFile ? () => new Worker(import.meta.url, { type: 'module' }) : null;

/** Why there is no worker to start, where there is none: the panel says it of every load a worker would have done. */
export const noWorkerWhy: string | null = ownFile ? null : "the viewer's file is not named shading-viewer…js: renamed, or bundled into another file, it starts none";

/**
 * A model's URL is fetched by the page, which hands it to a worker only where the response
 * announces more than a megabyte (load-mesh.ts): the files course pages show are mostly small, and
 * a worker's start (the library's code compiled again) took about 0.1 s more than a small file's
 * whole load on a page of one viewer, 0.3 s on a page of six (SwiftShader, two cores).
 */
export const downloadsInWorker = false;
