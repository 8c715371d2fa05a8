import { OffParseError } from './off-error';
import type { Scanner } from './scanner';
import type { VertexLayout } from './header';
import type { WarningSet } from './off-mesh';
import { DEFAULT_FACE_GREY, nanFaceColour, nanVertexColour, writeColormap, writeGrey, writeRgba } from './color';
import { zeroed } from '../mem/zeroed';
import { plainFace, plainFaceLine, plainNumberLine, plainRecords } from './plain-records';
import { PlainKernel } from './plain-kernel';

/**
 * Parsed data before recentring. Positions are stored in float32 relative to `base` (the first
 * vertex, kept in float64), so a mesh far from the origin keeps its precision without a float64 copy.
 */
export interface RawMesh {
  positions: Float32Array;
  base: [number, number, number];
  vertexCount: number;
  faceStarts: Uint32Array;
  faceIndices: Uint32Array;
  vertexColors?: Float32Array;
  faceColors?: Float32Array;
  vertexNormals?: Float32Array;
  /** 1 for a vertex with a nan/inf coordinate (left out of bounds, its faces dropped). */
  badVertex?: Uint8Array;
  /** The box of the positions kept (not the bad ones), as stored; the binary reader leaves it to finish. */
  box?: Box;
}

/** Lower and upper corners, each found with `<` and `>` over the values in order (see addToBox). */
export interface Box {
  lo: [number, number, number];
  hi: [number, number, number];
}

/** A box that holds nothing yet. */
export function emptyBox(): Box {
  return { lo: [Infinity, Infinity, Infinity], hi: [-Infinity, -Infinity, -Infinity] };
}

/** Widens `box` to position `i` of `p` (a NaN widens nothing). */
export function addToBox(box: Box, p: Float32Array, i: number): void {
  for (let c = 0; c < 3; c++) {
    const v = p[i * 3 + c];
    if (v < box.lo[c]) box.lo[c] = v;
    if (v > box.hi[c]) box.hi[c] = v;
  }
}

export interface Counts {
  nv: number;
  nf: number;
  line: number;
}

const MAX_COUNT = 2 ** 31;

/** Reads a non-negative integer count (NVertices, NFaces, NEdges). */
export function readCount(s: Scanner, what: string): number {
  if (!s.skip()) throw new OffParseError(s.eofLine(), `unexpected end of file: expected the number of ${what}`);
  const v = s.readNumber();
  const tok = s.tokenText();
  if (Number.isNaN(v) || s.tokIsFloat || !Number.isInteger(v)) {
    throw new OffParseError(s.tokLine, badToken(s, `is not a number of ${what} (expected a non-negative integer)`), s.tokColumn);
  }
  if (v < 0) throw new OffParseError(s.tokLine, `negative number of ${what} (${tok})`, s.tokColumn);
  if (v >= MAX_COUNT) throw new OffParseError(s.tokLine, `number of ${what} ${tok} is too large (at most 2^31 - 1)`, s.tokColumn);
  return v;
}

/**
 * The largest coordinate kept: half of what a 32-bit float holds, so that the difference of any two
 * (the positions are stored relative to a vertex, then recentred) fits in one too. A vertex beyond
 * it, or with a nan or inf, is left out of the bounds and its faces are dropped (SPEC.md row 34).
 */
export const MAX_COORD = 1.7e38;

/** Whether a position can be kept (see MAX_COORD); false for nan and inf. */
export function fitsFloat32(x: number, y: number, z: number): boolean {
  return Math.abs(x) <= MAX_COORD && Math.abs(y) <= MAX_COORD && Math.abs(z) <= MAX_COORD;
}

/** The warning for the vertices fitsFloat32 refuses (the binary reader gives the same). */
export function badVertexWarning(line: number, warnings: WarningSet): void {
  warnings.add('nan', line, (c) => `${c} vertices with nan/inf coordinates (or beyond ±1.7e38, more than 32-bit floats hold): left out of the bounds, their faces dropped`);
}

/** The warning for a face left out: fewer than 3 vertices (`short`), or one of them nan/inf (the binary reader gives the same). */
export function skippedFaceWarning(short: boolean, line: number, warnings: WarningSet): void {
  if (short) warnings.add('short', line, (c) => `${c} faces with fewer than 3 vertices skipped`);
  else warnings.add('nanface', line, (c) => `${c} faces using nan/inf vertices dropped`);
}

