import { parseOff } from '../off/parse-off';
import { OffParseError } from '../off/off-error';
import { addEdges, findEdges, prepareMesh, type EdgeData, type MeshData, type MeshSizes } from '../mesh/mesh-data';
import { faceTransferables, type WorkerReply, type WorkerRequest } from './worker-protocol';
import { announcedSize, readResponse, request } from './fetch-bytes';
import { meshWorker, startFailed, workersFailed, WorkerStartError } from './workers';
import { downloadsInWorker } from './start-worker';
import { takeEarlyLoad, type EarlyLoad } from './early-load';
import { unpack } from './unpack';

/** A loaded model: mesh data plus what the panel shows. */
export interface LoadedMesh {
  name: string;
  mesh: MeshData;
  warnings: string[];
  bytes: number;
  loadMs: number;
  /** True when the file was parsed off the main thread. */
  worker: boolean;
}

/** A failed load: the file name, and the OffParseError (line, message) or a network error. */
export class LoadError extends Error {
  readonly file: string;
  readonly line: number;
  constructor(file: string, message: string, line = 0) {
    super(`${file}: ${message}`);
    this.name = 'LoadError';
    this.file = file;
    this.line = line;
  }
}

export type MeshSource = string | File | ArrayBuffer | Uint8Array;

/** Files and buffers above this size are parsed in a worker (URLs always are in the app, see downloadsInWorker). */
const WORKER_BYTES = 1 << 20;

/**
 * Files of at least this size most likely have enough polygons for a second worker to find their
 * edges (see mesh-worker.ts): it is started as soon as the size is known, so that it is ready
 * when the face lists come. Where none was started, it is started then.
 */
const HELPER_BYTES = 4 << 20;

export interface LoadOptions {
  signal?: AbortSignal;
  /** Called while fetching (bytes so far, total or 0 when unknown) and once parsing starts. */
  onProgress?: (stage: 'fetch' | 'parse', loaded: number, total: number) => void;
  /**
   * Called, for a load in the worker, as soon as the mesh can be drawn: its polygon edges are still
   * being found (empty until the load resolves, which fills them in). `sealedToCome`: whether the
   * surface is sealed is not known yet either, and `onSealed` will tell. `edgesNow`: to be called
   * once the mesh is shown (or will not be): a large triangle mesh's worker holds the rest of its
   * edges until then (or 1.5 s after its verdict), so as not to slow the first frame's draw.
   */
  onMesh?: (mesh: MeshData, sealedToCome: boolean, edgesNow: () => void) => void;
  /** Called when a mesh already handed to `onMesh` is found sealed or not (`mesh.sealed` is set). */
  onSealed?: (sealed: boolean) => void;
  /** Called, for a large file loaded in the worker, with the sizes its counts announce (see MeshSizes). */
  onSizes?: (sizes: MeshSizes) => void;
}

export async function loadMesh(source: MeshSource, name: string, opts: LoadOptions = {}): Promise<LoadedMesh> {
  let r: LoadedMesh;
  try {
    r = await load(source, name, opts, meshWorker());
  } catch (e) {
    if (!(e instanceof WorkerStartError)) throw e;
    // the page's thread does the work: the source is still whole (a buffer given is copied before
    // it is moved to a worker, a file or a URL is read again)
    r = await load(source, name, opts, null);
  }
  // said of every load a worker would have done, on a page where none could start
  if (!r.worker && workersFailed() && ((typeof source === 'string' && downloadsInWorker) || r.bytes > WORKER_BYTES)) {
    r.warnings.unshift(`${new WorkerStartError().message}: the file was read on the page's thread`);
  }
  return r;
}

