import type { MeshData } from '../mesh/mesh-data';

/** What the mesh worker sends back. */
export type WorkerReply =
  | { ok: true; mesh: MeshData; warnings: string[]; parseMs: number; prepareMs: number }
  | { ok: false; line: number; column: number; detail: string; message: string };

/** The buffers of a MeshData, for postMessage's transfer list (moved, not copied). */
export function meshTransferables(m: MeshData): ArrayBuffer[] {
  const views = [m.positions, m.normals, m.fileColors, m.noise, m.indices, m.edges, m.boundaryEdges, m.sideFlags];
  const out = new Set<ArrayBuffer>();
  for (const v of views) if (v && v.buffer instanceof ArrayBuffer) out.add(v.buffer);
  return [...out];
}
