import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { earClip, polygon, triangulate } from '../../src/mesh/triangulate';
import { vertexNormals } from '../../src/mesh/normals';
import { polygonEdges } from '../../src/mesh/edges';
import { Arena } from '../../src/mem/arena';
import { copyFaces, facesOf, findEdges, meshNoise, prepareMesh, windingNumber, windsInward } from '../../src/mesh/mesh-data';
import { parseOff } from '../../src/off/parse-off';

/** Signed area of a 2D triangle. */
function area2(p: number[][], a: number, b: number, c: number): number {
  return ((p[b][0] - p[a][0]) * (p[c][1] - p[a][1]) - (p[b][1] - p[a][1]) * (p[c][0] - p[a][0])) / 2;
}

function polygonArea(p: number[][]): number {
  let s = 0;
  for (let i = 0; i < p.length; i++) {
    const j = (i + 1) % p.length;
    s += p[i][0] * p[j][1] - p[j][0] * p[i][1];
  }
  return s / 2;
}

function centroidInside(p: number[][], tri: number[]): [number, number] {
  return [(p[tri[0]][0] + p[tri[1]][0] + p[tri[2]][0]) / 3, (p[tri[0]][1] + p[tri[1]][1] + p[tri[2]][1]) / 3];
}

function pointInPolygon(p: number[][], x: number, y: number): boolean {
  let inside = false;
  for (let i = 0, j = p.length - 1; i < p.length; j = i++) {
    if (p[i][1] > y !== p[j][1] > y && x < ((p[j][0] - p[i][0]) * (y - p[i][1])) / (p[j][1] - p[i][1]) + p[i][0]) inside = !inside;
  }
  return inside;
}

