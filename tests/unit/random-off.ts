// Random OFF files, and a closed mesh, for the tests that hold two ways of computing the same
// thing to the same output (the fast paths, the WebAssembly kernels): the same every run.

/** A little generator of the same numbers every run. */
export function lcg(seed: number): () => number {
  let x = seed >>> 0;
  return () => ((x = (Math.imul(x, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/** A coordinate in one of the ways files write them, plain or not. */
export function coordinate(r: () => number, clean: boolean): string {
  const forms = [
    () => String(Math.round((r() - 0.5) * 2000) / 1000),
    () => (r() - 0.5).toFixed(6),
    () => (r() * 100).toPrecision(15),
    () => (r() * 100).toPrecision(17), // 17 significant digits: the general path's parseFloat
    () => `-${(r() * 10).toFixed(3)}`,
    () => `+${(r() * 10).toFixed(2)}`,
    () => `${Math.floor(r() * 10)}.`, // "5."
    () => `.${Math.floor(r() * 1000)}`, // ".25"
    () => `-.${Math.floor(r() * 1000)}`,
    () => `00${Math.floor(r() * 100)}`, // leading zeros
    () => '-0',
    () => `0.${'0'.repeat(Math.floor(r() * 26))}${1 + Math.floor(r() * 9)}`, // scales beyond 1e-22
    () => `${1 + Math.floor(r() * 9)}${'0'.repeat(Math.floor(r() * 20))}`, // beyond 15 digits
    () => (r() * 1e6).toExponential(4), // an exponent: the general path's
    () => `${(r() * 10).toFixed(1)}E+2`,
    () => 'nan',
  ];
  const broken = [
    () => `${Math.floor(r() * 10)}-${Math.floor(r() * 10)}`, // two numbers run together: no number
    () => '0.5.5',
  ];
  const all = clean ? forms : [...forms, ...broken];
  return all[Math.floor(r() * all.length)]();
}

export const SPACES = [' ', ' ', ' ', '  ', '\t', ' \t ', '\v', '\f'];
export const BREAKS = ['\n', '\n', '\n', '\r\n', '\r'];

/** A random OFF file whose records are mostly plain, with some of every other kind. */
export function randomFile(seed: number): string {
  const r = lcg(seed);
  const pick = <T,>(a: T[]): T => a[Math.floor(r() * a.length)];
  const nv = 4 + Math.floor(r() * 12);
  const nf = 1 + Math.floor(r() * 10);
  const br = pick(BREAKS);
  // half the files hold nothing that makes them an error
  const clean = r() < 0.5;
  // the header, and how many numbers its records hold before any colour
  const [head, need, colour] = pick<[string, number, boolean]>([['OFF', 3, false], ['OFF', 3, false], ['COFF', 3, true], ['NOFF', 6, false], ['CNOFF', 6, true], ['4OFF', 4, false], ['STOFF', 5, false]]);
  // most files write every record alike: with C, 4 colour numbers or 3; without, none (or 3, a colour the header does not say)
  const usual = need + (colour ? pick([4, 3]) : pick([0, 0, 0, 3]));
  let text = `${head}${br}${nv} ${nf} 0${br}`;
  for (let i = 0; i < nv; i++) {
    const n = r() < 0.9 ? usual : clean ? pick([need + 3, need + 4]) : pick([2, usual - 1, usual + 1, need + 4, 12]);
    const nums = Array.from({ length: n }, (_, k) => (r() < 0.85 ? (k >= need && r() < 0.5 ? String(Math.floor(r() * 256)) : String(Math.round((r() - 0.5) * 1e4) / 1e3)) : coordinate(r, clean)));
    text += (r() < 0.2 ? pick(SPACES) : '') + nums.join(pick(SPACES)) + (r() < 0.2 ? pick(SPACES) : '') + (r() < 0.1 ? br + '  ' : '') + pick(BREAKS);
  }
  // face colours: on most faces of some files, on a few of others, of the kinds files write
  const colourRate = pick([0, 0, 0.1, 0.9]);
  const byte = () => Math.floor(r() * 256);
  const unit = () => (r() < 0.1 ? 1 : Math.round(r() * 1000) / 1000);
  const faceColours = [
    () => `${byte()} ${byte()} ${byte()}`,
    () => `${unit()} ${unit()} ${unit()} ${unit()}`,
    () => `${byte()} ${byte()} ${byte()} ${byte()}`,
    () => String(Math.floor(r() * 160)), // a colormap index, some beyond Geomview's 148
    () => `${unit()}`,
    () => `${(r() * 3).toFixed(2)} ${unit()} ${byte()}`, // floats over 1 beside integers: clamped, not divided by 255
    () => `${Math.floor(r() * 148)}.0`, // a colormap index written as a float: not an index
    () => `${byte()} ${byte()}`, // 2: not a colour
    () => `${unit()} ${unit()} ${unit()} ${unit()} ${unit()}`, // 5: not one either
    () => (clean ? `${unit()} ${unit()} ${unit()}` : `${unit()} nan 0.5`),
  ];
  for (let f = 0; f < nf; f++) {
    const k = r() < 0.85 ? 3 : pick([1, 2, 4, 5, 40]);
    const idx = Array.from({ length: k }, () => String(clean || r() < 0.97 ? Math.floor(r() * nv) : pick([nv, nv + 3, -1, 1.5, '0x1', '+2', '007'])));
    let line = `${r() < 0.05 ? '0' : ''}${k}${pick(SPACES)}${idx.join(pick(SPACES))}`;
    if (r() < colourRate) line += ` ${pick(faceColours)()}`;
    if (r() < 0.05) line = line.replace(' ', br); // a face split over two lines
    text += line + (r() < 0.2 ? pick(SPACES) : '') + pick(BREAKS);
  }
  if (r() < 0.2) text = text.replace(/\s+$/, ''); // no break after the last face
  return text;
}

/** A subdivided octahedron (closed, wound outwards), its faces as lists of three. */
export function sphereFaces(levels: number): { v: number[][]; faces: number[][] } {
  const v: number[][] = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  let faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
  const mid = new Map<string, number>();
  const at = (a: number, b: number) => {
    const key = a < b ? `${a},${b}` : `${b},${a}`;
    let m = mid.get(key);
    if (m === undefined) {
      const p = v[a].map((x, i) => (x + v[b][i]) / 2);
      const l = Math.hypot(...p);
      mid.set(key, (m = v.push(p.map((x) => x / l)) - 1));
    }
    return m;
  };
  for (let level = 0; level < levels; level++) faces = faces.flatMap(([a, b, c]) => { const ab = at(a, b), bc = at(b, c), ca = at(c, a); return [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]; });
  return { v, faces };
}

/** An OFF file of these vertices and triangles, 6 decimals a coordinate. */
export function triangleOff(v: number[][], faces: number[][]): string {
  return `OFF\n${v.length} ${faces.length} 0\n${v.map((p) => p.map((x) => x.toFixed(6)).join(' ')).join('\n')}\n${faces.map((f) => `3 ${f.join(' ')}`).join('\n')}\n`;
}
