import type { EdgeData, FaceLists, MeshData, MeshSizes } from '../mesh/mesh-data';
import type { CreaseInput, CreaseOutput } from '../mesh/crease';

/**
 * What the mesh worker is sent: the bytes (moved, not copied), a dropped File, or the URL of a large
 * download, which the worker fetches itself: a browser copies a response into the page on the
 * thread that reads it, and for tens of megabytes that alone is a long task. Or a mesh shown
 * already, for its crease-angle normals (`crease`, see crease-job.ts). Or, once the mesh sent is
 * shown, `edgesNow`: the word that the rest of its edges may be found (see WorkerReply).
 */
export type WorkerRequest = { bytes: ArrayBuffer } | { file: File } | { url: string } | { edgesOf: FaceLists } | { crease: CreaseInput; degrees: number } | { edgesNow: true };

/**
 * What the mesh worker sends back: download progress, then the mesh (enough to draw; its edges
 * empty), then its polygon edges, or an error. A large mesh's edges are found by a second worker
 * while the first prepares the mesh: the first then sends, before the mesh, a copy of the face
 * lists (`faces`), which the page hands to a second worker (request `edgesOf`), which replies
 * with the edges. Those can come before the mesh. Whichever worker finds the edges first says
 * whether the surface is sealed (`sealed`), which is known sooner and is all a first frame needs
 * of them (to be culled). Where WebAssembly runs, the first worker finds a large triangle mesh's
 * edges itself, after the mesh (see mesh-service.ts), and says so with the file's counts
 * (`sizes`, `edgesHere`): no second worker is started then unless face lists come. It sends the
 * verdict at once and the edges once the page says the mesh is shown (`edgesNow`), or 1.5 s
 * after the verdict without that word, so that they do not take the cores from its first draw.
 */
export type WorkerReply =
  | { progress: 'fetch' | 'parse'; loaded: number; total: number }
  | { sizes: MeshSizes; edgesHere: boolean }
  | { faces: FaceLists }
  | { ok: true; mesh: MeshData; warnings: string[]; bytes: number; parseMs: number; prepareMs: number }
  | { sealed: boolean }
  | { edges: EdgeData; edgesMs: number }
  | { creased: CreaseOutput }
  | { ok: false; line: number; column: number; detail: string; message: string };

/** The buffers of face lists, to move them. */
export function faceTransferables(f: FaceLists): ArrayBuffer[] {
  // (both can be views of one buffer: see copyFaces)
  return [...new Set([f.faceStarts?.buffer, f.faceIndices.buffer])].filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
}

/** The buffers of a MeshData, for postMessage's transfer list (moved, not copied). */
export function meshTransferables(m: MeshData): ArrayBuffer[] {
  const views = [m.positions, m.normals, m.packedNormals, m.fileColors, m.noise, m.indices, m.edges, m.boundaryEdges, m.sideFlags, m.clusters?.bounds];
  const out = new Set<ArrayBuffer>();
  for (const v of views) if (v && v.buffer instanceof ArrayBuffer) out.add(v.buffer);
  return [...out];
}

/** Chunks into one buffer: of the announced size when there is one, else grown by doubling. */
export class ChunkAssembler {
  private out: Uint8Array;
  private loaded = 0;
  constructor(total: number) {
    this.out = new Uint8Array(total > 0 ? total : 1 << 20);
  }

  add(chunk: Uint8Array): number {
    if (this.loaded + chunk.length > this.out.length) {
      const grown = new Uint8Array(Math.max(this.out.length * 2, this.loaded + chunk.length));
      grown.set(this.out.subarray(0, this.loaded));
      this.out = grown;
    }
    this.out.set(chunk, this.loaded);
    return (this.loaded += chunk.length);
  }

  /** A view of the bytes received so far (until the next add). */
  received(): Uint8Array {
    return this.out.subarray(0, this.loaded);
  }

  /** The bytes received (the buffer itself when it is exactly full). */
  done(): ArrayBuffer {
    return this.loaded === this.out.length ? (this.out.buffer as ArrayBuffer) : (this.out.slice(0, this.loaded).buffer as ArrayBuffer);
  }
}