describe('triangulation', () => {
  // a concave "comb" polygon (an E shape): a fan from corner 0 would leave it
  const comb = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [0, 3]];
  const positions = new Float32Array(comb.flatMap(([x, y]) => [x, y, 0]));
  const starts = Uint32Array.of(0, comb.length);
  const idx = Uint32Array.from(comb.keys());

  it('a triangle mesh: its own index list, no triangle map; one polygon among triangles: a copy, and the map', () => {
    const p = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0]);
    const tris = Uint32Array.of(0, 1, 2, 0, 2, 3);
    const t = triangulate(p, Uint32Array.of(0, 3, 6), tris);
    expect(t.indices).toBe(tris);
    expect(t.triangleFace).toBeUndefined();
    const mixed = Uint32Array.of(0, 1, 2, 0, 1, 2, 3, 1, 4, 2);
    const m = triangulate(p, Uint32Array.of(0, 3, 7, 10), mixed);
    expect(m.indices).not.toBe(mixed);
    expect(Array.from(m.triangleFace!)).toEqual([0, 1, 1, 2]);
    expect(Array.from(m.indices.subarray(0, 3))).toEqual([0, 1, 2]);
    expect(Array.from(m.indices.subarray(9))).toEqual([1, 4, 2]);
  });
  it('ear-clips a concave polygon: area kept, every triangle inside, no overlap', () => {
    const { indices, triangleFace } = triangulate(positions, starts, idx);
    expect(indices.length).toBe((comb.length - 2) * 3);
    expect(Array.from(triangleFace!)).toEqual(new Array(comb.length - 2).fill(0));
    let sum = 0;
    for (let t = 0; t < indices.length; t += 3) {
      const a = area2(comb, indices[t], indices[t + 1], indices[t + 2]);
      expect(a).toBeGreaterThan(0); // same winding as the polygon: none is flipped
      sum += a;
      const [cx, cy] = centroidInside(comb, [indices[t], indices[t + 1], indices[t + 2]]);
      expect(pointInPolygon(comb, cx, cy)).toBe(true);
    }
    // positive triangles inside the polygon whose areas add up to its area cannot overlap
    expect(sum).toBeCloseTo(polygonArea(comb), 10);
  });

  it('a fan would have failed on the same polygon (the test can tell)', () => {
    let outside = 0;
    for (let i = 1; i < comb.length - 1; i++) {
      const [cx, cy] = centroidInside(comb, [0, i, i + 1]);
      if (!pointInPolygon(comb, cx, cy) || area2(comb, 0, i, i + 1) <= 0) outside++;
    }
    expect(outside).toBeGreaterThan(0);
  });

  it('works in the Newell plane of a polygon facing -X', () => {
    const p = new Float32Array(comb.flatMap(([x, y]) => [0, y, x]));
    const { indices } = triangulate(p, starts, idx);
    let sum = 0;
    for (let t = 0; t < indices.length; t += 3) sum += Math.abs(area2(comb, indices[t], indices[t + 1], indices[t + 2]));
    expect(sum).toBeCloseTo(polygonArea(comb), 10);
  });

  it('a convex quad takes its shorter diagonal', () => {
    // a rhombus long along x: the diagonal 1-3 (along y) is the short one
    const p = new Float32Array([-2, 0, 0, 0, -1, 0, 2, 0, 0, 0, 1, 0]);
    const { indices } = triangulate(p, Uint32Array.of(0, 4), Uint32Array.of(0, 1, 2, 3));
    const diag = [0, 1, 2, 3].filter((v) => indices.slice(0, 3).includes(v) && indices.slice(3).includes(v));
    expect(diag.sort()).toEqual([1, 3]);
  });

  it('quads take the path without arrays: the triangles polygon() gives each, convex, concave, bent, flat or facing any axis', () => {
    // a seeded mix: random quads (many concave or self-crossing), squares turned to face each axis
    // either way, quads bent out of their plane, and degenerate ones (a repeated or collinear corner)
    let seed = 12345;
    const rnd = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32) * 2 - 1;
    const quads: number[][] = [];
    for (let i = 0; i < 400; i++) quads.push(Array.from({ length: 12 }, rnd));
    for (const axis of [0, 1, 2]) for (const sgn of [1, -1]) for (let i = 0; i < 20; i++) {
      const q: number[] = [];
      for (const [a, b] of [[0, 0], [1, 0], [1, 1], [0, 1]]) {
        const c = [a + 0.1 * rnd(), sgn * (b + 0.1 * rnd()), 0.05 * rnd()]; // wound counter-clockwise, or not
        q.push(c[(3 - axis) % 3], c[(4 - axis) % 3], c[(5 - axis) % 3]);
      }
      quads.push(q);
    }
    quads.push([0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0], [0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0], [0, 0, 0, 1, 0, 0, 1, 1, 0.8, 0, 1, 0]);
    const positions = new Float32Array(quads.flat());
    const idx = Uint32Array.from(quads.flatMap((_, q) => [0, 1, 2, 3].map((k) => q * 4 + k)));
    const starts = Uint32Array.from({ length: quads.length + 1 }, (_, q) => q * 4);
    const { indices, triangleFace } = triangulate(positions, starts, idx);
    const expected = quads.flatMap((_, q) => polygon(positions, idx, q * 4, 4));
    expect(Array.from(indices)).toEqual(expected);
    expect(Array.from(triangleFace!)).toEqual(quads.flatMap((_, q) => [q, q]));
    // both ways are taken: the test can tell the fast path from the fallback
    let concave = 0;
    for (let q = 0; q < quads.length; q++) {
      const t = polygon(positions, idx, q * 4, 4);
      const fan = [q * 4, q * 4 + 1, q * 4 + 2, q * 4, q * 4 + 2, q * 4 + 3];
      const other = [q * 4, q * 4 + 1, q * 4 + 3, q * 4 + 1, q * 4 + 2, q * 4 + 3];
      if (t.join() !== fan.join() && t.join() !== other.join()) concave++;
    }
    expect(concave).toBeGreaterThan(50);
  });

  describe('large polygons (earClip\'s grid of reflex corners): n − 2 triangles, each inside, none flipped, the area kept', () => {
    /** Counter-clockwise test shapes: few reflex corners, half of them, and long thin ones. */
    const ring = (n: number, r: (i: number) => number) =>
      Array.from({ length: n }, (_, i) => [r(i) * Math.cos((i / n) * 2 * Math.PI), r(i) * Math.sin((i / n) * 2 * Math.PI)]);
    const shapes: [string, number[][]][] = [
      ['a circle of 4000 corners with one dent', ring(4000, (i) => (i === 0 ? 0.5 : 1))],
      ['a star of 3000 corners, every other one reflex', ring(3000, (i) => (i % 2 ? 1 : 0.5))],
      ['a wavy circle of 3000 corners (a gear)', ring(3000, (i) => 1 + 0.05 * Math.sin(i / 3))],
      ['a spiral strip of 2000 corners', (() => {
        const out: number[][] = [], inn: number[][] = [];
        for (let k = 0; k < 1000; k++) {
          const a = k * 0.05;
          out.push([(1 + a) * Math.cos(a), (1 + a) * Math.sin(a)]);
          inn.push([(1.5 + a) * Math.cos(a), (1.5 + a) * Math.sin(a)]);
        }
        return [...out, ...inn.reverse()].reverse();
      })()],
      ['a comb of 300 teeth', (() => {
        const p: number[][] = [[0, -1], [600, -1]];
        for (let i = 299; i >= 0; i--) p.push([2 * i + 1, 0], [2 * i + 0.5, 10], [2 * i, 0]);
        return p;
      })()],
    ];
    for (const [name, shape] of shapes) {
      it(name, () => {
        expect(polygonArea(shape)).toBeGreaterThan(0);
        const xy = Float64Array.from(shape.flat());
        const tris = earClip(xy, shape.length);
        expect(tris.length).toBe(3 * (shape.length - 2));
        let sum = 0;
        for (let t = 0; t < tris.length; t += 3) {
          const a = area2(shape, tris[t], tris[t + 1], tris[t + 2]);
          expect(a).toBeGreaterThan(0);
          sum += a;
        }
        expect(sum).toBeCloseTo(polygonArea(shape), 6);
        // every 7th triangle's centroid inside the polygon (each check walks every side)
        for (let t = 0; t < tris.length; t += 21) {
          const [cx, cy] = centroidInside(shape, [tris[t], tris[t + 1], tris[t + 2]]);
          expect(pointInPolygon(shape, cx, cy)).toBe(true);
        }
      });
    }
  });

  it('earClip finishes a degenerate (collinear) polygon without hanging', () => {
    const xy = new Float64Array([0, 0, 1, 0, 2, 0, 3, 0]);
    expect(earClip(xy, 4).length).toBe(6);
  });
});

describe('the lowest alpha of the colours (what tells the panel that transparency shows)', () => {
  const corpus = (f: string) => prepareMesh(parseOff(readFileSync(join(__dirname, '../../../shared/off/corpus', f)))).stats.minAlpha;
  it('face colours: Geomview\'s facecube 0.75, the mctet 0, an RGB cube 1; vertex colours; none', () => {
    expect(corpus('geomview_facecube_rgba_float.off')).toBeCloseTo(191 / 255, 6);
    expect(corpus('trimesh-zip_mctet_sci_rgba0.off')).toBe(0);
    expect(corpus('o3dv_rectangle_face_colors_int.off')).toBe(1);
    const coff = (a: string) => prepareMesh(parseOff(`COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 ${a}\n0 1 0 0 0 1 1\n3 0 1 2\n`)).stats.minAlpha;
    expect(coff('0.5')).toBeCloseTo(128 / 255, 6);
    expect(coff('1')).toBe(1);
    expect(prepareMesh(parseOff('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')).stats.minAlpha).toBe(1);
  });
});

