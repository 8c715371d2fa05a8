// AssemblyScript, compiled to WebAssembly by scripts/build-kernels.mjs into edges.wasm.ts (see ../edges-kernel.ts):
// edgeSets (../edges.ts) up to its sealed verdict, for a list of triangles: the same counting sort,
// the same buckets in the same order, the same counts, the same union-find. Each pass works on a
// range, so that the caller can call it often enough for V8's optimised code to take over.
//
// Memory, at addresses the caller gives: the triangles (3 uint32 each), and the scratch arrays
// of edgeSets (start, fill, other, uses, firstBack, parent).

let gSealed = true;
let gCount: u32 = 0;
let gFlipped: u32 = 0;
let gOverused: u32 = 0;

export function reset(faces: u32): void {
  gSealed = faces > 0;
  gCount = 0;
  gFlipped = 0;
  gOverused = 0;
}
export function sealed(): bool { return gSealed; }
export function count(): u32 { return gCount; }
export function flipped(): u32 { return gFlipped; }
export function overused(): u32 { return gOverused; }

/** Pass 1 over triangles [from, to): each side counted at its smaller vertex (start[v + 1]). */
export function countSides(t: u32, start: u32, from: u32, to: u32): void {
  for (let i = from; i < to; i++) {
    const q = t + i * 12;
    const a = load<u32>(q), b = load<u32>(q, 4), c = load<u32>(q, 8);
    side1(start, a, b);
    side1(start, b, c);
    side1(start, c, a);
  }
}

@inline function side1(start: u32, a: u32, b: u32): void {
  if (a != b) {
    const at = start + ((a < b ? a : b) + 1) * 4;
    store<u32>(at, load<u32>(at) + 1);
  }
}

/** The running sum over start[from..to]: start[v + 1] += start[v]. */
export function sum(start: u32, from: u32, to: u32): void {
  let prev = load<u32>(start + from * 4);
  for (let v = from; v < to; v++) {
    const at = start + (v + 1) * 4;
    prev += load<u32>(at);
    store<u32>(at, prev);
  }
}

/** Pass 2 over triangles [from, to): each side's larger vertex (times 2, plus 1 where it runs from larger to smaller) into its bucket. */
export function fillBuckets(t: u32, fill: u32, other: u32, from: u32, to: u32): void {
  for (let i = from; i < to; i++) {
    const q = t + i * 12;
    const a = load<u32>(q), b = load<u32>(q, 4), c = load<u32>(q, 8);
    side2(fill, other, a, b);
    side2(fill, other, b, c);
    side2(fill, other, c, a);
  }
}

@inline function side2(fill: u32, other: u32, a: u32, b: u32): void {
  if (a == b) return;
  const small = a < b ? a : b;
  const at = fill + small * 4;
  const k = load<u32>(at);
  store<u32>(at, k + 1);
  store<u32>(other + k * 4, a < b ? b * 2 : a * 2 + 1);
}

/** Pass 3 over vertices [from, to): each bucket deduplicated, its uses and directions counted. */
export function dedupe(start: u32, other: u32, uses: u32, firstBack: u32, from: u32, to: u32): void {
  for (let v = from; v < to; v++) {
    const s = load<u32>(start + v * 4), e = load<u32>(start + (v + 1) * 4);
    let w = s;
    for (let i = s; i < e; i++) {
      const o = load<u32>(other + i * 4);
      const b = o >>> 1;
      const back = <u8>(o & 1);
      let j = s;
      while (j < w && load<u32>(other + j * 4) != b) j++;
      if (j < w) {
        if (load<u8>(uses + j) != 1) {
          gSealed = false;
          gOverused++;
        } else if (load<u8>(firstBack + j) == back) {
          gSealed = false;
          gFlipped++;
        }
        store<u8>(uses + j, 2);
      } else {
        store<u32>(other + w * 4, b);
        store<u8>(uses + w, 1);
        store<u8>(firstBack + w, back);
        w++;
      }
    }
    gCount += w - s;
    for (let i = w; i < e; i++) store<u8>(uses + i, 0);
  }
}

/** How many of uses[from..to) are 1 (boundary edges). */
export function boundaryCount(uses: u32, from: u32, to: u32): u32 {
  let nb: u32 = 0;
  for (let i = from; i < to; i++) if (load<u8>(uses + i) == 1) nb++;
  return nb;
}

/** connected's root: path halving (parent[v] = parent[parent[v]] on the way). */
@inline function root(parent: u32, v: i32): i32 {
  let p = load<i32>(parent + <u32>v * 4);
  while (p != v) {
    const gp = load<i32>(parent + <u32>p * 4);
    store<i32>(parent + <u32>v * 4, gp);
    v = gp;
    p = load<i32>(parent + <u32>v * 4);
  }
  return v;
}

/** connected's union-find over the edges of vertices [from, to) (parent: nv int32, -1 before the first call). */
export function unite(start: u32, other: u32, uses: u32, parent: u32, from: u32, to: u32): void {
  for (let a = <i32>from; a < <i32>to; a++) {
    const s = load<u32>(start + <u32>a * 4), e = load<u32>(start + <u32>(a + 1) * 4);
    for (let i = s; i < e; i++) {
      if (load<u8>(uses + i) == 0) continue;
      const b = <i32>load<u32>(other + i * 4);
      if (load<i32>(parent + <u32>a * 4) < 0) store<i32>(parent + <u32>a * 4, a);
      if (load<i32>(parent + <u32>b * 4) < 0) store<i32>(parent + <u32>b * 4, b);
      const ra = root(parent, a), rb = root(parent, b);
      if (ra != rb) store<i32>(parent + <u32>(ra < rb ? rb : ra) * 4, ra < rb ? ra : rb);
    }
  }
}

/** How many of parent[from..to) are roots. */
export function roots(parent: u32, from: u32, to: u32): u32 {
  let n: u32 = 0;
  for (let v = <i32>from; v < <i32>to; v++) if (load<i32>(parent + <u32>v * 4) == v) n++;
  return n;
}