/** A load in a worker where `start` gives one (see start-worker.ts), else on this thread. */
async function load(source: MeshSource, name: string, opts: LoadOptions, start: (() => Worker) | null): Promise<LoadedMesh> {
  const { signal, onProgress } = opts;
  const t0 = performance.now();
  let bytes: ArrayBuffer;
  const url = start && typeof source === 'string' ? new URL(source, document.baseURI).href : null;
  // the download the app page's entry started for this URL, if any (any other load stops it)
  const early = takeEarlyLoad(url);
  if (typeof source === 'string') {
    // the worker downloads it too: the thread that reads a response is the one that copies it in,
    // and for tens of megabytes that copy alone would be a long task on the page's thread
    if (start && url && downloadsInWorker) return inWorker(start, { url }, name, early?.startedAt ?? t0, opts, early);
    try {
      const res = await request(source, signal);
      // (the one-file build: a file announced large is downloaded again by a worker, for the
      // reason above; a small one is read here, where a worker's start would cost more than it saves)
      if (start && url && announcedSize(res) > WORKER_BYTES) {
        void res.body?.cancel();
        return inWorker(start, { url }, name, t0, opts);
      }
      bytes = await readResponse(res, signal, (loaded, total) => onProgress?.('fetch', loaded, total));
    } catch (e) {
      throw new LoadError(name, (e as Error).message);
    }
  } else if (source instanceof File && start && source.size > WORKER_BYTES) {
    return inWorker(start, { file: source }, name, t0, opts);
  } else if (source instanceof ArrayBuffer) bytes = source.slice(0); // the worker takes its buffer: keep the caller's
  else if (source instanceof Uint8Array) bytes = source.slice().buffer as ArrayBuffer;
  else bytes = await source.arrayBuffer();
  // a gzip file or a ZIP archive is unpacked here, so that the unpacked size says where it is parsed
  let notes: string[];
  try {
    ({ bytes, notes } = await unpack(bytes));
  } catch (e) {
    throw new LoadError(name, (e as Error).message);
  }
  const size = bytes.byteLength;
  if (signal?.aborted) throw new LoadError(name, 'loading cancelled');
  onProgress?.('parse', size, size);
  if (start && size > WORKER_BYTES) return inWorker(start, { bytes }, name, t0, opts);
  const { mesh, warnings } = onThisThread(bytes, name);
  return { name, mesh, warnings: [...notes, ...warnings], bytes: size, loadMs: performance.now() - t0, worker: false };
}

function onThisThread(bytes: ArrayBuffer, name: string): { mesh: MeshData; warnings: string[] } {
  try {
    const off = parseOff(bytes);
    return { mesh: prepareMesh(off), warnings: off.warnings };
  } catch (e) {
    if (e instanceof OffParseError) throw new LoadError(name, e.message, e.line);
    throw new LoadError(name, (e as Error).message);
  }
}

/**
 * Parses (and for a URL, downloads) in a worker, which sends the typed arrays back (moved): first
 * the mesh, handed to `onMesh` so it can be drawn at once, then its polygon edges; the load ends
 * with the edges in the mesh. For a large mesh a second worker finds the edges meanwhile (see
 * worker-protocol.ts); when they come first, `onMesh` gets the mesh with its edges. Edges that
 * cannot be found fail nothing but the wireframe: the load ends with the mesh and a warning.
 */
