/**
 * The unique edges of the polygons as in the file (a quad gives its four sides, never the diagonal the
 * triangulation adds), as vertex pairs. Open addressing on (min, max) pairs: no per-edge objects.
 */
export function polygonEdges(faceStarts: Uint32Array, faceIndices: Uint32Array): Uint32Array {
  const total = faceIndices.length;
  let size = 16;
  while (size < total * 2) size *= 2;
  const mask = size - 1;
  const ka = new Int32Array(size).fill(-1);
  const kb = new Int32Array(size);
  const out = new Uint32Array(total * 2);
  let count = 0;
  for (let f = 0; f + 1 < faceStarts.length; f++) {
    const s = faceStarts[f], e = faceStarts[f + 1];
    for (let i = s; i < e; i++) {
      let a = faceIndices[i], b = faceIndices[i + 1 < e ? i + 1 : s];
      if (a === b) continue;
      if (a > b) { const t = a; a = b; b = t; }
      let h = (Math.imul(a, 0x9e3779b1) ^ Math.imul(b, 0x85ebca77)) & mask;
      for (;;) {
        if (ka[h] === -1) {
          ka[h] = a; kb[h] = b;
          out[count * 2] = a; out[count * 2 + 1] = b;
          count++;
          break;
        }
        if (ka[h] === a && kb[h] === b) break;
        h = (h + 1) & mask;
      }
    }
  }
  return out.slice(0, count * 2);
}
