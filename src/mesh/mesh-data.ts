import type { OffMesh } from '../off/off-mesh';
import { allTriangles, triangulate } from './triangulate';
import { normalizeAll, vertexNormals } from './normals';
import { edgeSets, triangleSideFlags, withoutRepeats } from './edges';
import { fractalNoise } from './noise';
import { packAndQuantizeNormals } from './pack-normals';
import { prepareTriangles, type PreparedTriangles } from './prepare-kernel';
import { dropKernelMemory } from '../mem/kernel-memory';
import { Arena } from '../mem/arena';
import type { Clusters } from './clusters';

/** What the GPU gets: one vertex stream, triangle indices, polygon edge indices, bounds. */
export interface MeshData {
  positions: Float32Array;
  /** Unit normals, snapped to the 10-bit grid the GPU stores them on (see pack-normals.ts). */
  normals: Float32Array;
  /**
   * The same normals as the GPU stores them, 10:10:10:2 (4 bytes a vertex): packed where the mesh
   * is prepared (a worker for large files), so the upload on the main thread is a copy and no more.
   */
  packedNormals: Int32Array;
  /**
   * Where a crease angle split vertices (see creaseMesh): the direction the animation's wave moves
   * each vertex, its point's normal over all the faces there, which the copies of a point share,
   * so that the surface does not open along its creases. Absent: the normals. Packed likewise.
   */
  waveNormals?: Float32Array;
  packedWaveNormals?: Int32Array;
  /** RGBA 0..255 per vertex: the file's vertex colours, or its face colours spread per face. */
  fileColors?: Uint8Array;
  /** Grey 0..255 per vertex from fractal noise, once shown: read it through meshNoise(). */
  noise?: Uint8Array;
  /** Triangles (32-bit indices). Empty for a point cloud. */
  indices: Uint32Array;
  /** Polygon edges as vertex pairs (no triangulation diagonals). */
  edges: Uint32Array;
  /** The edges used by only one polygon (the border of an open mesh). */
  boundaryEdges: Uint32Array;
  /**
   * Edges whose two polygons run along them the same way: the two are wound opposite ways, so one
   * of them is lit from behind with one-sided lighting (0 until the edges are known).
   */
  flippedEdges: number;
  /** Faces that repeat another (the same corners, the same way round), drawn twice (0 until the edges are known). */
  repeatedFaces: number;
  /**
   * One closed, consistently wound surface (see edgeSets): false until known (a worker's edge sort
   * says it just before its edge lists, which may be after the mesh is drawn).
   * With `volumeSign`, what lets the renderer cull the faces turned away from an eye outside it.
   */
  sealed: boolean;
  /** The sign of the volume the triangles enclose: +1 wound counter-clockwise seen from outside, −1 clockwise, 0 none. */
  volumeSign: number;
  /** Per triangle, which of its sides are polygon sides (bits 0..2, see triangleSideFlags). */
  sideFlags: Uint8Array;
  /** Bounding-box centre (in `positions` space) and the radius around it that holds every vertex. */
  center: [number, number, number];
  radius: number;
  /**
   * Runs of triangles with the bounds that let a frame culling the faces turned away leave out the
   * runs turned away as a whole (see clusters.ts). Absent where they were not found: a mesh
   * prepared without the kernel (a small one, one with polygons or face colours, a crease's form).
   */
  clusters?: Clusters;
  stats: MeshStats;
}

export interface MeshStats {
  vertices: number;
  faces: number;
  triangles: number;
  edges: number;
  /** Polygons with zero area (left out of the normals). */
  degenerateFaces: number;
  colors: 'vertex' | 'face' | 'none';
  /** The lowest alpha of the file's colours, 0..1 (1: opaque, or no colours): below 1, transparency (`alpha`) shows. */
  minAlpha: number;
  normalsFromFile: boolean;
  /** One closed, consistently wound surface (known with the edges): see MeshData.sealed. */
  sealed: boolean;
  /** See MeshData.volumeSign. */
  volumeSign: number;
  /**
   * A sealed surface wound clockwise seen from outside (the volume it encloses is negative), or an
   * open one wound consistently whose faces mostly turn inwards (see windsInward): its computed
   * normals point inwards, so one-sided lighting lights the inside and it looks dark from outside.
   */
  insideOut: boolean;
  /** See MeshData.flippedEdges (known with the edges). */
  flippedEdges: number;
  /** See MeshData.repeatedFaces (known with the edges). */
  repeatedFaces: number;
}

/**
 * OffMesh → MeshData. Face colours need one colour per polygon, so each coloured polygon gets its own
 * copies of its corners (normals stay the smooth vertex normals, so shading is unchanged).
 */
