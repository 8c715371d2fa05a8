import { OffParseError } from './off-error';
import type { Scanner } from './scanner';
import type { WarningSet } from './off-mesh';

/** What the header keyword says about each vertex record. */
export interface VertexLayout {
  keyword: string;
  /** 3, or 4 with the `4` letter (homogeneous, divided by w). */
  dim: 3 | 4;
  normal: boolean;
  color: boolean;
  texcoord: boolean;
  /** Data order inside a vertex record after the position: the reverse of the letters. */
  order: ('N' | 'C' | 'ST')[];
  binary: boolean;
  /** A count glued to the keyword (`OFF8` → 8), or -1. */
  gluedCount: number;
  headerless: boolean;
}

const STANDARD = /^(ST)?(C)?(N)?(4)?(n)?$/;
const LETTERS = /^(ST|C|N|4|n)*$/;

/**
 * What a file that is not OFF looks like, by its first word (or, for binary STL, its size): a hint
 * for the error, since a student who drops a PLY, STL or OBJ file should learn what to do with it.
 */
function otherFormat(bytes: Uint8Array, word: string): string {
  const convert = ': Shading Lab reads OFF; convert it (MeshLab: File > Export Mesh As, .off)';
  if (bytes.length >= 84) {
    const n = bytes[80] | (bytes[81] << 8) | (bytes[82] << 16) | (bytes[83] << 24);
    if (n > 0 && 84 + 50 * n === bytes.length) return `; this is a binary STL file (${n} triangles)${convert}`;
  }
  const head = String.fromCharCode(...bytes.subarray(0, 8));
  if (head.startsWith('\x89PNG')) return '; this is an image (PNG), not a mesh';
  if (head.startsWith('\xff\xd8\xff')) return '; this is an image (JPEG), not a mesh';
  if (head.startsWith('GIF8')) return '; this is an image (GIF), not a mesh';
  if (head.startsWith('%PDF')) return '; this is a PDF document, not a mesh';
  if (head.startsWith('{\\rtf')) return '; this is a rich-text document (RTF): save it as plain text (in TextEdit: Format > Make Plain Text), or save the .off itself';
  const w = word.toLowerCase();
  if (w === 'ply') return `; this is a PLY file${convert}`;
  if (w === 'solid') return `; this is an STL file${convert}`;
  if (['v', 'vn', 'vt', 'f', 'o', 'g', 'mtllib', 'usemtl', 's'].includes(w)) return `; this looks like an OBJ file${convert}`;
  // (VRML's first line is a comment to an OFF reader)
  if (String.fromCharCode(...bytes.subarray(0, 5)) === '#VRML') return `; this is a VRML file${convert}`;
  // a web page: most often a model's page on GitHub or a course site, saved or linked in place of the file
  if (w === '<!doctype' || w.startsWith('<html') || w.startsWith('<head')) {
    return '; this is a web page (HTML), not the model: a page that shows a file is not the file. Save or link the raw file (on GitHub: the Raw button)';
  }
  if (w.startsWith('<?xml') || w.startsWith('<')) return `; this is an XML file (COLLADA or X3D?)${convert}`;
  return '';
}

/**
 * Reads the optional `[ST][C][N][4][n]OFF` keyword (and `BINARY`). Leaves the scanner after it, or
 * at the first count for a headerless file.
 */
export function readHeader(s: Scanner, warnings: WarningSet): VertexLayout {
  const layout: VertexLayout = {
    keyword: '', dim: 3, normal: false, color: false, texcoord: false, order: [],
    binary: false, gluedCount: -1, headerless: false,
  };
  if (!s.skip()) throw new OffParseError(s.line, 'empty file: expected an OFF header or vertex counts');
  const save = { pos: s.pos, line: s.line, lineStart: s.lineStart };
  const word = s.readWord()!;
  const line = s.tokLine;
  const at = word.toUpperCase().indexOf('OFF');
  if (at < 0) {
    if (/^\d+$/.test(word)) {
      // Headerless (the spec allows it): the first token is NVertices; rewind to it.
      s.pos = save.pos;
      s.line = save.line;
      s.lineStart = save.lineStart;
      layout.headerless = true;
      warnings.add('headerless', line, () => 'no OFF keyword: the file starts with the counts');
      return layout;
    }
    throw new OffParseError(line, `not an OFF file (found '${s.shownToken()}', expected the keyword OFF or vertex counts)${otherFormat(s.bytes, word)}`, s.tokColumn);
  }
  const prefix = word.slice(0, at);
  const off = word.slice(at, at + 3);
  const suffix = word.slice(at + 3);
  layout.keyword = word;
  if (off !== 'OFF') warnings.add('case', line, () => `keyword '${word}' is not upper case; read as ${prefix.toUpperCase()}OFF`);
  if (suffix !== '') {
    if (!/^\d+$/.test(suffix)) throw new OffParseError(line, `not an OFF file (found '${s.shownToken()}')`, s.tokColumn);
    layout.gluedCount = Number(suffix);
    layout.keyword = word.slice(0, at + 3);
    warnings.add('glued', line, () => `counts glued to the keyword ('${word}', as in ModelNet): read as '${layout.keyword} ${suffix}'`);
  }
  // a lower-case keyword ('coff') is read as upper case, so there it cannot carry the n flag
  const letters = off === 'OFF' ? prefix : prefix.toUpperCase();
  if (!LETTERS.test(letters)) throw new OffParseError(line, `not an OFF file (unknown header '${word}')`, s.tokColumn);
  if (!STANDARD.test(letters)) {
    warnings.add('order', line, () => `header letters '${prefix}' are not in the spec's order [ST][C][N][4][n]; the vertex data is read in the reverse order of the letters (MeshLab's NCOFF: position, colour, normal)`);
  }
  const tokens: string[] = letters.match(/ST|C|N|4|n/g) ?? [];
  for (const t of tokens.slice().reverse()) {
    if (t === 'N' || t === 'C' || t === 'ST') layout.order.push(t);
  }
  layout.normal = tokens.includes('N');
  layout.color = tokens.includes('C');
  layout.texcoord = tokens.includes('ST');
  if (tokens.includes('4')) {
    layout.dim = 4;
    warnings.add('4off', line, () => '4OFF: positions divided by w (some files, such as Geomview\'s hypercube, use w as a fourth spatial axis)');
  }
  if (tokens.includes('n')) {
    if (layout.gluedCount >= 0) throw new OffParseError(line, `'${word}': nOFF needs Ndim after the keyword`);
    s.skip();
    const ndim = s.readNumber();
    if (ndim !== 3) throw new OffParseError(s.tokLine, `N-dimensional OFF not supported (Ndim ${s.tokenText()}, only 3 is)`, s.tokColumn);
  }
  // `OFF BINARY` on the keyword's line
  if (layout.gluedCount < 0 && s.skipInline()) {
    const before = { pos: s.pos, line: s.line, lineStart: s.lineStart };
    if (s.readWord() === 'BINARY') layout.binary = true;
    else {
      s.pos = before.pos;
      s.line = before.line;
      s.lineStart = before.lineStart;
    }
  }
  return layout;
}
