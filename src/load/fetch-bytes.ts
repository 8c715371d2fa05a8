import { ChunkAssembler } from './worker-protocol';

/**
 * A model's bytes from a URL, with progress; used by the worker and, where there is none (the
 * one-file library build), by the page. Failures throw an Error whose message says what went wrong
 * (the caller prefixes the file name).
 */
export async function fetchBytes(url: string, signal?: AbortSignal, onProgress?: (loaded: number, total: number) => void): Promise<ArrayBuffer> {
  let res: Response;
  try {
    res = await fetch(url, { signal });
  } catch (e) {
    if (signal?.aborted) throw new Error('loading cancelled');
    throw new Error(`could not fetch ${url} (${(e as Error).message})`);
  }
  if (!res.ok) throw new Error(`could not fetch ${url} (HTTP ${res.status})`);
  // dev servers and SPA hosts answer a missing file with their index page
  if (/text\/html/i.test(res.headers.get('content-type') ?? '')) {
    throw new Error(`could not fetch ${url} (the server sent an HTML page, not an OFF file: is the path right?)`);
  }
  const total = Number(res.headers.get('content-length') ?? 0);
  if (!res.body) return res.arrayBuffer();
  const whole = new ChunkAssembler(total);
  const reader = res.body.getReader();
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      onProgress?.(whole.add(value), total);
    }
  } catch (e) {
    if (signal?.aborted) throw new Error('loading cancelled');
    throw new Error(`download failed (${(e as Error).message})`);
  }
  return whole.done();
}
