import { peekCounts } from '../off/parse-off';
import { Prefault, reserve } from '../mem/zeroed';
import type { MeshSizes } from '../mesh/mesh-data';

/** Below this size a file's arrays are too small for a reservation to matter. */
const RESERVE_BYTES = 1 << 20;

/**
 * Reserves the zeroed arrays that a file's parse (parseAsciiBody) and preparation
 * (prepareMeshInStages) will ask for, from the counts in its first bytes, and returns what brings
 * their pages in (see zeroed.ts), and the sizes of the mesh's GPU buffers (worker-protocol.ts).
 * Null where the head does not say the counts yet, for a small or binary file, or where the
 * counts cannot fit in `total` bytes (the parse will say so).
 */
export function reserveForFile(head: Uint8Array, total: number): { prefault: Prefault; sizes: MeshSizes } | null {
  if (total < RESERVE_BYTES) return null;
  const c = peekCounts(head);
  // the parse refuses counts that cannot fit (a vertex takes at least 6 bytes, a face 4)
  if (!c || c.nv * 6 + c.nf * 4 > total) return null;
  const { layout, nv, nf } = c;
  const p = new Prefault();
  // the parse: positions, face starts, corner indices (room for triangles: it grows for more)
  p.add(reserve(Float32Array, nv * 3));
  p.add(reserve(Uint32Array, nf + 1));
  p.add(reserve(Uint32Array, Math.max(nf * 3, 16)));
  if (layout.normal) p.add(reserve(Float32Array, nv * 3));
  if (layout.color) p.add(reserve(Float32Array, nv * 4));
  // the preparation: vertex normals (unless the file has them), packed normals, one byte a triangle
  if (!layout.normal) p.add(reserve(Float32Array, nv * 3));
  p.add(reserve(Int32Array, nv));
  p.add(reserve(Uint8Array, nf));
  return { prefault: p, sizes: { vertices: nv, triangles: nf, vertexColors: layout.color } };
}