describe('normals', () => {
  it('area-weighted, unit length, degenerate faces left out', () => {
    // a unit square in z=0 split in two, plus a zero-area triangle that must not tilt the normal
    const p = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0]);
    const idx = Uint32Array.of(0, 1, 2, 0, 2, 3, 0, 1, 4);
    const { normals, degenerate } = vertexNormals(p, Uint32Array.of(0, 3, 6, 9), idx);
    expect(degenerate).toBe(1);
    for (let v = 0; v < 4; v++) expect(Array.from(normals.subarray(v * 3, v * 3 + 3))).toEqual([0, 0, 1]);
    expect(Array.from(normals.subarray(12))).toEqual([0, 0, 1]); // unused by any real face: +Z
  });

  it('the same whatever the units: coordinates of 1e30 or 1e-30 (areas beyond float32) give the normals of the same mesh at 1', () => {
    // a tetrahedron-like fan of unequal faces (area weights matter), and a quad (Newell's normal)
    const base = [0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 1, 1, 0.5];
    const starts = Uint32Array.of(0, 3, 6, 9, 13);
    const idx = Uint32Array.of(0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 4, 2, 3);
    const at = (scale: number) => vertexNormals(Float32Array.from(base, (x) => x * scale), starts, idx).normals;
    const one = at(1);
    // the expected normals from float64 sums of the faces' cross products (independent of the code's float32 sums)
    const cross = (a: number, b: number, c: number) => {
      const P = (i: number) => base.slice(i * 3, i * 3 + 3);
      const [pa, pb, pc] = [P(a), P(b), P(c)];
      const u = pb.map((x, i) => x - pa[i]), v = pc.map((x, i) => x - pa[i]);
      return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    };
    expect(Array.from(one.subarray(0, 3)).map((x) => +x.toFixed(6))).toEqual(((s) => s.map((x) => +(x / Math.hypot(...s)).toFixed(6)))(
      [cross(0, 2, 1), cross(0, 1, 3), cross(0, 3, 2)].reduce((a, b) => a.map((x, i) => x + b[i]))));
    for (const scale of [1e30, 1e-30, 1e19, 1e-19]) {
      const n = at(scale);
      for (let i = 0; i < n.length; i++) expect(n[i], `scale ${scale}, component ${i}`).toBeCloseTo(one[i], 6);
    }
  });

  it('a quad counts once, whatever its triangulation: a cube corner normal is the diagonal', () => {
    const off = parseOff(readFileSync(join(__dirname, '../../public/models/cube.off')));
    const m = prepareMesh(off);
    // corner with x,y,z all positive: equal-area faces around it give (1,1,1)/sqrt(3)
    let found = 0;
    for (let v = 0; v < off.vertexCount; v++) {
      if (off.positions[v * 3] > 0 && off.positions[v * 3 + 1] > 0 && off.positions[v * 3 + 2] > 0 && m.stats.colors === 'none') {
        // (to the 1/511 grid the normals are stored on)
        for (let c = 0; c < 3; c++) expect(m.normals[v * 3 + c]).toBeCloseTo(1 / Math.sqrt(3), 3);
        found++;
      }
    }
    expect(found).toBe(1);
  });
});

describe('scratch arena', () => {
  it('carves aligned views one after another from the spent part, then fresh arrays; zeroes on request', () => {
    const buf = new Uint8Array(64).fill(0xab).buffer;
    const arena = new Arena(buf, 3);
    const a = arena.u8(5);
    expect([a.buffer, a.byteOffset, a.length]).toEqual([buf, 4, 5]);
    expect(a[0]).toBe(0xab); // left-over contents
    const b = arena.u32(4, true);
    expect([b.buffer, b.byteOffset]).toEqual([buf, 12]);
    expect(Array.from(b)).toEqual([0, 0, 0, 0]);
    const c = arena.i32(9);
    expect([c.buffer, c.byteOffset]).toEqual([buf, 28]);
    const d = arena.u32(1); // 28 + 36 = 64: full
    expect(d.buffer).not.toBe(buf);
    expect(Array.from(new Arena().u32(3))).toEqual([0, 0, 0]);
  });
});

