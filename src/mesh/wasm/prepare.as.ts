// AssemblyScript, compiled to WebAssembly by scripts/build-kernels.mjs into prepare.wasm.ts (see ../prepare-kernel.ts):
// the loops of a triangle mesh's preparation that the first frame waits for, computed as
// vertexNormals (its triangle path), normalizeAll, packAndQuantizeNormals and volumeSign compute
// them: the same float64 arithmetic on the same float32 values, in the same order, so the same
// bits (tests/unit/prepare-kernel.test.ts holds them to it). Each works on a range, so that the
// caller can call it often enough for V8's optimised code to take over (it replaces a function's
// code only between calls).
//
// Memory: positions (3 float32 a vertex), triangles (3 uint32 each), normals (3 float32 a vertex,
// zero before the first call of sumNormals), packed normals (1 int32 a vertex), the runs' bounds
// (8 float64 a run of triangles) and a run's normals, at addresses the caller gives.

/** The first nonzero triangle normal's 1 / length, which every normal is scaled by (see vertexNormals); 0 until one is found. */
let gScale: f64 = 0;

export function reset(): void {
  gScale = 0;
}

/**
 * Adds the normals of triangles [from, to) to their corners; returns how many had none (zero area).
 * Beside them, the bounds of each run of `size` triangles (../clusters.ts; the arithmetic of
 * tests/reference/cluster-bounds.ts, in the same order) to out + run · 64, 8 float64 a run; `scratch`: room for a
 * run's normals (size · 24 bytes). `from` is a multiple of `size`, and `to` too but at the end.
 */
export function sumNormals(p: u32, t: u32, n: u32, out: u32, scratch: u32, size: u32, from: u32, to: u32): u32 {
  let degenerate: u32 = 0;
  for (let i = from; i < to; i++) {
    const q = t + i * 12;
    const ia = load<u32>(q), ib = load<u32>(q, 4), ic = load<u32>(q, 8);
    const a = p + ia * 12, b = p + ib * 12, c = p + ic * 12;
    const ax = <f64>load<f32>(a), ay = <f64>load<f32>(a, 4), az = <f64>load<f32>(a, 8);
    const bx = <f64>load<f32>(b), by = <f64>load<f32>(b, 4), bz = <f64>load<f32>(b, 8);
    const cx = <f64>load<f32>(c), cy = <f64>load<f32>(c, 4), cz = <f64>load<f32>(c, 8);
    const ux = bx - ax, uy = by - ay, uz = bz - az;
    const vx = cx - ax, vy = cy - ay, vz = cz - az;
    let nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const j = (i - from) % size;
    if (j == 0) startRun();
    grow(ax, ay, az);
    grow(bx, by, bz);
    grow(cx, cy, cz);
    const n2 = nx * nx + ny * ny + nz * nz;
    if (!(n2 > 0 && n2 < Infinity)) gRunSent = true;
    gSx += nx;
    gSy += ny;
    gSz += nz;
    const w = scratch + j * 24;
    store<f64>(w, nx);
    store<f64>(w, ny, 8);
    store<f64>(w, nz, 16);
    if (j + 1 == size || i + 1 == to) endRun(out + (i / size) * 64, scratch, j + 1);
    if (nx == 0 && ny == 0 && nz == 0) {
      degenerate++;
      continue;
    }
    if (gScale == 0) gScale = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
    nx *= gScale;
    ny *= gScale;
    nz *= gScale;
    add(n + ia * 12, nx, ny, nz);
    add(n + ib * 12, nx, ny, nz);
    add(n + ic * 12, nx, ny, nz);
  }
  return degenerate;
}

/** The run's sums so far (see sumNormals): its normals, and whether it is always sent. */
let gSx: f64 = 0;
let gSy: f64 = 0;
let gSz: f64 = 0;
let gRunSent = false;

/**
 * A box, lower and upper corners: the run's corners' while sumNormals runs, then the vertices'
 * (bounds in ../mesh-data.ts) from resetBox on, while extend runs.
 */
let gLx: f64 = Infinity;
let gLy: f64 = Infinity;
let gLz: f64 = Infinity;
let gHx: f64 = -Infinity;
let gHy: f64 = -Infinity;
let gHz: f64 = -Infinity;

@inline function emptyBox(): void {
  gLx = gLy = gLz = Infinity;
  gHx = gHy = gHz = -Infinity;
}

/** Grows the box to (x, y, z): `<` and `>`, so a NaN changes nothing. */
@inline function grow(x: f64, y: f64, z: f64): void {
  if (x < gLx) gLx = x;
  if (x > gHx) gHx = x;
  if (y < gLy) gLy = y;
  if (y > gHy) gHy = y;
  if (z < gLz) gLz = z;
  if (z > gHz) gHz = z;
}

@inline function startRun(): void {
  gSx = gSy = gSz = 0;
  emptyBox();
  gRunSent = false;
}

