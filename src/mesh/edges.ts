import { Arena } from '../mem/arena';
import { zeroed } from '../mem/zeroed';

/**
 * The unique edges of the polygons as in the file (a quad gives its four sides, never the diagonal the
 * triangulation adds), as vertex pairs, smaller vertex first.
 */
export function polygonEdges(faceStarts: Uint32Array, faceIndices: Uint32Array): Uint32Array {
  return edgeSets(faceStarts, faceIndices).edges;
}

/**
 * The unique polygon edges, and among them the boundary edges (used by exactly one polygon).
 * A counting sort by the smaller vertex: each vertex's bucket holds the few larger vertices it
 * shares an edge with, deduplicated in place. Linear time, no hash table, cache-friendly.
 *
 * `sealed`: the polygons form one closed, consistently wound surface: one connected piece in which
 * every edge is used by exactly two polygons, running along it in opposite directions. Seen from
 * outside such a surface (and not cut by the near plane), every polygon turned away from the eye is
 * hidden behind one turned towards it, so it can be culled without changing a pixel.
 *
 * Options: `arena`, where the scratch arrays come from (fresh ones unless given; what it returns is
 * fresh); `vertexCount`, more than the largest vertex number (found if not given); `onSealed`,
 * told whether the surface is sealed before the edge lists are built (a fifth of the time at a
 * million triangles), so that a first frame can be culled sooner.
 */
export function edgeSets(faceStarts: Uint32Array, faceIndices: Uint32Array, opts: EdgeSetOptions = {}): { edges: Uint32Array; boundary: Uint32Array; sealed: boolean; flipped: number; overused: number } {
  const arena = opts.arena ?? new Arena();
  let nv = opts.vertexCount ?? 0;
  if (opts.vertexCount === undefined) for (let i = 0; i < faceIndices.length; i++) if (faceIndices[i] >= nv) nv = faceIndices[i] + 1;
  const start = arena.u32(nv + 1, true);
  const faces = faceStarts.length - 1;
  // pass 1: count the edges by their smaller vertex
  for (let f = 0; f < faces; f++) {
    const s = faceStarts[f], e = faceStarts[f + 1];
    for (let i = s; i < e; i++) {
      const a = faceIndices[i], b = faceIndices[i + 1 < e ? i + 1 : s];
      if (a !== b) start[(a < b ? a : b) + 1]++;
    }
  }
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  // pass 2: each bucket gets the larger vertices
  const fill = arena.u32(nv);
  fill.set(start.subarray(0, nv));
  // the larger vertex, shifted left once; bit 0 set where the polygon runs from larger to smaller
  const other = arena.u32(start[nv]);
  for (let f = 0; f < faces; f++) {
    const s = faceStarts[f], e = faceStarts[f + 1];
    for (let i = s; i < e; i++) {
      const a = faceIndices[i], b = faceIndices[i + 1 < e ? i + 1 : s];
      if (a === b) continue;
      if (a < b) other[fill[a]++] = b * 2;
      else other[fill[b]++] = a * 2 + 1;
    }
  }
  // pass 3: deduplicate inside each bucket, counting uses (1: boundary) and directions
  const uses = arena.u8(other.length); // (written before it is read, like the scratch below)
  const firstBack = arena.u8(other.length); // the direction of an edge's first use
  let sealed = faces > 0;
  let count = 0;
  // edges whose two polygons run along them the same way: neighbours wound opposite ways
  let flipped = 0;
  // uses of an edge beyond its second (three polygons or more at an edge, or a repeated polygon)
  let overused = 0;
  for (let v = 0; v < nv; v++) {
    const s = start[v], e = start[v + 1];
    let w = s; // unique entries are compacted to s..w (as plain vertex numbers)
    for (let i = s; i < e; i++) {
      const b = other[i] >>> 1;
      const back = other[i] & 1;
      let j = s;
      while (j < w && other[j] !== b) j++;
      if (j < w) {
        // sealed: exactly two uses, running opposite ways; a second use running the first's way
        // is a flipped edge
        if (uses[j] !== 1) {
          sealed = false;
          overused++;
        } else if (firstBack[j] === back) {
          sealed = false;
          flipped++;
        }
        uses[j] = 2;
      } else {
        other[w] = b;
        uses[w] = 1;
        firstBack[w] = back;
        w++;
      }
    }
    count += w - s;
    for (let i = w; i < e; i++) uses[i] = 0; // the rest of the bucket is not an edge
  }
  let nb = 0;
  for (let i = 0; i < uses.length; i++) if (uses[i] === 1) nb++;
  sealed = sealed && nb === 0 && connected(nv, start, other, uses, arena);
  opts.onSealed?.(sealed);
  return { ...edgeLists(nv, start, other, uses, count, nb), sealed, flipped, overused };
}