describe('edges and mesh data', () => {
  it('a quad has 4 edges, not the 5 of its triangulation', () => {
    expect(polygonEdges(Uint32Array.of(0, 4), Uint32Array.of(0, 1, 2, 3)).length / 2).toBe(4);
  });
  it('two quads sharing a side have 7 edges', () => {
    expect(polygonEdges(Uint32Array.of(0, 4, 8), Uint32Array.of(0, 1, 2, 3, 1, 4, 5, 2)).length / 2).toBe(7);
  });
  it('face colours split the corners so each polygon has one colour', () => {
    const off = parseOff('OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 0 0 255\n');
    const m = prepareMesh(off);
    expect(m.stats.colors).toBe('face');
    expect(m.positions.length).toBe(6 * 3);
    expect(Array.from(m.fileColors!.subarray(0, 4))).toEqual([255, 0, 0, 255]);
    expect(Array.from(m.fileColors!.subarray(12, 16))).toEqual([0, 0, 255, 255]);
    expect(m.stats.edges).toBe(5);
    expect(m.stats.triangles).toBe(2);
  });
  it('face colours on polygons: every corner has its vertex\'s position and normal and its face\'s colour, every triangle its own face\'s corners', () => {
    const text = 'OFF\n6 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0.5\n2 1 0.5\n' +
      '4 0 1 2 3 0.2 0.4 0.6 0.8\n4 1 4 5 2 1 0.5 0\n3 0 3 2 0.1 0.9 0.3 1\n';
    const off = parseOff(text);
    const m = prepareMesh(off);
    const whole = prepareMesh(parseOff(text.replace(/ (0\.2 0\.4 0\.6 0\.8|1 0\.5 0|0\.1 0\.9 0\.3 1)\n/g, '\n'))); // the same without colours
    expect(m.stats.colors).toBe('face');
    const corners = Array.from(off.faceIndices);
    expect(m.positions.length).toBe(corners.length * 3);
    for (let k = 0; k < corners.length; k++) {
      const f = [0, 1, 2].find((g) => off.faceStarts[g] <= k && k < off.faceStarts[g + 1])!;
      const v = corners[k];
      expect(Array.from(m.positions.subarray(k * 3, k * 3 + 3))).toEqual(Array.from(off.positions.subarray(v * 3, v * 3 + 3)));
      expect(Array.from(m.normals.subarray(k * 3, k * 3 + 3))).toEqual(Array.from(whole.normals.subarray(v * 3, v * 3 + 3)));
      expect(Array.from(m.fileColors!.subarray(k * 4, k * 4 + 4))).toEqual(Array.from(off.faceColors!.subarray(f * 4, f * 4 + 4), (c) => Math.round(c * 255)));
    }
    // the triangles: the colourless mesh's, renumbered to the corners of their own face
    expect(m.indices.length).toBe(whole.indices.length);
    for (let i = 0; i < m.indices.length; i++) expect(corners[m.indices[i]]).toBe(whole.indices[i]);
    for (let t = 0; t < m.indices.length; t += 3) {
      const faces = [0, 1, 2].map((i) => [0, 1, 2].find((g) => off.faceStarts[g] <= m.indices[t + i] && m.indices[t + i] < off.faceStarts[g + 1]));
      expect(new Set(faces).size).toBe(1);
    }
    expect(Array.from(m.sideFlags)).toEqual(Array.from(whole.sideFlags));
  });
  it('a copy of the faces finds the same edges as the originals; a triangle mesh\'s copy leaves its starts out', () => {
    for (const name of ['sphere-low.off', 'torus-quads.off', 'cube-face-colors.off']) {
      const off = parseOff(readFileSync(join(__dirname, '../../public/models', name)));
      const copy = copyFaces(facesOf(off));
      expect(copy.faceIndices).not.toBe(off.faceIndices);
      expect(copy.faceStarts === undefined).toBe(name === 'sphere-low.off');
      if (copy.faceStarts) expect(copy.faceStarts).not.toBe(off.faceStarts);
      const a = findEdges(facesOf(off)), b = findEdges(copy);
      expect(Array.from(b.edges)).toEqual(Array.from(a.edges));
      expect(b.sealed).toBe(a.sealed);
      expect(a.edges.length).toBeGreaterThan(0);
      // written over a spent buffer when it fits (the file's bytes in the worker), else fresh
      const need = (off.faceIndices.length + (copy.faceStarts?.length ?? 0)) * 4;
      // (room to spare, left-over bytes in it: the edge sort's scratch arrays are carved from it)
      const spent = new Uint8Array(need * 8).fill(0xee).buffer;
      const over = copyFaces(facesOf(off), spent);
      expect(over.scratchFrom).toBe(need);
      expect(over.faceIndices.buffer).toBe(spent);
      if (over.faceStarts) expect(over.faceStarts.buffer).toBe(spent);
      expect(Array.from(over.faceIndices)).toEqual(Array.from(off.faceIndices));
      expect(over.faceStarts && Array.from(over.faceStarts)).toEqual(copy.faceStarts && Array.from(off.faceStarts));
      const small = copyFaces(facesOf(off), new ArrayBuffer(need - 4));
      expect(small.faceIndices.buffer.byteLength).toBe(off.faceIndices.length * 4);
      expect(small.scratchFrom).toBeUndefined();
      const b2 = findEdges(over);
      expect(Array.from(b2.boundaryEdges)).toEqual(Array.from(a.boundaryEdges));
      expect(b2.sealed).toBe(a.sealed);
      expect(b2.edges.buffer).not.toBe(spent); // what it returns is its own
      expect(Array.from(b2.edges)).toEqual(Array.from(a.edges));
    }
    // a triangle mesh's index list is its face list, the same array
    const tri = parseOff(readFileSync(join(__dirname, '../../public/models/sphere-low.off')));
    expect(prepareMesh(tri).indices).toBe(tri.faceIndices);
  });
  it('centre and radius of the corpus bunny', () => {
    const m = prepareMesh(parseOff(readFileSync(join(__dirname, '../../../shared/off/corpus/libigl_bunny.off'))));
    expect(m.stats.triangles).toBe(6966);
    expect(m.radius).toBeGreaterThan(0);
    let max = 0;
    for (let i = 0; i < m.positions.length; i += 3) {
      max = Math.max(max, Math.hypot(m.positions[i] - m.center[0], m.positions[i + 1] - m.center[1], m.positions[i + 2] - m.center[2]));
    }
    expect(max).toBeCloseTo(m.radius, 6);
    for (const g of meshNoise(m).subarray(0, 50)) expect(g).toBeGreaterThanOrEqual(0);
    expect(new Set(meshNoise(m)).size).toBeGreaterThan(20); // noise varies over the surface
  });
  it('the view frames what is drawn: a vertex in no face, far from the faces, is left out of the centre and radius', () => {
    // a square of side 2 in z = 0, and a leftover vertex a million units away that no face uses
    const square = 'OFF\n5 1 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1e6 1e6 1e6\n4 0 1 2 3\n';
    // the centre's offset from the middle of the box of the vertices the triangles use, and the radius
    const framed = (text: string) => {
      const m = prepareMesh(parseOff(text));
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      const drawn = m.indices.length ? Array.from(m.indices) : [...Array(m.positions.length / 3).keys()];
      for (const v of drawn) for (let c = 0; c < 3; c++) {
        lo[c] = Math.min(lo[c], m.positions[v * 3 + c]);
        hi[c] = Math.max(hi[c], m.positions[v * 3 + c]);
      }
      return [0, 1, 2].map((c) => Math.abs(m.center[c] - (lo[c] + hi[c]) / 2) < 0.1).concat(Math.abs(m.radius - Math.hypot(...[0, 1, 2].map((c) => (hi[c] - lo[c]) / 2))) < 0.1);
    };
    expect(framed(square)).toEqual([true, true, true, true]);
    expect(prepareMesh(parseOff(square)).radius).toBeCloseTo(Math.SQRT2, 1);
    // so with the file's own normals (which say nothing of the faces), and with face colours
    expect(framed('NOFF\n5 1 0\n0 0 0 0 0 1\n2 0 0 0 0 1\n2 2 0 0 0 1\n0 2 0 0 0 1\n1e6 1e6 1e6 0 0 1\n4 0 1 2 3\n')).toEqual([true, true, true, true]);
    expect(framed(square.replace('4 0 1 2 3', '4 0 1 2 3 1 0 0'))).toEqual([true, true, true, true]);
    // no face at all (a point cloud, drawn as points): every vertex
    expect(framed('OFF\n2 0 0\n0 0 0\n2 0 0\n')).toEqual([true, true, true, true]);
    expect(prepareMesh(parseOff('OFF\n2 0 0\n0 0 0\n2 0 0\n')).radius).toBeCloseTo(1, 6);
  });
});

