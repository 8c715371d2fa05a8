// Benchmark meshes, written once under bench/generated/ (git-ignored): geodesic icospheres with
// exactly 20·n² triangles, coordinates with 6 significant digits, and a torus of quads.
import { createWriteStream, existsSync, mkdirSync, statSync } from 'node:fs';
import { once } from 'node:events';

export const GENERATED = new URL('./generated/', import.meta.url);

const num = (x) => {
  const s = Number(x.toPrecision(6)).toString();
  return s === '-0' ? '0' : s;
};

/** Writes lines through a stream in big chunks (a 150 MB file never sits in one string). */
async function writeOff(path, nv, nf, vertex, face) {
  const out = createWriteStream(path);
  let buf = `OFF\n${nv} ${nf} 0\n`;
  const flush = async () => {
    if (!out.write(buf)) await once(out, 'drain');
    buf = '';
  };
  for (let i = 0; i < nv; i++) {
    buf += vertex(i) + '\n';
    if (buf.length > 1 << 20) await flush();
  }
  for (let f = 0; f < nf; f++) {
    buf += face(f) + '\n';
    if (buf.length > 1 << 20) await flush();
  }
  await flush();
  out.end();
  await once(out, 'finish');
}

const T = (1 + Math.sqrt(5)) / 2;
const ICO_V = [[-1, T, 0], [1, T, 0], [-1, -T, 0], [1, -T, 0], [0, -1, T], [0, 1, T], [0, -1, -T], [0, 1, -T], [T, 0, -1], [T, 0, 1], [-T, 0, -1], [-T, 0, 1]];
const ICO_F = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6],
  [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];

/** Each icosahedron face split into n² triangles; shared vertices on edges and corners merged. */
function geodesic(n) {
  const pos = [];
  const ids = new Map();
  const vid = (key, p) => {
    let i = ids.get(key);
    if (i === undefined) {
      i = pos.length / 3;
      const l = Math.hypot(p[0], p[1], p[2]);
      pos.push(p[0] / l, p[1] / l, p[2] / l);
      ids.set(key, i);
    }
    return i;
  };
  // a key that is the same for a point on a shared edge whichever face asks: the sorted corner
  // pair and the step along the edge, or the face and (i, j) inside it
  const keyOf = (f, i, j) => {
    const [a, b, c] = ICO_F[f];
    const k = n - i - j; // weights: a·k + b·i + c·j, in steps of 1/n
    const w = [[a, k], [b, i], [c, j]].filter(([, s]) => s > 0).sort((x, y) => x[0] - y[0]);
    return w.length === 3 ? `f${f}:${i}:${j}` : w.map(([v, s]) => `${v}:${s}`).join('|');
  };
  const tri = [];
  for (let f = 0; f < 20; f++) {
    const [A, B, C] = ICO_F[f].map((v) => ICO_V[v]);
    const at = (i, j) => {
      const k = n - i - j;
      return vid(keyOf(f, i, j), [0, 1, 2].map((c) => (A[c] * k + B[c] * i + C[c] * j) / n));
    };
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n - i; j++) {
        tri.push(at(i, j), at(i + 1, j), at(i, j + 1));
        if (j < n - i - 1) tri.push(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return { pos, tri };
}

export async function icosphereFile(name, n) {
  const path = new URL(name, GENERATED);
  if (existsSync(path)) return path;
  mkdirSync(GENERATED, { recursive: true });
  const { pos, tri } = geodesic(n);
  await writeOff(path, pos.length / 3, tri.length / 3,
    (i) => `${num(pos[i * 3])} ${num(pos[i * 3 + 1])} ${num(pos[i * 3 + 2])}`,
    (f) => `3 ${tri[f * 3]} ${tri[f * 3 + 1]} ${tri[f * 3 + 2]}`);
  return path;
}

export async function torusFile(name, nu, nv) {
  const path = new URL(name, GENERATED);
  if (existsSync(path)) return path;
  mkdirSync(GENERATED, { recursive: true });
  const R = 1, r = 0.4;
  await writeOff(path, nu * nv, nu * nv,
    (k) => {
      const u = (Math.floor(k / nv) / nu) * 2 * Math.PI, w = ((k % nv) / nv) * 2 * Math.PI;
      return `${num((R + r * Math.cos(w)) * Math.cos(u))} ${num((R + r * Math.cos(w)) * Math.sin(u))} ${num(r * Math.sin(w))}`;
    },
    (k) => {
      const i = Math.floor(k / nv), j = k % nv;
      const a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + ((j + 1) % nv), d = i * nv + ((j + 1) % nv);
      return `4 ${a} ${b} ${c} ${d}`;
    });
  return path;
}

export async function generateAll() {
  const files = {
    ico100k: await icosphereFile('ico-100k.off', 71), // 100,820 triangles
    ico1m: await icosphereFile('ico-1m.off', 224), // 1,003,520 triangles
    ico4m: await icosphereFile('ico-4m.off', 447), // 3,996,180 triangles
    torus1m: await torusFile('torus-1m-quads.off', 1000, 1000), // 1,000,000 quads
  };
  for (const [k, p] of Object.entries(files)) console.log(`  ${k}: ${(statSync(p).size / 1e6).toFixed(1)} MB`);
  return files;
}
