/**
 * Polygons → triangles. Triangles pass through; convex polygons become a fan (a quad takes its shorter
 * diagonal); concave ones are ear-clipped in the plane of their Newell normal, with a fan as the last resort.
 */
export interface Triangulation {
  indices: Uint32Array;
  /**
   * The polygon each triangle came from; absent when every polygon is a triangle (triangle t is
   * polygon t), which spares a large triangle mesh a 4-byte-a-triangle array nobody needs.
   */
  triangleFace?: Uint32Array;
}

/** Newell's normal of a polygon (unnormalised): robust for non-planar and concave polygons. */
export function newellNormal(positions: Float32Array, idx: ArrayLike<number>, start: number, end: number): [number, number, number] {
  let nx = 0, ny = 0, nz = 0;
  for (let i = start; i < end; i++) {
    const a = idx[i] * 3;
    const b = idx[i + 1 < end ? i + 1 : start] * 3;
    nx += (positions[a + 1] - positions[b + 1]) * (positions[a + 2] + positions[b + 2]);
    ny += (positions[a + 2] - positions[b + 2]) * (positions[a] + positions[b]);
    nz += (positions[a] - positions[b]) * (positions[a + 1] + positions[b + 1]);
  }
  return [nx, ny, nz];
}

/** Whether every polygon of these face starts has exactly 3 corners. */
export function allTriangles(faceStarts: Uint32Array): boolean {
  for (let f = 0; f + 1 < faceStarts.length; f++) if (faceStarts[f + 1] - faceStarts[f] !== 3) return false;
  return true;
}

export function triangulate(positions: Float32Array, faceStarts: Uint32Array, faceIndices: Uint32Array): Triangulation {
  const faces = faceStarts.length - 1;
  if (allTriangles(faceStarts)) {
    // A triangle mesh (most large files): its index list is the file's. The same array, not a
    // copy: fresh memory costs about 3 ms a megabyte to touch on these machines, and the copy of
    // a million triangles' 12 MB was a fifth of the preparation. So the caller owns both as one.
    const s = faceStarts[0] ?? 0, n = faces * 3;
    return { indices: s === 0 && faceIndices.length === n ? faceIndices : faceIndices.slice(s, s + n) };
  }
  let total = 0;
  for (let f = 0; f < faces; f++) total += faceStarts[f + 1] - faceStarts[f] - 2;
  const triFace = new Uint32Array(total);
  const out = new Uint32Array(total * 3);
  let t = 0;
  for (let f = 0; f < faces; f++) {
    const s = faceStarts[f];
    const n = faceStarts[f + 1] - s;
    if (n === 3) {
      out[t * 3] = faceIndices[s];
      out[t * 3 + 1] = faceIndices[s + 1];
      out[t * 3 + 2] = faceIndices[s + 2];
      triFace[t++] = f;
      continue;
    }
    if (n === 4 && convexQuad(positions, faceIndices, s, out, t * 3)) {
      triFace[t++] = f;
      triFace[t++] = f;
      continue;
    }
    const tris = polygon(positions, faceIndices, s, n);
    for (let k = 0; k < tris.length; k += 3) {
      out[t * 3] = tris[k];
      out[t * 3 + 1] = tris[k + 1];
      out[t * 3 + 2] = tris[k + 2];
      triFace[t++] = f;
    }
  }
  return { indices: out, triangleFace: triFace };
}

/**
 * A convex quad's two triangles written at out[o..o+6): what polygon() gives it (the same
 * projection, test and diagonal, in the same arithmetic), without its arrays, for a mesh of a
 * million quads makes millions of them. False, writing nothing, where the quad is concave.
 */
function convexQuad(positions: Float32Array, idx: Uint32Array, s: number, out: Uint32Array, o: number): boolean {
  const i0 = idx[s], i1 = idx[s + 1], i2 = idx[s + 2], i3 = idx[s + 3];
  const [nx, ny, nz] = newellNormal(positions, idx, s, s + 4);
  const ax = Math.abs(nx), ay = Math.abs(ny), az = Math.abs(nz);
  // project()'s choice of the two coordinates kept (u, v) and the sign of v
  let u = 0, w = 1, sign = nz >= 0 ? 1 : -1;
  if (!(az >= ax && az >= ay)) {
    if (ax >= ay) { u = 1; w = 2; sign = nx >= 0 ? 1 : -1; }
    else { u = 2; w = 0; sign = ny >= 0 ? 1 : -1; }
  }
  const x0 = positions[i0 * 3 + u], y0 = sign * positions[i0 * 3 + w];
  const x1 = positions[i1 * 3 + u], y1 = sign * positions[i1 * 3 + w];
  const x2 = positions[i2 * 3 + u], y2 = sign * positions[i2 * 3 + w];
  const x3 = positions[i3 * 3 + u], y3 = sign * positions[i3 * 3 + w];
  // cross2 at corners 1, 2, 3 and 0 (each of (i, i+1, i+2) in polygon()'s loop)
  if ((x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0) < 0) return false;
  if ((x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1) < 0) return false;
  if ((x3 - x2) * (y0 - y2) - (y3 - y2) * (x0 - x2) < 0) return false;
  if ((x0 - x3) * (y1 - y3) - (y0 - y3) * (x1 - x3) < 0) return false;
  if (dist2(positions, i0, i2) <= dist2(positions, i1, i3)) {
    out[o] = i0; out[o + 1] = i1; out[o + 2] = i2; out[o + 3] = i0; out[o + 4] = i2; out[o + 5] = i3;
  } else {
    out[o] = i0; out[o + 1] = i1; out[o + 2] = i3; out[o + 3] = i1; out[o + 4] = i2; out[o + 5] = i3;
  }
  return true;
}

