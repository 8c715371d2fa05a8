import kernelBase64 from './wasm/edges.wasm';
import { inCalls, kernelInstance, kernelModule } from '../mem/kernel-module';
import { edgeLists } from './edges';
import { countRepeats, triangleStarts, type EdgeData } from './mesh-data';
import type { KernelTriangles } from './prepare-kernel';

/**
 * findEdges for a large triangle mesh in WebAssembly (wasm/edges.as.ts): edgeSets's counting sort,
 * its counts and its sealed verdict, from the copy of the triangles that the preparation's kernel
 * kept in its memory (takeTriangles), in that memory (already mapped: the file's bytes were
 * there). The first frame of a sealed mesh waits for the verdict, to be drawn culled. The edge
 * lists are then read out of the buckets as edgeSets reads them. The same EdgeData as findEdges
 * gives (tests/unit/edges-kernel.test.ts).
 */

interface Exports {
  reset(faces: number): void;
  sealed(): number;
  count(): number;
  flipped(): number;
  overused(): number;
  countSides(t: number, start: number, from: number, to: number): void;
  sum(start: number, from: number, to: number): void;
  fillBuckets(t: number, fill: number, other: number, from: number, to: number): void;
  dedupe(start: number, other: number, uses: number, firstBack: number, from: number, to: number): void;
  boundaryCount(uses: number, from: number, to: number): number;
  unite(start: number, other: number, uses: number, parent: number, from: number, to: number): void;
  roots(parent: number, from: number, to: number): number;
}

/** Whether the kernel can run here (else the edges are found by findEdges, in a second worker for a large mesh). */
export function edgesKernelRuns(): boolean {
  return kernelModule(kernelBase64) !== null;
}

/**
 * The edges of the triangles `k` (see takeTriangles) in two steps; undefined where the kernel cannot
 * run. First the counting sort and the sealed verdict, which is all a first frame needs (to be
 * culled); `edges()` then reads the edge lists out of the buckets (about 30 ms for a million
 * triangles here), from the same memory: call it once, before anything else uses that memory.
 */
export function kernelVerdict(k: KernelTriangles): { sealed: boolean; edges: () => EdgeData } | undefined {
  const m = kernelModule(kernelBase64);
  if (!m) return undefined;
  const { mem, at: t, count: nt, vertexCount: nv } = k;
  const sides = nt * 3;
  const start = (t + nt * 12 + 7) & ~7;
  const fill = start + (nv + 1) * 4;
  const other = fill + nv * 4;
  const parent = other + sides * 4;
  const uses = parent + nv * 4;
  const firstBack = uses + sides;
  const end = firstBack + sides;
  const have = mem.buffer.byteLength;
  if (end > have) mem.grow(Math.ceil((end - have) / 65536));
  const x = kernelInstance<Exports>(m, mem);
  const heap = mem.buffer;
  const startView = new Uint32Array(heap, start, nv + 1).fill(0);
  x.reset(nt);
  inCalls(nt, (a, b) => x.countSides(t, start, a, b));
  inCalls(nv, (a, b) => x.sum(start, a, b));
  new Uint32Array(heap, fill, nv).set(startView.subarray(0, nv));
  inCalls(nt, (a, b) => x.fillBuckets(t, fill, other, a, b));
  inCalls(nv, (a, b) => x.dedupe(start, other, uses, firstBack, a, b));
  const used = startView[nv];
  let nb = 0;
  inCalls(used, (a, b) => (nb += x.boundaryCount(uses, a, b)));
  let sealed = x.sealed() !== 0 && nb === 0;
  if (sealed) {
    new Int32Array(heap, parent, nv).fill(-1);
    inCalls(nv, (a, b) => x.unite(start, other, uses, parent, a, b));
    let pieces = 0;
    inCalls(nv, (a, b) => (pieces += x.roots(parent, a, b)));
    sealed = pieces === 1;
  }
  const edges = (): EdgeData => {
    const { edges, boundary } = edgeLists(nv, startView, new Uint32Array(heap, other, used), new Uint8Array(heap, uses, used), x.count(), nb);
    const flipped = x.flipped(), overused = x.overused();
    const { flippedEdges, repeatedFaces } = flipped > 0 || overused > 0 ? countRepeats(flipped, overused, triangleStarts(sides), new Uint32Array(heap, t, sides), nv) : { flippedEdges: 0, repeatedFaces: 0 };
    return { edges, boundaryEdges: boundary, sealed, flippedEdges, repeatedFaces };
  };
  return { sealed, edges };
}
