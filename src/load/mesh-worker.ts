/// <reference lib="webworker" />
// The app's mesh worker (started by start-worker.ts): see mesh-service.ts. This first module is
// small, so that a download it is asked for is requested at once, while the rest of its code
// (mesh-service's chunk, about 49 kB) loads and compiles, rather than after that (about 10 ms).
import type { WorkerRequest } from './worker-protocol';

/** The requests that came before the rest of the code, answered in order once it is here. */
const early: WorkerRequest[] = [];
let started: { url: string; response: Promise<Response> } | undefined;
self.onmessage = (ev: MessageEvent<WorkerRequest>) => {
  const req = ev.data;
  if (!started && early.length === 0 && 'url' in req) {
    started = { url: req.url, response: fetch(req.url) };
    started.response.catch(() => {}); // (its failure is the download's: told when it is read)
  }
  early.push(req);
};
import('./mesh-service').then(
  (service) => service.serveMeshRequests(early, started),
  // the rest of the code could not be loaded: thrown from a task, this is the worker's error
  // event on the page, which then does the work itself (see loadMesh), as for a worker that
  // could not start
  (e: unknown) => setTimeout(() => {
    throw e;
  }),
);
