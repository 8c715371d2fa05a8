import type { MeshData } from './mesh-data';
import { packNormal, unpackNormal } from './pack-normals';

/**
 * Crease-angle normals (X3D's creaseAngle, Blender's "smooth by angle", three.js's
 * toCreasedNormals): at each corner of a triangle, the vertex normal sums only the faces around
 * that point whose normal is within `degrees` of this triangle's own. A cube's corners then keep
 * one normal per side and its faces shade flat, while a sphere, whose neighbouring faces differ by
 * a few degrees, stays smooth; a cylinder's side is smooth and its caps flat.
 *
 * The faces around a point are those of every vertex at the same position (the file's duplicate
 * points, and the corner copies that face colours make, are welded for the sum), so a seam of
 * duplicated vertices shades as one surface. Each face counts by its angle at the point (Thürmer
 * and Wüthrich's mean weighted by angle), which does not depend on how a polygon was split into
 * triangles: with only triangles left here, area weights (vertexNormals's, over polygons) would
 * count a quad with its whole area at the ends of its diagonal and with half at its other corners.
 *
 * A vertex whose corners end up with different normals is split: the first keeps its index (so
 * the polygon edges, which index the mesh's vertices, stay right), the others are appended, each
 * with the vertex's position and colour. A corner of a zero-area triangle keeps the smooth normal.
 *
 * `degrees` of 180 or more: the mesh itself (every face around a vertex counts, no split). A file's
 * own normals are its author's and are kept: the mesh itself too.
 */
export function creaseMesh(mesh: MeshData, degrees: number): MeshData {
  return creases(mesh, degrees) ? withCreases(mesh, creaseArrays(mesh, degrees)) : mesh;
}

/** Whether the crease angle changes anything of this mesh (see creaseMesh). */
export function creases(mesh: MeshData, degrees: number): boolean {
  return degrees < 180 && !mesh.stats.normalsFromFile && mesh.indices.length > 0;
}

/** What creaseArrays reads of a mesh (what a worker is sent). */
export type CreaseInput = Pick<MeshData, 'positions' | 'indices' | 'packedNormals' | 'fileColors'>;

/** The arrays creaseArrays makes: positions, colours and indices only where vertices were split. */
export type CreaseOutput = Pick<MeshData, 'normals' | 'packedNormals'> & Partial<Pick<MeshData, 'positions' | 'indices' | 'fileColors' | 'waveNormals' | 'packedWaveNormals'>>;

/** The mesh with the arrays creaseArrays made from it (its edges, bounds and stats shared). */
export function withCreases(mesh: MeshData, out: CreaseOutput): MeshData {
  return { ...mesh, ...out, noise: undefined };
}

