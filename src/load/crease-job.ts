import type { MeshData } from '../mesh/mesh-data';
import { creaseMesh, creases, withCreases } from '../mesh/crease';
import { meshWorker, startFailed, WorkerStartError } from './workers';
import type { WorkerReply, WorkerRequest } from './worker-protocol';

/**
 * Meshes of at least this many triangles get their crease-angle normals from a worker: a million
 * triangles take 0.2 to 0.5 s (a million quads, 2M triangles, about 0.85 s) in Node on these
 * machines, which on the page's thread would freeze the page at every move of the slider. Below
 * it, the page does it (65536 triangles: about 20 ms).
 */
const WORKER_TRIANGLES = 1 << 16;

/**
 * The mesh with the crease angle's normals (see creaseMesh): at once where that is quick, or where
 * no worker can start; else a promise of it, from a worker that `signal` stops. The mesh itself
 * where the angle changes nothing.
 */
export function creaseJob(mesh: MeshData, degrees: number, signal: AbortSignal): MeshData | Promise<MeshData> {
  if (!creases(mesh, degrees)) return mesh;
  const start = meshWorker();
  if (!start || mesh.indices.length / 3 < WORKER_TRIANGLES) return creaseMesh(mesh, degrees);
  // a worker that cannot start: the page's thread computes it (see workers.ts)
  return inWorker(start, mesh, degrees, signal).catch((e: unknown) => {
    if (e instanceof WorkerStartError && !signal.aborted) return creaseMesh(mesh, degrees);
    throw e;
  });
}

/** Bytes copied per task (fresh memory: a few milliseconds a megabyte to write). */
const COPY_SLICE = 4 << 20;

async function inWorker(start: () => Worker, mesh: MeshData, degrees: number, signal: AbortSignal): Promise<MeshData> {
  // copies, made a slice per task and then moved: the page draws from the arrays meanwhile, and
  // postMessage would copy all of them in one task (for a million quads, 36 MB: 0.3 s)
  const { positions, indices, packedNormals, fileColors } = mesh;
  const crease = { positions: await copy(positions, signal), indices: await copy(indices, signal), packedNormals: await copy(packedNormals, signal), fileColors: fileColors && (await copy(fileColors, signal)) };
  if (signal.aborted) throw aborted();
  const worker = start(); // (may throw WorkerStartError)
  return new Promise<MeshData>((resolve, reject) => {
    const done = () => {
      worker.terminate();
      signal.removeEventListener('abort', stop);
    };
    const stop = () => {
      done();
      reject(aborted());
    };
    signal.addEventListener('abort', stop);
    worker.onmessage = (ev: MessageEvent<WorkerReply>) => {
      const r = ev.data;
      done();
      if ('creased' in r) resolve(withCreases(mesh, r.creased));
      else reject(new Error('message' in r ? r.message : 'the crease worker sent no normals'));
    };
    // (its one message is the reply: an error event comes before it)
    worker.onerror = (ev) => {
      ev.preventDefault(); // (handled: the page computes the normals itself)
      done();
      startFailed(ev);
      reject(new WorkerStartError());
    };
    const req: WorkerRequest = { crease, degrees };
    worker.postMessage(req, [crease.positions.buffer, crease.indices.buffer, crease.packedNormals.buffer, ...(crease.fileColors ? [crease.fileColors.buffer] : [])] as ArrayBuffer[]);
  });
}

const aborted = () => new DOMException('crease angle superseded', 'AbortError');

/** A copy of a typed array, written a slice per task. */
async function copy<T extends Float32Array | Uint32Array | Int32Array | Uint8Array>(a: T, signal: AbortSignal): Promise<T> {
  const out = new (a.constructor as new (n: number) => T)(a.length);
  const step = COPY_SLICE / a.BYTES_PER_ELEMENT;
  for (let i = 0; i < a.length; i += step) {
    out.set(a.subarray(i, i + step), i);
    await new Promise((r) => setTimeout(r, 0));
    if (signal.aborted) throw aborted();
  }
  return out;
}
