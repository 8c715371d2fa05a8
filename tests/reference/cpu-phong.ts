/**
 * An independent CPU evaluation of the lab's Phong illumination model and of the two shadings, for
 * the pixel tests: rays through pixel centres hit the same triangles the GPU rasterised, the
 * barycentric weights interpolate what the shaders interpolate, and the formula is evaluated here in
 * float64. Written from the lab's formula, not from the GLSL:
 *   Lf = ρa·La·albedo + ρd·Ld·albedo·max(−n·l, 0) + ρs·Ls·max(r·e, 0)^s   (specular only where −n·l > 0)
 */
export type V3 = [number, number, number];

export interface Material {
  ka: number; kd: number; ks: number;
  la: V3; ld: V3; ls: V3;
  shininess: number;
  /** Blinn-Phong: max(n·h, 0)^s with h the half vector between the directions to the light and the eye. */
  blinn?: boolean;
}

/** The three terms separately (the lab's Figure 2); their sum is Lf. */
export function phongTerms(m: Material, n: V3, l: V3, worldPos: V3, cameraPos: V3, albedo: V3 = [1, 1, 1]): { ambient: V3; diffuse: V3; specular: V3 } {
  const e = normalize(sub(cameraPos, worldPos));
  const d = Math.max(-dot(n, l), 0);
  const lobe = m.blinn
    ? Math.pow(Math.max(dot(n, normalize(sub(e, l))), 0), m.shininess)
    : Math.pow(Math.max(dot(sub(l, scale(n, 2 * dot(n, l))), e), 0), m.shininess);
  const sp = d > 0 ? lobe : 0;
  const rgb = (f: (c: number) => number) => [0, 1, 2].map(f) as V3;
  return {
    ambient: rgb((c) => m.ka * m.la[c] * albedo[c]),
    diffuse: rgb((c) => m.kd * m.ld[c] * albedo[c] * d),
    specular: rgb((c) => m.ks * m.ls[c] * sp),
  };
}

export interface Scene {
  /** Model-space positions and normals, triangle indices (as uploaded). */
  positions: ArrayLike<number>;
  normals: ArrayLike<number>;
  indices: ArrayLike<number>;
  /** Column-major 4x4 and 3x3 matrices as WebGL takes them. */
  model: ArrayLike<number>;
  normalMatrix: ArrayLike<number>;
  viewProj: ArrayLike<number>;
  cameraPos: V3;
  /** l: the direction the light travels. */
  lightDir: V3;
  width: number;
  height: number;
}

export const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
export const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const normalize = (a: V3): V3 => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

/**
 * The animation's wave (shaders/lib/wave.glsl), written out: model-space point p moved along the
 * unit of `along` by amp·radius·sin(2π(speed·time + 2y/radius)), radius being the model's.
 */
export function waved(p: V3, along: V3, w: { amp: number; speed: number; time: number; radius: number }): V3 {
  const d = w.amp * w.radius * Math.sin(2 * Math.PI * (w.speed * w.time + (2 * p[1]) / w.radius));
  const n = normalize(along);
  return [p[0] + n[0] * d, p[1] + n[1] * d, p[2] + n[2] * d];
}

/** The illumination model at one point; n, l unit; e computed from the camera. */
export function phong(m: Material, n: V3, l: V3, worldPos: V3, cameraPos: V3, albedo: V3 = [1, 1, 1]): V3 {
  const t = phongTerms(m, n, l, worldPos, cameraPos, albedo);
  return [0, 1, 2].map((c) => t.ambient[c] + t.diffuse[c] + t.specular[c]) as V3;
}

function mul4(m: ArrayLike<number>, p: V3, w = 1): [number, number, number, number] {
  return [0, 1, 2, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * w) as [number, number, number, number];
}

function mul3(m: ArrayLike<number>, v: V3): V3 {
  return [0, 1, 2].map((r) => m[r] * v[0] + m[3 + r] * v[1] + m[6 + r] * v[2]) as V3;
}

