import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { OffInPieces, parseOff } from '../../src/off/parse-off';
import type { OffMesh } from '../../src/off/off-mesh';

/**
 * A file parsed as its bytes come in (OffInPieces, the edge worker's while the first downloads)
 * must give exactly what parseOff gives for the whole file, or throw the same error (line, column,
 * words), whatever the pieces.
 */
type Outcome = { mesh: OffMesh } | { error: string; line: number; column: number };

function outcome(f: () => OffMesh): Outcome {
  try {
    return { mesh: f() };
  } catch (e) {
    const x = e as Error & { line?: number; column?: number };
    return { error: `${x.name}: ${x.message}`, line: x.line ?? -1, column: x.column ?? -1 };
  }
}

/** Whether the last inPieces had to parse the file whole at the end (a record cut short, a binary file). */
let wholeAtEnd = false;

/** Feeds `bytes` in pieces of `size`. */
function inPieces(bytes: Uint8Array, size: number, headBytes = 0): Outcome {
  const p = new OffInPieces(headBytes);
  const buffer = new Uint8Array(bytes.length);
  return outcome(() => {
    for (let at = 0; ; ) {
      const n = Math.min(size, bytes.length - at);
      buffer.set(bytes.subarray(at, at + n), at);
      at += n;
      const final = at >= bytes.length;
      if (final) wholeAtEnd = (p as unknown as { whole: boolean }).whole;
      const m = p.feed(buffer, at, final);
      if (final) return m!;
      expect(m).toBeNull();
    }
  });
}

/**
 * `onTheWay`: the records are one a line, so every piece's whole records are read as they come
 * (nothing is found cut short and parsed again at the end).
 */
function agree(src: string | Uint8Array, onTheWay = false, sizes = [1, 2, 3, 7, 16, 61, 256, 4096, 1 << 20]): void {
  const bytes = typeof src === 'string' ? new TextEncoder().encode(src) : src;
  const whole = outcome(() => parseOff(bytes));
  for (const size of sizes) {
    expect(inPieces(bytes, size), `pieces of ${size}`).toEqual(whole);
    if (onTheWay) expect(wholeAtEnd, `pieces of ${size}: read on the way`).toBe(false);
  }
}

const TRI = '0 0 0\n1 0 0\n0 1 0\n';

describe('a file parsed as its bytes come in', () => {
  it('meshes: polygons, colours, normals, comments, every kind of line end', () => {
    const quads = 'OFF\n# by hand\n5 3 0\n0 0 0\n1 0 0 # a comment\n1 1 0\n\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4 255 0 0\n3 1 2 4 0.2 0.3 0.4 1\n';
    agree(quads, true);
    agree(quads.replace(/\n/g, '\r\n'), true);
    agree(quads.replace(/\n/g, '\r'));
    agree('\ufeffCOFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n', true);
    agree(`NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n`, true);
    agree(`OFF 3 1 0\n${TRI}3 0 1 2\n`, true);
    agree(`OFF3 1 0\n${TRI}3 0 1 2\n`, true);
    agree('OFF 4 2 0 0 0 0 1 0 0 1 1 0 0 1 0 3 0 1 2 3 0 2 3'); // one line
    agree('OFF\n3 1 0\n0 0\n0\n1 0 0\n0 1 0\n3 0 1\n2\n'); // records over lines
    agree('OFF\n4 2 0\n0 0 0\nnan 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n'); // a nan vertex drops its face
    agree(`OFF\n3 3 0\n${TRI}3 0 1 2\n2 0 1\n1 2\n7 7 7\n`, true); // short faces, trailing tokens
  });

  it('errors: the same line, column and words', () => {
    agree(`OFF\n3 2 0\n${TRI}3 0 1 2\n3 0 1 3\n`);
    agree(`OFF\n3 2 0\n${TRI}3 0 1 2\n3 0 x 2\n`);
    agree(`OFF\n3 2 0\n${TRI}3 0 1 2\n`);
    agree(`OFF\n4 1 0\n${TRI}# only three\n`);
    agree('OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n');
    agree('OFF\n100000 1 0\n0 0 0\n');
    agree('OFF\n');
    agree('');
    agree('ply\nformat ascii 1.0\n');
    agree(`OFF\n3 1 0\n${TRI}99999999 0 1 2\n`);
  });

  it('a large file in download-sized pieces reads its records before the last piece', () => {
    const lines = ['OFF', '2000 1000 0'];
    for (let i = 0; i < 2000; i++) lines.push(`${(i % 37) * 0.25} ${(i % 11) * 0.5} ${i * 0.001}`);
    for (let f = 0; f < 1000; f++) lines.push(`3 ${f} ${f + 1} ${f + 2}`);
    const bytes = new TextEncoder().encode(lines.join('\n') + '\n');
    agree(bytes, true, [1000, 4096, 16384]);
    // and it did read on before the end (the point of it): a feed of the first half reads vertices
    const p = new OffInPieces(0);
    const buffer = new Uint8Array(bytes.length);
    const half = bytes.length >> 1;
    buffer.set(bytes.subarray(0, half));
    expect(p.feed(buffer, half, false)).toBeNull();
    // every vertex line that ended in the first half (2 header lines before them)
    const ended = bytes.subarray(0, half).filter((c) => c === 10).length - 2;
    expect(ended).toBeGreaterThan(1000);
    expect((p as unknown as { body: { i: number } }).body.i).toBe(ended);
  });

  it('every corpus file, in pieces of several sizes', () => {
    const dir = join(__dirname, '../../../shared/off/corpus');
    for (const f of readdirSync(dir).filter((x) => x.endsWith('.off'))) {
      const bytes = new Uint8Array(readFileSync(join(dir, f)));
      agree(bytes, false, bytes.length > 200_000 ? [65536] : [61, 8192]);
    }
  }, 60_000);
});