export function prepareMesh(off: OffMesh): MeshData {
  const { mesh, edges } = prepareMeshInStages(off);
  return addEdges(mesh, edges());
}

/**
 * What a large file's counts announce, from its first bytes, while the rest downloads: the page
 * can make the GPU buffers meanwhile (see ReservedBuffers in gl/mesh-buffers.ts). `triangles` is the face count, which is
 * right for a triangle mesh; a buffer whose size turns out otherwise is made when the mesh comes.
 */
export interface MeshSizes {
  vertices: number;
  triangles: number;
  vertexColors: boolean;
}

/** The polygon edges of a MeshData: not needed to draw the first frame. */
export type EdgeData = Pick<MeshData, 'edges' | 'boundaryEdges' | 'sealed' | 'flippedEdges' | 'repeatedFaces'>;

/** Puts the edges found by prepareMeshInStages into its mesh (and their count into its stats). */
export function addEdges(mesh: MeshData, e: EdgeData): MeshData {
  Object.assign(mesh, e);
  mesh.stats.edges = e.edges.length / 2;
  mesh.stats.sealed = e.sealed;
  // a sealed surface by the sign of its volume; an open one, wound consistently, by its winding
  // number at its middle (a gap or two does not hide which way its faces turn)
  mesh.stats.insideOut = e.sealed ? mesh.volumeSign < 0 : e.flippedEdges === 0 && windsInward(mesh.positions, mesh.indices, mesh.center);
  mesh.stats.flippedEdges = e.flippedEdges;
  mesh.stats.repeatedFaces = e.repeatedFaces;
  return mesh;
}

/**
 * prepareMesh in two steps: what the first frame needs (its edges empty), then, on demand, the
 * polygon edges (a counting sort over every corner: the costliest step after parsing). It reads
 * only the OffMesh, so it still runs after the first step's arrays were transferred away. The worker posts the first before it computes the second, so a large
 * file shows a quarter of a second sooner; the viewer adds the edges when they arrive.
 */
export function prepareMeshInStages(off: OffMesh, keepTriangles = false): { mesh: MeshData; edges: () => EdgeData } {
  // face colours split the corners (below), and the triangles are made over those instead
  const split = !off.vertexColors && !!off.faceColors;
  const tri = split ? null : triangulate(off.positions, off.faceStarts, off.faceIndices);
  const fromFile = !!off.vertexNormals;
  let normals: Float32Array;
  let degenerate = 0;
  // whether some vertices may be in no face (a file's own normals do not tell)
  let faceless = 1;
  // a large triangle mesh's normals and volume in WebAssembly, where it runs (the same bits)
  let fast: PreparedTriangles | undefined;
  if (off.vertexNormals) {
    normals = off.vertexNormals.slice();
    normalizeAll(normals);
  } else if (tri && tri.indices === off.faceIndices && (fast = prepareTriangles(off.positions, tri.indices, keepTriangles))) {
    ({ normals, degenerate, faceless } = fast);
  } else {
    ({ normals, degenerate, faceless } = vertexNormals(off.positions, off.faceStarts, off.faceIndices));
  }
  // (the parse's kernel memory, where no kernel took it over)
  dropKernelMemory();
  let positions = off.positions;
  let indices: Uint32Array;
  let fileColors: Uint8Array | undefined;
  let colors: MeshStats['colors'] = 'none';
  let minAlpha = 255;
  let sideFlags: Uint8Array;
  if (tri) {
    indices = tri.indices;
    sideFlags = triangleSideFlags(tri.indices, tri.triangleFace, off.faceStarts, off.faceIndices);
    if (off.vertexColors) {
      fileColors = toBytes(off.vertexColors);
      colors = 'vertex';
      minAlpha = lowestAlpha(fileColors);
    }
  } else {
    const faceBytes = toBytes(off.faceColors!); // once a face, then copied to its corners
    minAlpha = lowestAlpha(faceBytes);
    // split: corner k of the polygon list becomes vertex k
    const corners = off.faceIndices;
    const nc = corners.length;
    const p = new Float32Array(nc * 3);
    const n = new Float32Array(nc * 3);
    const c = new Uint8Array(nc * 4);
    for (let k = 0; k < nc; k++) {
      const v = corners[k] * 3;
      for (let i = 0; i < 3; i++) {
        p[k * 3 + i] = positions[v + i];
        n[k * 3 + i] = normals[v + i];
      }
    }
    const rgba = new Uint32Array(c.buffer); // a corner's 4 bytes at once, in memory order either way
    const faceRgba = new Uint32Array(faceBytes.buffer);
    for (let f = 0; f + 1 < off.faceStarts.length; f++) rgba.fill(faceRgba[f], off.faceStarts[f], off.faceStarts[f + 1]);
    // triangles and edges again, now over the corner numbers
    const cornerStarts = off.faceStarts;
    const identity = new Uint32Array(nc);
    for (let k = 0; k < nc; k++) identity[k] = k;
    const t = triangulate(p, cornerStarts, identity);
    indices = t.indices;
    sideFlags = triangleSideFlags(t.indices, t.triangleFace, cornerStarts, identity);
    positions = p;
    normals = n;
    fileColors = c;
    colors = 'face';
  }
  // packed for the GPU, and the floats snapped to what those 10:10:10 words decode to
  const packedNormals = fast ? fast.packedNormals : packAndQuantizeNormals(normals);
  // the view frames what is drawn: a vertex in no face (a file's leftover, far from its faces,
  // would make the model a dot) is left out of the bounds where there are faces
  const { center, radius } = faceless > 0 && !split && indices.length > 0 ? bounds(positions, indices) : fast ? fast.bounds : bounds(positions);
  const none = new Uint32Array(0);
  const sign = fast ? fast.volumeSign : volumeSign(positions, indices);
  const mesh: MeshData = {
    positions, normals, packedNormals, fileColors, indices,
    edges: none, boundaryEdges: none, sealed: false, flippedEdges: 0, repeatedFaces: 0, volumeSign: sign, sideFlags, center, radius,
    clusters: fast?.clusters,
    stats: {
      vertices: off.vertexCount, faces: off.faceCount, triangles: indices.length / 3, edges: 0,
      degenerateFaces: degenerate, colors, minAlpha: minAlpha / 255, normalsFromFile: fromFile, sealed: false, volumeSign: sign, insideOut: false, flippedEdges: 0, repeatedFaces: 0,
    },
  };
  // (a triangle mesh's `indices` are its `off.faceIndices`, which the edges read: that is safe
  // while both stay on this thread; the worker copies the faces first, see copyFaces)
  return { mesh, edges: () => findEdges(facesOf(off)) };
}

