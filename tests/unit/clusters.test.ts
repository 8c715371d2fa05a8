import { describe, expect, it } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { ALWAYS_SENT, CLUSTER_MARGIN, CLUSTER_STRIDE, CLUSTER_TRIANGLES, sentRanges, turnedAway, type Clusters } from '../../src/mesh/clusters';
import { clusterBounds } from '../reference/cluster-bounds';
import { eyeInModel } from '../../src/camera/orbit';
import { lcg, sphereFaces } from './random-off';

// The runs of faces a culled frame leaves out (src/mesh/clusters.ts) must hold only faces the GPU
// culls: each face of a run left out is checked on its own, from its corners, against the eye.

interface Mesh {
  positions: Float32Array;
  indices: Uint32Array;
}

function mesh(v: number[][], faces: number[][]): Mesh {
  return { positions: Float32Array.from(v.flat()), indices: Uint32Array.from(faces.flat()) };
}

/** A subdivided octahedron of 32768 triangles (128 runs), its points pushed in and out by up to `bump` of the radius. */
function sphere(bump: number, seed = 1, flip = false): Mesh {
  const { v, faces } = sphereFaces(6);
  const r = lcg(seed);
  const pushed = v.map((p) => {
    const k = 1 + bump * (r() * 2 - 1);
    return p.map((x) => x * k);
  });
  return mesh(pushed, flip ? faces.map((f) => [...f].reverse()) : faces);
}

/** A torus of n·m quads as triangles, ring by ring round its tube (a run is a quarter of a ring where m is 512), the hole's radius 0.4. */
function torus(n: number, m: number): Mesh {
  const v: number[][] = [];
  const faces: number[][] = [];
  for (let i = 0; i < n; i++) {
    const u = (2 * Math.PI * i) / n;
    for (let j = 0; j < m; j++) {
      const w = (2 * Math.PI * j) / m;
      v.push([(1 + 0.6 * Math.cos(w)) * Math.cos(u), (1 + 0.6 * Math.cos(w)) * Math.sin(u), 0.6 * Math.sin(w)]);
    }
  }
  const at = (i: number, j: number) => (i % n) * m + (j % m);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      faces.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
    }
  }
  return mesh(v, faces);
}

/** Random triangles in a box: runs whose faces face every way. */
function soup(seed: number, nt: number): Mesh {
  const r = lcg(seed);
  const v = Array.from({ length: nt }, () => [r() - 0.5, r() - 0.5, r() - 0.5]);
  const faces = Array.from({ length: nt }, () => [0, 0, 0].map(() => Math.floor(r() * nt)));
  return mesh(v, faces);
}

/**
 * For a face: (p − eye)·n over |p − eye|·|n|, at its first corner, in float64 from the float32
 * corners: the sine of its angle to the line of sight, positive where the eye sees its corners
 * clockwise (a back face).
 */