/** Room for the colours of `nf` faces, made when the first coloured face comes: the `kept` faces before it get the spec's grey. */
export function greyFaces(nf: number, kept: number): Float32Array {
  const colors = new Float32Array(nf * 4);
  for (let g = 0; g < kept; g++) writeGrey(colors, g * 4);
  return colors;
}

/** Why a token read where a coordinate goes may not be one: a decimal comma, or separators other than spaces. */
function notANumberHint(tok: string): string {
  if (/^[-+]?\d+,\d+$/.test(tok)) return ' (a decimal comma? OFF writes 0.5, with a point)';
  if (/^[-+\d.eE]+([,;][-+\d.eE]+)+$/.test(tok)) return ' (numbers are separated by spaces in OFF, not commas or semicolons)';
  return oddBytesHint(tok);
}

/** The token that is not what was expected, quoted as a message shows it (see shownToken), then `what` it is not, and why it may not be. */
function badToken(s: Scanner, what: string, hint: (shown: string) => string = oddBytesHint): string {
  const shown = s.shownToken();
  return `'${shown}' ${what}${hint(shown)}`;
}

/** Why a token shown by shownToken is no number where its bytes are not plain text. */
function oddBytesHint(shown: string): string {
  if (shown.includes('\\u00a0')) return ' (a no-break space, U+00A0, as text copied from a web page or a word processor holds: replace it with a plain space)';
  if (/\\x(00|1a)/.test(shown)) return ' (zero bytes or Ctrl-Z, which text does not hold: is part of the file binary or damaged?)';
  if (/\\x[01][0-9a-f]|\\x7f/.test(shown)) return ' (a control character, which text does not hold: is part of the file binary or damaged?)';
  if (/[^\x20-\x7e]/.test(shown)) return ' (a character outside ASCII: OFF numbers are written with the digits 0-9, a point and an exponent)';
  return '';
}

/** Counts (vertices and faces together) whose arrays are small enough to allocate before the file is known to hold them. */
const SMALL_COUNTS = 1 << 16;

/** NVertices NFaces [NEdges]: NEdges may be missing when the counts line holds exactly two integers. */
export function readCounts(s: Scanner, layout: VertexLayout, warnings: WarningSet): Counts {
  const nv = layout.gluedCount >= 0 ? layout.gluedCount : readCount(s, 'vertices');
  const nvLine = layout.gluedCount >= 0 ? s.line : s.tokLine;
  const nf = readCount(s, 'faces');
  const line = s.tokLine;
  if (s.skipInline()) readCount(s, 'edges');
  else if (nvLine === line) warnings.add('nedges', line, () => 'the counts line has two numbers (NEdges missing): read as NVertices NFaces');
  else readCount(s, 'edges');
  // Every vertex needs at least "0 0 0\n" (6 bytes) and every face "1 0\n" (4 bytes, though only
  // faces of 3 or more are drawn): refuse impossible counts before allocating anything (a 60-byte
  // file may claim 2^64-1 vertices), so allocations stay within a few times the file size. Small
  // counts cost nothing to allocate: there the parse reads on and says where the file ends and how
  // many records it found (SPEC row 28: "expected 1000 vertices, found 4").
  const left = s.bytes.length - s.pos + 1;
  if (nv * 6 + nf * 4 > left && nv + nf > SMALL_COUNTS) {
    throw new OffParseError(line, `the counts ${nv} vertices and ${nf} faces cannot fit in the ${left - 1} bytes that follow (a vertex takes at least 6 bytes, a face 4): the file is truncated or the counts are wrong`);
  }
  return { nv, nf, line };
}

