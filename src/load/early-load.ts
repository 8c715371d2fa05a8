import { meshWorker } from './workers';
import type { WorkerRequest } from './worker-protocol';

/**
 * A download started by the app page's first, small script, before the viewer's code has loaded:
 * a worker takes about 0.1 s to start, and the page's script about as long to arrive and run, so
 * both happen at once instead of one after the other. The worker's replies wait here, in order,
 * until the viewer's load of the same URL takes the worker over (see loadMesh).
 */
interface Early {
  url: string;
  worker: Worker;
  /** The replies and failures that came before a load took the worker over. */
  events: ({ message: MessageEvent } | { error: ErrorEvent })[];
  /** Where they go once a load has taken the worker over. */
  target: { message: (ev: MessageEvent) => void; error: (ev: ErrorEvent) => void } | null;
  startedAt: number;
}

let early: Early | null = null;

/** Starts downloading and parsing `url` in a worker, for the load that will ask for it. */
export function startEarlyLoad(url: string): void {
  const start = meshWorker();
  if (!start || early) return;
  let worker: Worker;
  try {
    worker = start();
  } catch {
    return; // (a browser without module workers) the viewer's own load will try, and tell
  }
  const e: Early = { url, worker, events: [], target: null, startedAt: performance.now() };
  worker.onmessage = (ev) => (e.target ? e.target.message(ev) : e.events.push({ message: ev }));
  worker.onerror = (ev) => {
    ev.preventDefault(); // (handled: by the load, which says what went wrong; not the page's error)
    if (e.target) e.target.error(ev);
    else e.events.push({ error: ev });
  };
  worker.postMessage({ url } satisfies WorkerRequest);
  early = e;
}

/** A download started early, as a load takes it over. */
export interface EarlyLoad {
  worker: Worker;
  /** performance.now() when it started */
  startedAt: number;
  /**
   * Hands the worker's replies and failures to these, those that came before first (in a
   * microtask: no message event can be dispatched before it runs, so they stay in order).
   */
  listen: (message: (ev: MessageEvent) => void, error: (ev: ErrorEvent) => void) => void;
}

/**
 * The early load of `url`, if there is one. Any other load (another URL, a file: `null`) makes an
 * early one pointless: it is stopped.
 */
export function takeEarlyLoad(url: string | null): EarlyLoad | null {
  const e = early;
  early = null;
  if (!e) return null;
  if (e.url !== url) {
    e.worker.terminate();
    return null;
  }
  return {
    worker: e.worker,
    startedAt: e.startedAt,
    listen: (message, error) =>
      queueMicrotask(() => {
        for (const ev of e.events) {
          if ('error' in ev) error(ev.error);
          else message(ev.message);
        }
        e.events.length = 0;
        e.target = { message, error };
      }),
  };
}
