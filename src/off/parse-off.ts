import { OffParseError } from './off-error';
import { type OffMesh, WarningSet } from './off-mesh';
import { Scanner } from './scanner';
import { readHeader, type VertexLayout } from './header';
import { AsciiBody, parseAsciiBody, readCount, readCounts, type RawMesh } from './parse-ascii';
import { parseBinaryBody } from './parse-binary';

/**
 * Parses an OFF file (ASCII or `OFF BINARY`) following ../shared/off/SPEC.md section 4.
 * Pure: runs in Node and in a worker. Throws OffParseError with a 1-based line.
 */
export function parseOff(input: string | ArrayBuffer | Uint8Array): OffMesh {
  let bytes: Uint8Array =
    typeof input === 'string' ? new TextEncoder().encode(input) : input instanceof Uint8Array ? input : new Uint8Array(input);
  const warnings = new WarningSet();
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
 * Parses an OFF file while its bytes come in (on a thread of its own while another downloads it):
 * each `feed` gets the buffer the file is being copied into (its final size) and how many bytes
 * are in it; the records that have come whole are read at once, the rest at the next feed, and the
 * `final` feed returns what parseOff returns for the whole file, or throws what it throws. A binary
 * file, or a record cut short at a feed (one spread over lines), is parsed whole at the final feed.
 */
export class OffInPieces {
  private s?: Scanner;
  private body?: AsciiBody;
  private keyword = '';
  private warnings?: WarningSet;
  /** Parse it whole at the end. */
  private whole = false;

  /** `headBytes`: how much of the file to wait for before reading its header (the counts may follow comments). */
  constructor(private readonly headBytes = 1 << 16) {}

  feed(buffer: Uint8Array, received: number, final: boolean): OffMesh | null {
    // (a file shorter than the size it was announced at is checked against its own size, whole)
    if (final && (this.whole || !this.body || received !== buffer.length)) return parseOff(buffer.subarray(0, received));
    if (this.whole) return null;
    // up to the last line feed only: no number cut in two, and no \r\n split (which would count two lines)
    let end = received;
    if (!final) {
      end = buffer.lastIndexOf(10, received - 1) + 1;
      if (end <= 0) return null;
    }
    const view = buffer.subarray(0, end);
    if (!this.body) {
      if (end < this.headBytes) return null;
      try {
        const warnings = new WarningSet();
        const s = new Scanner(view, bomLength(view));
        s.total = buffer.length;
        const layout = readHeader(s, warnings);
        if (layout.binary) {
          this.whole = true;
          return null;
        }
        const counts = readCounts(s, layout, warnings);
        this.body = new AsciiBody(s, layout, counts, warnings);
        Object.assign(this, { s, keyword: layout.keyword, warnings });
      } catch {
        return null; // the header is not all here yet (or is broken: the final feed says how)
      }
    }
    this.s!.bytes = view;
    try {
      const raw = this.body.step(final);
      return raw ? finish(raw, this.keyword, false, this.warnings!) : null;
    } catch (e) {
      if (final) throw e;
      this.whole = true;
      return null;
    }
  }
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
    warnings: warnings.list(),
    header,
    binary,
  };
}