/**
 * The edge lists from edgeSets's buckets: `count` unique edges, `nb` of them boundary edges (used
 * once), each as its smaller vertex v and `other[i]` for the entries of v's bucket in use.
 */
export function edgeLists(nv: number, start: Uint32Array, other: Uint32Array, uses: Uint8Array, count: number, nb: number): { edges: Uint32Array; boundary: Uint32Array } {
  const edges = new Uint32Array(count * 2);
  const boundary = new Uint32Array(nb * 2);
  for (let v = 0, k = 0, q = 0; v < nv; v++) {
    for (let i = start[v]; i < start[v + 1]; i++) {
      if (uses[i] === 0) continue;
      edges[k++] = v;
      edges[k++] = other[i];
      if (uses[i] === 1) {
        boundary[q++] = v;
        boundary[q++] = other[i];
      }
    }
  }
  return { edges, boundary };
}

/**
 * The faces that repeat an earlier one (the same corners in the same cyclic order: a file's doubled
 * faces), and the face lists without them. Their shared edges run the same way, which edgeSets
 * counts as neighbours wound opposite ways (or as an edge used more than twice, on a closed
 * surface); the lists without them tell the true count. An open
 * hash table of face numbers, keyed by each face's corners from its smallest one on.
 */
export function withoutRepeats(faceStarts: Uint32Array, faceIndices: Uint32Array): { repeated: number; faceStarts: Uint32Array; faceIndices: Uint32Array } {
  const faces = faceStarts.length - 1;
  let size = 1;
  while (size < faces * 2) size *= 2;
  const table = new Int32Array(size).fill(-1);
  // where each face's smallest corner is
  const first = new Uint32Array(faces);
  const keep = new Uint8Array(faces);
  let repeated = 0;
  const same = (f: number, g: number) => {
    const fs = faceStarts[f], fe = faceStarts[f + 1], gs = faceStarts[g], ge = faceStarts[g + 1];
    if (fe - fs !== ge - gs) return false;
    // both from their smallest corner on, round to it
    for (let i = fs + first[f], j = gs + first[g], k = fs; k < fe; k++) {
      if (faceIndices[i] !== faceIndices[j]) return false;
      if (++i === fe) i = fs;
      if (++j === ge) j = gs;
    }
    return true;
  };
  for (let f = 0; f < faces; f++) {
    const s = faceStarts[f], e = faceStarts[f + 1];
    let m = s;
    let twice = false;
    for (let i = s + 1; i < e; i++) {
      if (faceIndices[i] < faceIndices[m]) (m = i), (twice = false);
      else if (faceIndices[i] === faceIndices[m]) twice = true;
    }
    // a polygon that has its smallest corner twice (a degenerate one) starts where the corners
    // from it on come first in order, so that a repeat of it is found from any corner on too
    if (twice) m = s + smallestRotation(faceIndices, s, e, m - s);
    first[f] = m - s;
    let h = 2166136261;
    for (let i = m; i < e; i++) h = Math.imul(h ^ faceIndices[i], 16777619);
    for (let i = s; i < m; i++) h = Math.imul(h ^ faceIndices[i], 16777619);
    let slot = h & (size - 1);
    let repeat = false;
    for (; table[slot] >= 0; slot = (slot + 1) & (size - 1)) {
      if (same(table[slot], f)) {
        repeat = true;
        break;
      }
    }
    if (repeat) repeated++;
    else {
      table[slot] = f;
      keep[f] = 1;
    }
  }
  if (repeated === 0) return { repeated, faceStarts, faceIndices };
  const starts = new Uint32Array(faces - repeated + 1);
  const indices = new Uint32Array(faceIndices.length);
  let len = 0;
  for (let f = 0, k = 0; f < faces; f++) {
    if (!keep[f]) continue;
    for (let i = faceStarts[f]; i < faceStarts[f + 1]; i++) indices[len++] = faceIndices[i];
    starts[++k] = len;
  }
  return { repeated, faceStarts: starts, faceIndices: indices.subarray(0, len) };
}

