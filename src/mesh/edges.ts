/**
 * The unique edges of the polygons as in the file (a quad gives its four sides, never the diagonal the
 * triangulation adds), as vertex pairs. Open addressing on (min, max) pairs: no per-edge objects.
 */
export function polygonEdges(faceStarts: Uint32Array, faceIndices: Uint32Array): Uint32Array {
  return edgeSets(faceStarts, faceIndices).edges;
}

/** The unique polygon edges, and among them the boundary edges (used by exactly one polygon). */
export function edgeSets(faceStarts: Uint32Array, faceIndices: Uint32Array): { edges: Uint32Array; boundary: Uint32Array } {
  const total = faceIndices.length;
  let size = 16;
  while (size < total * 2) size *= 2;
  const mask = size - 1;
  const ka = new Int32Array(size).fill(-1);
  const kb = new Int32Array(size);
  const out = new Uint32Array(total * 2);
  const uses = new Uint8Array(total); // per unique edge, saturating at 2
  const slot = new Int32Array(size); // hash slot → unique edge number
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
          slot[h] = count;
          out[count * 2] = a; out[count * 2 + 1] = b;
          uses[count] = 1;
          count++;
          break;
        }
        if (ka[h] === a && kb[h] === b) {
          uses[slot[h]] = 2;
          break;
        }
        h = (h + 1) & mask;
      }
    }
  }
  let nb = 0;
  for (let e = 0; e < count; e++) if (uses[e] === 1) nb++;
  const boundary = new Uint32Array(nb * 2);
  for (let e = 0, k = 0; e < count; e++) {
    if (uses[e] !== 1) continue;
    boundary[k++] = out[e * 2];
    boundary[k++] = out[e * 2 + 1];
  }
  return { edges: out.slice(0, count * 2), boundary };
}

/**
 * For the wireframe drawn inside the surface pass: per triangle, which of its sides are sides of
 * its polygon (bit 0: corner 0→1, bit 1: 1→2, bit 2: 2→0), so a quad's diagonal is never drawn.
 */
export function triangleSideFlags(indices: Uint32Array, triangleFace: Uint32Array, faceStarts: Uint32Array, faceIndices: Uint32Array): Uint8Array {
  const n = indices.length / 3;
  const flags = new Uint8Array(n);
  for (let t = 0; t < n; t++) {
    const f = triangleFace[t];
    const s = faceStarts[f], e = faceStarts[f + 1];
    if (e - s === 3) {
      flags[t] = 7;
      continue;
    }
    let bits = 0;
    for (let k = 0; k < 3; k++) if (adjacent(faceIndices, s, e, indices[t * 3 + k], indices[t * 3 + ((k + 1) % 3)])) bits |= 1 << k;
    flags[t] = bits;
  }
  return flags;
}

/** Whether vertices a and b follow each other (either way) around the polygon s..e. */
function adjacent(ring: Uint32Array, s: number, e: number, a: number, b: number): boolean {
  for (let i = s; i < e; i++) {
    if (ring[i] !== a) continue;
    const next = ring[i + 1 < e ? i + 1 : s];
    const prev = ring[i > s ? i - 1 : e - 1];
    if (next === b || prev === b) return true;
  }
  return false;
}