describe('packed normals', () => {
  it('10:10:10 snorm: the quantised floats pack back to the same bits and stay unit length within 0.3%', async () => {
    const { packAndQuantizeNormals } = await import('../../src/mesh/pack-normals');
    const n = new Float32Array([0, 0, 1, 0.6, -0.8, 0, -1, 0, 0, 0.577, 0.577, -0.577]);
    const bits = packAndQuantizeNormals(n);
    // n is snapped now: packed again it gives the same words, and stays as it is
    const snapped = n.slice();
    expect(Array.from(packAndQuantizeNormals(snapped))).toEqual(Array.from(bits));
    expect(Array.from(snapped)).toEqual(Array.from(n));
    // each component is what its 10-bit field decodes to (signed, over 511)
    for (let i = 0; i < bits.length; i++) {
      for (let c = 0; c < 3; c++) expect(n[i * 3 + c]).toBe(Math.fround((((bits[i] >> (10 * c)) << 22) >> 22) / 511));
    }
    expect(bits[0]).toBe(511 << 20);
    expect(bits[2]).toBe((-511 & 1023) | 0);
    for (let i = 0; i < n.length; i += 3) expect(Math.abs(Math.hypot(n[i], n[i + 1], n[i + 2]) - 1)).toBeLessThan(0.003);
  });
});

describe('wireframe data', () => {
  it('a quad split in two: the diagonal is flagged as no polygon side, the four sides are', async () => {
    const { triangleSideFlags, edgeSets } = await import('../../src/mesh/edges');
    const p = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    const starts = Uint32Array.of(0, 4);
    const idx = Uint32Array.of(0, 1, 2, 3);
    const t = triangulate(p, starts, idx);
    const flags = triangleSideFlags(t.indices, t.triangleFace, starts, idx);
    let sides = 0;
    for (let k = 0; k < 2; k++) for (let b = 0; b < 3; b++) if (flags[k] & (1 << b)) sides++;
    expect(sides).toBe(4); // 6 triangle sides, 2 of them the shared diagonal
    expect(edgeSets(starts, idx).boundary.length / 2).toBe(4); // an open quad: all four are boundary
  });
  it('a closed cube has no boundary edges; triangles of a triangle mesh have all sides flagged', () => {
    const m = prepareMesh(parseOff(readFileSync(join(__dirname, '../../public/models/cube.off'))));
    expect(m.boundaryEdges.length).toBe(0);
    const s = prepareMesh(parseOff(readFileSync(join(__dirname, '../../public/models/sphere-low.off'))));
    expect(Array.from(new Set(s.sideFlags))).toEqual([7]);
    expect(Array.from(m.sideFlags).every((f) => f !== 0 && f !== 7)).toBe(true);
  });
});

describe('edge sets against a naive count', () => {
  it('every corpus mesh: the same unique edges and boundary edges as a Map of sorted pairs', async () => {
    const { edgeSets } = await import('../../src/mesh/edges');
    const dir = join(__dirname, '../../../shared/off/corpus');
    for (const name of ['cgal_non_manifold_face_graph.off', 'geomview_br2_comments_colors.off', 'vcg_fertility_quad.off', 'libigl_cow.off']) {
      const off = parseOff(readFileSync(join(dir, name)));
      const count = new Map<string, number>();
      for (let f = 0; f + 1 < off.faceStarts.length; f++) {
        const s = off.faceStarts[f], e = off.faceStarts[f + 1];
        for (let i = s; i < e; i++) {
          const a = off.faceIndices[i], b = off.faceIndices[i + 1 < e ? i + 1 : s];
          if (a === b) continue;
          const k = a < b ? `${a},${b}` : `${b},${a}`;
          count.set(k, (count.get(k) ?? 0) + 1);
        }
      }
      const pairs = (u: Uint32Array) => Array.from({ length: u.length / 2 }, (_, i) => `${u[i * 2]},${u[i * 2 + 1]}`).sort();
      // scratch arrays fresh, and carved from a buffer full of left-over bytes (as in the edge worker)
      const spent = new Uint8Array(off.faceIndices.length * 64).fill(0x5a).buffer;
      for (const got of [edgeSets(off.faceStarts, off.faceIndices), edgeSets(off.faceStarts, off.faceIndices, { arena: new Arena(spent, 0), vertexCount: off.vertexCount })]) {
        expect(pairs(got.edges), name).toEqual([...count.keys()].sort());
        expect(pairs(got.boundary), name).toEqual([...count].filter(([, n]) => n === 1).map(([k]) => k).sort());
      }
    }
  });
});

