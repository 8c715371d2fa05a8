import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { angleOf, creaseMesh, sharpCorners } from '../../src/mesh/crease';
import { prepareMesh, type MeshData } from '../../src/mesh/mesh-data';
import { parseOff } from '../../src/off/parse-off';
import { latticeCubeOff, prismNormal, prismOff } from '../reference/crease-shapes';

const off = (text: string) => prepareMesh(parseOff(new TextEncoder().encode(text)));
const bundled = (name: string) => prepareMesh(parseOff(readFileSync(new URL(`../../public/models/${name}.off`, import.meta.url))));

type V3 = [number, number, number];
const at = (a: ArrayLike<number>, i: number): V3 => [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]];
const unit = (v: V3): V3 => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};
/** The triangle's own normal, from its corners' positions (the cross product of two sides). */
function faceNormal(m: MeshData, t: number): V3 {
  const [a, b, c] = [0, 1, 2].map((k) => at(m.positions, m.indices[t * 3 + k]));
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  return unit([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]);
}
/** The largest angle (degrees) between each corner's normal and what `expected` says it is. */
function worstCorner(m: MeshData, expected: (t: number, v: number) => V3): number {
  let worst = 0;
  for (let c = 0; c < m.indices.length; c++) {
    const v = m.indices[c];
    const e = expected((c / 3) | 0, v), n = at(m.normals, v);
    const cos = (n[0] * e[0] + n[1] * e[1] + n[2] * e[2]) / Math.hypot(...n) / Math.hypot(...e);
    worst = Math.max(worst, (Math.acos(Math.min(1, cos)) * 180) / Math.PI);
  }
  return worst;
}
// the normals are stored on a 1/511 grid: under 0.2° off the exact direction
const GRID = 0.2;

