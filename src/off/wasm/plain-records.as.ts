// AssemblyScript, compiled to WebAssembly by scripts/build-kernels.mjs into plain-records.wasm.ts (see ../plain-kernel.ts): the
// fast paths of ../plain-records.ts over many records at once. Each function reads records from a
// byte address for as long as they are plain, and stops at the first one that is not, which the
// TypeScript parser then reads as it reads every record (with its warnings and errors). What it
// reads, it reads as plainNumberLine and plainFaceLine do: the same values from the same
// arithmetic, the same lines counted as Scanner.skip counts them. A test holds the two to the same
// output for random files (tests/unit/plain-kernel.test.ts).
//
// Memory: the file's bytes at the address the caller gives; the records read, at the addresses it
// gives. The globals below are where a call stopped: the scanner's place, read back by the caller.

const POW10: StaticArray<f64> = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];

/** Where the call stopped: the address of the first record it did not read (after Scanner.skip). */
let gPos: u32 = 0;
/** Scanner.line and Scanner.lineStart (an address) there. */
let gLine: u32 = 0;
let gLineStart: u32 = 0;
/** The line of the last record read. */
let gLastLine: u32 = 0;

/** The box of the positions stored so far (their float32 values), as finish (../parse-off.ts) finds it: set by the caller before a call, read after. */
let gLoX: f64 = 0, gLoY: f64 = 0, gLoZ: f64 = 0, gHiX: f64 = 0, gHiY: f64 = 0, gHiZ: f64 = 0;

export function setBox(lx: f64, ly: f64, lz: f64, hx: f64, hy: f64, hz: f64): void {
  gLoX = lx; gLoY = ly; gLoZ = lz; gHiX = hx; gHiY = hy; gHiZ = hz;
}
export function box(i: u32): f64 {
  return i == 0 ? gLoX : i == 1 ? gLoY : i == 2 ? gLoZ : i == 3 ? gHiX : i == 4 ? gHiY : gHiZ;
}

export function stopPos(): u32 { return gPos; }
export function stopLine(): u32 { return gLine; }
export function stopLineStart(): u32 { return gLineStart; }
export function lastLine(): u32 { return gLastLine; }

@inline function isSpace(c: u32): bool {
  return c == 32 || c == 9 || c == 11 || c == 12;
}

/** Scanner.skip from `p`: whitespace, line breaks (counted) and comments. */
function skip(p: u32, n: u32): u32 {
  while (p < n) {
    const c = <u32>load<u8>(p);
    if (isSpace(c)) p++;
    else if (c == 10) {
      p++;
      gLine++;
      gLineStart = p;
    } else if (c == 13) {
      p++;
      if (p < n && load<u8>(p) == 10) p++;
      gLine++;
      gLineStart = p;
    } else if (c == 35) {
      while (p < n) {
        const d = <u32>load<u8>(p);
        if (d == 10 || d == 13) break;
        p++;
      }
    } else break;
  }
  return p;
}

/** The numbers plainLine read. */
let gX: f64 = 0;
let gY: f64 = 0;
let gZ: f64 = 0;

/**
 * plainNumbers (../plain-records.ts) from `p` with max 3, wanting exactly 3: the line's end, its
 * numbers in gX, gY, gZ; 0 where the line is anything else.
 */
function plainLine3(p: u32, n: u32): u32 {
  let k = 0;
  for (;;) {
    while (p < n && isSpace(<u32>load<u8>(p))) p++;
    if (p >= n) break;
    let c = <u32>load<u8>(p);
    if (c == 10 || c == 13) break;
    if (k == 3) return 0;
    let neg = false;
    if (c == 45) {
      neg = true;
      p++;
    } else if (c == 43) p++;
    let mant: f64 = 0;
    let digits = 0;
    let scale = 0;
    let any = false;
    while (p < n) {
      const d = <u32>load<u8>(p) - 48;
      if (d > 9) break;
      any = true;
      if (digits < 17) {
        mant = mant * 10 + <f64>d;
        if (mant != 0) digits++;
      } else scale++;
      p++;
    }
    if (p < n && load<u8>(p) == 46) {
      p++;
      while (p < n) {
        const d = <u32>load<u8>(p) - 48;
        if (d > 9) break;
        any = true;
        if (digits < 17) {
          mant = mant * 10 + <f64>d;
          if (mant != 0) digits++;
          scale--;
        }
        p++;
      }
    }
    if (!any || digits > 15 || scale < -22 || scale > 22) return 0;
    if (p < n) {
      c = <u32>load<u8>(p);
      if (!isSpace(c) && c != 10 && c != 13) return 0;
    }
    let v = scale < 0 ? mant / unchecked(POW10[-scale]) : mant * unchecked(POW10[scale]);
    if (neg) v = -v;
    if (k == 0) gX = v;
    else if (k == 1) gY = v;
    else gZ = v;
    k++;
  }
  return k == 3 ? p : 0;
}