/** The ASCII vertex and face records. */
export function parseAsciiBody(s: Scanner, layout: VertexLayout, counts: Counts, warnings: WarningSet): RawMesh {
  const { nv, nf } = counts;
  const dim = layout.dim;
  const need = dim + (layout.normal ? 3 : 0) + (layout.texcoord ? 2 : 0);
  const positions = zeroed(Float32Array, nv * 3);
  const base: [number, number, number] = [0, 0, 0];
  const normals = layout.normal ? zeroed(Float32Array, nv * 3) : undefined;
  let colors = layout.color ? zeroed(Float32Array, nv * 4) : undefined;
  let badVertex: Uint8Array | undefined;
  const line = new Float64Array(32);
  // Stream mode: records are not one per line (e.g. the whole file on one line), so nothing can be
  // read from "the rest of the line"; every record is a fixed number of tokens.
  let stream = false;
  let prevLine = -1;
  // how many plain numbers a vertex line alone holds, for the fast path (see plain-records.ts): the
  // record's, with C its 4 colour numbers, then as many as the last line the general path read
  // (a file's records are mostly alike: 3 colour numbers, or colours without C); 0: not taken
  let plainCount = plainRecords.enabled ? need + (layout.color ? 4 : 0) : 0;
  // a large file's plain records read thousands at a time (plain-kernel.ts): vertices of three
  // numbers alone, faces without colours; given up after KERNEL_MISSES records in a row it could
  // not read (a file written with exponents, say)
  const kernel = plainRecords.enabled ? PlainKernel.over(s) : undefined;
  let kernelVertices = kernel !== undefined && need === 3 && dim === 3 && !layout.color;
  let misses = 0;
  const box = emptyBox();

  for (let i = 0; i < nv; i++) {
    if (!s.skip()) throw new OffParseError(s.eofLine(), `unexpected end of file: expected ${nv} vertices, found ${i}${nf > 0 ? `, and no faces after them (is the vertex count on line ${counts.line} right?)` : ''}`);
    // (vertex 0 sets the base, below)
    if (kernelVertices && i > 0 && plainCount === 3 && !stream && s.line !== prevLine) {
      const r = kernel!.vertices(s, positions, i, nv - i, base, box);
      if (r > 0) {
        misses = 0;
        prevLine = s.tokLine;
        i += r - 1;
        continue;
      }
      if (++misses > KERNEL_MISSES) kernelVertices = false;
    }
    let n = -2;
    if (!stream && s.line !== prevLine) {
      const save = s.pos;
      if (plainCount > 0 && plainNumberLine(s, line, plainCount)) n = plainCount;
      else {
        n = s.readLine(line);
        if (plainCount > 0 && n >= need && n <= need + 4) plainCount = n;
        if (n < 0 || n < need) {
          // a non-number on the line, or a record split across lines: read it token by token
          s.pos = save;
          n = -2;
        } else if (n > need + 4) {
          stream = true;
          s.pos = save;
          n = -2;
        }
      }
    }
    if (n === -2) {
      // token stream: exactly `need` numbers, plus 4 colour floats with C (as Geomview reads them)
      n = need + (layout.color ? 4 : 0);
      for (let k = 0; k < n; k++) {
        if (!s.skip()) throw new OffParseError(s.eofLine(), `unexpected end of file in vertex ${i} (expected ${n} numbers, found ${k})`);
        const v = s.readNumber();
        if (Number.isNaN(v) && !s.isNanInfToken()) {
          throw new OffParseError(s.tokLine, `vertex ${i}: ${badToken(s, 'is not a number', notANumberHint)}`, s.tokColumn);
        }
        if (k < line.length) line[k] = v;
      }
      s.lineFloat = true;
    }
    prevLine = s.line;
    // position
    let x = line[0];
    let y = line[1];
    let z = line[2];
    if (dim === 4) {
      const w = line[3];
      if (w === 0) throw new OffParseError(s.tokLine, `vertex ${i}: w = 0 (4OFF positions are divided by w)`);
      x /= w;
      y /= w;
      z /= w;
    }
    const fits = fitsFloat32(x, y, z);
    if (i === 0 && fits) {
      base[0] = x;
      base[1] = y;
      base[2] = z;
    }
    positions[i * 3] = x - base[0];
    positions[i * 3 + 1] = y - base[1];
    positions[i * 3 + 2] = z - base[2];
    if (!fits) {
      badVertex ??= new Uint8Array(nv);
      badVertex[i] = 1;
      badVertexWarning(s.tokLine, warnings);
    } else addToBox(box, positions, i);
    // the rest of the record, in data order (the reverse of the header letters)
    let k = dim;
    const colorCount = layout.color ? n - need : 0;
    for (const part of layout.order) {
      if (part === 'N') {
        normals![i * 3] = line[k];
        normals![i * 3 + 1] = line[k + 1];
        normals![i * 3 + 2] = line[k + 2];
        k += 3;
      } else if (part === 'ST') k += 2;
      else {
        vertexColor(colors!, i, line.subarray(k), colorCount, s.lineFloat, s.tokLine, warnings);
        k += colorCount;
      }
    }
    if (!layout.color && n > need) {
      const extra = n - need;
      if (extra === 3 || extra === 4) {
        if (!colors) colors = new Float32Array(nv * 4).fill(1);
        if (!writeRgba(line.subarray(k), extra, s.lineFloat, colors, i * 4, 1)) nanVertexColour(s.tokLine, warnings);
        warnings.add('noC', s.tokLine, (c) => `${c} vertex lines have ${extra} extra numbers but the header has no C: read as vertex colours`);
      } else {
        warnings.add('extra', s.tokLine, (c) => `${c} vertex lines have extra numbers: ignored`);
      }
    }
  }

  // faces
  let indices: Uint32Array = zeroed(Uint32Array, Math.max(nf * 3, 16));
  const projectAt = Math.min(PROJECT_AT, nf - 1);
  let len = 0;
  const starts = zeroed(Uint32Array, nf + 1);
  let faceColors: Float32Array | undefined;
  let kept = 0;
  const plain = new Uint32Array(line.length);
  // the fast path reads whole lines of a file whose vertices it can trust: not a token stream (a
  // record over several lines), nor one with a nan vertex (whose faces are dropped, see below)
  const fastFaces = !stream && !badVertex && plainRecords.enabled;
  let kernelFaces = kernel !== undefined && fastFaces;
  misses = 0;
  for (let f = 0; f < nf; f++) {
    if (!s.skip()) throw new OffParseError(s.eofLine(), `unexpected end of file: expected ${nf} faces, found ${f}`);
    // (not once a face has a colour: each face after it needs one, grey where it has none)
    if (kernelFaces && !faceColors) {
      const r = kernel!.faces(s, nf - f, nv, len);
      if (r > 0) {
        misses = 0;
        const ends = kernel!.ends(r);
        const added = ends[r - 1] - len;
        if (len + added > indices.length || (f <= projectAt && projectAt < f + r)) indices = roomFor(indices, len, added, f + r - 1, nf);
        indices.set(kernel!.indices(added), len);
        starts.set(ends, kept + 1);
        len += added;
        kept += r;
        f += r - 1;
        continue;
      }
      if (++misses > KERNEL_MISSES) kernelFaces = false;
    }
    let nval: number;
    // the numbers after the last index, on that index's line: the face's colour
    let cn: number;
    // "3 i j k" alone on its line (and maybe a colour), as most files write their faces: the fast
    // path's (see plain-records.ts)
    if (fastFaces && plainFaceLine(s, plain, nv, line)) {
      nval = plainFace.corners;
      cn = plainFace.colours;
      if (len + nval > indices.length || f === projectAt) indices = roomFor(indices, len, nval, f, nf);
      for (let k = 0; k < nval; k++) indices[len + k] = plain[k];
    } else {
      nval = s.readNumber();
      if (s.tokIsFloat || !Number.isInteger(nval)) {
        throw new OffParseError(s.tokLine, `face ${f}: ${badToken(s, 'is not a vertex count (expected an integer)')}`, s.tokColumn);
      }
      if (nval <= 0) throw new OffParseError(s.tokLine, `face ${f}: vertex count ${nval} (a face needs at least 1 vertex, 3 to be drawn)`, s.tokColumn);
      if (nval > s.bytes.length - s.pos) throw new OffParseError(s.tokLine, `face ${f}: vertex count ${nval} is larger than the rest of the file`, s.tokColumn);
      if (len + nval > indices.length || f === projectAt) indices = roomFor(indices, len, nval, f, nf);
      let dropped = false;
      for (let k = 0; k < nval; k++) {
        if (!s.skip()) throw new OffParseError(s.eofLine(), `unexpected end of file in face ${f} (expected ${nval} vertex indices, found ${k})`);
        const v = s.readNumber();
        if (s.tokIsFloat || !Number.isInteger(v)) {
          throw new OffParseError(s.tokLine, `face ${f}: vertex index ${badToken(s, 'is not an integer')}`, s.tokColumn);
        }
        if (v < 0 || v >= nv) {
          const why = v < 0
            ? ' (negative indices come from an old converter bug, see the Princeton Shape Benchmark notes)'
            : v === nv ? ' (OFF counts vertices from 0: a file that counts them from 1, as OBJ does, names the last one so)' : '';
          throw new OffParseError(s.tokLine, `face ${f}: vertex index ${v} out of range 0..${nv - 1}${why}`, s.tokColumn);
        }
        if (badVertex && badVertex[v]) dropped = true;
        indices[len + k] = v;
      }
      cn = stream ? 0 : s.readLine(line);
      if (cn < 0) throw new OffParseError(s.tokLine, `face ${f}: colour ${badToken(s, 'is not a number')}`, s.tokColumn);
      if (nval < 3 || dropped) {
        skippedFaceWarning(nval < 3, s.tokLine, warnings);
        continue;
      }
    }
    len += nval;
    starts[kept + 1] = len;
    faceColors = faceColour(faceColors, cn, s, line, kept, nf, warnings);
    kept++;
  }
  kernel?.done();
  if (s.skip()) {
    let extra = 0;
    let padding = true; // zero bytes or Ctrl-Z alone, as a tool that pads a file, or DOS's end of file, leaves
    const line0 = s.line;
    while (s.skip() && extra < 1e6) {
      s.readWord();
      padding &&= /^[\0\x1a]+$/.test(s.tokenText());
      extra++;
    }
    warnings.add('trailing', line0, () =>
      padding ? 'zero bytes or Ctrl-Z after the last face ignored (padding)' : `${extra >= 1e6 ? 'over a million' : extra} token${extra === 1 ? '' : 's'} after the last face ignored`,
    );
  }
  return {
    positions,
    base,
    vertexCount: nv,
    faceStarts: kept === nf ? starts : starts.slice(0, kept + 1),
    faceIndices: len === indices.length ? indices : indices.slice(0, len),
    vertexColors: colors,
    faceColors: faceColors && kept < nf ? faceColors.slice(0, kept * 4) : faceColors,
    vertexNormals: normals,
    badVertex,
    box,
  };
}