/** The lowest of the alpha bytes of RGBA colours. */
function lowestAlpha(rgba: Uint8Array): number {
  let low = 255;
  for (let i = 3; i < rgba.length; i += 4) if (rgba[i] < low) low = rgba[i];
  return low;
}

/**
 * What the edges of a mesh are found from: its polygons, and whether the mesh's vertices are its
 * corners (face colours split every corner into a vertex of its own).
 */
export interface FaceLists {
  /** Where each polygon's corners start in faceIndices; absent when every polygon is a triangle. */
  faceStarts?: Uint32Array;
  faceIndices: Uint32Array;
  vertexCount: number;
  perCorner: boolean;
  /**
   * Set by copyFaces on a copy written over a spent buffer: from this byte on, that buffer (the
   * face lists' own) is free for the edge sort's scratch arrays (see Arena).
   */
  scratchFrom?: number;
}

/** The face lists an OffMesh's edges are found from (its own arrays, not copies). */
export function facesOf(off: OffMesh): FaceLists {
  return { faceStarts: off.faceStarts, faceIndices: off.faceIndices, vertexCount: off.vertexCount, perCorner: !off.vertexColors && !!off.faceColors };
}

/**
 * A copy of face lists, for another thread to find the edges from while this one goes on with the
 * originals (a triangle mesh's index list is its face list). A triangle mesh's copy leaves out its
 * polygon starts (0, 3, 6, …), which the receiver rebuilds: 4 MB less to copy at a million.
 *
 * `into`: a buffer this thread is done with (the file's bytes, once parsed), written over when the
 * copy fits in it. Memory already in use is several times faster to write here than fresh memory,
 * whose every page the system must first map and clear (12 MB: about 40 ms fresh, 5 reused). The
 * copy's arrays are then views of that buffer, which goes with them.
 */
export function copyFaces(f: FaceLists, into?: ArrayBuffer): FaceLists {
  const { faceStarts: s, faceIndices } = f;
  const triangles = !s || (s[0] === 0 && s[s.length - 1] === faceIndices.length && allTriangles(s));
  const n = faceIndices.length, ns = triangles ? 0 : s!.length;
  const reuse = into && (n + ns) * 4 <= into.byteLength;
  const indices = reuse ? new Uint32Array(into, 0, n) : new Uint32Array(n);
  indices.set(faceIndices);
  let starts: Uint32Array | undefined;
  if (!triangles) {
    starts = reuse ? new Uint32Array(into, n * 4, ns) : new Uint32Array(ns);
    starts.set(s!);
  }
  return { ...f, faceStarts: starts, faceIndices: indices, scratchFrom: reuse ? (n + ns) * 4 : undefined };
}

