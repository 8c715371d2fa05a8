import { ChunkAssembler } from './worker-protocol';

/**
 * Told after each piece of a download: the bytes so far (`total`: as announced, 0 if not), and a
 * view of them, valid during the call only (the next read may move the buffer).
 */
export type OnProgress = (loaded: number, total: number, received: Uint8Array) => void;

/** Why a fetch from another site fails where the browser does not say (it tells a page no more than "Failed to fetch"). */
const CROSS_ORIGIN_HINT =
  ': the server is unreachable, or it does not let other sites read its files (no Access-Control-Allow-Origin header); save the file and open it here instead';

/** Whether `url` is on another origin than the page (or worker) fetching it. */
function crossOrigin(url: string): boolean {
  try {
    return new URL(url, self.location.href).origin !== self.location.origin;
  } catch {
    return false;
  }
}

/**
 * A model's bytes from a URL, with progress: the worker's download (the page, which may hand a
 * large file over to a worker once it has the response, calls the two halves). Failures throw an
 * Error whose message says what went wrong (the caller prefixes the file name).
 */
export async function fetchBytes(url: string, signal?: AbortSignal, onProgress?: OnProgress, requested?: Promise<Response>): Promise<ArrayBuffer> {
  return readResponse(await request(url, signal, requested), signal, onProgress);
}

/**
 * The response for a model's URL, its headers checked (fetchBytes's first half: the caller may
 * read the size before the body). `requested`: the fetch of that URL, made already.
 */
export async function request(url: string, signal?: AbortSignal, requested?: Promise<Response>): Promise<Response> {
  let res: Response;
  try {
    res = await (requested ?? fetch(url, { signal }));
  } catch (e) {
    if (signal?.aborted) throw new Error('loading cancelled');
    throw new Error(`could not fetch ${url} (${(e as Error).message}${crossOrigin(url) ? CROSS_ORIGIN_HINT : ''})`);
  }
  if (!res.ok) throw new Error(`could not fetch ${url} (HTTP ${res.status})`);
  // dev servers and SPA hosts answer a missing file with their index page
  if (/text\/html/i.test(res.headers.get('content-type') ?? '')) {
    throw new Error(`could not fetch ${url} (the server sent an HTML page, not an OFF file: is the path right?)`);
  }
  return res;
}

/** The size a response announces (0 where it does not). */
export function announcedSize(res: Response): number {
  return Number(res.headers.get('content-length') ?? 0);
}

/** A checked response's body (see request), with progress. */
export async function readResponse(res: Response, signal?: AbortSignal, onProgress?: OnProgress): Promise<ArrayBuffer> {
  if (!res.body) return res.arrayBuffer();
  try {
    return await readBody(res.body, announcedSize(res), onProgress);
  } catch (e) {
    if (signal?.aborted) throw new Error('loading cancelled');
    throw new Error(`download failed (${(e as Error).message})`);
  }
}

/**
 * A stream's bytes (a response's body, a dropped file's `stream()`) in one buffer, `total` long
 * where that is known (0 where it is not), with progress after each piece.
 */
export async function readBody(body: ReadableStream<Uint8Array>, total: number, onProgress?: OnProgress): Promise<ArrayBuffer> {
  return (total > 0 && (await readInto(body, total, onProgress))) || (await readChunks(body, total, onProgress));
}

/** Chunk by chunk into a buffer that grows as needed. */
async function readChunks(body: ReadableStream<Uint8Array>, total: number, onProgress?: OnProgress): Promise<ArrayBuffer> {
  const whole = new ChunkAssembler(total);
  const reader = body.getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return whole.done();
    onProgress?.(whole.add(value), total, whole.received());
  }
}

/**
 * Straight into one buffer of the announced size (a BYOB reader: the browser writes where we say,
 * in as large pieces as have arrived; no chunk objects, no copies). Null, with nothing read, where
 * the stream has no BYOB reader; a body longer than announced is read on by readChunks's rules.
 */
async function readInto(body: ReadableStream<Uint8Array>, total: number, onProgress?: OnProgress): Promise<ArrayBuffer | null> {
  let reader: ReadableStreamBYOBReader;
  try {
    reader = body.getReader({ mode: 'byob' });
  } catch {
    return null;
  }
  let buffer = new ArrayBuffer(total);
  let loaded = 0;
  while (loaded < total) {
    const { done, value } = await reader.read(new Uint8Array(buffer, loaded, total - loaded));
    // the read moved the buffer: this is it now (also when the stream ended, with nothing in it)
    if (value) buffer = value.buffer as ArrayBuffer;
    if (done || !value) break;
    loaded += value.byteLength;
    onProgress?.(loaded, total, new Uint8Array(buffer, 0, loaded));
  }
  if (loaded < total) return buffer.slice(0, loaded); // shorter than announced
  const more = await reader.read(new Uint8Array(1 << 16));
  if (more.done) return buffer;
  // longer than announced: keep what came, then the rest as chunks
  const whole = new ChunkAssembler(total * 2);
  whole.add(new Uint8Array(buffer));
  whole.add(more.value!);
  for (;;) {
    const { done, value } = await reader.read(new Uint8Array(1 << 16));
    if (done || !value) return whole.done();
    onProgress?.(whole.add(value), total, whole.received());
  }
}