/**
 * Face `kept`'s colour from the `cn` numbers read after its indices into `line` (the scanner's
 * `lineFloat` and `tokLine` are theirs): a colormap index, RGB or RGBA, or grey where it has none.
 * The face colours are made when the first coloured face comes; returns them.
 */
function faceColour(faceColors: Float32Array | undefined, cn: number, s: Scanner, line: Float64Array, kept: number, nf: number, warnings: WarningSet): Float32Array | undefined {
  if (cn === 1 || cn === 3 || cn === 4) {
    faceColors ??= greyFaces(nf, kept);
    if (cn === 1) {
      if (s.lineFloat || !writeColormap(line[0], faceColors, kept * 4)) {
        writeGrey(faceColors, kept * 4);
        warnings.add('cmap', s.tokLine, (c) => `${c} face colour indices outside Geomview's colormap (0..147): grey used`);
      }
    } else if (!writeRgba(line, cn, s.lineFloat, faceColors, kept * 4, DEFAULT_FACE_GREY)) nanFaceColour(s.tokLine, warnings);
  } else {
    if (cn !== 0) warnings.add('fcolor', s.tokLine, (c) => `${c} faces have ${cn} colour numbers (expected 1, 3 or 4): ignored`);
    if (faceColors) writeGrey(faceColors, kept * 4);
  }
  return faceColors;
}

