import { mat4, vec4 } from 'gl-matrix';
import type { FrameMatrices } from '../camera/orbit';
import { meshNoise, type MeshData } from '../mesh/mesh-data';
import type { Settings } from '../settings';
import { isUniformScale } from './variants';

/**
 * The probe: the lab's formula evaluated on the CPU at one point of the surface, term by term, with
 * the vectors it takes (n, l, e, r or h) and what the pixel there shows for the shading chosen. A
 * teaching aid: the numbers behind a pixel. It follows the shaders (shaders/lib/lighting.glsl and
 * surface.*.glsl) step for step, and the tests hold it to the pixels the GPU draws.
 */
export type V3 = [number, number, number];

/**
 * The probe's vectors as drawn at its point: n, −l, and r or h, in these colours, this long (world
 * units). Not e: it points at the eye, so every view sees it end on, as a dot.
 */
export const PROBE_VECTOR_COLORS: [V3, V3, V3] = [[0.2, 0.8, 1], [1, 0.84, 0.29], [1, 0.36, 0.78]];
export const PROBE_VECTOR_LENGTH = 0.35;

/** What the renderer draws of the probe: its point and its three unit vectors (see PROBE_VECTOR_COLORS). */
export interface ProbeArrows {
  point: V3;
  dirs: [V3, V3, V3];
}

export function probeArrows(v: ProbeValues): ProbeArrows {
  const h = v.here;
  return { point: v.position, dirs: [h.n, h.toLight, unit(h.mirror)] };
}

/** A point of the surface: a triangle of MeshData.indices and the barycentric weights of its three corners. */
export interface ProbePoint {
  triangle: number;
  bary: V3;
}

type ProbeSettings = Pick<Settings, 'shading' | 'specular' | 'toon' | 'term' | 'ka' | 'kd' | 'ks' | 'la' | 'ld' | 'ls' | 'shininess' | 'colors' | 'twoside' | 'cull' | 'anim' | 'amp' | 'speed' | 'scale'>;

/**
 * Where the surface, as drawn (the wave included: shaders/lib/wave.glsl), puts vertex i, in model
 * space: written at out[o..o+3) (the pick writes every vertex, with nothing made for each).
 */
function modelVertex(mesh: MeshData, s: ProbeSettings, time: number, i: number, out: Float32Array | V3, o = 0): void {
  const p = mesh.positions;
  const x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
  if (!s.anim) {
    out[o] = x; out[o + 1] = y; out[o + 2] = z;
    return;
  }
  const w = mesh.waveNormals ?? mesh.normals; // (see MeshData.waveNormals)
  const nx = w[3 * i], ny = w[3 * i + 1], nz = w[3 * i + 2];
  // along the unit normal (see unit)
  const d = (s.amp * mesh.radius * Math.sin(2 * Math.PI * (s.speed * time + (2 * y) / mesh.radius))) / (Math.hypot(nx, ny, nz) || 1);
  out[o] = x + nx * d; out[o + 1] = y + ny * d; out[o + 2] = z + nz * d;
}

/** Where the surface, as drawn, puts vertex i, in world space. */
function worldVertex(mesh: MeshData, m: FrameMatrices, s: ProbeSettings, time: number, i: number): V3 {
  const v: V3 = [0, 0, 0];
  modelVertex(mesh, s, time, i, v);
  const w = vec4.transformMat4(vec4.create(), [...v, 1], m.model);
  return [w[0], w[1], w[2]];
}

/**
 * The triangle drawn nearest the eye at a point of the view (nx, ny in −1..1, y up), and where on
 * it: a ray from the eye through that point, against every triangle (what the lab's back-face
 * culling hides left out). The ray is taken into the model's space (the model matrix is a
 * translation and a positive scale: the order of the hits along the ray, their barycentric weights
 * and their winding are the same there), and the animation's wave is applied to each vertex once,
 * not at each of its triangles: a million triangles cost one pass over the positions, with nothing
 * made in it (1M triangles in Node here: 8–37 ms, 53–59 animated; 54–68 and about 800 with a
 * vector made for each step and, animated, the wave applied at each corner in world space).
 */