/** The polygon starts of a list of triangles. */
export function triangleStarts(corners: number, arena = new Arena()): Uint32Array {
  const s = arena.u32(corners / 3 + 1);
  s[0] = 0;
  for (let i = 1; i < s.length; i++) s[i] = i * 3;
  return s;
}

/**
 * The polygon edges over the mesh's vertices (prepareMeshInStages's second step); `onSealed` is
 * told whether the surface is sealed before the edge lists are built (see edgeSets).
 */
export function findEdges(f: FaceLists, onSealed?: (sealed: boolean) => void): EdgeData {
  const arena = new Arena(f.scratchFrom === undefined ? undefined : (f.faceIndices.buffer as ArrayBuffer), f.scratchFrom);
  const starts = f.faceStarts ?? triangleStarts(f.faceIndices.length, arena);
  const { edges, boundary, sealed, flipped, overused } = edgeSets(starts, f.faceIndices, { arena, vertexCount: f.vertexCount, onSealed });
  const { flippedEdges, repeatedFaces } = countRepeats(flipped, overused, starts, f.faceIndices, f.vertexCount);
  if (!f.perCorner) return { edges, boundaryEdges: boundary, sealed, flippedEdges, repeatedFaces };
  const firstCorner = cornerOfVertex(f.faceIndices, f.vertexCount, arena);
  return { edges: edges.map((v) => firstCorner[v]), boundaryEdges: boundary.map((v) => firstCorner[v]), sealed, flippedEdges, repeatedFaces };
}

/**
 * Edges that run the same way in two faces (`flipped`: neighbours wound opposite ways), or used
 * by more than two (`overused`): a face the file repeats may be why (rare: only then are repeats
 * looked for, and the edges counted again without them).
 */
export function countRepeats(flipped: number, overused: number, faceStarts: Uint32Array, faceIndices: Uint32Array, vertexCount: number): { flippedEdges: number; repeatedFaces: number } {
  let flippedEdges = flipped;
  let repeatedFaces = 0;
  if (flipped > 0 || overused > 0) {
    const once = withoutRepeats(faceStarts, faceIndices);
    repeatedFaces = once.repeated;
    if (repeatedFaces > 0) flippedEdges = edgeSets(once.faceStarts, once.faceIndices, { vertexCount }).flipped;
  }
  return { flippedEdges, repeatedFaces };
}

/**
 * The fractal-noise grey of each vertex (the base code's `colorize`), computed the first time it is
 * shown and kept: most views never show it, and for a million vertices it costs a tenth of a second.
 */
export function meshNoise(mesh: MeshData): Uint8Array {
  if (mesh.noise) return mesh.noise;
  const { positions, center, radius } = mesh;
  const noise = new Uint8Array(positions.length / 3);
  // noise on the normalised shape, so its grain is the same for every model size
  for (let i = 0; i < noise.length; i++) {
    const x = (positions[i * 3] - center[0]) / radius;
    const y = (positions[i * 3 + 1] - center[1]) / radius;
    const z = (positions[i * 3 + 2] - center[2]) / radius;
    // fractal noise bunches around 0.5: stretch it so the grain reads as marble, not as a dark grey
    const g = 0.6 + 1.8 * (fractalNoise(x, y, z) - 0.5);
    noise[i] = Math.round(255 * Math.min(1, Math.max(0.15, g)));
  }
  return (mesh.noise = noise);
}

/** Each vertex's first corner copy (what edges over original vertices become after face colours split them). */
function cornerOfVertex(corners: Uint32Array, nv: number, arena: Arena): Uint32Array {
  const firstCorner = arena.u32(nv).fill(0xffffffff);
  for (let k = 0; k < corners.length; k++) if (firstCorner[corners[k]] === 0xffffffff) firstCorner[corners[k]] = k;
  return firstCorner;
}

/** The noise greys as RGBA bytes (alpha 255), so they bind and sample like a colour. */
export function greyToRgba(grey: Uint8Array): Uint8Array {
  const out = new Uint8Array(grey.length * 4);
  for (let i = 0; i < grey.length; i++) {
    out[i * 4] = out[i * 4 + 1] = out[i * 4 + 2] = grey[i];
    out[i * 4 + 3] = 255;
  }
  return out;
}