/**
 * Of the rotations of the polygon at faceIndices[s..e) that start at its smallest corner (`from`:
 * the first of them), the one whose corners come first in order, as an offset from s.
 */
function smallestRotation(faceIndices: Uint32Array, s: number, e: number, from: number): number {
  const n = e - s;
  let best = from;
  for (let r = from + 1; r < n; r++) {
    if (faceIndices[s + r] !== faceIndices[s + from]) continue;
    for (let k = 1; k < n; k++) {
      const a = faceIndices[s + ((r + k) % n)], b = faceIndices[s + ((best + k) % n)];
      if (a !== b) {
        if (a < b) best = r;
        break;
      }
    }
  }
  return best;
}

export interface EdgeSetOptions {
  arena?: Arena;
  vertexCount?: number;
  onSealed?: (sealed: boolean) => void;
}

/**
 * Whether the edges (vertex v and each larger vertex `other[i]` its bucket keeps, `uses[i]` > 0)
 * join every vertex they touch into one piece (union-find, path halving).
 */
function connected(nv: number, start: Uint32Array, other: Uint32Array, uses: Uint8Array, arena: Arena): boolean {
  const parent = arena.i32(nv).fill(-1); // -1: touched by no edge
  const root = (v: number): number => {
    while (parent[v] !== v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (let a = 0; a < nv; a++) {
    for (let i = start[a]; i < start[a + 1]; i++) {
      if (uses[i] === 0) continue;
      const b = other[i];
      if (parent[a] < 0) parent[a] = a;
      if (parent[b] < 0) parent[b] = b;
      const ra = root(a), rb = root(b);
      if (ra !== rb) parent[ra < rb ? rb : ra] = ra < rb ? ra : rb;
    }
  }
  let pieces = 0;
  for (let v = 0; v < nv; v++) if (parent[v] === v) pieces++;
  return pieces === 1;
}

/**
 * For the wireframe drawn inside the surface pass: per triangle, which of its sides are sides of
 * its polygon (bit 0: corner 0→1, bit 1: 1→2, bit 2: 2→0), so a quad's diagonal is never drawn.
 */
export function triangleSideFlags(indices: Uint32Array, triangleFace: Uint32Array | undefined, faceStarts: Uint32Array, faceIndices: Uint32Array): Uint8Array {
  const n = indices.length / 3;
  const flags = zeroed(Uint8Array, n);
  // no triangle map: every polygon is a triangle, and all three of its sides are polygon sides
  if (!triangleFace) return flags.fill(7);
  for (let t = 0; t < n; t++) {
    const f = triangleFace[t];
    const s = faceStarts[f], e = faceStarts[f + 1];
    if (e - s === 3) {
      flags[t] = 7;
      continue;
    }
    let bits = 0;
    for (let k = 0; k < 3; k++) if (adjacent(faceIndices, s, e, indices[t * 3 + k], indices[t * 3 + ((k + 1) % 3)])) bits |= 1 << k;
    flags[t] = bits;
  }
  return flags;
}

/** Whether vertices a and b follow each other (either way) around the polygon s..e. */
function adjacent(ring: Uint32Array, s: number, e: number, a: number, b: number): boolean {
  for (let i = s; i < e; i++) {
    if (ring[i] !== a) continue;
    const next = ring[i + 1 < e ? i + 1 : s];
    const prev = ring[i > s ? i - 1 : e - 1];
    if (next === b || prev === b) return true;
  }
  return false;
}
