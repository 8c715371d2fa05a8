/// <reference lib="webworker" />
// What a mesh worker does: fetches (a URL) or reads (a dropped file), parses and prepares a mesh
// off the main thread, finds its edges, computes a crease angle's normals; the typed arrays are
// transferred back, not copied. The app's worker is mesh-worker.ts; the one-file library's is the
// library itself (lib.ts), which serves these requests where it finds no document.
import { parseOff } from '../off/parse-off';
import { OffParseError } from '../off/off-error';
import { copyFaces, facesOf, findEdges, prepareMeshInStages, type FaceLists } from '../mesh/mesh-data';
import { fetchBytes, readBody, type OnProgress } from './fetch-bytes';
import { reserveForFile } from './reserve-mesh';
import { copyWhileDownloading } from '../off/plain-kernel';
import { releaseReserved, type Prefault } from '../mem/zeroed';
import { unpack } from './unpack';
import { creaseArrays } from '../mesh/crease';
import { edgesKernelRuns, kernelVerdict } from '../mesh/edges-kernel';
import { takeTriangles, type KernelTriangles } from '../mesh/prepare-kernel';
import { faceTransferables, meshTransferables, type WorkerReply, type WorkerRequest } from './worker-protocol';

/**
 * Meshes with at least this many polygon corners have their edges found by a second worker, at the
 * same time as this one prepares the mesh (about 0.25 s each for a million triangles; on two
 * cores, one of which is otherwise idle meanwhile). Then the edges, and with them whether the
 * surface is closed, mostly come before the first frame is drawn, so that frame can be culled.
 * Below it a second worker's start costs more than it saves.
 */
const HELPER_CORNERS = 1 << 17;

/** Where a file's counts are looked for: comments before them may take some room. */
const HEAD_BYTES = 1 << 16;

/** How much of the reserved memory is brought in after each piece of a download (about 3 ms). */
const PREFAULT_STEP = 1 << 20;

/**
 * How long (ms) the rest of a large triangle mesh's edges wait after its sealed verdict for the
 * page's word that the mesh is shown (`edgesNow`), when that word does not come: a page that
 * draws nothing (a viewer hidden in a background tab, say) gets them then.
 */
const EDGES_WAIT_MS = 1500;