/**
 * Up to `count` vertex lines of exactly three plain numbers from `p` (a record's start, after
 * skip; `line` and `lineStart` the scanner's there), each stored at `out` as float32 of the number
 * less the base (bx, by, bz), as parseAsciiBody stores it, and added to the box. Returns how many it read.
 */
export function vertices(p: u32, n: u32, line: u32, lineStart: u32, count: u32, out: u32, bx: f64, by: f64, bz: f64): u32 {
  gLine = line;
  gLineStart = lineStart;
  let r: u32 = 0;
  while (r < count && p < n) {
    const e = plainLine3(p, n);
    if (e == 0) break;
    const x = <f64><f32>(gX - bx), y = <f64><f32>(gY - by), z = <f64><f32>(gZ - bz);
    store<f32>(out, <f32>x);
    store<f32>(out, <f32>y, 4);
    store<f32>(out, <f32>z, 8);
    if (x < gLoX) gLoX = x;
    if (x > gHiX) gHiX = x;
    if (y < gLoY) gLoY = y;
    if (y > gHiY) gHiY = y;
    if (z < gLoZ) gLoZ = z;
    if (z > gHiZ) gHiZ = z;
    out += 12;
    gLastLine = gLine;
    r++;
    p = skip(e, n);
  }
  gPos = p;
  return r;
}

/**
 * Up to `count` face lines as plainFaceLine reads them, without a colour: a corner count of 3 to
 * 32, that many indices below `nv` (plain digits, at most 10), spaces, then the line's end. The
 * indices go to `indices` one after another, the running total of corners (from `len`) to
 * `starts`, one u32 a face; at most `room` indices. Returns how many faces it read.
 */
export function faces(p: u32, n: u32, line: u32, lineStart: u32, count: u32, nv: u32, indices: u32, room: u32, starts: u32, len: u32): u32 {
  gLine = line;
  gLineStart = lineStart;
  let r: u32 = 0;
  let used: u32 = 0;
  while (r < count && p < n && used + 32 <= room) {
    let q = p;
    let corners: u32 = 0;
    let k: u32 = 0;
    let ok = true;
    for (;;) {
      let v: u64 = 0;
      const start = q;
      while (q < n) {
        const d = <u32>load<u8>(q) - 48;
        if (d > 9) break;
        v = v * 10 + <u64>d;
        q++;
      }
      if (q == start || q - start > 10) {
        ok = false;
        break;
      }
      if (q < n) {
        const c = <u32>load<u8>(q);
        if (!isSpace(c) && c != 10 && c != 13) {
          ok = false;
          break;
        }
      }
      if (corners == 0) {
        if (v < 3 || v > 32) {
          ok = false;
          break;
        }
        corners = <u32>v;
      } else {
        if (v >= <u64>nv) {
          ok = false;
          break;
        }
        store<u32>(indices + ((used + k) << 2), <u32>v);
        k++;
        if (k == corners) break;
      }
      while (q < n && isSpace(<u32>load<u8>(q))) q++;
    }
    if (!ok) break;
    while (q < n && isSpace(<u32>load<u8>(q))) q++;
    // a colour (or anything else) after the indices: the TypeScript path's
    if (q < n && load<u8>(q) != 10 && load<u8>(q) != 13) break;
    used += corners;
    store<u32>(starts + (r << 2), len + used);
    gLastLine = gLine;
    r++;
    p = skip(q, n);
  }
  gPos = p;
  return r;
}
