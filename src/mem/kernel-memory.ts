/**
 * The WebAssembly memory the kernels work in (off/plain-kernel.ts, mesh/prepare-kernel.ts), passed
 * from one to the next: the parse copies a large file into one, and the preparation that follows
 * takes it over for the mesh's arrays, where a fresh one would have every page mapped and cleared
 * again by the system (about as long as the copy itself). Once the preparation has read its results
 * out, no one keeps it, unless it keeps the triangles for the edges' kernel (takeTriangles), whose
 * caller lets it go when the edges are found: a worker keeps none between loads.
 */
const PAGE = 65536;

let spare: WebAssembly.Memory | undefined;

/** A memory of at least `bytes`: the one left by the last kernel (grown if need be), else a new one. */
export function kernelMemory(bytes: number): WebAssembly.Memory {
  const pages = Math.ceil(bytes / PAGE);
  const m = spare;
  spare = undefined;
  if (m) {
    const have = m.buffer.byteLength / PAGE;
    if (have < pages) m.grow(pages - have);
    return m;
  }
  return new WebAssembly.Memory({ initial: pages });
}

/** Leaves `m` for the next kernel (its contents are not kept: the next one writes over them). */
export function leaveKernelMemory(m: WebAssembly.Memory): void {
  spare = m;
}

/** Drops the memory left for the next kernel, if any. */
export function dropKernelMemory(): void {
  spare = undefined;
}