export function pickPoint(mesh: MeshData, m: FrameMatrices, s: ProbeSettings, time: number, nx: number, ny: number): ProbePoint | null {
  const inv = mat4.invert(mat4.create(), m.viewProj);
  const toModel = mat4.invert(mat4.create(), m.model);
  if (!inv || !toModel) return null;
  const far = vec4.transformMat4(vec4.create(), [nx, ny, 1, 1], inv);
  const o = vec4.transformMat4(vec4.create(), [m.cameraPos[0], m.cameraPos[1], m.cameraPos[2], 1], toModel);
  const d = vec4.transformMat4(vec4.create(), [far[0] / far[3] - m.cameraPos[0], far[1] / far[3] - m.cameraPos[1], far[2] / far[3] - m.cameraPos[2], 0], toModel);
  const [ox, oy, oz] = [o[0], o[1], o[2]];
  const [dx, dy, dz] = [d[0], d[1], d[2]];
  let p = mesh.positions;
  if (s.anim) {
    const waved = new Float32Array(mesh.positions.length); // (as the positions are: one kind of array in the loop below)
    for (let i = 0; i * 3 < waved.length; i++) modelVertex(mesh, s, time, i, waved, i * 3);
    p = waved;
  }
  const idx = mesh.indices;
  let best: ProbePoint | null = null;
  let bestT = Infinity;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ax = p[a], ay = p[a + 1], az = p[a + 2];
    // Möller–Trumbore
    const e1x = p[b] - ax, e1y = p[b + 1] - ay, e1z = p[b + 2] - az;
    const e2x = p[c] - ax, e2y = p[c + 1] - ay, e2z = p[c + 2] - az;
    const pvx = dy * e2z - dz * e2y, pvy = dz * e2x - dx * e2z, pvz = dx * e2y - dy * e2x;
    const det = e1x * pvx + e1y * pvy + e1z * pvz;
    if (Math.abs(det) < 1e-20) continue;
    // det = −d·(e1 × e2): negative for a triangle wound clockwise on the screen, seen from
    // behind, which the lab's culling hides
    if (s.cull && det < 0) continue;
    const tx = ox - ax, ty = oy - ay, tz = oz - az;
    const u = (tx * pvx + ty * pvy + tz * pvz) / det;
    if (u < 0 || u > 1) continue;
    const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
    const v = (dx * qx + dy * qy + dz * qz) / det;
    if (v < 0 || u + v > 1) continue;
    const dist = (e2x * qx + e2y * qy + e2z * qz) / det;
    if (dist > 0 && dist < bestT) {
      bestT = dist;
      best = { triangle: t / 3, bary: [1 - u - v, u, v] };
    }
  }
  return best;
}

/** The formula's pieces at one point, for one normal and one eye direction. */
export interface Evaluation {
  /** The unit normal the formula takes, and the unit vectors towards the light and the eye. */
  n: V3;
  toLight: V3;
  e: V3;
  /** r = reflect(l, n) (Phong's specular), or the half vector h (Blinn's). */
  mirror: V3;
  /** −n·l, and r·e or n·h. */
  cosLight: number;
  cosLobe: number;
  /** The factors the terms are scaled by: max(−n·l, 0) and the lobe (zero where the light does not reach), after toon banding. */
  diffuseFactor: number;
  specularFactor: number;
  albedo: V3;
  /** ρa·La·albedo, ρd·Ld·max(−n·l, 0)·albedo, ρs·Ls·lobe (the terms setting zeroes those hidden). */
  ambient: V3;
  diffuse: V3;
  specular: V3;
  /** Their sum, Lf (not clamped). */
  total: V3;
}

export interface ProbeValues {
  point: ProbePoint;
  /** World position of the point. */
  position: V3;
  /** The formula at the point, with the normal the shading lights it with (per fragment). */
  here: Evaluation;
  /**
   * What the pixel shows, 0..1, and how the shading makes it: the formula per fragment (Phong,
   * facet), the corners' values interpolated (Gouraud), the last corner's (flat), or the albedo (unlit).
   */
  shown: V3;
  how: 'fragment' | 'interpolated' | 'provoking' | 'unlit';
  /** Gouraud and flat: the formula at the three corners (each with its own normal and eye direction). */
  corners?: [Evaluation, Evaluation, Evaluation];
  /** The face is seen from behind (wound clockwise on the screen). */
  behind: boolean;
}

const TERMS: Record<Settings['term'], V3> = { total: [1, 1, 1], ambient: [1, 0, 0], diffuse: [0, 1, 0], specular: [0, 0, 1] };

/** The lab's formula: shaders/lib/lighting.glsl's phongFactors and phongIllumination. */
function evaluate(s: ProbeSettings, m: FrameMatrices, n: V3, e: V3, albedo: V3): Evaluation {
  const l: V3 = [m.lightDir[0], m.lightDir[1], m.lightDir[2]];
  const cosLight = -dot(n, l);
  let diffuseFactor = Math.max(cosLight, 0);
  let mirror: V3, cosLobe: number;
  if (s.specular === 'blinn') {
    mirror = unit([e[0] - l[0], e[1] - l[1], e[2] - l[2]]);
    cosLobe = dot(n, mirror);
  } else {
    const k = 2 * dot(n, l);
    mirror = [l[0] - k * n[0], l[1] - k * n[1], l[2] - k * n[2]];
    cosLobe = dot(mirror, e);
  }
  const lobe = Math.pow(Math.max(cosLobe, 0), s.shininess);
  let specularFactor = diffuseFactor > 0 ? lobe : 0;
  if (s.toon > 0) {
    const levels = Math.max(2, s.toon);
    diffuseFactor = Math.min(Math.floor(diffuseFactor * levels), levels - 1) / (levels - 1);
    specularFactor = specularFactor >= 0.5 ? 1 : 0;
  }
  const [ta, td, ts] = TERMS[s.term];
  const ambient = albedo.map((c, i) => ta * s.ka * s.la[i] * c) as V3;
  const diffuse = albedo.map((c, i) => td * s.kd * s.ld[i] * diffuseFactor * c) as V3;
  const specular = [0, 1, 2].map((i) => ts * s.ks * s.ls[i] * specularFactor) as V3;
  const total = [0, 1, 2].map((i) => ambient[i] + diffuse[i] + specular[i]) as V3;
  return { n, toLight: [-l[0], -l[1], -l[2]], e, mirror, cosLight, cosLobe, diffuseFactor, specularFactor, albedo, ambient, diffuse, specular, total };
}