describe('sealed surfaces (what lets the renderer cull the faces turned away)', () => {
  /** The naive rule: every directed edge once, its reverse once, and one piece (a breadth-first walk). */
  function naiveSealed(starts: Uint32Array, idx: Uint32Array): boolean {
    const directed = new Map<string, number>();
    const next = new Map<number, number[]>();
    for (let f = 0; f + 1 < starts.length; f++) {
      for (let i = starts[f]; i < starts[f + 1]; i++) {
        const a = idx[i], b = idx[i + 1 < starts[f + 1] ? i + 1 : starts[f]];
        if (a === b) continue;
        directed.set(`${a},${b}`, (directed.get(`${a},${b}`) ?? 0) + 1);
        (next.get(a) ?? next.set(a, []).get(a)!).push(b);
        (next.get(b) ?? next.set(b, []).get(b)!).push(a);
      }
    }
    for (const [k, n] of directed) {
      const [a, b] = k.split(',');
      if (n !== 1 || directed.get(`${b},${a}`) !== 1) return false;
    }
    const seen = new Set<number>();
    const todo = [next.keys().next().value!];
    while (todo.length) for (const w of next.get(todo.pop()!)!) if (!seen.has(w)) { seen.add(w); todo.push(w); }
    return directed.size > 0 && seen.size === next.size;
  }
  const cube = () => parseOff(readFileSync(join(__dirname, '../../public/models/cube.off')));
  const faces = (lists: number[][]) => {
    const starts = [0];
    for (const l of lists) starts.push(starts[starts.length - 1] + l.length);
    return { starts: Uint32Array.from(starts), idx: Uint32Array.from(lists.flat()) };
  };
  const cubeFaces = () => {
    const c = cube();
    return Array.from({ length: c.faceCount }, (_, f) => Array.from(c.faceIndices.subarray(c.faceStarts[f], c.faceStarts[f + 1])));
  };

  it('the cube: sealed and wound counter-clockwise from outside; reversed, sealed and clockwise', async () => {
    const { edgeSets } = await import('../../src/mesh/edges');
    const { volumeSign } = await import('../../src/mesh/mesh-data');
    const m = prepareMesh(cube());
    expect(m.sealed).toBe(true);
    expect(m.volumeSign).toBe(1);
    const reversed = faces(cubeFaces().map((f) => f.reverse()));
    expect(edgeSets(reversed.starts, reversed.idx).sealed).toBe(true);
    const tri = triangulate(m.positions, reversed.starts, reversed.idx);
    expect(volumeSign(m.positions, tri.indices)).toBe(-1);
    // what the stats tell the panel: the reversed cube is wound inside out, and so is the open box
    // it makes without one face; the cube and the open box wound as the cube is are not
    const text = readFileSync(join(__dirname, '../../public/models/cube.off'), 'utf8');
    const reversedText = text.replace(/^4 (\d+) (\d+) (\d+) (\d+)$/gm, '4 $4 $3 $2 $1');
    expect(reversedText).not.toBe(text);
    expect(m.stats).toMatchObject({ sealed: true, insideOut: false });
    expect(prepareMesh(parseOff(new TextEncoder().encode(reversedText))).stats).toMatchObject({ sealed: true, insideOut: true });
    const openBox = reversedText.replace('8 6 0', '8 5 0').replace('4 3 7 4 0', ''); // its last face left out
    expect(openBox).not.toBe(reversedText.replace('8 6 0', '8 5 0'));
    expect(prepareMesh(parseOff(new TextEncoder().encode(openBox))).stats).toMatchObject({ sealed: false, flippedEdges: 0, insideOut: true });
    const openRightBox = text.replace('8 6 0', '8 5 0').replace('4 0 4 7 3', '');
    expect(openRightBox).not.toBe(text.replace('8 6 0', '8 5 0'));
    expect(prepareMesh(parseOff(new TextEncoder().encode(openRightBox))).stats).toMatchObject({ sealed: false, flippedEdges: 0, insideOut: false });
  });

  it('not sealed: one face flipped, one face missing, two separate cubes, a lone triangle', async () => {
    const { edgeSets } = await import('../../src/mesh/edges');
    const flipped = cubeFaces();
    flipped[2].reverse();
    const open = cubeFaces().slice(1);
    const two = [...cubeFaces(), ...cubeFaces().map((f) => f.map((v) => v + 8))];
    for (const [name, lists] of [['flipped', flipped], ['open', open], ['two pieces', two], ['triangle', [[0, 1, 2]]]] as const) {
      const { starts, idx } = faces(lists as number[][]);
      expect(edgeSets(starts, idx).sealed, name).toBe(false);
      expect(naiveSealed(starts, idx), name).toBe(false);
    }
  });

  it('flipped edges (faces wound against their neighbours): as a naive count finds them, on built cases and every corpus mesh', async () => {
    const { edgeSets } = await import('../../src/mesh/edges');
    /** Undirected edges whose first two uses, in face order, run the same way. */
    const naiveFlipped = (starts: Uint32Array, idx: Uint32Array) => {
      const first = new Map<string, { back: boolean; uses: number }>();
      let n = 0;
      for (let f = 0; f + 1 < starts.length; f++) {
        for (let i = starts[f]; i < starts[f + 1]; i++) {
          const a = idx[i], b = idx[i + 1 < starts[f + 1] ? i + 1 : starts[f]];
          if (a === b) continue;
          const key = a < b ? `${a},${b}` : `${b},${a}`;
          const e = first.get(key);
          if (!e) first.set(key, { back: a > b, uses: 1 });
          else if (e.uses++ === 1 && e.back === a > b) n++;
        }
      }
      return n;
    };
    const flipped = cubeFaces();
    flipped[2].reverse();
    const two = cubeFaces();
    two[0].reverse();
    two[1].reverse(); // faces 0 and 1 are opposite sides: 8 edges
    for (const [name, lists, want] of [['cube', cubeFaces(), 0], ['inside out', cubeFaces().map((f) => f.reverse()), 0], ['one face flipped', flipped, 4], ['two opposite faces flipped', two, 8]] as const) {
      const { starts, idx } = faces(lists as number[][]);
      expect(edgeSets(starts, idx).flipped, name).toBe(want);
      expect(naiveFlipped(starts, idx), name).toBe(want);
    }
    let some = 0;
    for (const name of readdirSync(join(__dirname, '../../../shared/off/corpus')).filter((n) => n.endsWith('.off'))) {
      let off;
      try {
        off = parseOff(readFileSync(join(__dirname, '../../../shared/off/corpus', name)));
      } catch {
        continue;
      }
      const n = naiveFlipped(off.faceStarts, off.faceIndices);
      expect(prepareMesh(off).stats.flippedEdges, name).toBe(n);
      if (n > 0) some++;
    }
    expect(some).toBeGreaterThan(0); // Geomview's unitcube has a face wound the wrong way
  });

  it('a face a file repeats (the same corners, the same way round, from any corner on) is counted as such, not as faces wound opposite ways', async () => {
    const { withoutRepeats } = await import('../../src/mesh/edges');
    const off = (lists: number[][]) => `OFF\n8 ${lists.length} 0\n${[0, 1].flatMap((x) => [0, 1].flatMap((y) => [0, 1].map((z) => `${x} ${y} ${z}`))).join('\n')}\n${lists.map((l) => `${l.length} ${l.join(' ')}`).join('\n')}\n`;
    const c = cubeFaces();
    const rotated = (f: number[], k: number) => [...f.slice(k), ...f.slice(0, k)];
    // face 0 again, from its third corner on; face 3 twice more
    const doubled = [...c, rotated(c[0], 2), c[3], rotated(c[3], 1)];
    expect(prepareMesh(parseOff(off(doubled))).stats).toMatchObject({ repeatedFaces: 3, flippedEdges: 0 });
    const r = withoutRepeats(faces(doubled).starts, faces(doubled).idx);
    expect(r.repeated).toBe(3);
    expect(Array.from(r.faceStarts)).toEqual(Array.from(faces(c).starts));
    expect(Array.from(r.faceIndices)).toEqual(c.flat());
    // a face and its reverse are no repeat (a sheet's two sides): its edges run opposite ways
    expect(withoutRepeats(...Object.values(faces([c[0], [...c[0]].reverse()])) as [Uint32Array, Uint32Array]).repeated).toBe(0);
    // a repeat beside a face really wound the wrong way: that one's 4 edges are still counted
    const flipped = cubeFaces();
    flipped[2].reverse();
    expect(prepareMesh(parseOff(off([...flipped, rotated(flipped[5], 3)]))).stats).toMatchObject({ repeatedFaces: 1, flippedEdges: 4 });
    // the same corners in another order are another face
    expect(withoutRepeats(...Object.values(faces([[0, 1, 2, 3], [0, 2, 1, 3]])) as [Uint32Array, Uint32Array]).repeated).toBe(0);
    expect(prepareMesh(cube()).stats.repeatedFaces).toBe(0);
    // a degenerate polygon with its smallest corner twice, repeated from each of its corners on
    // (and once the other way round, and once with other corners between, neither a repeat)
    const pinched = [0, 5, 0, 7, 3];
    const repeats = [1, 2, 3, 4].map((k) => rotated(pinched, k));
    const count = (lists: number[][]) => withoutRepeats(...(Object.values(faces(lists)) as [Uint32Array, Uint32Array])).repeated;
    expect(count([pinched, ...repeats])).toBe(4);
    expect(count([...repeats, pinched])).toBe(4);
    expect(count([pinched, [...pinched].reverse(), [0, 7, 0, 5, 3]])).toBe(0);
  });

  it('every corpus mesh and sample model: the same verdict as the naive rule', async () => {
    const { edgeSets } = await import('../../src/mesh/edges');
    const dirs = [join(__dirname, '../../../shared/off/corpus'), join(__dirname, '../../public/models')];
    let sealed = 0, checked = 0;
    for (const dir of dirs) {
      for (const name of readdirSync(dir).filter((n) => n.endsWith('.off'))) {
        let off;
        try {
          off = parseOff(readFileSync(join(dir, name)));
        } catch {
          continue; // the corpus keeps broken files too
        }
        if (off.faceCount === 0) continue;
        // told early (before the edge lists are built), through the worker's path too: the same verdict
        const told: boolean[] = [];
        const got = edgeSets(off.faceStarts, off.faceIndices, { onSealed: (v) => told.push(v) }).sealed;
        expect(got, name).toBe(naiveSealed(off.faceStarts, off.faceIndices));
        expect(told, name).toEqual([got]);
        const early: boolean[] = [];
        expect(findEdges(copyFaces(facesOf(off)), (v) => early.push(v)).sealed, name).toBe(got);
        expect(early, name).toEqual([got]);
        checked++;
        if (got) sealed++;
      }
    }
    expect(checked).toBeGreaterThan(10);
    expect(sealed).toBeGreaterThan(2); // both verdicts occur
    expect(sealed).toBeLessThan(checked);
  });
});

