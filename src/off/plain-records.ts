import { isSpace, POW10, type Scanner } from './scanner';

/**
 * Fast paths for the records nearly every large file is made of: a vertex line of plain numbers
 * (`-0.5 1.25 3`) and a face line of plain indices (`3 10 11 12`). Each reads one whole line from
 * the scanner's position with nothing but local variables, and gives up at anything else (an
 * exponent, a comment, a colour, a record that goes on to the next line, a long number): it then
 * leaves the scanner as it was, and the general path (Scanner.readLine, readNumber) reads the same
 * record, with its warnings and errors. What a fast path reads, it reads as the general path
 * does: the same values (the same arithmetic, see Scanner.readNumber) and the same end, the line's
 * break, which it leaves for the next skip().
 *
 * Why: the general path keeps its place and the last token's line, column and kind in the
 * scanner's fields, for its messages, and stores them for every number. The V8 of Chromium 156
 * (and of Node 26) no longer inlines that reader into the record loops: a million-triangle file
 * took 1.4–2.1x the minimal scanner's time there, 0.9–1.1x on Node 20's V8 (bench/RESULTS.md,
 * the twenty-sixth session).
 */

/** Whether the parser takes the fast paths: tests turn them off to read the same bytes by the general path alone. */
export const plainRecords = { enabled: true };

/**
 * Reads the line at the scanner's position when it holds exactly `count` plain decimal numbers
 * (an optional sign, digits, an optional point and digits; at most 15 significant digits, no
 * exponent) and nothing else, into `out`. True when it did: the scanner then stands at the line's
 * end, with `tokLine` on this line and `lineFloat` set where a number had a point; false, with
 * the scanner untouched, for any other line.
 */
export function plainNumberLine(s: Scanner, out: Float64Array, count: number): boolean {
  const b = s.bytes;
  const n = b.length;
  let p = s.pos;
  let anyFloat = false;
  for (let k = 0; k < count; k++) {
    if (k > 0) {
      // at least one space before each number after the first (the last one's end checked it)
      while (p < n && isSpace(b[p])) p++;
    }
    let neg = false;
    let c = b[p];
    if (c === 45 /* - */) {
      neg = true;
      c = b[++p];
    } else if (c === 43 /* + */) c = b[++p];
    let mant = 0;
    let digits = 0;
    let scale = 0;
    let any = false;
    while (p < n) {
      const d = b[p] - 48;
      if (d < 0 || d > 9) break;
      any = true;
      if (digits < 17) {
        mant = mant * 10 + d;
        if (mant !== 0) digits++;
      } else scale++;
      p++;
    }
    if (p < n && b[p] === 46 /* . */) {
      anyFloat = true;
      p++;
      while (p < n) {
        const d = b[p] - 48;
        if (d < 0 || d > 9) break;
        any = true;
        if (digits < 17) {
          mant = mant * 10 + d;
          if (mant !== 0) digits++;
          scale--;
        }
        p++;
      }
    }
    if (!any || digits > 15 || scale < -22 || scale > 22) return false;
    // what ends the number: a space, the line's end, or the file's; anything else (an exponent,
    // a '#', a letter) is the general path's
    if (p < n) {
      c = b[p];
      if (!isSpace(c) && c !== 10 && c !== 13) return false;
    }
    const v = scale < 0 ? mant / POW10[-scale] : mant * POW10[scale];
    out[k] = neg ? -v : v;
  }
  while (p < n && isSpace(b[p])) p++;
  if (p < n && b[p] !== 10 && b[p] !== 13) return false;
  s.pos = p;
  s.tokLine = s.line;
  s.lineFloat = anyFloat;
  return true;
}

/**
 * Reads the face line at the scanner's position when it is a vertex count of 3 to `out.length`
 * and that many indices below `nv`, all plain digits, and nothing else (no colour, no comment),
 * into `out`. Returns the count, the scanner then at the line's end; or -1, the scanner untouched.
 */
export function plainFaceLine(s: Scanner, out: Uint32Array, nv: number): number {
  const b = s.bytes;
  const n = b.length;
  let p = s.pos;
  let count = -1;
  let k = 0;
  for (;;) {
    let v = 0;
    const start = p;
    while (p < n) {
      const d = b[p] - 48;
      if (d < 0 || d > 9) break;
      v = v * 10 + d;
      p++;
    }
    // no digits, or more than an index below 2^31 can have
    if (p === start || p - start > 10) return -1;
    if (p < n) {
      const c = b[p];
      if (!isSpace(c) && c !== 10 && c !== 13) return -1;
    }
    if (count < 0) {
      if (v < 3 || v > out.length) return -1;
      count = v;
    } else {
      if (v >= nv) return -1;
      out[k++] = v;
      if (k === count) break;
    }
    while (p < n && isSpace(b[p])) p++;
  }
  while (p < n && isSpace(b[p])) p++;
  if (p < n && b[p] !== 10 && b[p] !== 13) return -1;
  s.pos = p;
  s.tokLine = s.line;
  return count;
}
