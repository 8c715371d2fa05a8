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
  // one walk over the face starts: whether all are triangles, and how many triangles there are
  let total = 0;
  let triangles = true;
  for (let f = 0; f < faces; f++) {
    const n = faceStarts[f + 1] - faceStarts[f];
    total += n - 2;
    if (n !== 3) triangles = false;
  }
  if (triangles) {
    // A triangle mesh (most large files): its index list is the file's. The same array, not a
    // copy: fresh memory costs 0.4–4.5 ms a megabyte to touch on the machines measured, and the
    // copy of a million triangles' 12 MB was a fifth of the preparation when it was measured. So
    // the caller owns both as one.
    const s = faceStarts[0] ?? 0, n = faces * 3;
    return { indices: s === 0 && faceIndices.length === n ? faceIndices : faceIndices.slice(s, s + n) };
  }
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

/**
 * Ear clipping of a simple counter-clockwise polygon; returns corner numbers (0..n-1).
 *
 * The corners left form a ring (linked both ways), walked on from the last ear's neighbours
 * (whose angles it changed), so an ear is found in a few steps, not by a walk from the start. Only a reflex (or flat)
 * corner can lie in an ear of a simple polygon, so the ear test looks at those alone: a polygon with
 * r of them takes about n·r steps, where testing every corner made it n² or worse (a 16,000-gon
 * with one dent took 0.8 s; a spiral strip of 6,000 corners 0.56 s). Clipping an ear only changes
 * its two neighbours' angles, so only they are looked at again.
 */
export function earClip(xy: Float64Array, n: number): number[] {
  const prev = new Int32Array(n), next = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    prev[i] = i === 0 ? n - 1 : i - 1;
    next[i] = i === n - 1 ? 0 : i + 1;
  }
  // the reflex (or flat) corners: a list, and each one's place in it (-1: not in it)
  const reflex = new Int32Array(n);
  const at = new Int32Array(n).fill(-1);
  let nr = 0;
  let grid: CornerGrid | null = null;
  const update = (v: number) => {
    const r = cross2(xy, prev[v], v, next[v]) <= 0;
    if (r && at[v] < 0) {
      at[v] = nr;
      reflex[nr++] = v;
      grid?.add(v);
    } else if (!r && at[v] >= 0) {
      const last = reflex[--nr];
      reflex[at[v]] = last;
      at[last] = at[v];
      at[v] = -1;
    }
  };
  for (let i = 0; i < n; i++) update(i);
  // many reflex corners: a grid of them, so that an ear is tested against those near it alone
  if (nr > 32) grid = new CornerGrid(xy, reflex.subarray(0, nr));
  const blocks = (a: number, b: number, c: number, p: number) =>
    p !== a && p !== c && at[p] >= 0 && cross2(xy, a, b, p) >= 0 && cross2(xy, b, c, p) >= 0 && cross2(xy, c, a, p) >= 0;
  const isEar = (a: number, b: number, c: number) => {
    if (grid) return !grid.some(a, b, c, blocks);
    for (let k = 0; k < nr; k++) if (blocks(a, b, c, reflex[k])) return false;
    return true;
  };
  const tris: number[] = [];
  let left = n, b = 0;
  // corners looked at since the last ear: a whole round without one means no ear is left
  // (a degenerate or self-intersecting polygon), and a fan finishes it below
  for (let tried = 0; left > 3 && tried < left; ) {
    const a = prev[b], c = next[b];
    if (at[b] < 0 && isEar(a, b, c)) {
      tris.push(a, b, c);
      next[a] = c;
      prev[c] = a;
      left--;
      update(a);
      update(c);
      // the corners whose angles changed are where the next ear most likely is: a, then c
      b = a;
      tried = 0;
    } else {
      b = c;
      tried++;
    }
  }
  for (let v = next[b]; next[v] !== b; v = next[v]) tris.push(b, v, next[v]);
  return tris;
}

/**
 * Corners in a uniform grid over their polygon's bounding box, of about one corner a cell, the
 * cells about square (a long thin polygon gets a long thin grid): which of them may lie in a
 * triangle is asked of the cells its bounding box covers. A corner is never taken out (the ear
 * test skips one that is no longer reflex).
 */
class CornerGrid {
  private readonly cells: number[][];
  private readonly nx: number;
  private readonly ny: number;
  private readonly x0: number;
  private readonly y0: number;
  private readonly sx: number;
  private readonly sy: number;
  constructor(private readonly xy: Float64Array, corners: Int32Array) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < xy.length; i += 2) {
      x0 = Math.min(x0, xy[i]); x1 = Math.max(x1, xy[i]);
      y0 = Math.min(y0, xy[i + 1]); y1 = Math.max(y1, xy[i + 1]);
    }
    const w = x1 - x0, h = y1 - y0, n = corners.length;
    const aspect = w > 0 && h > 0 ? w / h : 1;
    this.nx = Math.max(1, Math.min(n, Math.ceil(Math.sqrt(n * aspect))));
    this.ny = Math.max(1, Math.min(n, Math.ceil(n / this.nx)));
    this.x0 = x0;
    this.y0 = y0;
    this.sx = w > 0 ? this.nx / w : 0;
    this.sy = h > 0 ? this.ny / h : 0;
    this.cells = Array.from({ length: this.nx * this.ny }, () => []);
    for (const v of corners) this.add(v);
  }
  private col(x: number): number {
    const c = Math.floor((x - this.x0) * this.sx);
    return c < 0 ? 0 : c >= this.nx ? this.nx - 1 : c;
  }
  private row(y: number): number {
    const c = Math.floor((y - this.y0) * this.sy);
    return c < 0 ? 0 : c >= this.ny ? this.ny - 1 : c;
  }
  add(v: number): void {
    this.cells[this.row(this.xy[v * 2 + 1]) * this.nx + this.col(this.xy[v * 2])].push(v);
  }
  /** Whether `test` holds for a corner in a cell that the triangle a, b, c's bounding box covers. */
  some(a: number, b: number, c: number, test: (a: number, b: number, c: number, p: number) => boolean): boolean {
    const xy = this.xy;
    const cx0 = this.col(Math.min(xy[a * 2], xy[b * 2], xy[c * 2]));
    const cx1 = this.col(Math.max(xy[a * 2], xy[b * 2], xy[c * 2]));
    const cy0 = this.row(Math.min(xy[a * 2 + 1], xy[b * 2 + 1], xy[c * 2 + 1]));
    const cy1 = this.row(Math.max(xy[a * 2 + 1], xy[b * 2 + 1], xy[c * 2 + 1]));
    for (let y = cy0; y <= cy1; y++) {
      for (let x = cx0; x <= cx1; x++) {
        for (const p of this.cells[y * this.nx + x]) if (test(a, b, c, p)) return true;
      }
    }
    return false;
  }
}
