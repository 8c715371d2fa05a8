import { startWorker } from './start-worker';

/**
 * The mesh worker, while it can start. A worker whose script cannot be loaded (a server that
 * answers 404 for it, or the wrong type for a module, a policy that forbids workers) fails
 * without a word: an `error` event with no message (no ErrorEvent), before any reply. The load or job that
 * met it then does its work on the page's thread, as a small file's load does, and so does every
 * later one (see workerBroken). `broken`: why, once one could not start.
 */
let broken: string | null = null;

/** Why, where a worker's start failed without a word (see workerBroken). */
const NOT_LOADED = "its script was not loaded, or the page's policy refused it";

/** How to start a mesh worker, or null where there are none or they cannot start. */
export function meshWorker(): (() => Worker) | null {
  const start = startWorker;
  if (typeof Worker === 'undefined' || broken || !start) return null;
  return () => {
    try {
      return start();
    } catch (e) {
      // (refused at once: the one-file library taken from another site, whose file the browser
      // will not run as a worker of this page; a page's policy fails it later, see workerBroken)
      broken = (e as Error)?.name === 'SecurityError' ? "the viewer's script is on another site, and a worker cannot run it" : `it was refused: ${(e as Error)?.message ?? e}`;
      throw new WorkerStartError();
    }
  };
}

/**
 * Whether this error event says the worker could not start (its script not loaded), rather than
 * that its code threw (an ErrorEvent with the exception's message). Marks workers broken if so.
 */
export function workerBroken(ev: Event): boolean {
  if ((ev as ErrorEvent).message) return false;
  // (a page's policy that forbids workers, `worker-src`, fails them the same way)
  broken = NOT_LOADED;
  return true;
}

/** Whether a worker failed to start on this page (all work is then done on its thread). */
export function workersFailed(): boolean {
  return broken !== null;
}

/** Thrown where a worker could not start: the caller does the work on the page's thread. */
export class WorkerStartError extends Error {
  constructor() {
    super(`the mesh worker could not start (${broken ?? NOT_LOADED})`);
    this.name = 'WorkerStartError';
  }
}