/** The work of creaseMesh, on the arrays alone (a worker's part for a large mesh). */
export function creaseArrays(mesh: CreaseInput, degrees: number): CreaseOutput {
  const { positions: p, indices } = mesh;
  const nv = p.length / 3, nc = indices.length, nt = nc / 3;
  const at = weld(p);
  // each triangle's direction, and the angle at each of its corners
  const unit = new Float64Array(nt * 3);
  const angle = new Float64Array(nc);
  for (let t = 0; t < nt; t++) {
    const a = indices[t * 3] * 3, b = indices[t * 3 + 1] * 3, c = indices[t * 3 + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const l = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (!(l > 0 && Number.isFinite(l))) continue; // zero area: no direction, no weight
    unit[t * 3] = nx / l; unit[t * 3 + 1] = ny / l; unit[t * 3 + 2] = nz / l;
    // |u×v| is the same at all three corners: each angle is atan2(|u×v|, the sides' dot product)
    const wx = p[c] - p[b], wy = p[c + 1] - p[b + 1], wz = p[c + 2] - p[b + 2];
    angle[t * 3] = angleOf(l, ux * vx + uy * vy + uz * vz);
    angle[t * 3 + 1] = angleOf(l, -(ux * wx + uy * wy + uz * wz));
    angle[t * 3 + 2] = Math.PI - angle[t * 3] - angle[t * 3 + 1];
  }
  // the corners at each welded point (a counting sort of the corners by point)
  const start = new Uint32Array(nv + 1);
  for (let c = 0; c < nc; c++) start[at[indices[c]] + 1]++;
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  const around = new Uint32Array(nc);
  const fill = start.slice(0, nv);
  for (let c = 0; c < nc; c++) around[fill[at[indices[c]]]++] = c;
  // each corner's normal, as the word the GPU gets; faces within the angle (a hair more, so that a
  // cube's faces at exactly 90° are smoothed together at 90)
  const cos = Math.cos((degrees * Math.PI) / 180) - 1e-9;
  const word = new Int32Array(nc);
  // a point at a time: its corners' face directions and angles gathered side by side, so that the
  // sums (every corner there against every other) read memory already at hand
  let near = new Float64Array(4 * 32);
  // and each point's normal over all its faces: what the animation's wave moves it along, so that
  // the copies of a point split at a crease move together (see waveNormals)
  const smooth = new Int32Array(nv);
  for (let g = 0; g < nv; g++) {
    const s0 = start[g], k = start[g + 1] - s0;
    if (k === 0) continue;
    if (k * 4 > near.length) near = new Float64Array(k * 8);
    let ax = 0, ay = 0, az = 0;
    for (let j = 0; j < k; j++) {
      const d = around[s0 + j], u = ((d / 3) | 0) * 3;
      near[j * 4] = unit[u]; near[j * 4 + 1] = unit[u + 1]; near[j * 4 + 2] = unit[u + 2]; near[j * 4 + 3] = angle[d];
      ax += unit[u] * angle[d]; ay += unit[u + 1] * angle[d]; az += unit[u + 2] * angle[d];
    }
    const al = Math.sqrt(ax * ax + ay * ay + az * az);
    smooth[g] = al > 0 ? packNormal(ax / al, ay / al, az / al) : mesh.packedNormals[g];
    // the smooth part of a surface: every face here within the angle of every other, so every
    // corner sums them all (half the products of the sums below, and no normal to pack at each)
    let within = al > 0;
    for (let j = 0; j < k && within; j++) {
      const tx = near[j * 4], ty = near[j * 4 + 1], tz = near[j * 4 + 2];
      if (tx === 0 && ty === 0 && tz === 0) within = false;
      for (let i = (j + 1) * 4; i < k * 4 && within; i += 4) within = near[i] * tx + near[i + 1] * ty + near[i + 2] * tz >= cos;
    }
    if (within) {
      for (let j = 0; j < k; j++) word[around[s0 + j]] = smooth[g];
      continue;
    }
    for (let j = 0; j < k; j++) {
      const d = around[s0 + j];
      const tx = near[j * 4], ty = near[j * 4 + 1], tz = near[j * 4 + 2];
      if (tx === 0 && ty === 0 && tz === 0) {
        word[d] = mesh.packedNormals[indices[d]];
        continue;
      }
      let sx = 0, sy = 0, sz = 0;
      for (let i = 0; i < k * 4; i += 4) {
        const ux = near[i], uy = near[i + 1], uz = near[i + 2], w = near[i + 3];
        if (ux * tx + uy * ty + uz * tz < cos) continue;
        sx += ux * w; sy += uy * w; sz += uz * w;
      }
      const l = Math.sqrt(sx * sx + sy * sy + sz * sz);
      word[d] = l > 0 ? packNormal(sx / l, sy / l, sz / l) : packNormal(tx, ty, tz);
    }
  }
  // one vertex per (vertex, normal word): the first word a vertex meets keeps its index
  const packed = mesh.packedNormals.slice();
  const first = new Uint8Array(nv);
  const head = new Int32Array(nv).fill(-1);
  const extraOf: number[] = [], extraWord: number[] = [], next: number[] = [];
  const out = new Uint32Array(nc);
  for (let c = 0; c < nc; c++) {
    const v = indices[c], w = word[c];
    if (!first[v]) {
      first[v] = 1;
      packed[v] = w;
      out[c] = v;
      continue;
    }
    if (packed[v] === w) {
      out[c] = v;
      continue;
    }
    let e = head[v];
    while (e >= 0 && extraWord[e] !== w) e = next[e];
    if (e < 0) {
      e = extraOf.length;
      extraOf.push(v);
      extraWord.push(w);
      next.push(head[v]);
      head[v] = e;
    }
    out[c] = nv + e;
  }
  const n2 = nv + extraOf.length;
  const packedNormals = new Int32Array(n2);
  packedNormals.set(packed);
  for (let e = 0; e < extraOf.length; e++) packedNormals[nv + e] = extraWord[e];
  const normals = new Float32Array(n2 * 3);
  for (let v = 0; v < n2; v++) unpackNormal(packedNormals[v], normals, v * 3);
  if (extraOf.length === 0) return { normals, packedNormals }; // (no copies to keep together)
  // the wave's direction: a vertex's point's over all its faces (a vertex no face uses keeps its own)
  const packedWaveNormals = new Int32Array(n2);
  for (let v = 0; v < n2; v++) {
    const o = v < nv ? v : extraOf[v - nv];
    packedWaveNormals[v] = first[o] ? smooth[at[o]] : mesh.packedNormals[o];
  }
  const waveNormals = new Float32Array(n2 * 3);
  for (let v = 0; v < n2; v++) unpackNormal(packedWaveNormals[v], waveNormals, v * 3);
  const positions = new Float32Array(n2 * 3);
  positions.set(p);
  for (let e = 0; e < extraOf.length; e++) positions.copyWithin((nv + e) * 3, extraOf[e] * 3, extraOf[e] * 3 + 3);
  let fileColors: Uint8Array | undefined;
  if (mesh.fileColors) {
    fileColors = new Uint8Array(n2 * 4);
    fileColors.set(mesh.fileColors);
    for (let e = 0; e < extraOf.length; e++) fileColors.copyWithin((nv + e) * 4, extraOf[e] * 4, extraOf[e] * 4 + 4);
  }
  return { positions, normals, packedNormals, fileColors, indices: out, waveNormals, packedWaveNormals };
}

/**
 * atan2(y, x) for y ≥ 0 (an angle of a triangle: y the length of a cross product, x a dot
 * product), from a polynomial of atan on [0, 1] good to 1e-5 radians: a weight of the normals'
 * sums, whose result is stored on a grid 100 times coarser, and three times as quick as Math.atan2.
 */
export function angleOf(y: number, x: number): number {
  const ax = Math.abs(x);
  const big = y > ax;
  const z = big ? ax / y : y / (ax || 1);
  const z2 = z * z;
  const a = z * (0.99997726 + z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 + z2 * (0.05265332 + z2 * -0.0117212)))));
  const r = big ? Math.PI / 2 - a : a; // the angle with |x|
  return x < 0 ? Math.PI - r : r;
}

