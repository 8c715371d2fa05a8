/**
 * Runs of consecutive triangles with the bounds that tell when every face of a run is turned away
 * from an eye: a cone around the faces' normals and a sphere around their corners (the cluster
 * bounds of meshoptimizer's `meshopt_computeClusterBounds`, for runs in the file's order). A frame
 * that culls the faces turned away then sends only the runs that may hold a face turned towards the
 * eye: the same pixels, since the GPU would cull every face left out, with less vertex work (about
 * 0.6 of a closed smooth mesh's faces, seen from outside, at a quarter less time a frame under
 * SwiftShader: bench/RESULTS.md, the thirty-sixth session).
 *
 * Pure: the renderer (src/gl) draws the ranges; a large triangle mesh's preparation finds the
 * bounds in WebAssembly beside its normals (wasm/prepare.as.ts's sumNormals, clusterBounds's
 * arithmetic in the same order; clusterBounds is what it is tested against).
 */

/** Triangles a run. */
export const CLUSTER_TRIANGLES = 256;

/** Numbers a run's bounds take in `Clusters.bounds`. */
export const CLUSTER_STRIDE = 8;

/**
 * How far every face of a run must be turned away for the run to be left out: the sine of its
 * angle to the line of sight, at least. The GPU decides a face's side from its corners snapped to
 * a grid in the window (a sixteenth of a pixel under SwiftShader), so a face seen almost edge-on
 * may come out on either side, and be drawn; such faces lie at an outline, where a run turned away
 * by less than this is sent. It costs about 1% of the faces left out of a smooth sphere.
 */
export const CLUSTER_MARGIN = 0.02;

/**
 * Per run of CLUSTER_TRIANGLES triangles (the last may be shorter): the cone's axis (x, y, z, unit),
 * the cosine of its half-angle, the sphere's centre (x, y, z) and its radius, in the mesh's own
 * coordinates. A cosine of −2 marks a run never left out (a face of zero area, or numbers that are
 * not finite).
 */
export interface Clusters {
  triangles: number;
  bounds: Float64Array;
}

/** The cosine of a run that is always sent. */
export const ALWAYS_SENT = -2;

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

/**
 * Whether every face of run `r` is turned away from `eye` (mesh coordinates): `side` 1 for the
 * faces whose corners the eye would see clockwise (the back faces, the front ones anticlockwise),
 * −1 for the others. A face with unit normal n (anticlockwise) through a point p is turned away
 * when (p − eye)·n > 0. With n within the cone (axis a, half-angle α) and p within the sphere
 * (centre c, radius ρ), v = c − eye at distance d and angle θ to a: (p − eye)·n ≥ d·cos(θ + α) − ρ.
 */
export function turnedAway(c: Clusters, r: number, eye: ArrayLike<number>, side: 1 | -1): boolean {
  const b = c.bounds, o = r * CLUSTER_STRIDE;
  const cos = b[o + 3];
  if (!(cos > 0)) return false;
  const vx = b[o + 4] - eye[0], vy = b[o + 5] - eye[1], vz = b[o + 6] - eye[2];
  const d = Math.sqrt(vx * vx + vy * vy + vz * vz), rho = b[o + 7];
  if (!(d > rho)) return false;
  const cosT = (side * (vx * b[o] + vy * b[o + 1] + vz * b[o + 2])) / d;
  if (!(cosT > 0)) return false;
  const sinT = Math.sqrt(Math.max(0, 1 - cosT * cosT)), sinA = Math.sqrt(Math.max(0, 1 - cos * cos));
  return d * (cosT * cos - sinT * sinA) - rho > CLUSTER_MARGIN * (d + rho);
}

/**
 * The triangle ranges a frame culling the faces on `side` must send (see turnedAway): pairs of
 * (first triangle, count) in `out`, runs next to each other joined; returns how many pairs. `out`
 * holds up to one pair a run.
 */
export function sentRanges(c: Clusters, eye: ArrayLike<number>, side: 1 | -1, out: Uint32Array): number {
  const runs = c.bounds.length / CLUSTER_STRIDE;
  let pairs = 0, open = false;
  for (let r = 0; r < runs; r++) {
    if (turnedAway(c, r, eye, side)) {
      open = false;
      continue;
    }
    const first = r * CLUSTER_TRIANGLES, count = Math.min(c.triangles, first + CLUSTER_TRIANGLES) - first;
    if (open) out[2 * pairs - 1] += count;
    else {
      out[2 * pairs] = first;
      out[2 * pairs + 1] = count;
      pairs++;
      open = true;
    }
  }
  return pairs;
}