function invert4(m: ArrayLike<number>): number[] {
  // Gauss-Jordan on a row-major copy; returns column-major
  const a: number[][] = [0, 1, 2, 3].map((r) => [m[r], m[4 + r], m[8 + r], m[12 + r], ...[0, 1, 2, 3].map((c) => (c === r ? 1 : 0))]);
  for (let c = 0; c < 4; c++) {
    let piv = c;
    for (let r = c + 1; r < 4; r++) if (Math.abs(a[r][c]) > Math.abs(a[piv][c])) piv = r;
    [a[c], a[piv]] = [a[piv], a[c]];
    const d = a[c][c];
    for (let k = 0; k < 8; k++) a[c][k] /= d;
    for (let r = 0; r < 4; r++) {
      if (r === c) continue;
      const f = a[r][c];
      for (let k = 0; k < 8; k++) a[r][k] -= f * a[c][k];
    }
  }
  const out: number[] = [];
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) out.push(a[r][4 + c]);
  return out;
}

export interface Hit {
  triangle: number;
  /** Barycentric weights of the triangle's three corners (world space, hence perspective-correct). */
  bary: V3;
  worldPos: V3;
}

/** World-space triangles of a scene, computed once for many rays. */
export class RayCaster {
  private readonly world: V3[];
  private readonly invViewProj: number[];
  constructor(private readonly s: Scene) {
    this.world = [];
    for (let i = 0; i < s.positions.length; i += 3) {
      const p = mul4(s.model, [s.positions[i], s.positions[i + 1], s.positions[i + 2]]);
      this.world.push([p[0] / p[3], p[1] / p[3], p[2] / p[3]]);
    }
    this.invViewProj = invert4(s.viewProj);
  }

  /** The nearest triangle under the centre of pixel (x, y), y counted from the bottom row (readPixels). */
  cast(x: number, y: number): Hit | null {
    let best: Hit | null = null;
    let bestT = Infinity;
    this.hits(x, y, (hit, t) => {
      if (t < bestT) [best, bestT] = [hit, t];
    });
    return best;
  }

  /** Every triangle under the centre of pixel (x, y), nearest first. */
  castAll(x: number, y: number): Hit[] {
    const all: [Hit, number][] = [];
    this.hits(x, y, (hit, t) => all.push([hit, t]));
    return all.sort((p, q) => p[1] - q[1]).map((p) => p[0]);
  }

  /** Calls `on` with each triangle the ray through the centre of pixel (x, y) meets, and its distance. */
  private hits(x: number, y: number, on: (hit: Hit, t: number) => void): void {
    const ndcX = ((x + 0.5) / this.s.width) * 2 - 1;
    const ndcY = ((y + 0.5) / this.s.height) * 2 - 1;
    const a = mul4(this.invViewProj, [ndcX, ndcY, -1]);
    const b = mul4(this.invViewProj, [ndcX, ndcY, 1]);
    const o: V3 = [a[0] / a[3], a[1] / a[3], a[2] / a[3]];
    const d = normalize(sub([b[0] / b[3], b[1] / b[3], b[2] / b[3]], o));
    const idx = this.s.indices;
    for (let t = 0; t < idx.length; t += 3) {
      // Möller–Trumbore
      const p0 = this.world[idx[t]], p1 = this.world[idx[t + 1]], p2 = this.world[idx[t + 2]];
      const e1 = sub(p1, p0), e2 = sub(p2, p0);
      const pv = cross(d, e2);
      const det = dot(e1, pv);
      if (Math.abs(det) < 1e-14) continue;
      const tv = sub(o, p0);
      const u = dot(tv, pv) / det;
      if (u < 0 || u > 1) continue;
      const qv = cross(tv, e1);
      const v = dot(d, qv) / det;
      if (v < 0 || u + v > 1) continue;
      const dist = dot(e2, qv) / det;
      if (dist > 0) on({ triangle: t / 3, bary: [1 - u - v, u, v], worldPos: [o[0] + d[0] * dist, o[1] + d[1] * dist, o[2] + d[2] * dist] }, dist);
    }
  }

