import { startWorker } from './start-worker';

/**
 * The mesh worker, while it can start. A worker whose script cannot be loaded (a server that
 * answers 404 for it, or the wrong type for a module, a policy that forbids workers) fails
 * without a word: an `error` event with no message (no ErrorEvent), before any reply. The load or job that
 * met it then does its work on the page's thread, as the one-file build does, and so does every
 * later one (see workerBroken).
 */
let broken = false;

/** How to start a mesh worker, or null where there are none (the one-file build) or they cannot start. */
export function meshWorker(): (() => Worker) | null {
  const start = startWorker;
  if (typeof Worker === 'undefined' || broken || !start) return null;
  return () => {
    try {
      return start();
    } catch {
      // (a policy may refuse it at once)
      broken = true;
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
  broken = true;
  return true;
}

/** Whether a worker failed to start on this page (all work is then done on its thread). */
export function workersFailed(): boolean {
  return broken;
}

/** Thrown where a worker could not start: the caller does the work on the page's thread. */
export class WorkerStartError extends Error {
  constructor() {
    super('the mesh worker could not start (its script was not loaded)');
    this.name = 'WorkerStartError';
  }
}