/** The end of a run of `count` triangles (clusterOf in tests/reference/cluster-bounds.ts), whose normals are at `scratch`: its bounds to `o`. */
function endRun(o: u32, scratch: u32, count: u32): void {
  const sl = Math.sqrt(gSx * gSx + gSy * gSy + gSz * gSz);
  if (gRunSent || !(sl > 0 && sl < Infinity)) {
    // ALWAYS_SENT, the rest zero (as the reference leaves them)
    for (let k: u32 = 0; k < 64; k += 8) store<f64>(o + k, k == 24 ? -2 : 0);
    return;
  }
  const sx = gSx / sl, sy = gSy / sl, sz = gSz / sl;
  let q: f64 = 1;
  for (let j: u32 = 0; j < count; j++) {
    const w = scratch + j * 24;
    const nx = load<f64>(w), ny = load<f64>(w, 8), nz = load<f64>(w, 16);
    const d = nx * sx + ny * sy + nz * sz;
    const f = (d * Math.abs(d)) / (nx * nx + ny * ny + nz * nz);
    if (f < q) q = f;
  }
  const dx = gHx - gLx, dy = gHy - gLy, dz = gHz - gLz;
  store<f64>(o, sx);
  store<f64>(o, sy, 8);
  store<f64>(o, sz, 16);
  store<f64>(o, q < 0 ? -Math.sqrt(-q) : Math.sqrt(q), 24);
  store<f64>(o, (gLx + gHx) / 2, 32);
  store<f64>(o, (gLy + gHy) / 2, 40);
  store<f64>(o, (gLz + gHz) / 2, 48);
  store<f64>(o, Math.sqrt(dx * dx + dy * dy + dz * dz) / 2, 56);
}

@inline function add(at: u32, x: f64, y: f64, z: f64): void {
  store<f32>(at, <f32>(<f64>load<f32>(at) + x));
  store<f32>(at, <f32>(<f64>load<f32>(at, 4) + y), 4);
  store<f32>(at, <f32>(<f64>load<f32>(at, 8) + z), 8);
}

/** normalizeAll over vertices [from, to): returns how many were zero (or not finite) and became +Z. */
export function normalize(n: u32, from: u32, to: u32): u32 {
  let zero: u32 = 0;
  for (let i = from; i < to; i++) {
    const q = n + i * 12;
    const x = <f64>load<f32>(q), y = <f64>load<f32>(q, 4), z = <f64>load<f32>(q, 8);
    const l = Math.sqrt(x * x + y * y + z * z);
    if (l > 0 && l < Infinity) {
      store<f32>(q, <f32>(x / l));
      store<f32>(q, <f32>(y / l), 4);
      store<f32>(q, <f32>(z / l), 8);
    } else {
      store<f32>(q, 0);
      store<f32>(q, 0, 4);
      store<f32>(q, 1, 8);
      zero++;
    }
  }
  return zero;
}

/** JavaScript's Math.round of a component times 511 (half up; -0 for -0.5 ≤ x < 0), as snorm in pack-normals.ts. */
@inline function snorm(v: f64): f64 {
  const x = Math.max(-1, Math.min(1, v)) * 511;
  // x holds at most 33 significant bits, so x + 0.5 is exact and its floor is Math.round's
  const r = Math.floor(x + 0.5);
  return r == 0 ? copysign<f64>(0, x) : r;
}

/** packAndQuantizeNormals over vertices [from, to): the words to `out`, the normals snapped to them. */
export function pack(n: u32, out: u32, from: u32, to: u32): void {
  for (let i = from; i < to; i++) {
    const q = n + i * 12;
    const x = snorm(<f64>load<f32>(q)), y = snorm(<f64>load<f32>(q, 4)), z = snorm(<f64>load<f32>(q, 8));
    store<f32>(q, <f32>(x / 511));
    store<f32>(q, <f32>(y / 511), 4);
    store<f32>(q, <f32>(z / 511), 8);
    store<i32>(out + i * 4, (<i32>x & 1023) | ((<i32>y & 1023) << 10) | ((<i32>z & 1023) << 20));
  }
}

/** volumeSign's sum over triangles [from, to), added to `v`. */
export function volume(p: u32, t: u32, from: u32, to: u32, v: f64): f64 {
  for (let i = from; i < to; i++) {
    const q = t + i * 12;
    const a = p + load<u32>(q) * 12, b = p + load<u32>(q, 4) * 12, c = p + load<u32>(q, 8) * 12;
    const ax = <f64>load<f32>(a), ay = <f64>load<f32>(a, 4), az = <f64>load<f32>(a, 8);
    const bx = <f64>load<f32>(b), by = <f64>load<f32>(b, 4), bz = <f64>load<f32>(b, 8);
    const cx = <f64>load<f32>(c), cy = <f64>load<f32>(c, 4), cz = <f64>load<f32>(c, 8);
    v += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  }
  return v;
}

/** bounds's largest squared distance so far (see reach). */
let gR2: f64 = 0;

/** Empties the box (see gLx) for the vertices' bounds: after the last call of sumNormals. */
export function resetBox(): void {
  emptyBox();
  gR2 = 0;
}
export function box(i: u32): f64 {
  return i == 0 ? gLx : i == 1 ? gLy : i == 2 ? gLz : i == 3 ? gHx : i == 4 ? gHy : gHz;
}
export function r2(): f64 {
  return gR2;
}

/** The box of vertices [from, to), as bounds's first loop: `<` and `>` on float32 values (a NaN changes nothing). */
export function extend(p: u32, from: u32, to: u32): void {
  for (let i = from; i < to; i++) {
    const q = p + i * 12;
    grow(<f64>load<f32>(q), <f64>load<f32>(q, 4), <f64>load<f32>(q, 8));
  }
}

/** bounds's second loop over vertices [from, to): the largest squared distance from (cx, cy, cz). */
export function reach(p: u32, from: u32, to: u32, cx: f64, cy: f64, cz: f64): void {
  for (let i = from; i < to; i++) {
    const q = p + i * 12;
    const dx = <f64>load<f32>(q) - cx, dy = <f64>load<f32>(q, 4) - cy, dz = <f64>load<f32>(q, 8) - cz;
    const d = dx * dx + dy * dy + dz * dz;
    if (d > gR2) gR2 = d;
  }
}
