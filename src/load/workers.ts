import { noWorkerWhy, startWorker } from './start-worker';

/**
 * The mesh worker, while it can start. A worker whose script cannot be loaded (a server that
 * answers 404 for it, or the wrong type for a module, a policy that forbids workers) fails
 * without a word: an `error` event with no message (no ErrorEvent), before any reply; one whose
 * script throws as it is evaluated (not the worker's code: see start-worker.lib.ts) fails with an
 * ErrorEvent, before any reply too. The load or job that met it then does its work on the page's
 * thread, as a small file's load does, and so does every later one (see startFailed). `broken`:
 * why, once one could not start, or from the start where there is none to start (noWorkerWhy).
 */
let broken: string | null = noWorkerWhy;

/** Why, where a worker's start failed without a word (see startFailed). */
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
      // will not run as a worker of this page; a page's policy fails it later, see startFailed)
      broken = (e as Error)?.name === 'SecurityError' ? "the viewer's script is on another site, and a worker cannot run it" : `it was refused: ${(e as Error)?.message ?? e}`;
      throw new WorkerStartError();
    }
  };
}

/**
 * Marks workers broken, for an error event that came before the worker's first reply: its script
 * was not loaded (no message) or threw as it ran (the ErrorEvent's message). The work's own
 * failures are replies (its handlers catch what it throws), so such an event is the start's.
 */
export function startFailed(ev: Event): void {
  const message = (ev as ErrorEvent).message;
  broken = message ? `its script failed as it started: ${message}` : NOT_LOADED;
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
