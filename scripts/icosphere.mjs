/** Icosphere generator shared by the bundled models and the benchmark (subdivided icosahedron, unit radius). */
export function icosphere(level) {
  const t = (1 + Math.sqrt(5)) / 2;
  let v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
    [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]].map(norm);
  let f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6],
    [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];
  for (let l = 0; l < level; l++) {
    const cache = new Map();
    const mid = (a, b) => {
      const k = a < b ? a * 1e7 + b : b * 1e7 + a;
      let i = cache.get(k);
      if (i === undefined) {
        i = v.length;
        v.push(norm([(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2]));
        cache.set(k, i);
      }
      return i;
    };
    const nf = [];
    for (const [a, b, c] of f) {
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      nf.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    f = nf;
  }
  return { v, f };
}

function norm(p) {
  const l = Math.hypot(p[0], p[1], p[2]);
  return [p[0] / l, p[1] / l, p[2] / l];
}

/** Six significant digits, as the reference 1M-triangle file of the performance issue. */
export const num = (x) => {
  const s = Number(x.toPrecision(6)).toString();
  return s === '-0' ? '0' : s;
};

export function toOff({ v, f }, { header = 'OFF', vertexExtra, faceExtra, comment } = {}) {
  const out = [];
  if (comment) out.push(`# ${comment}`);
  out.push(header, `${v.length} ${f.length} 0`);
  v.forEach((p, i) => out.push(p.map(num).join(' ') + (vertexExtra ? ' ' + vertexExtra(p, i) : '')));
  f.forEach((face, i) => out.push(`${face.length} ${face.join(' ')}` + (faceExtra ? ' ' + faceExtra(face, i) : '')));
  return out.join('\n') + '\n';
}
