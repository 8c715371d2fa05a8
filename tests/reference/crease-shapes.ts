/**
 * A closed prism of n sides, radius 1, from y = −1 to 1: its side as triangles (two a face, wound
 * counter-clockwise seen from outside), its caps as n-gons. With its crease-angle mesh worked out
 * by hand, for the tests: every side corner's normal is radial (each vertex is shared by two side
 * faces of equal angle there) and every cap corner's ±y.
 */
export function prismOff(n: number): string {
  const lines = ['OFF', `${2 * n} ${2 * n + 2} 0`];
  for (const y of [-1, 1]) for (let i = 0; i < n; i++) lines.push(`${Math.cos((2 * Math.PI * i) / n)} ${y} ${Math.sin((2 * Math.PI * i) / n)}`);
  const b = (i: number) => i % n, t = (i: number) => n + (i % n);
  for (let i = 0; i < n; i++) lines.push(`3 ${b(i)} ${t(i)} ${t(i + 1)}`, `3 ${b(i)} ${t(i + 1)} ${b(i + 1)}`);
  lines.push(`${n} ${Array.from({ length: n }, (_, i) => b(i)).join(' ')}`); // −y
  lines.push(`${n} ${Array.from({ length: n }, (_, i) => t(n - 1 - i)).join(' ')}`); // +y
  return lines.join('\n') + '\n';
}

/** The crease-angle normal, by hand, at a corner (a vertex at `point`) of a face of the prism whose normal is `face`: radial on the side, the cap's own on a cap. */
export function prismNormal(point: ArrayLike<number>, face: ArrayLike<number>): [number, number, number] {
  if (Math.abs(face[1]) > 0.5) return [0, Math.sign(face[1]), 0];
  const r = Math.hypot(point[0], point[2]);
  return [point[0] / r, 0, point[2] / r];
}

/**
 * The prism as a crease angle between 360/n and 90 degrees should draw it, built by hand: the side's
 * vertices with radial normals, each cap with vertices of its own (a fan of triangles), its normal ±y.
 */
export function prismCreased(n: number): { positions: Float32Array; normals: Float32Array; indices: Uint32Array } {
  const pos: number[] = [], nor: number[] = [], idx: number[] = [];
  const ring = (y: number, normal: (x: number, z: number) => number[]) => {
    const first = pos.length / 3;
    for (let i = 0; i < n; i++) {
      const x = Math.cos((2 * Math.PI * i) / n), z = Math.sin((2 * Math.PI * i) / n);
      pos.push(x, y, z);
      nor.push(...normal(x, z));
    }
    return first;
  };
  const b = ring(-1, (x, z) => [x, 0, z]), t = ring(1, (x, z) => [x, 0, z]);
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    idx.push(b + i, t + i, t + j, b + i, t + j, b + j);
  }
  const bottom = ring(-1, () => [0, -1, 0]), top = ring(1, () => [0, 1, 0]);
  for (let i = 1; i + 1 < n; i++) idx.push(bottom, bottom + i, bottom + i + 1, top, top + i + 1, top + i);
  return { positions: new Float32Array(pos), normals: new Float32Array(nor), indices: new Uint32Array(idx) };
}

/**
 * The cube [−1, 1]³ as an n×n grid of quads a side, its vertices shared along its edges (so its
 * smooth normals lean there): 12n² triangles, wound counter-clockwise seen from outside.
 */
export function latticeCubeOff(n: number): string {
  const ids = new Map<string, number>();
  const points: string[] = [];
  const id = (p: number[]) => {
    const key = p.join(',');
    let i = ids.get(key);
    if (i === undefined) {
      ids.set(key, (i = points.length));
      points.push(p.map((g) => (2 * g) / n - 1).join(' '));
    }
    return i;
  };
  const faces: string[] = [];
  // the axis d at side s, and the two along it whose cross product is +d
  for (const [d, u, v] of [[0, 1, 2], [1, 2, 0], [2, 0, 1]]) {
    for (const s of [0, n]) {
      const at = (a: number, b: number) => {
        const p = [0, 0, 0];
        p[d] = s; p[u] = a; p[v] = b;
        return id(p);
      };
      for (let a = 0; a < n; a++) {
        for (let b = 0; b < n; b++) {
          const q = [at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)];
          faces.push(`4 ${(s === n ? q : q.reverse()).join(' ')}`);
        }
      }
    }
  }
  return ['OFF', `${points.length} ${faces.length} 0`, ...points, ...faces].join('\n') + '\n';
}
