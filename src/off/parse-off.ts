import { OffParseError } from './off-error';
import { type OffMesh, WarningSet } from './off-mesh';
import { Scanner } from './scanner';
import { readHeader, type VertexLayout } from './header';
import { parseAsciiFaces, parseAsciiVertices, readCount, readCounts, type Counts, type FacePart, type RawMesh, type VertexPart } from './parse-ascii';
import { parseBinaryBody } from './parse-binary';

/**
 * Parses an OFF file (ASCII or `OFF BINARY`) following ../shared/off/SPEC.md section 4.
 * Pure: runs in Node and in a worker. Throws OffParseError with a 1-based line.
 */
export function parseOff(input: string | ArrayBuffer | Uint8Array): OffMesh {
  const bytes: Uint8Array =
    typeof input === 'string' ? new TextEncoder().encode(input) : input instanceof Uint8Array ? input : new Uint8Array(input);
  return finishOff(parseOffVertices(bytes));
}

/**
 * The first half of parseOff: the header, the counts and (ASCII) the vertex records; finishOff
 * reads the faces after them, or takes faces parsed elsewhere from the same bytes (parseOffFaces,
 * at the place planFaceSection found), where `splitOk` says that place is right.
 */
export interface OffHead {
  bytes: Uint8Array;
  s: Scanner;
  keyword: string;
  warnings: WarningSet;
  /** A binary file, parsed whole already. */
  raw?: RawMesh;
  counts?: Counts;
  vertices?: VertexPart;
  splitOk: boolean;
}

export function parseOffVertices(bytes: Uint8Array, section?: FaceSection): OffHead {
  const warnings = new WarningSet();
  const s = new Scanner(bytes, bomLength(bytes));
  const layout = readHeader(s, warnings);
  if (layout.binary) {
    // the binary data starts after the first line break that follows BINARY (a comment may sit before it)
    let p = s.pos;
    while (p < bytes.length && bytes[p] !== 10 && bytes[p] !== 13) p++;
    if (p >= bytes.length) throw new OffParseError(s.line, 'BINARY header without data after it');
    p += bytes[p] === 13 && bytes[p + 1] === 10 ? 2 : 1;
    const raw = parseBinaryBody(bytes, p, layout, s.line, warnings);
    return { bytes, s, keyword: layout.keyword, warnings, raw, splitOk: false };
  }
  const counts = readCounts(s, layout, warnings);
  const vertices = parseAsciiVertices(s, layout, counts, warnings);
  // faces parsed apart are the ones read here next only when they start where the vertex records end
  // and need nothing these said (no vertex dropped its faces, records one per line)
  const splitOk = !!section && counts.nv === section.nv && counts.nf === section.nf && !vertices.stream && !vertices.badVertex &&
    s.skip() && s.lineStart === section.start && s.line === section.line;
  return { bytes, s, keyword: layout.keyword, warnings, counts, vertices, splitOk };
}

/** The faces parsed apart (parseOffFaces), or none: they are read from the head's scanner. */
export function finishOff(head: OffHead, faces?: ParsedFaces): OffMesh {
  let raw = head.raw;
  let warnings = head.warnings.list();
  if (!raw) {
    const { counts, vertices } = head as Required<OffHead>;
    if (faces && !head.splitOk) throw new Error('faces parsed apart from a place that is not where the vertex records end');
    raw = { ...vertices, ...(faces ? faces.faces : parseAsciiFaces(head.s, counts.nv, counts.nf, vertices, head.warnings)) };
    warnings = faces ? [...warnings, ...faces.warnings] : head.warnings.list();
  }
  const out = finish(raw, head.keyword, !!head.raw, warnings);
  head.bytes = new Uint8Array(0);
  return out;
}

/** Where an ASCII file's face records start: the byte that starts their first line, and its line number. */
export interface FaceSection {
  start: number;
  line: number;
  nv: number;
  nf: number;
}

/**
 * Where the face records start if each vertex record is one line, found by counting lines (the
 * system's byte search, not the parse): for a second thread to parse the faces while this one
 * parses the vertices. Trusts nothing: parseOffVertices says whether the faces really start
 * there (a record split over lines, a vertex on the counts line: they do not, and the faces are
 * then read in the ordinary way). Undefined for a binary or broken header, or no face.
 */
