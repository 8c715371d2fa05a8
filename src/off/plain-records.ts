import { isSpace, POW10, type Scanner } from './scanner';

/**
 * Fast paths for the records nearly every large file is made of: a vertex line of plain numbers
 * (`-0.5 1.25 3`, with its normal or colour numbers where the file has them) and a face line of
 * plain indices (`3 10 11 12`, maybe with a colour after them). Each reads one whole line from
 * the scanner's position with nothing but local variables, and gives up at anything else (an
 * exponent, a comment, `nan`, a record that goes on to the next line, a long number): it then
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

/** Where plainNumbers stopped (the line's end), and whether a number it read had a point. */
let plainEnd = 0;
let plainFloat = false;

/**
 * The plain decimal numbers from byte `p` to the line's end (an optional sign, digits, an optional
 * point and digits; at most 15 significant digits, no exponent), at most `max` of them, into
 * `out`: how many there were, the line's end in plainEnd; -1 where anything else is on the line
 * (more than `max` numbers too).
 */
function plainNumbers(b: Uint8Array, p: number, out: Float64Array, max: number): number {
  const n = b.length;
  let anyFloat = false;
  let k = 0;
  for (;;) {
    while (p < n && isSpace(b[p])) p++;
    let c = b[p];
    if (p >= n || c === 10 || c === 13) break;
    if (k === max) return -1;
    let neg = false;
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
    if (!any || digits > 15 || scale < -22 || scale > 22) return -1;
    // what ends the number: a space, the line's end, or the file's; anything else (an exponent,
    // a '#', a letter) is the general path's
    if (p < n) {
      c = b[p];
      if (!isSpace(c) && c !== 10 && c !== 13) return -1;
    }
    const v = scale < 0 ? mant / POW10[-scale] : mant * POW10[scale];
    out[k++] = neg ? -v : v;
  }
  plainEnd = p;
  plainFloat = anyFloat;
  return k;
}

/**
 * Reads the line at the scanner's position when it holds exactly `count` plain numbers (see
 * plainNumbers) and nothing else, into `out`. True when it did: the scanner then stands at the
 * line's end, with `tokLine` on this line and `lineFloat` set where a number had a point; false,
 * with the scanner untouched, for any other line.
 */
export function plainNumberLine(s: Scanner, out: Float64Array, count: number): boolean {
  if (plainNumbers(s.bytes, s.pos, out, count) !== count) return false;
  s.pos = plainEnd;
  s.tokLine = s.line;
  s.lineFloat = plainFloat;
  return true;
}

/** What plainFaceLine read: the face's corners, and how many colour numbers followed them. */
export const plainFace = { corners: 0, colours: 0 };

/**
 * Reads the face line at the scanner's position when it is a vertex count of 3 to `out.length`,
 * that many indices below `nv`, all plain digits, and at most 4 plain numbers after them (its
 * colour), and nothing else (no comment): the indices into `out`, the colour into `colour`, their
 * counts into plainFace. True when it did, the scanner then at the line's end with `tokLine` on
 * this line and `lineFloat` set where a colour number had a point; false, the scanner untouched.
 */
export function plainFaceLine(s: Scanner, out: Uint32Array, nv: number, colour: Float64Array): boolean {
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
    if (p === start || p - start > 10) return false;
    if (p < n) {
      const c = b[p];
      if (!isSpace(c) && c !== 10 && c !== 13) return false;
    }
    if (count < 0) {
      if (v < 3 || v > out.length) return false;
      count = v;
    } else {
      if (v >= nv) return false;
      out[k++] = v;
      if (k === count) break;
    }
    while (p < n && isSpace(b[p])) p++;
  }
  while (p < n && isSpace(b[p])) p++;
  let colours = 0;
  if (p < n && b[p] !== 10 && b[p] !== 13) {
    // more on the line: its colour, if it is one
    colours = plainNumbers(b, p, colour, 4);
    if (colours < 0) return false;
    p = plainEnd;
  }
  plainFace.corners = count;
  plainFace.colours = colours;
  s.pos = p;
  s.tokLine = s.line;
  s.lineFloat = colours > 0 && plainFloat;
  return true;
}
