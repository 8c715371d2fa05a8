import { ALWAYS_SENT, CLUSTER_STRIDE, CLUSTER_TRIANGLES, type Clusters } from '../../src/mesh/clusters';

// The runs' bounds (src/mesh/clusters.ts) as the preparation's kernel finds them beside the normals
// (src/mesh/wasm/prepare.as.ts, sumNormals), written again in TypeScript for the tests: the same
// float64 arithmetic in the same order, so the same bits (tests/unit/prepare-kernel.test.ts).

/** The bounds of each run of `indices` (three a triangle) over `positions` (float32 values, as the GPU's). */
export function clusterBounds(positions: Float32Array, indices: Uint32Array): Clusters {
  const nt = Math.floor(indices.length / 3);
  const runs = Math.ceil(nt / CLUSTER_TRIANGLES);
  const bounds = new Float64Array(runs * CLUSTER_STRIDE);
  for (let r = 0; r < runs; r++) clusterOf(positions, indices, r * CLUSTER_TRIANGLES, Math.min(nt, (r + 1) * CLUSTER_TRIANGLES), bounds, r * CLUSTER_STRIDE);
  return { triangles: nt, bounds };
}

/**
 * Run [from, to)'s bounds into out[o..o+8), as the kernel's sumNormals finds them beside the
 * normals (the same float64 arithmetic, in the same order): the sum of its faces' normals (each as
 * long as twice its face's area) and the box of its corners; then the smallest cosine between a
 * normal and the sum's direction, found as its square, signed (d·|d| / |n|², for d = n·axis: no
 * square root a face), and the sphere around the box.
 */
function clusterOf(P: Float32Array, I: Uint32Array, from: number, to: number, out: Float64Array, o: number): void {
  let sx = 0, sy = 0, sz = 0, sent = false;
  let lx = Infinity, ly = Infinity, lz = Infinity, hx = -Infinity, hy = -Infinity, hz = -Infinity;
  for (let i = 3 * from; i < 3 * to; i++) {
    const q = 3 * I[i], x = P[q], y = P[q + 1], z = P[q + 2];
    if (x < lx) lx = x;
    if (x > hx) hx = x;
    if (y < ly) ly = y;
    if (y > hy) hy = y;
    if (z < lz) lz = z;
    if (z > hz) hz = z;
  }
  for (let t = from; t < to; t++) {
    const n2 = normal(P, I, t);
    // a face of zero area (the GPU may still light a pixel of it, its corners rounded apart) or
    // of numbers not finite: the run is always sent
    if (!(n2 > 0 && n2 < Infinity)) sent = true;
    sx += nx; sy += ny; sz += nz;
  }
  const sl = Math.sqrt(sx * sx + sy * sy + sz * sz);
  // (or faces facing every way, summed to nothing)
  if (sent || !(sl > 0 && sl < Infinity)) return void (out[o + 3] = ALWAYS_SENT);
  sx /= sl; sy /= sl; sz /= sl;
  let q = 1;
  for (let t = from; t < to; t++) {
    normal(P, I, t);
    const d = nx * sx + ny * sy + nz * sz;
    const f = (d * Math.abs(d)) / (nx * nx + ny * ny + nz * nz);
    if (f < q) q = f;
  }
  const dx = hx - lx, dy = hy - ly, dz = hz - lz;
  out[o] = sx; out[o + 1] = sy; out[o + 2] = sz; out[o + 3] = q < 0 ? -Math.sqrt(-q) : Math.sqrt(q);
  out[o + 4] = (lx + hx) / 2; out[o + 5] = (ly + hy) / 2; out[o + 6] = (lz + hz) / 2;
  out[o + 7] = Math.sqrt(dx * dx + dy * dy + dz * dz) / 2;
}

/** normal's result (module state: no object a triangle). */
let nx = 0, ny = 0, nz = 0;

/** Sets (nx, ny, nz) to triangle t's normal, (b − a) × (c − a) of its corners; returns its squared length. */
function normal(P: Float32Array, I: Uint32Array, t: number): number {
  const a = 3 * I[3 * t], b = 3 * I[3 * t + 1], c = 3 * I[3 * t + 2];
  const ax = P[a], ay = P[a + 1], az = P[a + 2];
  const ux = P[b] - ax, uy = P[b + 1] - ay, uz = P[b + 2] - az;
  const vx = P[c] - ax, vy = P[c + 1] - ay, vz = P[c + 2] - az;
  nx = uy * vz - uz * vy;
  ny = uz * vx - ux * vz;
  nz = ux * vy - uy * vx;
  return nx * nx + ny * ny + nz * nz;
}