export function planFaceSection(bytes: Uint8Array): FaceSection | undefined {
  let nv: number, nf: number;
  let s: Scanner;
  try {
    s = new Scanner(bytes, bomLength(bytes));
    const layout = readHeader(s, new WarningSet());
    if (layout.binary) return undefined;
    ({ nv, nf } = readCounts(s, layout, new WarningSet()));
  } catch {
    return undefined;
  }
  if (nf === 0) return undefined;
  const n = bytes.length;
  // the vertex records start on the line after the counts
  let p = bytes.indexOf(10, s.pos);
  if (p < 0) return undefined;
  p++;
  let line = s.line + 1;
  let found = 0;
  for (;;) {
    let q = p;
    while (q < n && isSpace(bytes[q])) q++;
    if (q >= n) return undefined;
    const c = bytes[q];
    const data = c !== 10 && c !== 13 && c !== 35;
    if (data && found === nv) return { start: p, line, nv, nf };
    if (data) found++;
    const eol = bytes.indexOf(10, q);
    if (eol < 0) return undefined;
    p = eol + 1;
    line++;
  }
}

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 11 || c === 12;
}

/** Face records parsed apart: the arrays, and their warnings as parseOff words them. */
export interface ParsedFaces {
  faces: FacePart;
  warnings: string[];
}

/**
 * The face records of an ASCII file alone: `section` is the file from the start of the faces'
 * first line (planFaceSection's `start`), which is line `line`. Errors and warnings carry the
 * file's own line numbers and columns, as parseOff's do.
 */
export function parseOffFaces(section: Uint8Array, line: number, nv: number, nf: number): ParsedFaces {
  const s = new Scanner(section, 0);
  s.line = line;
  s.tokLine = line;
  const warnings = new WarningSet();
  const faces = parseAsciiFaces(s, nv, nf, { badVertex: undefined, stream: false }, warnings);
  return { faces, warnings: warnings.list() };
}

/** The length of a UTF-8 byte order mark at the start (3), or 0. */
function bomLength(bytes: Uint8Array): number {
  return bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
}

/**
 * What the first bytes of an ASCII OFF file announce: its vertex layout and counts. Undefined where
 * they do not say yet (the counts may be cut off), for a binary file, or for a broken header (the
 * parse reports that). Trusts nothing: for reserving memory ahead of the parse, which checks again.
 */
export function peekCounts(head: Uint8Array): { layout: VertexLayout; nv: number; nf: number } | undefined {
  try {
    const s = new Scanner(head, bomLength(head));
    const layout = readHeader(s, new WarningSet());
    if (layout.binary) return undefined;
    const nv = layout.gluedCount >= 0 ? layout.gluedCount : readCount(s, 'vertices');
    const nf = readCount(s, 'faces');
    return s.pos < head.length ? { layout, nv, nf } : undefined;
  } catch {
    return undefined;
  }
}

/**
 * Recentres on the bounding box: the positions arrive relative to the first vertex (`raw.base`,
 * float64), so the shift left to do is within the mesh's own extent and float32 keeps its precision
 * even for a mesh far from the origin.
 */
function finish(raw: RawMesh, header: string, binary: boolean, warnings: string[]): OffMesh {
  const positions = raw.positions;
  const nv = raw.vertexCount;
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < nv; i++) {
    if (raw.badVertex && raw.badVertex[i]) continue;
    for (let c = 0; c < 3; c++) {
      const v = positions[i * 3 + c];
      if (v < min[c]) min[c] = v;
      if (v > max[c]) max[c] = v;
    }
  }
  const shift = [0, 0, 0];
  if (min[0] <= max[0]) for (let c = 0; c < 3; c++) shift[c] = (min[c] + max[c]) / 2;
  const origin: [number, number, number] = [raw.base[0] + shift[0], raw.base[1] + shift[1], raw.base[2] + shift[2]];
  if (shift[0] !== 0 || shift[1] !== 0 || shift[2] !== 0) {
    for (let i = 0; i < nv * 3; i += 3) {
      positions[i] -= shift[0];
      positions[i + 1] -= shift[1];
      positions[i + 2] -= shift[2];
    }
  }
  // nan/inf vertices are used by no face (their faces were dropped): park them at the centre
  if (raw.badVertex) for (let i = 0; i < nv; i++) if (raw.badVertex[i]) positions.fill(0, i * 3, i * 3 + 3);
  return {
    positions,
    origin,
    faceStarts: raw.faceStarts,
    faceIndices: raw.faceIndices,
    vertexColors: raw.vertexColors,
    faceColors: raw.faceColors,
    vertexNormals: raw.vertexNormals,
    vertexCount: nv,
    faceCount: raw.faceStarts.length - 1,
    warnings,
    header,
    binary,
  };
}
