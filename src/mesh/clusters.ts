/**
 * Runs of consecutive triangles with the bounds that tell when every face of a run is turned away
 * from an eye: a cone around the faces' normals and a sphere around their corners (the cluster
 * bounds of meshoptimizer's `meshopt_computeClusterBounds`, for runs in the file's order). A frame
 * that culls the faces turned away then sends only the runs that may hold a face turned towards the
 * eye: the same pixels, since the GPU would cull every face left out, with less vertex work (about
 * 0.6 of a closed smooth mesh's faces, seen from outside, at a quarter less time a frame under
 * SwiftShader: bench/RESULTS.md, the thirty-sixth session).
 *
 * Pure: the renderer (src/gl) draws the ranges. A large triangle mesh's preparation finds the
 * bounds in WebAssembly beside its normals (wasm/prepare.as.ts's sumNormals; tests hold it to the
 * same arithmetic written in TypeScript, tests/reference/cluster-bounds.ts). Where WebAssembly
 * cannot run, or for a mesh prepared without the kernel, there are none, and every face is sent.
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
 * Per run of CLUSTER_TRIANGLES triangles (the last may be shorter): the cone's axis (x, y, z, unit:
 * the direction of the sum of its faces' normals, each as long as twice its face's area), the
 * cosine of its half-angle (the smallest between a face's normal and the axis), the sphere's
 * centre (x, y, z) and its radius (the box of its corners, and the sphere through that box's
 * corners), in the mesh's own coordinates. A cosine of −2 marks a run never left out (a face of
 * zero area, or numbers that are not finite).
 */
export interface Clusters {
  triangles: number;
  bounds: Float64Array;
}

/** The cosine of a run that is always sent. */
export const ALWAYS_SENT = -2;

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