/** Projects the polygon on the plane of its Newell normal: 2D coordinates, counter-clockwise. */
function project(positions: Float32Array, idx: Uint32Array, s: number, n: number): Float64Array {
  const [nx, ny, nz] = newellNormal(positions, idx, s, s + n);
  // drop the dominant axis of the normal; flip one axis so the polygon stays counter-clockwise
  const ax = Math.abs(nx), ay = Math.abs(ny), az = Math.abs(nz);
  const xy = new Float64Array(n * 2);
  for (let i = 0; i < n; i++) {
    const p = idx[s + i] * 3;
    if (az >= ax && az >= ay) { xy[i * 2] = positions[p]; xy[i * 2 + 1] = nz >= 0 ? positions[p + 1] : -positions[p + 1]; }
    else if (ax >= ay) { xy[i * 2] = positions[p + 1]; xy[i * 2 + 1] = nx >= 0 ? positions[p + 2] : -positions[p + 2]; }
    else { xy[i * 2] = positions[p + 2]; xy[i * 2 + 1] = ny >= 0 ? positions[p] : -positions[p]; }
  }
  return xy;
}

function cross2(xy: Float64Array, a: number, b: number, c: number): number {
  return (xy[b * 2] - xy[a * 2]) * (xy[c * 2 + 1] - xy[a * 2 + 1]) - (xy[b * 2 + 1] - xy[a * 2 + 1]) * (xy[c * 2] - xy[a * 2]);
}

/** Triangles of one polygon with n >= 4 corners, as vertex indices. */
export function polygon(positions: Float32Array, idx: Uint32Array, s: number, n: number): number[] {
  const xy = project(positions, idx, s, n);
  let convex = true;
  for (let i = 0; i < n && convex; i++) if (cross2(xy, i, (i + 1) % n, (i + 2) % n) < 0) convex = false;
  const v = (i: number) => idx[s + i];
  if (convex) {
    if (n === 4) {
      // the shorter diagonal gives the better-shaped pair of triangles
      const d02 = dist2(positions, v(0), v(2));
      const d13 = dist2(positions, v(1), v(3));
      return d02 <= d13 ? [v(0), v(1), v(2), v(0), v(2), v(3)] : [v(0), v(1), v(3), v(1), v(2), v(3)];
    }
    const fan: number[] = [];
    for (let i = 1; i < n - 1; i++) fan.push(v(0), v(i), v(i + 1));
    return fan;
  }
  return earClip(xy, n).map(v);
}

function dist2(p: Float32Array, a: number, b: number): number {
  const dx = p[a * 3] - p[b * 3], dy = p[a * 3 + 1] - p[b * 3 + 1], dz = p[a * 3 + 2] - p[b * 3 + 2];
  return dx * dx + dy * dy + dz * dz;
}

/** Ear clipping of a simple counter-clockwise polygon; returns corner numbers (0..n-1). */
export function earClip(xy: Float64Array, n: number): number[] {
  const ring = Array.from({ length: n }, (_, i) => i);
  const tris: number[] = [];
  let guard = 0;
  while (ring.length > 3 && guard++ < n * n) {
    let clipped = false;
    for (let i = 0; i < ring.length; i++) {
      const a = ring[(i + ring.length - 1) % ring.length], b = ring[i], c = ring[(i + 1) % ring.length];
      if (cross2(xy, a, b, c) <= 0) continue; // reflex (or flat) corner: not an ear
      let inside = false;
      for (const p of ring) {
        if (p === a || p === b || p === c) continue;
        if (cross2(xy, a, b, p) >= 0 && cross2(xy, b, c, p) >= 0 && cross2(xy, c, a, p) >= 0) { inside = true; break; }
      }
      if (inside) continue;
      tris.push(a, b, c);
      ring.splice(i, 1);
      clipped = true;
      break;
    }
    if (!clipped) break; // degenerate or self-intersecting: finish with a fan below
  }
  for (let i = 1; i < ring.length - 1; i++) tris.push(ring[0], ring[i], ring[i + 1]);
  return tris;
}
