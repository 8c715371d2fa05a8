import { newellNormal } from './triangulate';
import { zeroed } from '../mem/zeroed';

/**
 * Area-weighted vertex normals over the file's polygons: each polygon adds its Newell normal (length
 * = twice its area) to its corners, so big faces count more, zero-area faces add nothing, and the
 * result does not depend on how a quad was split. Vertices no face touches get +Z.
 */
export function vertexNormals(positions: Float32Array, faceStarts: Uint32Array, faceIndices: Uint32Array): { normals: Float32Array; degenerate: number; faceless: number } {
  const n = zeroed(Float32Array, positions.length);
  let degenerate = 0;
  // every face's normal is summed relative to the first one's length, so that the sums stay far
  // from float32's limits whatever the file's units: coordinates of 1e30 (or 1e-30) give areas
  // of 1e60 (1e-60), which a float32 sum holds as Infinity (0), and every normal came out +Z
  let k = 0;
  const p = positions;
  for (let f = 0; f + 1 < faceStarts.length; f++) {
    const s = faceStarts[f], e = faceStarts[f + 1];
    let nx: number, ny: number, nz: number;
    if (e - s === 3) {
      // the triangle fast path: one cross product
      const a = faceIndices[s] * 3, b = faceIndices[s + 1] * 3, c = faceIndices[s + 2] * 3;
      const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
      const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
      nx = uy * vz - uz * vy; ny = uz * vx - ux * vz; nz = ux * vy - uy * vx;
    } else [nx, ny, nz] = newellNormal(p, faceIndices, s, e);
    if (nx === 0 && ny === 0 && nz === 0) {
      degenerate++;
      continue;
    }
    if (k === 0) k = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
    nx *= k; ny *= k; nz *= k;
    for (let i = s; i < e; i++) {
      const v = faceIndices[i] * 3;
      n[v] += nx; n[v + 1] += ny; n[v + 2] += nz;
    }
  }
  // (faceless: the vertices no face gave a normal, no face or zero-area ones alone)
  const faceless = normalizeAll(n);
  return { normals: n, degenerate, faceless };
}

/** Normalises 3-vectors in place; zero (or non-finite) ones become +Z. Returns how many there were. */
export function normalizeAll(n: Float32Array): number {
  let zero = 0;
  for (let i = 0; i < n.length; i += 3) {
    // float32 components: their squares neither overflow nor vanish in float64 (no need for the
    // much slower Math.hypot)
    const l = Math.sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
    if (l > 0 && Number.isFinite(l)) {
      n[i] /= l; n[i + 1] /= l; n[i + 2] /= l;
    } else {
      n[i] = 0; n[i + 1] = 0; n[i + 2] = 1;
      zero++;
    }
  }
  return zero;
}