/** How far (degrees) a corner's face may lean from its smooth vertex normal before sharpCorners counts it. */
export const SHARP_DEGREES = 30;

/**
 * The share of the triangles' corners whose face leans more than SHARP_DEGREES from the vertex
 * normal there: smooth normals smear those edges over (a cube's corners lean 54.7°, a fine sphere's
 * a few degrees), which a crease angle keeps sharp. At most 2^16 triangles are looked at, evenly
 * spread (a millisecond or two, whatever the mesh): the panel suggests the crease angle from it.
 */
export function sharpCorners(mesh: Pick<MeshData, 'positions' | 'normals' | 'indices'>): number {
  const { positions: p, normals: n, indices } = mesh;
  const triangles = indices.length / 3;
  if (triangles === 0) return 0;
  const step = Math.max(1, Math.ceil(triangles / (1 << 16))) * 3;
  const cos = Math.cos((SHARP_DEGREES * Math.PI) / 180);
  let sharp = 0, seen = 0;
  for (let t = 0; t < indices.length; t += step) {
    const a = indices[t] * 3, b = indices[t + 1] * 3, c = indices[t + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const fx = uy * vz - uz * vy, fy = uz * vx - ux * vz, fz = ux * vy - uy * vx;
    const l = Math.sqrt(fx * fx + fy * fy + fz * fz);
    if (!(l > 0 && Number.isFinite(l))) continue;
    for (const v of [a, b, c]) {
      seen++;
      // (the normals are unit vectors, as snapped for the GPU)
      if ((fx * n[v] + fy * n[v + 1] + fz * n[v + 2]) / l < cos) sharp++;
    }
  }
  return seen ? sharp / seen : 0;
}

/**
 * For each vertex, the first vertex at the same position (itself when none is before it): a hash
 * of the coordinates' bits, open addressing. −0 and 0 are one position; a NaN is never equal.
 */
function weld(p: Float32Array): Uint32Array {
  const nv = p.length / 3;
  const bits = new Uint32Array(p.buffer, p.byteOffset, p.length);
  let size = 1;
  while (size < nv * 2) size <<= 1;
  const table = new Int32Array(size).fill(-1);
  const at = new Uint32Array(nv);
  for (let v = 0; v < nv; v++) {
    const x = p[v * 3] === 0 ? 0 : bits[v * 3], y = p[v * 3 + 1] === 0 ? 0 : bits[v * 3 + 1], z = p[v * 3 + 2] === 0 ? 0 : bits[v * 3 + 2];
    let h = (Math.imul(x, 0x9e3779b1) ^ Math.imul(y, 0x85ebca77) ^ Math.imul(z, 0xc2b2ae3d)) >>> 0;
    h = (h ^ (h >>> 15)) & (size - 1);
    for (;;) {
      const u = table[h];
      if (u < 0) {
        table[h] = v;
        at[v] = v;
        break;
      }
      if (p[u * 3] === p[v * 3] && p[u * 3 + 1] === p[v * 3 + 1] && p[u * 3 + 2] === p[v * 3 + 2]) {
        at[v] = u;
        break;
      }
      h = (h + 1) & (size - 1);
    }
  }
  return at;
}
