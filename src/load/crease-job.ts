import type { MeshData } from '../mesh/mesh-data';
import { creaseMesh, creases, withCreases } from '../mesh/crease';
import { startWorker } from './start-worker';
import type { WorkerReply, WorkerRequest } from './worker-protocol';

/**
 * Meshes of at least this many triangles get their crease-angle normals from a worker: a million
 * triangles take 0.3 to 1.2 s (twice that for a million quads) on these machines, which on the
 * page's thread would freeze the page at every move of the slider. Below it, the page does it
 * (65536 triangles: about 30 ms).
 */
const WORKER_TRIANGLES = 1 << 16;

/**
 * The mesh with the crease angle's normals (see creaseMesh): at once where that is quick, or where
 * there are no workers (the one-file library build); else a promise of it, from a worker that
 * `signal` stops. The mesh itself where the angle changes nothing.
 */
export function creaseJob(mesh: MeshData, degrees: number, signal: AbortSignal): MeshData | Promise<MeshData> {
  if (!creases(mesh, degrees)) return mesh;
  const start = typeof Worker !== 'undefined' ? startWorker : null;
  if (!start || mesh.indices.length / 3 < WORKER_TRIANGLES) return creaseMesh(mesh, degrees);
  return new Promise<MeshData>((resolve, reject) => {
    const worker = start();
    const done = () => {
      worker.terminate();
      signal.removeEventListener('abort', stop);
    };
    const stop = () => {
      done();
      reject(new DOMException('crease angle superseded', 'AbortError'));
    };
    signal.addEventListener('abort', stop);
    worker.onmessage = (ev: MessageEvent<WorkerReply>) => {
      const r = ev.data;
      done();
      if ('creased' in r) resolve(withCreases(mesh, r.creased));
      else reject(new Error('message' in r ? r.message : 'the crease worker sent no normals'));
    };
    worker.onerror = (ev) => {
      done();
      reject(new Error(ev.message || 'the crease worker failed'));
    };
    // copied, not moved: the page draws from these meanwhile
    const { positions, indices, packedNormals, fileColors } = mesh;
    const req: WorkerRequest = { crease: { positions, indices, packedNormals, fileColors }, degrees };
    worker.postMessage(req);
  });
}