/** Everything the probe says of a point, for the view as set (`time`: the animation's, as the frame drew it). */
export function probeValues(mesh: MeshData, s: ProbeSettings, m: FrameMatrices, point: ProbePoint, time: number): ProbeValues | null {
  const t = point.triangle * 3;
  if (t + 2 >= mesh.indices.length) return null;
  const ids = [mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]];
  const world = ids.map((i) => worldVertex(mesh, m, s, time, i));
  const w = point.bary;
  const position = [0, 1, 2].map((k) => w[0] * world[0][k] + w[1] * world[1][k] + w[2] * world[2][k]) as V3;
  const eye: V3 = [m.cameraPos[0], m.cameraPos[1], m.cameraPos[2]];
  const toEye = (p: V3) => unit(sub(eye, p));
  const face = cross(sub(world[1], world[0]), sub(world[2], world[0])); // the winding's normal
  const behind = dot(face, sub(eye, position)) < 0;
  // normals through the normal matrix where the scale is not uniform (the shaders' NORMAL_MATRIX)
  const nm = m.normalMatrix;
  const vertexNormal = (i: number): V3 => {
    const n: V3 = [mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]];
    if (isUniformScale(s.scale)) return unit(n);
    return unit([0, 1, 2].map((r) => nm[r] * n[0] + nm[3 + r] * n[1] + nm[6 + r] * n[2]) as V3);
  };
  const turn = (n: V3, back: boolean): V3 => (back ? [-n[0], -n[1], -n[2]] : n);
  const colour = albedoSource(mesh, s, ids);
  const interpolate = (v: V3[]): V3 => [0, 1, 2].map((k) => w[0] * v[0][k] + w[1] * v[1][k] + w[2] * v[2][k]) as V3;
  const albedoAt = (n: V3, c: V3): V3 => (s.colors === 'normal' ? (n.map((x) => x * 0.5 + 0.5) as V3) : c);
  const clamp = (v: V3): V3 => v.map((x) => Math.min(1, Math.max(0, x))) as V3;

  // the normal per fragment: the face's (facet), or the corners' interpolated and normalised
  let n = s.shading === 'facet' ? unit(face) : unit(interpolate(ids.map(vertexNormal)));
  // two-sided lighting: a face seen from behind is lit with its normal turned towards the eye
  n = turn(n, s.twoside && behind);
  const here = evaluate(s, m, n, toEye(position), albedoAt(n, interpolate(colour)));
  const base = { point, position, here, behind };
  // unlit: the albedo per vertex (coloured by the vertex's own normal where colours=normal), interpolated
  if (s.shading === 'unlit') return { ...base, shown: clamp(interpolate(ids.map((i, k) => albedoAt(vertexNormal(i), colour[k])))), how: 'unlit' };
  if (s.shading === 'gouraud' || s.shading === 'flat') {
    // per vertex: each corner's own normal, eye direction and colour (the back's with the normal turned round)
    const corners = ids.map((i, k) => {
      const nk = turn(vertexNormal(i), s.twoside && behind);
      return evaluate(s, m, nk, toEye(world[k]), albedoAt(nk, colour[k]));
    }) as [Evaluation, Evaluation, Evaluation];
    // flat: WebGL2's provoking vertex is the triangle's last
    const shown = s.shading === 'flat' ? corners[2].total : interpolate(corners.map((c) => c.total));
    return { ...base, shown: clamp(shown), how: s.shading === 'flat' ? 'provoking' : 'interpolated', corners };
  }
  return { ...base, shown: clamp(here.total), how: 'fragment' };
}

/** The three corners' albedo before a normal colours it: the file's colours, the noise's grey, or white. */
function albedoSource(mesh: MeshData, s: ProbeSettings, ids: number[]): V3[] {
  if (s.colors === 'file' && mesh.fileColors) return ids.map((i) => [0, 1, 2].map((k) => mesh.fileColors![4 * i + k] / 255) as V3);
  if (s.colors === 'noise') {
    const noise = meshNoise(mesh);
    return ids.map((i) => [noise[i] / 255, noise[i] / 255, noise[i] / 255]);
  }
  return [[1, 1, 1], [1, 1, 1], [1, 1, 1]];
}

function sub(a: V3, b: V3): V3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
function dot(a: V3, b: V3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
function cross(a: V3, b: V3): V3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function unit(v: V3): V3 {
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}