  /** Unit world normal of vertex i through the given normal matrix. */
  vertexNormal(i: number, normalMatrix: ArrayLike<number> = this.s.normalMatrix): V3 {
    const n = this.s.normals;
    return normalize(mul3(normalMatrix, [n[i * 3], n[i * 3 + 1], n[i * 3 + 2]]));
  }

  worldVertex(i: number): V3 {
    return this.world[i];
  }
}

/** The interpolated unit normal at a hit (what the Phong fragment shader sees). */
export function interpolatedNormal(rc: RayCaster, s: Scene, hit: Hit, normalMatrix?: ArrayLike<number>): V3 {
  let n: V3 = [0, 0, 0];
  corners(s, hit).forEach((v, k) => (n = [0, 1, 2].map((i) => n[i] + rc.vertexNormal(v, normalMatrix)[i] * hit.bary[k]) as V3));
  return normalize(n);
}

/** Per-vertex RGBA bytes interpolated at a hit, as 0..1 RGB. */
export function interpolatedColor(colors: ArrayLike<number>, s: Scene, hit: Hit): V3 {
  const out: V3 = [0, 0, 0];
  corners(s, hit).forEach((v, k) => {
    for (let c = 0; c < 3; c++) out[c] += (colors[v * 4 + c] / 255) * hit.bary[k];
  });
  return out;
}

/** Phong shading: interpolate the normal, normalise it again, evaluate per pixel. */
export function phongShadingAt(rc: RayCaster, s: Scene, m: Material, hit: Hit, normalMatrix?: ArrayLike<number>, albedo?: V3): V3 {
  return phong(m, interpolatedNormal(rc, s, hit, normalMatrix), s.lightDir, hit.worldPos, s.cameraPos, albedo);
}

/** The geometric normal of the hit triangle (what the derivative "facet" shading computes). */
export function faceNormal(rc: RayCaster, s: Scene, hit: Hit): V3 {
  const [a, b, c] = corners(s, hit).map((v) => rc.worldVertex(v));
  return normalize(cross(sub(b, a), sub(c, a)));
}

/**
 * Whether the hit triangle is seen from behind: its winding's normal points away from the eye. That
 * is the triangle wound clockwise on the screen, the one gl_FrontFacing calls a back face.
 */
export function seenFromBehind(rc: RayCaster, s: Scene, hit: Hit): boolean {
  return dot(faceNormal(rc, s, hit), sub(s.cameraPos, hit.worldPos)) < 0;
}

/** Two-sided lighting: a face seen from behind is lit with its normal turned round, towards the eye's side. */
export function twoSided(n: V3, behind: boolean): V3 {
  return behind ? scale(n, -1) : n;
}

/** Gouraud shading: evaluate at the three corners, interpolate the colours. */
export function gouraudShadingAt(rc: RayCaster, s: Scene, m: Material, hit: Hit, twoSidedLighting = false): V3 {
  const behind = twoSidedLighting && seenFromBehind(rc, s, hit);
  const out: V3 = [0, 0, 0];
  corners(s, hit).forEach((v, k) => {
    const col = phong(m, twoSided(rc.vertexNormal(v), behind), s.lightDir, rc.worldVertex(v), s.cameraPos);
    for (let i = 0; i < 3; i++) out[i] += col[i] * hit.bary[k];
  });
  return out;
}

export function corners(s: Scene, hit: Hit): [number, number, number] {
  const t = hit.triangle * 3;
  return [s.indices[t], s.indices[t + 1], s.indices[t + 2]];
}

/** A colour in 0..1 as the 8-bit value the framebuffer stores. */
export function toByte(c: number): number {
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}