describe('open surfaces wound inside out (what tells the panel why one looks dark)', () => {
  const load = (text: string | Buffer) => prepareMesh(parseOff(typeof text === 'string' ? new TextEncoder().encode(text) : new Uint8Array(text)));
  const cubeText = readFileSync(join(__dirname, '../../public/models/cube.off'), 'utf8');

  it('the winding number: each face of the cube subtends a sixth of the sphere from its centre (4·asin(a²/(a²+4d²)) for a square), the cube 1 inside, 0 outside, −1 reversed', () => {
    const m = load(cubeText);
    const face = m.indices.subarray(0, 6); // the first quad's two triangles
    expect(windingNumber(m.positions, face, [0, 0, 0])).toBeCloseTo((4 * Math.asin(4 / 8)) / (4 * Math.PI), 9);
    // seen from farther along its axis (d = 3 from the face at z = −1): smaller, by the same formula
    expect(Math.abs(windingNumber(m.positions, face, [0, 0, 2]))).toBeCloseTo((4 * Math.asin(4 / (4 + 36))) / (4 * Math.PI), 9);
    expect(windingNumber(m.positions, m.indices, [0.3, -0.2, 0.5])).toBeCloseTo(1, 9);
    expect(windingNumber(m.positions, m.indices, [3, 0.5, 0])).toBeCloseTo(0, 9);
    const reversed = load(cubeText.replace(/^4 (\d+) (\d+) (\d+) (\d+)$/gm, '4 $4 $3 $2 $1'));
    expect(windingNumber(reversed.positions, reversed.indices, [0.3, -0.2, 0.5])).toBeCloseTo(-1, 9);
  });

  it('a sheet is never taken for one, wound either way; a bowl is when its faces turn into it, not when they turn out', () => {
    // a 2x2 grid of quads in z = 0, wound counter-clockwise seen from above, and bent up into a bowl
    const grid = (z: (x: number, y: number) => number, reverse: boolean) => {
      const v = [-1, 0, 1].flatMap((y) => [-1, 0, 1].map((x) => `${x} ${y} ${z(x, y)}`));
      const f = [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]].map((q) => (reverse ? [...q].reverse() : q));
      return `OFF\n9 4 0\n${v.join('\n')}\n${f.map((q) => `4 ${q.join(' ')}`).join('\n')}\n`;
    };
    for (const reverse of [false, true]) expect(load(grid(() => 0, reverse)).stats.insideOut).toBe(false);
    const bowl = (x: number, y: number) => 1.5 * (x * x + y * y);
    // wound counter-clockwise from above, its faces turn into the bowl: from below (outside) they
    // are seen from behind. It winds between −1 and −1/2 around its box's centre
    const inward = load(grid(bowl, false));
    const w = windingNumber(inward.positions, inward.indices, inward.center);
    expect(w).toBeLessThan(-0.5);
    expect(w).toBeGreaterThan(-1);
    expect(inward.stats).toMatchObject({ sealed: false, flippedEdges: 0, insideOut: true });
    expect(load(grid(bowl, true)).stats).toMatchObject({ sealed: false, insideOut: false });
  });

  it('of the corpus, Wuson (open, its faces turned inwards) is; the 70k bunny (open, turned outwards) is not', () => {
    const corpus = (f: string) => load(readFileSync(join(__dirname, '../../../shared/off/corpus', f)));
    const wuson = corpus('assimp_Wuson.off');
    expect(wuson.stats).toMatchObject({ sealed: false, flippedEdges: 0, insideOut: true });
    expect(windingNumber(wuson.positions, wuson.indices, wuson.center)).toBeLessThan(-0.9);
    const bunny = corpus('meshlabjs_bunny70k_asc.off');
    expect(bunny.stats).toMatchObject({ sealed: false, insideOut: false });
    expect(windingNumber(bunny.positions, bunny.indices, bunny.center)).toBeGreaterThan(0.9);
  });

  it('above 2^16 triangles every k-th is counted k times: the estimate stays near the whole sum', () => {
    // a finely cut sphere (a latitude-longitude grid of 2^19 triangles), wound inside out, with a cap cut off
    const rings = 512, segs = 512;
    const pos: number[] = [];
    for (let i = 0; i <= rings; i++) {
      const th = (Math.PI * i) / rings;
      for (let j = 0; j < segs; j++) pos.push(Math.sin(th) * Math.cos((2 * Math.PI * j) / segs), Math.cos(th), Math.sin(th) * Math.sin((2 * Math.PI * j) / segs));
    }
    const idx: number[] = [];
    for (let i = 20; i < rings; i++) {
      for (let j = 0; j < segs; j++) {
        const a = i * segs + j, b = i * segs + ((j + 1) % segs), c = a + segs, d = b + segs;
        idx.push(a, d, b, a, c, d); // clockwise seen from outside
      }
    }
    const p = Float32Array.from(pos), ix = Uint32Array.from(idx);
    expect(ix.length / 3).toBeGreaterThan(1 << 18);
    const step = Math.ceil(ix.length / 3 / (1 << 16)) * 3;
    expect(step).toBe(24); // every 8th triangle
    const whole = windingNumber(p, ix, [0, 0, 0]);
    const sampled = windingNumber(p, ix, [0, 0, 0], step);
    expect(whole).toBeLessThan(-0.9);
    expect(Math.abs(sampled - whole)).toBeLessThan(0.01);
    expect(windsInward(p, ix, [0, 0, 0])).toBe(true);
  });
});