function toBytes(c: Float32Array): Uint8Array {
  const out = new Uint8Array(c.length);
  for (let i = 0; i < c.length; i++) out[i] = Math.round(c[i] * 255);
  return out;
}

/** The sign of the signed volume of the triangles (the sum of det[p0, p1, p2]); 0 when it is 0. */
export function volumeSign(p: Float32Array, indices: Uint32Array): number {
  let v = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    const ax = p[a], ay = p[a + 1], az = p[a + 2];
    const bx = p[b], by = p[b + 1], bz = p[b + 2];
    const cx = p[c], cy = p[c + 1], cz = p[c + 2];
    v += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  }
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

/**
 * Whether an open surface's faces mostly turn inwards: its winding number (the solid angle its
 * triangles subtend, signed by their winding, over 4π) is below −1/2 both at the centre of its
 * box and at its area's centroid. A closed surface wound counter-clockwise from outside winds +1
 * around a point inside it and inside out −1; one with a few holes still nearly so (Wuson, of the
 * corpus: −1.05), while a sheet winds at most ±1/2 around any point, so it is never taken for
 * one. Above 2^16 triangles every k-th is summed, k times (neighbouring triangles subtend about
 * the same): it runs on the page's thread when the edges come, and its first run on 1M triangles
 * took 165 ms summing 2^18 of them, 55 ms summing 2^16 (a long task is 100).
 */
export function windsInward(p: Float32Array, indices: Uint32Array, center: ArrayLike<number>): boolean {
  const triangles = indices.length / 3;
  if (triangles === 0) return false;
  const step = Math.max(1, Math.ceil(triangles / (1 << 16))) * 3;
  // the area's centroid, over the same triangles
  let area = 0, gx = 0, gy = 0, gz = 0;
  for (let t = 0; t < indices.length; t += step) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const w = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    area += w;
    gx += w * (p[a] + p[b] + p[c]);
    gy += w * (p[a + 1] + p[b + 1] + p[c + 1]);
    gz += w * (p[a + 2] + p[b + 2] + p[c + 2]);
  }
  if (!(area > 0)) return false;
  const centroid = [gx / (3 * area), gy / (3 * area), gz / (3 * area)];
  return windingNumber(p, indices, center, step) < -0.5 && windingNumber(p, indices, centroid, step) < -0.5;
}

/** The winding number of triangles around q (Van Oosterom and Strackee's solid angle), every step/3-th triangle counted step/3 times. */
export function windingNumber(p: Float32Array, indices: Uint32Array, q: ArrayLike<number>, step = 3): number {
  const [qx, qy, qz] = [q[0], q[1], q[2]];
  let sum = 0;
  for (let t = 0; t < indices.length; t += step) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    const ax = p[a] - qx, ay = p[a + 1] - qy, az = p[a + 2] - qz;
    const bx = p[b] - qx, by = p[b + 1] - qy, bz = p[b + 2] - qz;
    const cx = p[c] - qx, cy = p[c + 1] - qy, cz = p[c + 2] - qz;
    const la = Math.sqrt(ax * ax + ay * ay + az * az);
    const lb = Math.sqrt(bx * bx + by * by + bz * bz);
    const lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
    const det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    const den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (bx * cx + by * cy + bz * cz) * la + (cx * ax + cy * ay + cz * az) * lb;
    sum += Math.atan2(det, den); // half the triangle's signed solid angle
  }
  return (sum * 2 * (step / 3)) / (4 * Math.PI);
}

/**
 * Bounding-box centre and the largest distance from it (the base code's centre + radius
 * normalisation): of every vertex, or of those `indices` name.
 */
export function bounds(p: Float32Array, indices?: Uint32Array): { center: [number, number, number]; radius: number } {
  let used: Uint8Array | null = null;
  if (indices) {
    used = new Uint8Array(p.length / 3);
    for (let i = 0; i < indices.length; i++) used[indices[i]] = 1;
  }
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    if (used && !used[i / 3]) continue;
    for (let c = 0; c < 3; c++) {
      const v = p[i + c];
      if (v < min[c]) min[c] = v;
      if (v > max[c]) max[c] = v;
    }
  }
  if (!(min[0] <= max[0])) return { center: [0, 0, 0], radius: 1 };
  const center: [number, number, number] = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  let r2 = 0;
  for (let i = 0; i < p.length; i += 3) {
    if (used && !used[i / 3]) continue;
    const dx = p[i] - center[0], dy = p[i + 1] - center[1], dz = p[i + 2] - center[2];
    const d = dx * dx + dy * dy + dz * dz;
    if (d > r2) r2 = d;
  }
  return { center, radius: Math.sqrt(r2) || 1 };
}
