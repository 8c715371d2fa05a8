import { inCalls, kernelInstance, kernelModule } from '../mem/kernel-module';
import kernelBase64 from './wasm/prepare.wasm';
import { kernelMemory } from '../mem/kernel-memory';
import { zeroed } from '../mem/zeroed';
import { CLUSTER_STRIDE, CLUSTER_TRIANGLES, type Clusters } from './clusters';

/**
 * A large triangle mesh's normals, packed normals, volume sign and bounds computed in WebAssembly
 * (wasm/prepare.as.ts): the same bits as vertexNormals, packAndQuantizeNormals, volumeSign and bounds,
 * in about half their time under V8 (bench/RESULTS.md, the twenty-ninth session); and beside the
 * normals its runs' bounds (clusters.ts), which nothing else finds. The first frame waits for
 * them. Undefined where WebAssembly cannot run (see off/plain-kernel.ts), or for a small mesh.
 */

/** Whether the preparation uses the kernel (tests turn it off), from how many triangles, and how many meshes it prepared (for tests). */
export const prepareKernelUse = { enabled: true, minTriangles: 1 << 15, runs: 0 };

/** The kernel's own data lies below this address. */
const ARRAYS_AT = 1 << 16;

interface Exports {
  reset(): void;
  sumNormals(p: number, t: number, n: number, out: number, scratch: number, size: number, from: number, to: number): number;
  normalize(n: number, from: number, to: number): number;
  pack(n: number, out: number, from: number, to: number): void;
  volume(p: number, t: number, from: number, to: number, v: number): number;
  resetBox(): void;
  box(i: number): number;
  r2(): number;
  extend(p: number, from: number, to: number): void;
  reach(p: number, from: number, to: number, cx: number, cy: number, cz: number): void;
}

const compiled = () => kernelModule(kernelBase64);

/** The triangles of the last preparation asked to keep them, in its memory (see takeTriangles). */
let kept: KernelTriangles | undefined;

/** A list of triangles in a kernel's memory: `count` of them from byte `at`, over `vertexCount` vertices. */
export interface KernelTriangles {
  mem: WebAssembly.Memory;
  at: number;
  count: number;
  vertexCount: number;
}

/**
 * The triangles the last prepareTriangles kept (`keepTriangles`), once: a copy of the mesh's
 * indices in WebAssembly memory, for the edges' kernel (edges-kernel.ts) once the mesh itself has
 * gone to the page. Undefined where it kept none.
 */
export function takeTriangles(): KernelTriangles | undefined {
  const k = kept;
  kept = undefined;
  return k;
}

export interface PreparedTriangles {
  normals: Float32Array;
  packedNormals: Int32Array;
  degenerate: number;
  faceless: number;
  volumeSign: number;
  /** bounds(positions): the box's centre and the farthest vertex's distance from it, over every vertex. */
  bounds: { center: [number, number, number]; radius: number };
  /** The runs' bounds (clusters.ts; tests/reference/cluster-bounds.ts writes their arithmetic in TypeScript). */
  clusters: Clusters;
}

/**
 * For a mesh of triangles alone (`indices`, three a face, as the file's faces are): the vertex
 * normals (area-weighted, unit, snapped to their packed words), the packed words, the count of
 * zero-area triangles and of vertices no triangle gave a normal, and the sign of the volume.
 */
export function prepareTriangles(positions: Float32Array, indices: Uint32Array, keepTriangles = false): PreparedTriangles | undefined {
  kept = undefined;
  const nt = indices.length / 3;
  const nv = positions.length / 3;
  if (!prepareKernelUse.enabled || nt < prepareKernelUse.minTriangles) return undefined;
  const m = compiled();
  if (!m) return undefined;
  let mem: WebAssembly.Memory;
  let x: Exports;
  const p = ARRAYS_AT;
  const t = p + positions.byteLength;
  const n = t + indices.byteLength;
  const k = n + positions.byteLength;
  const runs = Math.ceil(nt / CLUSTER_TRIANGLES);
  const out = (k + nv * 4 + 7) & ~7;
  const scratch = out + runs * CLUSTER_STRIDE * 8;
  try {
    // (the parse's memory, which this takes over: see kernel-memory.ts)
    mem = kernelMemory(scratch + CLUSTER_TRIANGLES * 24);
    x = kernelInstance<Exports>(m, mem);
  } catch {
    return undefined;
  }
  const heap = mem.buffer;
  new Float32Array(heap, p, nv * 3).set(positions);
  new Uint32Array(heap, t, nt * 3).set(indices);
  // (a memory passed on holds the last kernel's data: the normals are sums, so start them at zero)
  new Float32Array(heap, n, nv * 3).fill(0);
  x.reset();
  let degenerate = 0;
  let v = 0;
  inCalls(nt, (from, to) => {
    degenerate += x.sumNormals(p, t, n, out, scratch, CLUSTER_TRIANGLES, from, to);
    v = x.volume(p, t, from, to, v);
  });
  let faceless = 0;
  x.resetBox();
  inCalls(nv, (from, to) => {
    faceless += x.normalize(n, from, to);
    x.pack(n, k, from, to);
    x.extend(p, from, to);
  });
  // bounds(positions) (mesh-data.ts), for the caller to take where every vertex is in a face
  let box: PreparedTriangles['bounds'];
  const lo = [x.box(0), x.box(1), x.box(2)], hi = [x.box(3), x.box(4), x.box(5)];
  if (lo[0] <= hi[0]) {
    const center: [number, number, number] = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
    inCalls(nv, (from, to) => x.reach(p, from, to, center[0], center[1], center[2]));
    box = { center, radius: Math.sqrt(x.r2()) || 1 };
  } else box = { center: [0, 0, 0], radius: 1 };
  const normals = zeroed(Float32Array, nv * 3);
  normals.set(new Float32Array(heap, n, nv * 3));
  const packedNormals = zeroed(Int32Array, nv);
  packedNormals.set(new Int32Array(heap, k, nv));
  const clusters = { triangles: nt, bounds: new Float64Array(heap, out, runs * CLUSTER_STRIDE).slice() };
  if (keepTriangles) kept = { mem, at: t, count: nt, vertexCount: nv };
  prepareKernelUse.runs++;
  return { normals, packedNormals, degenerate, faceless, volumeSign: v > 0 ? 1 : v < 0 ? -1 : 0, bounds: box, clusters };
}
