import { describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import { OffParseError } from '../../src/off/off-error';
import { CMAP } from '../../src/off/cmap';

/** One fixture per row of ../shared/off/SPEC.md section 3 (numbers match the rows). */

const TRI = '0 0 0\n1 0 0\n0 1 0\n';
/** A comment long enough that short fixtures pass the counts-vs-size check and reach the record checks. */
const PAD = `# ${'padding '.repeat(8)}\n`;

function error(src: string | Uint8Array): OffParseError {
  try {
    parseOff(src);
  } catch (e) {
    if (e instanceof OffParseError) return e;
    throw e;
  }
  throw new Error('expected an OffParseError');
}

function faceSizes(src: string | Uint8Array): number[] {
  const m = parseOff(src);
  return Array.from({ length: m.faceCount }, (_, f) => m.faceStarts[f + 1] - m.faceStarts[f]);
}

function rgba(a: Float32Array | undefined, i: number): number[] {
  return Array.from(a!.subarray(i * 4, i * 4 + 4)).map((x) => Math.round(x * 1000) / 1000);
}

/** Big-endian binary OFF as the spec lays it out. */
function binaryOff(opts: { le?: boolean; ncolor?: boolean; faceColor?: number[] } = {}): Uint8Array {
  const { le = false, ncolor = true, faceColor = [] } = opts;
  const head = new TextEncoder().encode('OFF BINARY\n');
  const words: ['i' | 'f', number][] = [['i', 3], ['i', 1], ['i', 0]];
  for (const v of [0, 0, 0, 1, 0, 0, 0, 1, 0]) words.push(['f', v]);
  words.push(['i', 3], ['i', 0], ['i', 1], ['i', 2]);
  if (ncolor) {
    words.push(['i', faceColor.length]);
    for (const c of faceColor) words.push(['f', c]);
  }
  const out = new Uint8Array(head.length + words.length * 4);
  out.set(head);
  const dv = new DataView(out.buffer, head.length);
  words.forEach(([t, v], i) => (t === 'i' ? dv.setInt32(i * 4, v, le) : dv.setFloat32(i * 4, v, le)));
  return out;
}

describe('SPEC.md section 3: accept rows', () => {
  it('1 counts on the header line', () => expect(parseOff(`OFF 3 1 0\n${TRI}3 0 1 2\n`).faceCount).toBe(1));
  it('2 glued OFF8 (ModelNet), with a warning', () => {
    const m = parseOff(`OFF3 1 0\n${TRI}3 0 1 2\n`);
    expect([m.vertexCount, m.faceCount]).toEqual([3, 1]);
    expect(m.warnings.join()).toMatch(/glued/);
  });
  it('3 whole file on one line', () => {
    const m = parseOff('OFF 4 2 0 0 0 0 1 0 0 1 1 0 0 1 0 3 0 1 2 3 0 2 3');
    expect(faceSizes('OFF 4 2 0 0 0 0 1 0 0 1 1 0 0 1 0 3 0 1 2 3 0 2 3')).toEqual([3, 3]);
    expect(Array.from(m.faceIndices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(m.faceColors).toBeUndefined();
  });
  it('4 blank lines, comment lines and trailing comments everywhere', () => {
    const m = parseOff(`OFF # header\n\n# a comment\n3 1 0 # counts\n0 0 0 # v0\n1 0 0\n# between\n0 1 0\n3 0 1 2 # face\n`);
    expect(Array.from(m.positions).map((x) => x + 0)).toEqual([-0.5, -0.5, 0, 0.5, -0.5, 0, -0.5, 0.5, 0]);
    expect(m.faceColors).toBeUndefined();
  });
  it('5 comment and whitespace before the keyword', () => expect(parseOff(`# made by hand\n  \n  OFF\n3 1 0\n${TRI}3 0 1 2\n`).faceCount).toBe(1));
  it('6 CRLF and bare CR line breaks, with correct line numbers', () => {
    expect(parseOff(`OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n`).faceCount).toBe(1);
    expect(parseOff(`OFF\r3 1 0\r0 0 0\r1 0 0\r0 1 0\r3 0 1 2 1 0 0\r`).faceColors).toBeDefined();
    expect(error(`OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 7\r\n`).line).toBe(6);
    expect(error(`OFF\r3 1 0\r0 0 0\r1 0 0\r0 1 0\r3 0 1 7\r`).line).toBe(6);
  });
  it('7 UTF-8 BOM', () => expect(parseOff(`\ufeffOFF\n3 1 0\n${TRI}3 0 1 2\n`).faceCount).toBe(1));
  it('8 NEdges missing, with a warning, and vertex 0 intact', () => {
    const m = parseOff(`OFF\n3 1\n1.5 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`);
    expect(m.warnings.join()).toMatch(/NEdges missing/);
    expect(m.positions[0] + m.origin[0]).toBeCloseTo(1.5);
  });
  it('9 headerless', () => {
    const m = parseOff(`3 1 0\n${TRI}3 0 1 2\n`);
    expect([m.vertexCount, m.faceCount, m.header]).toEqual([3, 1, '']);
  });
  it('10 lowercase off, with a warning', () => expect(parseOff(`off\n3 1 0\n${TRI}3 0 1 2\n`).warnings.join()).toMatch(/upper case/));
  it('11 NCOFF (MeshLab order: position, colour, normal) and CNOFF (spec order: position, normal, colour)', () => {
    const nc = parseOff('NCOFF\n3 1 0\n0 0 0 255 0 0 255 0 0 1\n1 0 0 255 0 0 255 0 0 1\n0 1 0 255 0 0 255 0 0 1\n3 0 1 2\n');
    expect(rgba(nc.vertexColors, 0)).toEqual([1, 0, 0, 1]);
    expect(Array.from(nc.vertexNormals!.subarray(0, 3))).toEqual([0, 0, 1]);
    expect(nc.warnings.join()).toMatch(/order/);
    const cn = parseOff('CNOFF\n3 1 0\n0 0 0 0 0 1 1 0 0 1\n1 0 0 0 0 1 1 0 0 1\n0 1 0 0 0 1 1 0 0 1\n3 0 1 2\n');
    expect(rgba(cn.vertexColors, 0)).toEqual([1, 0, 0, 1]);
    expect(Array.from(cn.vertexNormals!.subarray(0, 3))).toEqual([0, 0, 1]);
    expect(cn.warnings.join()).not.toMatch(/order/);
  });
  it('12 NOFF normals are kept', () => {
    const m = parseOff('NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n');
    expect(Array.from(m.vertexNormals!)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
    expect(m.vertexColors).toBeUndefined();
  });
  it('13 COFF colours: 4 ints 0..255, 3 floats 0..1, mixed tokens', () => {
    const ints = parseOff('COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 255\n3 0 1 2\n');
    expect(rgba(ints.vertexColors, 1)).toEqual([0, 1, 0, 0.502]);
    const floats = parseOff('COFF\n3 1 0\n0 0 0 0.5 0 0\n1 0 0 0 1.0 0\n0 1 0 .2 .2 .2\n3 0 1 2\n');
    expect(rgba(floats.vertexColors, 0)).toEqual([0.5, 0, 0, 1]);
    expect(rgba(floats.vertexColors, 1)).toEqual([0, 1, 0, 1]);
  });
  it('14 colours on vertex lines without C: read as colours with a warning; other extras ignored', () => {
    const m = parseOff('OFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n');
    expect(rgba(m.vertexColors, 2)).toEqual([0, 0, 1, 1]);
    expect(m.warnings.join()).toMatch(/no C/);
    const e = parseOff('OFF\n3 1 0\n0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n');
    expect(e.vertexColors).toBeUndefined();
    expect(e.warnings.join()).toMatch(/extra numbers: ignored/);
  });
  it('15 face colour as 3 ints: RGB with alpha 1 (not Geomview\'s 0.667)', () =>
    expect(rgba(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2 255 0 0\n`).faceColors, 0)).toEqual([1, 0, 0, 1]));
  it('16 face colour as 4 floats: RGBA kept', () =>
    expect(rgba(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2 0.1 0.2 0.3 0\n`).faceColors, 0)).toEqual([0.1, 0.2, 0.3, 0]));
  it('17 int-looking 0/1 colours are floats (Geomview rule: green)', () =>
    expect(rgba(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2 0 1 0 1\n`).faceColors, 0)).toEqual([0, 1, 0, 1]));
  it('18 colormap index; out of range gives grey and a warning', () => {
    const m = parseOff(`OFF\n3 2 0\n${TRI}3 0 1 2 6\n3 0 2 1 999\n`);
    expect(rgba(m.faceColors, 0)).toEqual(CMAP.slice(24, 28).map((x) => Math.round(x * 1000) / 1000));
    expect(rgba(m.faceColors, 1)).toEqual([0.666, 0.666, 0.666, 1]);
    expect(m.warnings.join()).toMatch(/colormap/);
  });
  it('19 colours on some faces only: the others get grey .666', () => {
    const m = parseOff(`OFF\n3 3 0\n${TRI}3 0 1 2\n3 0 2 1 255 0 0\n3 1 2 0\n`);
    expect([rgba(m.faceColors, 0), rgba(m.faceColors, 1), rgba(m.faceColors, 2)]).toEqual([
      [0.666, 0.666, 0.666, 1], [1, 0, 0, 1], [0.666, 0.666, 0.666, 1],
    ]);
  });
  it('20 mixed triangles, quads and pentagons kept as polygons', () =>
    expect(faceSizes('OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n.5 1.5 0\n3 0 1 2\n4 0 1 2 3\n5 0 1 2 4 3\n')).toEqual([3, 4, 5]));
  it('21 a face split across lines; its colour is what follows the last index on its line', () => {
    const m = parseOff('OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0\n1\n2\n\n3 255 0 0\n3 0 1 2\n');
    expect(faceSizes('OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0\n1\n2\n\n3 255 0 0\n3 0 1 2\n')).toEqual([4, 3]);
    expect(rgba(m.faceColors, 0)).toEqual([1, 0, 0, 1]);
  });
  it('22 faces with 1 or 2 vertices are skipped with a warning', () => {
    const m = parseOff(`OFF\n3 3 0\n${TRI}2 0 1\n1 2\n3 0 1 2\n`);
    expect(m.faceCount).toBe(1);
    expect(m.warnings.join()).toMatch(/2 faces with fewer than 3 vertices skipped/);
  });
  it('23 repeated indices and zero-area faces are accepted', () => expect(parseOff(`OFF\n3 1 0\n${TRI}3 0 0 1\n`).faceCount).toBe(1));
  it('29 extra data after the faces: accepted with a warning', () =>
    expect(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2\n\n1 2 3\n`).warnings.join()).toMatch(/3 tokens after the last face/));
  it('30 zero faces: a point cloud', () => {
    const m = parseOff(`OFF\n3 0 0\n${TRI}`);
    expect([m.vertexCount, m.faceCount]).toEqual([3, 0]);
  });
  it('32 1e-3, .5 and 5. ', () => {
    const m = parseOff('OFF\n3 1 0\n1e-3 .5 5.\n-2.5E+1 0 0\n0 1 0\n3 0 1 2\n');
    const p = Array.from(m.positions.subarray(0, 3)).map((v, i) => v + m.origin[i]);
    expect(p[0]).toBeCloseTo(0.001, 6);
    expect(p[1]).toBeCloseTo(0.5, 6);
    expect(p[2]).toBeCloseTo(5, 6);
    expect(m.positions[3] + m.origin[0]).toBeCloseTo(-25, 5);
  });
  it('33 leading +', () => {
    const m = parseOff('OFF\n3 1 0\n+1 0 +0\n+1 0 0\n0 +1 0\n3 0 1 2\n');
    expect([m.positions[0] + m.origin[0], m.positions[7] + m.origin[1]]).toEqual([1, 1]);
  });
  it('34 nan/inf: accepted with a warning, out of the bounds, their faces dropped', () => {
    const m = parseOff('OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\nnan inf 0\n3 0 1 2\n3 0 1 3\n');
    expect(m.faceCount).toBe(1);
    expect(m.origin).toEqual([0.5, 0.5, 0]);
    expect(m.warnings.join()).toMatch(/nan\/inf/);
  });
  it('35 tabs and double spaces', () => expect(parseOff('OFF\n3\t1  0\n0\t0  0\n1 0 0\n0 1 0\n3\t0 1  2\n').faceCount).toBe(1));
  it('36 OFF BINARY big-endian, spec layout, with a face colour', () => {
    const m = parseOff(binaryOff({ faceColor: [1, 0, 0, 1] }));
    expect([m.vertexCount, m.faceCount, m.binary]).toEqual([3, 1, true]);
    expect(Array.from(m.faceIndices)).toEqual([0, 1, 2]);
    expect(rgba(m.faceColors, 0)).toEqual([1, 0, 0, 1]);
  });
  it('37 PMP binary: little-endian, no face colour count, with a warning', () => {
    const m = parseOff(binaryOff({ le: true, ncolor: false }));
    expect([m.vertexCount, m.faceCount]).toEqual([3, 1]);
    expect(m.warnings.join()).toMatch(/little-endian/);
  });
  it('38 4OFF divides by w', () => {
    const m = parseOff('4OFF\n3 1 0\n0 0 0 2\n2 0 0 2\n0 4 0 2\n3 0 1 2\n');
    expect(Array.from(m.positions).map((v, i) => v + m.origin[i % 3])).toEqual([0, 0, 0, 1, 0, 0, 0, 2, 0]);
    expect(m.warnings.join()).toMatch(/divided by w/);
  });
  it('39 nOFF with Ndim 3 reads as OFF', () => expect(parseOff(`nOFF 3\n3 1 0\n${TRI}3 0 1 2\n`).faceCount).toBe(1));
  it('41 non-manifold soup and duplicate points', () =>
    expect(parseOff('OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n3 0 1 2\n3 0 1 2\n3 3 1 2\n').faceCount).toBe(3));
  it('42 far-out coordinates keep their precision (recentred in float64)', () => {
    const m = parseOff('OFF\n3 1 0\n1000000.125 0 0\n1000000.25 0 0\n1000000.125 1 0\n3 0 1 2\n');
    expect(m.origin[0]).toBeCloseTo(1000000.1875, 6);
    expect(m.positions[0]).toBeCloseTo(-0.0625, 6);
    expect(m.positions[3]).toBeCloseTo(0.0625, 6);
  });
});

describe('SPEC.md section 3: error rows (OffParseError with line and token)', () => {
  const cases: [string, string, number, RegExp][] = [
    ['24 index out of range', `OFF\n3 1 0\n${TRI}3 0 1 3\n`, 6, /face 0: vertex index 3 out of range 0\.\.2/],
    ['24 negative index', `OFF\n3 1 0\n${TRI}3 0 -1 2\n`, 6, /vertex index -1 out of range.*Princeton/],
    ['25 index written as a float', `OFF\n3 1 0\n${TRI}3 0 1 2.0\n`, 6, /vertex index '2\.0' is not an integer/],
    ['26 negative counts', `OFF\n-3 1 0\n${TRI}`, 2, /negative number of vertices \(-3\)/],
    ['27 absurd counts vs file size (2^64-1)', 'OFF\n18446744073709551615 1 0\n0 0 0\n', 2, /too large/],
    ['27 counts that cannot fit', 'OFF\n100000 1 0\n0 0 0\n', 2, /cannot fit/],
    ['28 fewer vertices than declared', `OFF\n4 0 0\n${TRI}${PAD}`, 6, /expected 4 vertices, found 3/],
    // openscad_bogus-face-index.off: small counts are not refused up front, so the parse reaches the end
    ['28 fewer vertices than declared, no padding', 'OFF\n1000 1 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 999\n', 6, /unexpected end of file: expected 1000 vertices, found 4, and no faces after them \(is the vertex count on line 2 right\?\)/],
    ['28 fewer faces than declared', `OFF\n3 2 0\n${TRI}3 0 1 2\n`, 6, /expected 2 faces, found 1/],
    ['31 header only', 'OFF\n', 1, /end of file: expected the number of vertices/],
    ['31 empty file', '', 1, /empty file/],
    ['22 N = 0', `OFF\n3 1 0\n${TRI}0\n`, 6, /vertex count 0/],
    ['38 4OFF with w = 0', '4OFF\n3 1 0\n0 0 0 0\n2 0 0 2\n0 4 0 2\n3 0 1 2\n', 3, /w = 0/],
    ['39 nOFF with Ndim 4', `nOFF 4\n3 1 0\n${TRI}3 0 1 2\n`, 1, /N-dimensional OFF not supported/],
    ['40 not OFF at all', 'appearance { shading smooth }\nUMESH\n', 1, /not an OFF file \(found 'appearance'/],
    ['40 ply', 'ply\nformat ascii 1.0\n', 1, /not an OFF file \(found 'ply'/],
    ['non-number in a vertex', 'OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n', 4, /vertex 1: 'x' is not a number/],
    ['non-integer count', 'OFF\n3.5 1 0\n', 2, /'3\.5' is not a number of vertices/],
  ];
  for (const [name, src, line, msg] of cases) {
    it(name, () => {
      const e = error(src);
      expect(e.line).toBe(line);
      expect(e.message).toMatch(msg);
      expect(e.message.startsWith(`line ${line}: `)).toBe(true);
    });
  }
  it('a 60-byte file declaring 2^64-1 vertices fails at once', () => {
    const t = performance.now();
    expect(error('OFF 18446744073709551615 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n').message).toMatch(/too large/);
    expect(error('OFF 2147483000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n').message).toMatch(/cannot fit/);
    expect(performance.now() - t).toBeLessThan(1000);
  });
  it('37 binary that fits no layout is an error', () => {
    const b = binaryOff();
    expect(error(b.subarray(0, b.length - 3)).message).toMatch(/unrecognised binary OFF layout/);
  });
});

describe('the corner list of large polygon meshes', () => {
  /** A grid of n x n quads (and, for `mixed`, every seventh face a triangle or a pentagon). */
  function grid(n: number, mixed = false): string {
    const lines: string[] = [];
    for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) lines.push(`${i} ${j} ${(i * j) % 3}`);
    const at = (i: number, j: number) => j * (n + 1) + i;
    const faces: string[] = [];
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
      const k = faces.length % 7;
      faces.push(mixed && k === 3 ? `3 ${q[0]} ${q[1]} ${q[2]}` : mixed && k === 5 ? `5 ${q[0]} ${q[1]} ${q[2]} ${q[3]} ${q[0]}` : `4 ${q.join(' ')}`);
    }
    return `OFF\n${lines.length} ${faces.length} 0\n${lines.join('\n')}\n${faces.join('\n')}\n`;
  }
  it('a quad mesh (past the 1024 faces its room is projected from): its corners and face starts, in an array of their exact size', () => {
    const m = parseOff(grid(60)); // 3600 quads
    expect(m.faceIndices.length).toBe(4 * 3600);
    expect(m.faceIndices.buffer.byteLength).toBe(4 * 4 * 3600); // not a view into a larger array
    expect(Array.from(m.faceIndices.subarray(0, 8))).toEqual([0, 1, 62, 61, 1, 2, 63, 62]);
    expect(Array.from(m.faceIndices.subarray(-4))).toEqual([3658, 3659, 3720, 3719]);
    for (let f = 0; f <= 3600; f++) expect(m.faceStarts[f]).toBe(4 * f);
  });
  it('mixed polygon sizes read the same corners, however the room for them grows', () => {
    const text = grid(60, true);
    const m = parseOff(text);
    // the corners as the text lists them
    const faceLines = text.trim().split('\n').slice(2 + 61 * 61).map((l) => l.split(' ').map(Number));
    expect(Array.from(m.faceIndices)).toEqual(faceLines.flatMap((l) => l.slice(1)));
    expect(Array.from(m.faceStarts)).toEqual(faceLines.reduce((s, l) => [...s, s[s.length - 1] + l[0]], [0]));
  });
});

describe('what the fuzz test found: values no reader should pass on', () => {
  /** Big-endian binary OFF from words: ['i', n] an int, ['f', x] a float. */
  function binary(words: ['i' | 'f', number][]): Uint8Array {
    const head = new TextEncoder().encode('OFF BINARY\n');
    const out = new Uint8Array(head.length + words.length * 4);
    out.set(head);
    const dv = new DataView(out.buffer, head.length);
    words.forEach(([t, v], i) => (t === 'i' ? dv.setInt32(i * 4, v) : dv.setFloat32(i * 4, v)));
    return out;
  }
  const f = (...v: number[]): ['f', number][] => v.map((x) => ['f', x]);
  const i = (...v: number[]): ['i', number][] => v.map((x) => ['i', x]);

  it('a face colour with a nan is the default grey, with a warning (it was nan, shown black)', () => {
    const m = parseOff(`OFF\n4 2 0\n${TRI}1 1 0\n3 0 1 2 nan 0 0\n3 1 3 2 0 0 1\n`);
    expect(rgba(m.faceColors, 0)).toEqual([0.666, 0.666, 0.666, 1]);
    expect(rgba(m.faceColors, 1)).toEqual([0, 0, 1, 1]);
    expect(m.warnings.join()).toMatch(/1 face colours with nan components: grey used/);
  });
  it('a vertex colour with a nan is white, with a warning; inf is clamped', () => {
    const m = parseOff(`COFF\n3 1 0\n0 0 0 1 nan 0 1\n1 0 0 inf 0 -inf 1\n0 1 0 0 1 0 1\n3 0 1 2\n`);
    expect(rgba(m.vertexColors, 0)).toEqual([1, 1, 1, 1]);
    expect(rgba(m.vertexColors, 1)).toEqual([1, 0, 0, 1]);
    expect(m.warnings.join()).toMatch(/1 vertex colours with nan components: white used/);
  });
  it('a coordinate beyond what float32 holds is treated as inf: out of the bounds, its faces dropped', () => {
    // 1 - (-1e307) became -Infinity in the float32 positions, and the camera fit got inf
    const m = parseOff(`OFF\n5 2 0\n-1e307 0 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n`);
    expect(m.faceCount).toBe(1);
    expect(Array.from(m.positions).every(Number.isFinite)).toBe(true);
    expect(m.origin).toEqual([0.5, 0.5, 0]);
    expect(m.warnings.join()).toMatch(/1 vertices with nan\/inf coordinates \(or beyond ±1.7e38/);
  });
  it('binary: a nan position drops its faces, a face of 2 vertices is skipped, colours are clamped', () => {
    const m = parseOff(binary([
      ...i(4, 4, 0), ...f(0, 0, 0, 1, 0, 0, 0, 1, 0, NaN, 0, 0),
      ...i(3, 0, 1, 2, 3), ...f(300, 0.5, -1), // colour clamped
      ...i(3, 0, 1, 3, 0), // uses the nan vertex: dropped
      ...i(2, 0, 1, 0), // 2 vertices: skipped
      ...i(3, 2, 1, 0, 0), // no colour: grey, opaque
    ]));
    expect(m.faceCount).toBe(2);
    expect(Array.from(m.faceIndices)).toEqual([0, 1, 2, 2, 1, 0]);
    expect(Array.from(m.positions).every(Number.isFinite)).toBe(true);
    expect(rgba(m.faceColors, 0)).toEqual([1, 0.5, 0, 1]);
    expect(rgba(m.faceColors, 1)).toEqual([0.666, 0.666, 0.666, 1]);
    const w = m.warnings.join('\n');
    expect(w).toMatch(/1 vertices with nan\/inf/);
    expect(w).toMatch(/1 faces using nan\/inf vertices dropped/);
    expect(w).toMatch(/1 faces with fewer than 3 vertices skipped/);
  });
  it('binary: the oddities of a layout tried and given up are not told', () => {
    // big-endian without colour counts: read with them first, the vertices (one nan) are read, then
    // the faces do not fit; the nan is told once, by the layout that fits
    const m = parseOff(binary([...i(4, 2, 0), ...f(0, 0, 0, 1, 0, 0, 0, 1, 0, NaN, 0, 0), ...i(3, 0, 1, 2), ...i(3, 1, 2, 3)]));
    expect(m.faceCount).toBe(1);
    expect(m.warnings).toEqual([
      'line 1: binary OFF without face colour counts',
      'line 1: 1 vertices with nan/inf coordinates (or beyond ±1.7e38, more than 32-bit floats hold): left out of the bounds, their faces dropped',
      'line 1: 1 faces using nan/inf vertices dropped',
    ]);
  });
});

describe('files that are not OFF as it is usually saved: a clear word on what they are', () => {
  const text = `OFF\n3 1 0\n# a comment, é\n${TRI}3 0 1 2\n`;
  function utf16(t: string, le: boolean, bom: boolean): Uint8Array {
    const out = new Uint8Array((bom ? 2 : 0) + t.length * 2);
    let o = 0;
    if (bom) out.set(le ? [0xff, 0xfe] : [0xfe, 0xff], (o += 2) - 2);
    for (let i = 0; i < t.length; i++, o += 2) {
      out[o + (le ? 0 : 1)] = t.charCodeAt(i) & 0xff;
      out[o + (le ? 1 : 0)] = t.charCodeAt(i) >> 8;
    }
    return out;
  }
  for (const [name, le, bom] of [['UTF-16LE with its mark (Notepad\'s "Unicode")', true, true], ['UTF-16BE with its mark', false, true], ['UTF-16LE without a mark', true, false], ['UTF-16BE without a mark', false, false]] as const) {
    it(`${name} is read, with a warning`, () => {
      const m = parseOff(utf16(text, le, bom));
      expect([m.vertexCount, m.faceCount]).toEqual([3, 1]);
      expect(m.warnings.join()).toMatch(new RegExp(`line 1: the file is UTF-16${le ? 'LE' : 'BE'} text: read as UTF-8`));
    });
  }
  it('gzip: an error that says to decompress it', () => {
    expect(error(Uint8Array.of(0x1f, 0x8b, 8, 0, 0, 0, 0, 0)).message).toMatch(/^line 1: the file is gzip-compressed/);
  });
  it('PLY, STL, OBJ, VRML, XML and binary STL: named, with what to do', () => {
    const hint = /Shading Lab reads OFF; convert it \(MeshLab: File > Export Mesh As, \.off\)$/;
    for (const [src, what] of [
      ['ply\nformat ascii 1.0\n', 'a PLY file'],
      ['solid cube\n facet normal 0 0 1\n', 'an STL file'],
      ['# Blender v2.9\nv 0 0 0\nv 1 0 0\n', 'looks like an OBJ file'],
      ['#VRML V2.0 utf8\nShape {\n', 'a VRML file'],
      ['<?xml version="1.0"?>\n<COLLADA>\n', 'an XML file'],
    ]) {
      const e = error(src);
      expect(e.message, src).toContain(`not an OFF file (found '`);
      expect(e.message, src).toContain(`; this ${what.startsWith('looks') ? what : `is ${what}`}`);
      expect(e.message, src).toMatch(hint);
    }
    const stl = new Uint8Array(84 + 50 * 2);
    stl.set(new TextEncoder().encode('binary STL written by some exporter'));
    new DataView(stl.buffer).setUint32(80, 2, true);
    expect(error(stl).message).toMatch(/this is a binary STL file \(2 triangles\)/);
    // an image, a PDF, a rich-text document: no mesh, and their bytes shown as text can show
    const png = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13);
    expect(error(png).message).toBe("line 1: not an OFF file (found '\\x89PNG', expected the keyword OFF or vertex counts); this is an image (PNG), not a mesh");
    const jpeg = Uint8Array.of(0xff, 0xd8, 0xff, 0xe0, 0, 16, 0x4a, 0x46, 0x49, 0x46, 0);
    expect(error(jpeg).message).toBe("line 1: not an OFF file (found '\\xff\\xd8\\xff\\xe0\\x00\\x10JFIF\\x00', expected the keyword OFF or vertex counts); this is an image (JPEG), not a mesh");
    expect(error('%PDF-1.7\n').message).toMatch(/; this is a PDF document, not a mesh$/);
    expect(error('{\\rtf1\\ansi OFF\\par 3 1 0}').message).toMatch(/; this is a rich-text document \(RTF\): save it as plain text/);
    // a file that is none of these keeps the plain message
    expect(error('appearance { shading smooth }\n').message).toBe("line 1: not an OFF file (found 'appearance', expected the keyword OFF or vertex counts)");
  });
});

describe('the mistakes of a file written by hand: the error says what is likely wrong', () => {
  it('a decimal comma, and commas or semicolons between numbers', () => {
    expect(error(`OFF\n3 1 0\n0,5 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`).message).toBe("line 3: vertex 0: '0,5' is not a number (a decimal comma? OFF writes 0.5, with a point)");
    expect(error(`OFF\n3 1 0\n0;0;0\n1 0 0\n0 1 0\n3 0 1 2\n`).message).toMatch(/'0;0;0' is not a number \(numbers are separated by spaces in OFF, not commas or semicolons\)$/);
    expect(error(`OFF\n3 1 0\n0 0 x\n1 0 0\n0 1 0\n3 0 1 2\n`).message).toBe("line 3: vertex 0: 'x' is not a number");
  });
  it('a no-break space, a zero byte, a control character or a letter outside ASCII in a number: shown, and said what it is', () => {
    expect(error(`OFF\n3 1 0\n0 0 0\n1\u00a00 0\n0 1 0\n3 0 1 2\n`).message).toBe(
      "line 4: vertex 1: '1\\u00a00' is not a number (a no-break space, U+00A0, as text copied from a web page or a word processor holds: replace it with a plain space)",
    );
    expect(error(`OFF\n3 1 0\n0 0 0\n\0 0 0\n0 1 0\n3 0 1 2\n`).message).toBe(
      "line 4: vertex 1: '\\x00' is not a number (zero bytes or Ctrl-Z, which text does not hold: is part of the file binary or damaged?)",
    );
    expect(error(`OFF\n3 1 0\n${TRI}3 0 1 2\x07\n`).message).toBe(
      "line 6: face 0: vertex index '2\\x07' is not an integer (a control character, which text does not hold: is part of the file binary or damaged?)",
    );
    expect(error(`OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 0 ½\n`).message).toBe(
      "line 6: face 0: colour '½' is not a number (a character outside ASCII: OFF numbers are written with the digits 0-9, a point and an exponent)",
    );
    expect(error(`OFF\n3\x001 0\n`).message).toMatch(/^line 2: '3\\x001' is not a number of vertices \(expected a non-negative integer\) \(zero bytes/);
  });
  it("zero bytes or Ctrl-Z after the last face (a padded file, or DOS's end of file): padding, ignored", () => {
    for (const tail of ['\0\0\0\0', '\x1a', '\n\0\0\n\0']) {
      const m = parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2\n${tail}`);
      expect(m.faceCount).toBe(1);
      expect(m.warnings.join(), JSON.stringify(tail)).toMatch(/zero bytes or Ctrl-Z after the last face ignored \(padding\)$/);
    }
    // where the scan stood still on such a byte, the warning counted a million tokens
    expect(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2\n\0 7\n`).warnings.join()).toMatch(/line 7: 2 tokens after the last face ignored$/);
    expect(parseOff(`OFF\n3 1 0\n${TRI}3 0 1 2\nend\n`).warnings.join()).toMatch(/line 7: 1 token after the last face ignored$/);
  });
  it("a web page saved or linked in place of the model (a file's page on GitHub): said so, with what to do", () => {
    for (const page of ['<!DOCTYPE html>\n<html lang="en">', '\n  <html>\n<head>', '<!doctype html><title>bunny.off</title>']) {
      expect(error(page).message, page).toMatch(/; this is a web page \(HTML\), not the model: a page that shows a file is not the file\. Save or link the raw file \(on GitHub: the Raw button\)$/);
    }
  });
  it('indices counted from 1', () => {
    expect(error(`OFF\n3 1 0\n${TRI}3 1 2 3\n`).message).toBe('line 6: face 0: vertex index 3 out of range 0..2 (OFF counts vertices from 0: a file that counts them from 1, as OBJ does, names the last one so)');
    expect(error(`OFF\n3 1 0\n${TRI}3 0 1 7\n`).message).toBe('line 6: face 0: vertex index 7 out of range 0..2');
  });
});
