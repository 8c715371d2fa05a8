import { OffParseError } from './off-error';
import { packedKind } from './packed';
import { type OffMesh, WarningSet } from './off-mesh';
import { Scanner } from './scanner';
import { readHeader, type VertexLayout } from './header';
import { addToBox, emptyBox, parseAsciiBody, readCount, readCounts, type RawMesh } from './parse-ascii';
import { parseBinaryBody } from './parse-binary';

/**
 * Parses an OFF file (ASCII or `OFF BINARY`) following ../shared/off/SPEC.md section 4.
 * Pure: runs in Node and in a worker. Throws OffParseError with a 1-based line.
 */
export function parseOff(input: string | ArrayBuffer | Uint8Array): OffMesh {
  let bytes: Uint8Array =
    typeof input === 'string' ? new TextEncoder().encode(input) : input instanceof Uint8Array ? input : new Uint8Array(input);
  const warnings = new WarningSet();
  // (the loads unpack these first: load/unpack.ts)
  const packed = packedKind(bytes);
  if (packed === 'gzip') throw new OffParseError(1, 'the file is gzip-compressed (.gz): decompress it first (gunzip, or 7-Zip on Windows), then open the .off inside');
  if (packed) throw new OffParseError(1, `the file is a ${packed} archive: extract it first, then open the .off inside`);
  const utf16 = utf16Order(bytes);
  if (utf16) {
    // every character two bytes (Windows' Notepad saves "Unicode" so): the text, in UTF-8
    bytes = new TextEncoder().encode(new TextDecoder(utf16).decode(bytes));
    warnings.add('utf16', 1, () => `the file is ${utf16.toUpperCase()} text: read as UTF-8 (saving it as UTF-8 or ASCII halves its size)`);
  }
  const s = new Scanner(bytes, bomLength(bytes));
  const layout = readHeader(s, warnings);
  let raw: RawMesh;
  if (layout.binary) {
    // the binary data starts after the first line break that follows BINARY (a comment may sit before it)
    let p = s.pos;
    while (p < bytes.length && bytes[p] !== 10 && bytes[p] !== 13) p++;
    if (p >= bytes.length) throw new OffParseError(s.line, 'BINARY header without data after it');
    p += bytes[p] === 13 && bytes[p + 1] === 10 ? 2 : 1;
    raw = parseBinaryBody(bytes, p, layout, s.line, warnings);
  } else {
    const counts = readCounts(s, layout, warnings);
    raw = parseAsciiBody(s, layout, counts, warnings);
  }
  bytes = new Uint8Array(0);
  return finish(raw, layout.keyword, layout.binary, warnings);
}

/**
 * The byte order of a UTF-16 text: from its byte order mark, or, without one, from zero bytes in
 * every other place of its first characters (an OFF file starts with ASCII: a letter, a digit,
 * a '#' or a space). Undefined for anything else, a binary OFF file among them (it starts with
 * 'OFF BINARY' in ASCII).
 */
function utf16Order(b: Uint8Array): 'utf-16le' | 'utf-16be' | undefined {
  if (b.length < 4) return undefined;
  if (b[0] === 0xff && b[1] === 0xfe) return 'utf-16le';
  if (b[0] === 0xfe && b[1] === 0xff) return 'utf-16be';
  if (b[1] === 0 && b[3] === 0 && b[0] !== 0 && b[2] !== 0) return 'utf-16le';
  if (b[0] === 0 && b[2] === 0 && b[1] !== 0 && b[3] !== 0) return 'utf-16be';
  return undefined;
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
function finish(raw: RawMesh, header: string, binary: boolean, warnings: WarningSet): OffMesh {
  const positions = raw.positions;
  const nv = raw.vertexCount;
  // (the ASCII reader finds the box as it stores the positions)
  let box = raw.box;
  if (!box) {
    box = emptyBox();
    for (let i = 0; i < nv; i++) if (!raw.badVertex?.[i]) addToBox(box, positions, i);
  }
  const { lo: min, hi: max } = box;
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
    warnings: warnings.list(),
    header,
    binary,
  };
}