describe('crease-angle normals', () => {
  it('a cube at 30°: every corner lit by its own face, 24 vertices from 8; its triangles, positions and edges as before', () => {
    const cube = bundled('cube');
    const c = creaseMesh(cube, 30);
    expect(worstCorner(cube, (t) => faceNormal(cube, t))).toBeGreaterThan(50); // smooth: a corner's normal is the cube's diagonal
    expect(worstCorner(c, (t) => faceNormal(c, t))).toBeLessThan(GRID);
    expect(c.positions.length / 3).toBe(24);
    expect(c.indices.length).toBe(cube.indices.length);
    for (let i = 0; i < c.indices.length; i++) expect(at(c.positions, c.indices[i])).toEqual(at(cube.positions, cube.indices[i]));
    // the first copy of each vertex keeps its index, so the polygon edges (over 0..7) still hold
    expect(c.positions.subarray(0, 24)).toEqual(cube.positions);
    // the wave moves every copy of a corner along the corner's diagonal, together
    for (let v = 0; v < 24; v++) {
      const d = unit(at(c.positions, v)), w = at(c.waveNormals!, v);
      expect(Math.hypot(w[0] - d[0], w[1] - d[1], w[2] - d[2])).toBeLessThan(0.003);
    }
    expect(cube.waveNormals).toBeUndefined();
    // packed words and floats say the same (the GPU's and the CPU's normals)
    for (let v = 0; v < 24; v++) {
      const w = c.packedNormals[v];
      expect([(w << 22) >> 22, (w << 12) >> 22, (w << 2) >> 22].map((x) => x / 511)).toEqual(Array.from(at(c.normals, v)));
    }
  });

  it('a cube of 4×4 quads a side, its vertices shared: flat at 30°; each vertex along an edge split in two, each corner in three', () => {
    const cube = off(latticeCubeOff(4));
    expect([cube.stats.sealed, cube.volumeSign]).toEqual([true, 1]); // closed, wound counter-clockwise seen from outside
    const c = creaseMesh(cube, 30);
    expect(worstCorner(c, (t) => faceNormal(c, t))).toBeLessThan(GRID);
    expect(c.positions.length / 3 - cube.positions.length / 3).toBe(12 * 3 + 8 * 2);
  });

  it('180° (the default) is the mesh itself; so is a mesh whose file gives its normals', () => {
    const cube = bundled('cube');
    expect(creaseMesh(cube, 180)).toBe(cube);
    const withNormals = off('NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n');
    expect(creaseMesh(withNormals, 10)).toBe(withNormals);
  });

  it('a 16-sided prism at 40°: the side smooth (radial normals), the caps flat; each rim vertex split in two', () => {
    const prism = off(prismOff(16));
    const c = creaseMesh(prism, 40);
    const expected = (t: number, v: number) => prismNormal(at(c.positions, v), faceNormal(c, t));
    expect(worstCorner(c, expected)).toBeLessThan(GRID);
    expect(c.positions.length / 3).toBe(64);
    // smooth everywhere, the rim's normals lean 45° between side and cap
    expect(worstCorner(prism, (t, v) => prismNormal(at(prism.positions, v), faceNormal(prism, t)))).toBeGreaterThan(40);
    // 20° is under the 22.5° between neighbouring sides: every face flat
    expect(worstCorner(creaseMesh(prism, 20), (t) => faceNormal(prism, t))).toBeLessThan(GRID);
  });

  it("the angle weights do not depend on how a polygon was split: the prism's sides as quads give the same normals", () => {
    // quads instead of triangle pairs: the app splits them along the other diagonal or the same one
    const text = prismOff(16).split('\n');
    const n = 16, quads: string[] = [];
    for (let i = 0; i < n; i++) quads.push(`4 ${i} ${n + i} ${n + ((i + 1) % n)} ${(i + 1) % n}`);
    const faces = text.slice(2 + 2 * n, 2 + 4 * n);
    expect(faces.every((l) => l.startsWith('3 '))).toBe(true);
    const quadText = [text[0], `${2 * n} ${n + 2} 0`, ...text.slice(2, 2 + 2 * n), ...quads, ...text.slice(2 + 4 * n)].join('\n');
    const c = creaseMesh(off(quadText), 40);
    expect(worstCorner(c, (t, v) => prismNormal(at(c.positions, v), faceNormal(c, t)))).toBeLessThan(GRID);
  });

  it('a sphere at 30°: no vertex split, the same triangles, normals within a degree of the smooth ones', () => {
    const sphere = bundled('sphere');
    const c = creaseMesh(sphere, 30);
    expect(c.positions).toBe(sphere.positions);
    expect(c.waveNormals).toBeUndefined(); // no copies: the wave goes along the normals
    expect(c.indices).toBe(sphere.indices);
    let worst = 0;
    for (let v = 0; v < sphere.positions.length / 3; v++) {
      const a = at(sphere.normals, v), b = at(c.normals, v);
      worst = Math.max(worst, Math.acos(Math.min(1, (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / Math.hypot(...a) / Math.hypot(...b))) * 180 / Math.PI);
    }
    expect(worst).toBeLessThan(1); // (angle weights against area weights)
  });

  it('duplicate points are welded for the sum: two faces meeting at a 20° fold over vertices of their own shade as one surface at 30°', () => {
    // two triangles share the edge (0,0,0)–(0,1,0) by position only; their normals are 20° apart
    const s = Math.sin((20 * Math.PI) / 180), k = Math.cos((20 * Math.PI) / 180);
    const text = `OFF\n6 2 0\n0 0 0\n0 1 0\n-1 0 0\n0 0 0\n${k} 0 ${s}\n0 1 0\n3 2 0 1\n3 3 4 5\n`;
    const mesh = off(text);
    const c = creaseMesh(mesh, 30);
    // before: each triangle's vertices have only their own face (a seam down the fold)
    expect(at(mesh.normals, 0)).not.toEqual(at(mesh.normals, 3));
    for (const [a, b] of [[0, 3], [1, 5]]) expect(at(c.normals, a)).toEqual(at(c.normals, b));
    // the two faces have the same angle at the shared points: the normal halves the fold
    const n0 = at(c.normals, 0), half = unit([-s, 0, 1 + k]);
    expect(Math.hypot(n0[0] - half[0], n0[1] - half[1], n0[2] - half[2])).toBeLessThan(0.004);
    // at 10° the fold is a crease: each side its own face's normal again
    expect(worstCorner(creaseMesh(mesh, 10), (t) => faceNormal(mesh, t))).toBeLessThan(GRID);
  });

  it("face colours: each corner keeps its face's colour (the corners are split already, no vertex added)", () => {
    const cube = bundled('cube-face-colors');
    const c = creaseMesh(cube, 30);
    expect(c.positions.length).toBe(cube.positions.length);
    expect(c.fileColors).toBe(cube.fileColors);
    expect(worstCorner(c, (t) => faceNormal(c, t))).toBeLessThan(GRID);
    // smooth (welded over the corner copies the colours made): the diagonal, as the plain cube's
    expect(worstCorner(cube, (t) => faceNormal(cube, t))).toBeGreaterThan(50);
  });

  it('vertex colours go with each copy of a split vertex', () => {
    // the cube, each vertex a colour of its own
    let v = 0;
    const text = readFileSync(new URL('../../public/models/cube.off', import.meta.url), 'utf8').replace('OFF', 'COFF')
      .replace(/^-?1 -?1 -?1$/gm, (l) => `${l} ${v / 8} ${1 - v / 8} ${v++ % 2} 1`);
    expect(v).toBe(8);
    const mesh = off(text);
    expect(mesh.stats.colors).toBe('vertex');
    const c = creaseMesh(mesh, 30);
    expect(c.positions.length / 3).toBe(24);
    for (let i = 0; i < c.indices.length; i++) {
      const a = c.indices[i], b = mesh.indices[i];
      expect(Array.from(c.fileColors!.subarray(a * 4, a * 4 + 4))).toEqual(Array.from(mesh.fileColors!.subarray(b * 4, b * 4 + 4)));
    }
  });

  it('a zero-area triangle keeps the smooth normal at its corners', () => {
    const mesh = off('OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 1 3\n');
    const c = creaseMesh(mesh, 30);
    expect(c.positions.length).toBe(mesh.positions.length);
    expect(Array.from(c.normals)).toEqual(Array.from(mesh.normals));
  });

  it("the share of sharp corners the panel suggests a crease angle from: a cube's and a CAD part's high, a sphere's and scanned models' low", () => {
    const corpus = (name: string) => prepareMesh(parseOff(readFileSync(new URL(`../../../shared/off/corpus/${name}.off`, import.meta.url))));
    expect(sharpCorners(bundled('cube'))).toBe(1); // every corner leans 54.7° from the diagonal
    expect(sharpCorners(bundled('sphere'))).toBe(0);
    // every vertex is on a rim, whose smooth normal leans towards the cap (its area is larger): the side's corners lean far from it
    expect(sharpCorners(off(prismOff(16)))).toBeGreaterThan(0.5);
    expect(sharpCorners(corpus('trimesh-zip_socket_counts_on_header'))).toBeGreaterThan(0.3); // a machined part
    for (const organic of ['libigl_cow', 'libigl_bunny', 'keeganl_armadillo']) expect(sharpCorners(corpus(organic)), organic).toBeLessThan(0.15);
    // over 2^16 triangles, a sample: the lattice cube's few sharp corners (along its edges) still found, and no more
    const lattice = off(latticeCubeOff(75)); // 67,500 triangles
    const share = sharpCorners(lattice);
    expect(share).toBeGreaterThan(0.01);
    expect(share).toBeLessThan(0.05);
  });

  it("a triangle's angles from the polynomial are Math.atan2's within 2e-5 radians, 0 to 180°", () => {
    let worst = 0;
    for (let k = 0; k <= 3600; k++) {
      const a = (k / 3600) * Math.PI;
      for (const r of [1e-6, 1, 1e6]) worst = Math.max(worst, Math.abs(angleOf(r * Math.sin(a), r * Math.cos(a)) - Math.atan2(r * Math.sin(a), r * Math.cos(a))));
    }
    expect(worst).toBeLessThan(2e-5);
    expect(angleOf(1, 0)).toBeCloseTo(Math.PI / 2, 12);
  });
});