function awaySine(m: Mesh, t: number, eye: ArrayLike<number>): number {
  const P = m.positions, I = m.indices;
  const [a, b, c] = [3 * I[3 * t], 3 * I[3 * t + 1], 3 * I[3 * t + 2]];
  const u = [0, 1, 2].map((k) => P[b + k] - P[a + k]);
  const w = [0, 1, 2].map((k) => P[c + k] - P[a + k]);
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  const d = [0, 1, 2].map((k) => P[a + k] - eye[k]);
  return (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / (Math.hypot(...d) * Math.hypot(...n));
}

/** Which triangles the ranges send. */
function sentSet(c: Clusters, eye: ArrayLike<number>, side: 1 | -1): Uint8Array {
  const out = new Uint32Array((2 * c.bounds.length) / CLUSTER_STRIDE);
  const pairs = sentRanges(c, eye, side, out);
  const sent = new Uint8Array(c.triangles);
  let last = -1;
  for (let i = 0; i < pairs; i++) {
    const [first, count] = [out[2 * i], out[2 * i + 1]];
    // in order, apart (runs next to each other are joined), each a whole number of runs
    expect(first).toBeGreaterThan(last);
    expect(first % CLUSTER_TRIANGLES).toBe(0);
    expect(count).toBeGreaterThan(0);
    sent.fill(1, first, first + count);
    last = first + count;
  }
  return sent;
}

/** Random eyes at 0.1 to 12 from the origin (inside the models and outside them). */
function eyes(seed: number, n: number): number[][] {
  const r = lcg(seed);
  return Array.from({ length: n }, () => {
    const d = [r() - 0.5, r() - 0.5, r() - 0.5];
    const k = (0.1 + 12 * r() * r()) / Math.hypot(...d);
    return d.map((x) => x * k);
  });
}

/** Every face left out is one the GPU culls (turned away by more than the margin); returns the share left out. */
function expectOnlyTurnedAwayLeftOut(m: Mesh, eye: ArrayLike<number>, side: 1 | -1): number {
  const c = clusterBounds(m.positions, m.indices);
  const sent = sentSet(c, eye, side);
  let out = 0;
  const wrong: string[] = [];
  for (let t = 0; t < c.triangles; t++) {
    if (sent[t]) continue;
    out++;
    const sine = side * awaySine(m, t, eye);
    if (!(sine > CLUSTER_MARGIN * 0.999)) wrong.push(`triangle ${t} (${sine})`);
  }
  expect(wrong, `left out from the eye at ${Array.from(eye)}, side ${side}`).toEqual([]);
  // and the ranges send exactly the runs not turned away
  const runs = Array.from({ length: c.bounds.length / CLUSTER_STRIDE }, (_, r) => r);
  expect(runs.map((r) => sent[r * CLUSTER_TRIANGLES])).toEqual(runs.map((r) => (turnedAway(c, r, eye, side) ? 0 : 1)));
  return out / c.triangles;
}

describe('runs of faces turned away (clusters.ts)', () => {
  it('leave out only faces turned away, on smooth, bumpy and inside-out spheres, a torus and triangle soups, from eyes inside and out', () => {
    const meshes = [sphere(0), sphere(0.01, 2), sphere(0.2, 3), sphere(0.01, 4, true), torus(48, 512), soup(5, 5000)];
    for (const [k, m] of meshes.entries()) {
      for (const eye of eyes(10 + k, 12)) for (const side of [1, -1] as const) expectOnlyTurnedAwayLeftOut(m, eye, side);
    }
  }, 60000);

  it('leave out much of a smooth closed surface seen from outside, and the other side from inside', () => {
    // from 3 radii a sphere shows a third of its area: most of the rest is left out
    const smooth = sphere(0);
    const outside = expectOnlyTurnedAwayLeftOut(smooth, [0, 0.6, 3], 1);
    expect(outside).toBeGreaterThan(0.4);
    expect(outside).toBeLessThan(2 / 3);
    // culling the front faces instead: the part towards the eye is left out
    expect(expectOnlyTurnedAwayLeftOut(smooth, [0, 0.6, 3], -1)).toBeGreaterThan(0.15);
    // from its centre every face of a sphere wound outwards is turned away
    expect(expectOnlyTurnedAwayLeftOut(smooth, [0, 0, 0], 1)).toBe(1);
    expect(expectOnlyTurnedAwayLeftOut(smooth, [0, 0, 0], -1)).toBe(0);
    // a torus from above: the quarter of each ring round its tube that faces down
    expect(expectOnlyTurnedAwayLeftOut(torus(48, 512), [0, 0, 4], 1)).toBeGreaterThan(0.2);
  });

  it('send a run with a face of zero area, or a corner not a number, whatever the eye', () => {
    const m = sphere(0);
    const I = m.indices.slice();
    I[3 * 300 + 1] = I[3 * 300]; // a face of run 1 with two corners the same
    const P = m.positions.slice();
    P[3 * m.indices[3 * 700]] = NaN; // a corner of a face of run 2
    const c = clusterBounds(P, I);
    expect(c.bounds[1 * CLUSTER_STRIDE + 3]).toBe(ALWAYS_SENT);
    expect(c.bounds[2 * CLUSTER_STRIDE + 3]).toBe(ALWAYS_SENT);
    expect(c.bounds[0 * CLUSTER_STRIDE + 3]).toBeGreaterThan(0.9);
    // the NaN's vertex is in other runs too: each is sent
    const nanRuns = new Set<number>();
    for (let t = 0; t < I.length / 3; t++) for (let k = 0; k < 3; k++) if (I[3 * t + k] === m.indices[3 * 700]) nanRuns.add(Math.floor(t / CLUSTER_TRIANGLES));
    for (const r of nanRuns) expect(c.bounds[r * CLUSTER_STRIDE + 3]).toBe(ALWAYS_SENT);
    for (const eye of eyes(3, 20)) for (const r of [1, 2, ...nanRuns]) expect(turnedAway(c, r, eye, 1) || turnedAway(c, r, eye, -1)).toBe(false);
  });

  it('bound each run: its faces within the cone, its corners within the sphere', () => {
    const m = sphere(0.2, 7);
    const c = clusterBounds(m.positions, m.indices);
    const P = m.positions, I = m.indices, b = c.bounds;
    for (let t = 0; t < c.triangles; t++) {
      const o = Math.floor(t / CLUSTER_TRIANGLES) * CLUSTER_STRIDE;
      const [a, p, q] = [3 * I[3 * t], 3 * I[3 * t + 1], 3 * I[3 * t + 2]];
      const u = [0, 1, 2].map((k) => P[p + k] - P[a + k]);
      const w = [0, 1, 2].map((k) => P[q + k] - P[a + k]);
      const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      expect((n[0] * b[o] + n[1] * b[o + 1] + n[2] * b[o + 2]) / Math.hypot(...n)).toBeGreaterThanOrEqual(b[o + 3] - 1e-12);
      for (const v of [a, p, q]) expect(Math.hypot(P[v] - b[o + 4], P[v + 1] - b[o + 5], P[v + 2] - b[o + 6])).toBeLessThanOrEqual(b[o + 7] * (1 + 1e-12));
    }
  });
});

describe('eyeInModel', () => {
  it('takes the eye back through the model matrix, and says where it mirrors', () => {
    for (const scale of [[1, 1, 1], [0.5, 3, 2], [-1, 2, 1], [-1, -1, -1]] as const) {
      const model = mat4.fromRotationTranslationScale(mat4.create(), [0.1, 0.7, -0.2, 0.68], [0.3, -2, 5], scale);
      const cameraPos = vec3.fromValues(1, 2, 9);
      const eye = vec3.create();
      const side = eyeInModel({ model, cameraPos }, eye);
      expect(side).toBe(scale[0] * scale[1] * scale[2] < 0 ? -1 : 1);
      const back = vec3.transformMat4(vec3.create(), eye, model);
      for (let k = 0; k < 3; k++) expect(back[k]).toBeCloseTo(cameraPos[k], 4);
    }
    expect(eyeInModel({ model: mat4.fromScaling(mat4.create(), [1, 0, 1]), cameraPos: vec3.fromValues(0, 0, 3) }, vec3.create())).toBeNull();
  });
});
