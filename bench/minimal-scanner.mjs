// The reference for the parser target: a minimal byte scanner for triangle-only OFF (no comments,
// colours, polygons or checks), the practical limit of JavaScript on this input.
export function minimalScan(bytes) {
  let p = 0;
  const n = bytes.length;
  const skip = () => {
    while (p < n && bytes[p] <= 32) p++;
  };
  const int = () => {
    skip();
    let v = 0;
    while (p < n && bytes[p] > 32) v = v * 10 + (bytes[p++] - 48);
    return v;
  };
  const float = () => {
    skip();
    let neg = false;
    if (bytes[p] === 45) { neg = true; p++; }
    let m = 0, e = 0, c;
    while (p < n && (c = bytes[p]) > 47 && c < 58) { m = m * 10 + c - 48; p++; }
    if (bytes[p] === 46) {
      p++;
      while (p < n && (c = bytes[p]) > 47 && c < 58) { m = m * 10 + c - 48; e--; p++; }
    }
    if (bytes[p] === 101 || bytes[p] === 69) {
      p++;
      let es = 1, ev = 0;
      if (bytes[p] === 45) { es = -1; p++; } else if (bytes[p] === 43) p++;
      while (p < n && (c = bytes[p]) > 47 && c < 58) { ev = ev * 10 + c - 48; p++; }
      e += es * ev;
    }
    const v = e < 0 ? m / 10 ** -e : m * 10 ** e;
    return neg ? -v : v;
  };
  skip();
  p += 3; // OFF
  const nv = int(), nf = int();
  int();
  const positions = new Float32Array(nv * 3);
  for (let i = 0; i < nv * 3; i++) positions[i] = float();
  const indices = new Uint32Array(nf * 3);
  for (let f = 0; f < nf; f++) {
    int();
    indices[f * 3] = int();
    indices[f * 3 + 1] = int();
    indices[f * 3 + 2] = int();
  }
  return { positions, indices };
}

/** The naive reader many tutorials show: split the text on whitespace, parseFloat each token. */
export function splitParse(bytes) {
  const t = new TextDecoder().decode(bytes).split(/\s+/).filter(Boolean);
  let k = 1;
  const nv = parseInt(t[k++]), nf = parseInt(t[k++]);
  k++;
  const positions = new Float32Array(nv * 3);
  for (let i = 0; i < nv * 3; i++) positions[i] = parseFloat(t[k++]);
  const indices = new Uint32Array(nf * 3);
  for (let f = 0; f < nf; f++) {
    k++;
    for (let c = 0; c < 3; c++) indices[f * 3 + c] = parseInt(t[k++]);
  }
  return { positions, indices };
}