function inWorker(start: () => Worker, req: WorkerRequest, name: string, t0: number, opts: LoadOptions, early: EarlyLoad | null = null): Promise<LoadedMesh> {
  const { signal, onProgress, onMesh, onSealed } = opts;
  return new Promise((resolve, reject) => {
    const workers: Worker[] = [];
    const stop = () => workers.forEach((w) => w.terminate());
    let mesh: LoadedMesh | null = null;
    // the edges, or why there are none
    let edges: EdgeData | string | null = null;
    // whether the surface is sealed, told before the edges (see worker-protocol.ts)
    let sealed: boolean | null = null;
    /** Starts a worker, or takes over the one the page's entry started (whose request is sent). */
    const spawn = (onReply: (r: WorkerReply) => void, onFailure: (message: string, line?: number) => void, taken: EarlyLoad | null = null): Worker => {
      const w = taken?.worker ?? start();
      workers.push(w);
      let heard = false;
      const onMessage = (ev: MessageEvent<WorkerReply>) => {
        heard = true;
        const r = ev.data;
        if ('ok' in r && !r.ok) onFailure(r.message, r.line);
        else onReply(r);
      };
      const onError = (ev: ErrorEvent) => {
        ev.preventDefault(); // (handled here, and said in the panel: not an error of the page's)
        // a worker that never started: the load goes on without workers (see loadMesh)
        if (!heard && !mesh && workers[0] === w) {
          startFailed(ev);
          stop();
          return reject(new WorkerStartError());
        }
        onFailure(`the loader worker failed (${ev.message || 'it could not start'})`);
      };
      if (taken) taken.listen(onMessage, onError);
      else {
        w.onmessage = onMessage;
        w.onerror = onError;
      }
      return w;
    };
    /** Resolves once both the mesh and its edges (or their failure) are here. */
    const settle = () => {
      if (!mesh || edges === null) return;
      stop();
      if (typeof edges === 'string') mesh.warnings.push(`the polygon edges could not be found (${edges}): no wireframe`);
      else if (mesh.mesh.edges !== edges.edges) addEdges(mesh.mesh, edges);
      resolve(mesh);
    };
    const edgesFailed = (message: string) => {
      edges ??= message;
      settle();
    };
    const onEdges = (r: WorkerReply) => {
      if ('sealed' in r) {
        // what the renderer reads at each draw: a mesh already shown is culled from its next frame on
        sealed = r.sealed;
        if (mesh) {
          mesh.mesh.sealed = sealed;
          onSealed?.(sealed);
        }
        return;
      }
      if (!('edges' in r)) return;
      edges = r.edges;
      settle();
    };
    // the edges' worker, started while the file downloads when it is large enough to need one,
    // unless the mesh's worker finds them itself (sizes' edgesHere): then when face lists come
    let helper: Worker | null = null;
    let edgesHere = false;
    const expect = (bytes: number, facesCame = false) => {
      if (helper || bytes < HELPER_BYTES || (edgesHere && !facesCame)) return;
      try {
        helper = spawn(onEdges, edgesFailed);
      } catch {
        // (it could not start: the faces' edges are then found here, below)
      }
    };
    const onReply = (r: WorkerReply) => {
      if ('progress' in r) {
        expect(r.total);
        return onProgress?.(r.progress, r.loaded, r.total);
      }
      if ('sizes' in r) {
        edgesHere = r.edgesHere;
        return opts.onSizes?.(r.sizes);
      }
      if ('faces' in r) {
        expect(Infinity, true);
        if (helper) return helper.postMessage({ edgesOf: r.faces } satisfies WorkerRequest, faceTransferables(r.faces));
        return onEdges({ edges: findEdges(r.faces, (s) => onEdges({ sealed: s })), edgesMs: 0 });
      }
      if ('edges' in r || 'sealed' in r) return onEdges(r);
      if ('creased' in r || !r.ok) return; // (failures go to `failed`; crease replies go to crease-job.ts)
      mesh = { name, mesh: r.mesh, warnings: r.warnings, bytes: r.bytes, loadMs: performance.now() - t0, worker: true };
      // edges that came first are in the mesh before it is drawn (which is then culled at once, where it is closed)
      if (edges !== null && typeof edges !== 'string') addEdges(mesh.mesh, edges);
      else if (sealed !== null) mesh.mesh.sealed = sealed;
      const worker = workers[0];
      const edgesNow = () => {
        // (once the edges are here, the word is moot: the worker may be gone)
        if (edges === null) worker.postMessage({ edgesNow: true } satisfies WorkerRequest);
      };
      onMesh?.(mesh.mesh, sealed === null && edges === null, edgesNow);
      settle();
    };
    const failed = (message: string, line = 0) => {
      // once the mesh is here, this worker's only work left is the edges (when there is no helper)
      if (mesh) return edgesFailed(message);
      stop();
      reject(new LoadError(name, message, line));
    };
    signal?.addEventListener('abort', () => {
      stop();
      reject(new LoadError(name, 'loading cancelled'));
    }, { once: true });
    const size = 'bytes' in req ? req.bytes.byteLength : 'file' in req ? req.file.size : 0; // a URL's, once it answers
    if (early) spawn(onReply, failed, early);
    else spawn(onReply, failed).postMessage(req, 'bytes' in req ? [req.bytes] : []);
    expect(size);
  });
}