/** How many records in a row the kernel may fail to read before the parse stops asking it. */
const KERNEL_MISSES = 16;

/** Where the faces so far say how many corners all of them will need (see roomFor). */
const PROJECT_AT = 1024;

/**
 * The face indices with room for face `f`'s `nval` corners after the `len` there are (called when
 * they outgrow it, and at face PROJECT_AT to look ahead): room is made for triangles at first,
 * then for the corners the faces so far project for all `nf` of them. A quad mesh outgrows its
 * room for triangles early on and gets exactly what it needs then, with no second copy at the
 * end; at least a quarter more, so that mixed sizes do not grow it a little at a time.
 */
function roomFor(indices: Uint32Array, len: number, nval: number, f: number, nf: number): Uint32Array {
  const cap = indices.length;
  if (len + nval <= cap && len <= cap * (f / nf)) return indices;
  const grown = new Uint32Array(Math.max(len + nval, Math.ceil(((len + nval) / (f + 1)) * nf), Math.ceil(cap * 1.25)));
  grown.set(indices.subarray(0, len));
  return grown;
}

function vertexColor(out: Float32Array, i: number, v: Float64Array, n: number, anyFloat: boolean, line: number, warnings: WarningSet): void {
  if (n === 3 || n === 4) {
    if (!writeRgba(v, n, anyFloat, out, i * 4, 1)) nanVertexColour(line, warnings);
  } else if (n === 1 && writeColormap(v[0], out, i * 4)) return;
  else {
    out.fill(1, i * 4, i * 4 + 4);
    warnings.add('vcolor', line, (c) => `${c} vertices have ${n} colour numbers (expected 3 or 4): white used`);
  }
}
