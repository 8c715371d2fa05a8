/** What `parseOff` returns: the file's data, polygons kept as in the file (CSR form). */
export interface OffMesh {
  /** x, y, z per vertex, recentred: file coordinate = positions + origin. */
  positions: Float32Array;
  /** The centre of the bounding box that was subtracted (kept in float64 for far-out files). */
  origin: [number, number, number];
  /** faceStarts[f]..faceStarts[f+1] index faceIndices; length faces + 1. */
  faceStarts: Uint32Array;
  faceIndices: Uint32Array;
  /** RGBA 0..1, 4 per vertex, when the file has vertex colours. */
  vertexColors?: Float32Array;
  /** RGBA 0..1, 4 per kept face, when any face has a colour (uncoloured faces get the spec's .666 grey). */
  faceColors?: Float32Array;
  /** x, y, z per vertex when the file has normals (NOFF). */
  vertexNormals?: Float32Array;
  vertexCount: number;
  faceCount: number;
  /** One line per kind of oddity, with a count, e.g. "3 faces with fewer than 3 vertices skipped". */
  warnings: string[];
  /** The header keyword as written ('OFF', 'COFF', '' when headerless), and whether the data was binary. */
  header: string;
  binary: boolean;
}

/** Collects warnings once per kind, with a count and the first line where it happened. */
export class WarningSet {
  private readonly counts = new Map<string, { n: number; line: number; text: (n: number) => string }>();
  add(kind: string, line: number, text: (n: number) => string): void {
    const w = this.counts.get(kind);
    if (w) w.n++;
    else this.counts.set(kind, { n: 1, line, text });
  }
  /** Adds another set's counts to this one's. */
  merge(other: WarningSet): void {
    for (const [kind, w] of other.counts) {
      const mine = this.counts.get(kind);
      if (mine) mine.n += w.n;
      else this.counts.set(kind, { ...w });
    }
  }
  list(): string[] {
    return [...this.counts.values()].map((w) => `line ${w.line}: ${w.text(w.n)}`);
  }
}