const post = (reply: WorkerReply, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(reply, transfer);
const fail = (message: string) => post({ ok: false, line: 0, column: 0, detail: message, message });

/**
 * Answers the page's requests (WorkerRequest) on this worker's thread: those that came before this
 * code was loaded (`early`, in order) and those after. `started`: the request for the first one's
 * URL, made already (see mesh-worker.ts).
 */
export function serveMeshRequests(early: WorkerRequest[] = [], started?: { url: string; response: Promise<Response> }): void {
  prefetched = started;
  self.onmessage = (ev: MessageEvent<WorkerRequest>) => void answer(ev.data);
  for (const req of early.splice(0)) void answer(req);
}

/** A download requested before this code was loaded, until its load takes it. */
let prefetched: { url: string; response: Promise<Response> } | undefined;

/** That download's response, for the load of its URL (the first load only: later ones fetch their own). */
function takePrefetched(url: string): Promise<Response> | undefined {
  const p = prefetched?.url === url ? prefetched.response : undefined;
  prefetched = undefined;
  return p;
}

async function answer(req: WorkerRequest): Promise<void> {
  if ('edgesNow' in req) return edgesNow();
  if ('edgesOf' in req) {
    try {
      return edges(req.edgesOf);
    } catch (e) {
      return fail(String((e as Error)?.message ?? e));
    }
  }
  if ('crease' in req) {
    // (this handler is async: what it throws would reject its promise, which the page never hears
    // of, and the page would wait for the normals for ever)
    try {
      const c = creaseArrays(req.crease, req.degrees);
      const moved = [c.positions, c.normals, c.packedNormals, c.indices, c.fileColors, c.waveNormals, c.packedWaveNormals].map((a) => a?.buffer);
      return post({ creased: c }, moved.filter((b): b is ArrayBuffer => b instanceof ArrayBuffer));
    } catch (e) {
      return fail(String((e as Error)?.message ?? e));
    }
  }
  if ('bytes' in req) return parse(req.bytes);
  let bytes: ArrayBuffer;
  const piece = onPiece();
  try {
    // a dropped file is read as a download is: a piece at a time, with progress and the reservation
    bytes = 'file' in req
      ? await readBody(req.file.stream(), req.file.size, piece)
      : await fetchBytes(req.url, undefined, piece, takePrefetched(req.url));
    piece.downloaded(bytes);
  } catch (e) {
    piece.downloaded(undefined);
    releaseReserved();
    return fail('file' in req ? `could not read the file (${(e as Error).message})` : (e as Error).message);
  }
  post({ progress: 'parse', loaded: bytes.byteLength, total: bytes.byteLength });
  parse(bytes);
}

/**
 * What is done with each piece of a download or of a file being read: once the head has the
 * file's counts, the arrays the parse will need are reserved and their pages brought in a step a
 * piece, and the page hears of the progress every 1% or so.
 */
function onPiece(): OnProgress & { downloaded(bytes: ArrayBuffer | undefined): void } {
  let shown = 0;
  // undefined: the file's counts not known yet; null: no reservation (see reserveForFile)
  let prefault: Prefault | null | undefined;
  // the bytes copied for the parse's kernel as they come (a text file's, once its counts are read)
  let copy: ReturnType<typeof copyWhileDownloading>;
  const onProgress: OnProgress = (loaded, total, received) => {
    if (prefault === undefined) {
      const r = reserveForFile(received, total);
      if (r || loaded >= HEAD_BYTES) prefault = r?.prefault ?? null;
      if (r) {
        post({ sizes: r.sizes, edgesHere: edgesKernelRuns() });
        copy = copyWhileDownloading(total);
      }
    }
    // a few milliseconds a piece: the download goes on meanwhile
    prefault?.step(PREFAULT_STEP);
    copy?.piece(received);
    // a message every 1% or so is plenty for a progress bar
    if (loaded - shown >= Math.max(1 << 18, total / 100)) post({ progress: 'fetch', loaded: (shown = loaded), total });
  };
  return Object.assign(onProgress, { downloaded: (bytes: ArrayBuffer | undefined) => copy?.downloaded(bytes) });
}

async function parse(bytes: ArrayBuffer): Promise<void> {
  try {
    // a gzip file or a ZIP archive is unpacked first (its reservation, made from no counts, is none)
    let notes: string[];
    ({ bytes, notes } = await unpack(bytes));
    const t0 = performance.now();
    const size = bytes.byteLength; // (the bytes may go to the second worker below)
    const off = parseOff(new Uint8Array(bytes));
    const t1 = performance.now();
    // The edges are found from a copy of the faces, for a triangle mesh's index list is its face
    // list, and goes to the page with the mesh. A large triangle mesh's copy is the one the
    // preparation's kernel makes in its memory, where this worker then finds the edges in
    // WebAssembly (edges-kernel.ts), in about the time a second worker takes in JavaScript.
    // Otherwise a large mesh's copy goes to the second worker now, written over the file's bytes,
    // which the parse is done with (see copyFaces).
    const inKernel = off.faceIndices.length >= HELPER_CORNERS && allTriangles(off) && edgesKernelRuns();
    let faces = inKernel ? undefined : copyFaces(facesOf(off), bytes);
    const helped = !!faces && faces.faceIndices.length >= HELPER_CORNERS;
    if (helped) post({ faces: faces! }, faceTransferables(faces!));
    const { mesh } = prepareMeshInStages(off, inKernel);
    const kept = inKernel ? takeTriangles() : undefined;
    // (the kernel did not run after all: the faces are still here to copy)
    if (inKernel && !kept) faces = copyFaces(facesOf(off), bytes);
    releaseReserved(); // what the file's counts did not call for
    post({ ok: true, mesh, warnings: [...notes, ...off.warnings], bytes: size, parseMs: t1 - t0, prepareMs: performance.now() - t1 }, meshTransferables(mesh));
    // the page draws the mesh meanwhile; the wireframe's edges follow
    if (kept) void kernelEdgesPosted(kept);
    else if (!helped) edges(faces!);
  } catch (e) {
    releaseReserved();
    if (e instanceof OffParseError) post({ ok: false, line: e.line, column: e.column, detail: e.detail, message: e.message });
    else fail(String((e as Error)?.message ?? e));
  }
}

/** Whether every face of `off` is a triangle (its faces are then its triangles, in the same order). */
function allTriangles(off: { faceIndices: Uint32Array; faceCount: number }): boolean {
  return off.faceIndices.length === off.faceCount * 3;
}

/**
 * A large triangle mesh's edges, found in WebAssembly: the sealed verdict at once (its first frame
 * may wait for it), the edge lists once the page has shown the mesh. Read out beside the first
 * frame's draw, they took the cores from it: on two cores that draw runs in software on both.
 */
async function kernelEdgesPosted(k: KernelTriangles): Promise<void> {
  // (a failure is the edges' alone, as in parse: the page keeps the mesh, without a wireframe)
  try {
    const t0 = performance.now();
    const v = kernelVerdict(k)!;
    post({ sealed: v.sealed });
    await shown();
    const e = v.edges();
    post({ edges: e, edgesMs: performance.now() - t0 }, [e.edges.buffer as ArrayBuffer, e.boundaryEdges.buffer as ArrayBuffer]);
  } catch (e) {
    fail(String((e as Error)?.message ?? e));
  }
}

/** The page's word that the mesh is shown: `edgesNow` (the request) resolves it. */
let edgesNow!: () => void;
const meshShown = new Promise<void>((resolve) => (edgesNow = resolve));

/** Resolves once the page has said that the mesh is shown, or EDGES_WAIT_MS from now. */
const shown = () => Promise.race([meshShown, new Promise<void>((resolve) => setTimeout(resolve, EDGES_WAIT_MS))]);

function edges(f: FaceLists): void {
  const t0 = performance.now();
  const e = findEdges(f, (sealed) => post({ sealed }));
  post({ edges: e, edgesMs: performance.now() - t0 }, [e.edges.buffer as ArrayBuffer, e.boundaryEdges.buffer as ArrayBuffer]);
}
