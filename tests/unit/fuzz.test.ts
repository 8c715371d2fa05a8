import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { parseOff } from '../../src/off/parse-off';
import { OffParseError } from '../../src/off/off-error';
import type { OffMesh } from '../../src/off/off-mesh';
import { copyFaces, facesOf, findEdges, prepareMesh } from '../../src/mesh/mesh-data';

/**
 * Broken files as a student's editor, a truncated download or a bad exporter makes them: the corpus's
 * small files (and binary ones made here) with bytes changed, spans cut or doubled, tokens put in
 * and the end cut off. Whatever comes in, `parseOff` returns a mesh that holds together (and that
 * `prepareMesh` turns into finite GPU data) or throws an OffParseError with a line inside the file:
 * never a TypeError, a RangeError or an index past the vertices. Seeded, so a failure repeats.
 */
const CORPUS = join(__dirname, '../../../shared/off/corpus');
const MUTANTS_PER_FILE = Number(process.env.FUZZ_N ?? 120);
const SEED = Number(process.env.FUZZ_SEED ?? 0x9e3779b9);

/** xorshift32: the same mutants on every run. */
function rng(seed: number): () => number {
  let x = seed >>> 0 || 1;
  return () => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x / 4294967296;
  };
}

const TOKENS = [
  '-1', '0', '3', '4', '1e309', '-1e309', 'nan', 'NaN', 'inf', '-inf', '1.5e-400', '-0', '0x10', '99999999999',
  '4294967296', '2147483647', '#', '# x\n', '\n', '\r\n', '\t', ' ', '1.', '.5', '+', '-', 'e5', '1e', 'OFF', 'COFF',
  'BINARY', '\0', '\u00e9', '3 0 1 2', '1 2 3 4 5 6 7 8 9',
];

/** Words a binary file's count, index or float may become. */
const WORDS: ((dv: DataView, o: number, le: boolean) => void)[] = [
  (dv, o, le) => dv.setFloat32(o, NaN, le),
  (dv, o, le) => dv.setFloat32(o, Infinity, le),
  (dv, o, le) => dv.setFloat32(o, -2.5, le),
  (dv, o, le) => dv.setFloat32(o, 300, le),
  (dv, o, le) => dv.setInt32(o, -1, le),
  (dv, o, le) => dv.setInt32(o, 1, le),
  (dv, o, le) => dv.setInt32(o, 2, le),
  (dv, o, le) => dv.setInt32(o, 4, le),
  (dv, o, le) => dv.setInt32(o, 0x7fffffff, le),
];

function mutate(src: Uint8Array, r: () => number, binaryFrom = -1): Uint8Array {
  const at = (n: number) => Math.floor(r() * n);
  let b = src;
  const edits = 1 + at(4);
  for (let k = 0; k < edits; k++) {
    const n = b.length;
    const p = at(n + 1);
    if (binaryFrom >= 0 && r() < 0.7) {
      // a binary file: one of its 4-byte words (a count, an index or a float) changed
      const words = Math.floor((n - binaryFrom) / 4);
      if (words <= 0) continue;
      const c = b.slice();
      WORDS[at(WORDS.length)](new DataView(c.buffer), binaryFrom + 4 * at(words), r() < 0.5);
      b = c;
      continue;
    }
    switch (at(6)) {
      case 0: {
        // one byte changed: half the time to a digit or separator, else to anything
        if (n === 0) break;
        const c = b.slice();
        c[Math.min(p, n - 1)] = r() < 0.5 ? ' 0123456789-.e\n#'.charCodeAt(at(16)) : at(256);
        b = c;
        break;
      }
      case 1: {
        // a span cut out
        const q = Math.min(n, p + 1 + at(40));
        b = concat(b.subarray(0, p), b.subarray(q));
        break;
      }
      case 2: {
        // a span doubled
        const q = Math.min(n, p + 1 + at(60));
        b = concat(b.subarray(0, q), b.subarray(p, q), b.subarray(q));
        break;
      }
      case 3: {
        // a token put in, with a space on either side half the time
        const t = TOKENS[at(TOKENS.length)];
        const s = r() < 0.5 ? ` ${t} ` : t;
        b = concat(b.subarray(0, p), new TextEncoder().encode(s), b.subarray(p));
        break;
      }
      case 4:
        // the end cut off (a download that stopped)
        b = b.subarray(0, p);
        break;
      default: {
        // a number on the line changed into another one
        const text = new TextDecoder('latin1').decode(b);
        const re = /-?\d+(\.\d+)?/g;
        re.lastIndex = p;
        const m = re.exec(text);
        if (!m) break;
        const t = TOKENS[at(8)];
        b = concat(b.subarray(0, m.index), new TextEncoder().encode(t), b.subarray(m.index + m[0].length));
      }
    }
  }
  return b;
}

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((s, p) => s + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

/** Line breaks in the file, counted as the parser counts them (\n, \r\n or a lone \r): an error's line is at most this + 1. */
function lineCount(b: Uint8Array): number {
  let n = 1;
  for (let i = 0; i < b.length; i++) {
    if (b[i] === 10) n++;
    else if (b[i] === 13) {
      n++;
      if (b[i + 1] === 10) i++;
    }
  }
  return n;
}

const BINARY_HEAD = 'OFF BINARY\n';

/** A binary OFF: a square of two triangles and a quad face, with or without face colours, either byte order. */
function binaryFile(le: boolean, colour: boolean): Uint8Array {
  const head = new TextEncoder().encode(BINARY_HEAD);
  const w: ['i' | 'f', number][] = [['i', 5], ['i', 2], ['i', 0]];
  for (const v of [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 1]) w.push(['f', v]);
  w.push(['i', 3], ['i', 0], ['i', 1], ['i', 4]);
  if (colour) w.push(['i', 3], ['f', 1], ['f', 0], ['f', 0]);
  else w.push(['i', 0]);
  w.push(['i', 4], ['i', 0], ['i', 1], ['i', 2], ['i', 3], ['i', 0]);
  const out = new Uint8Array(head.length + w.length * 4);
  out.set(head);
  const dv = new DataView(out.buffer, head.length);
  w.forEach(([t, v], i) => (t === 'i' ? dv.setInt32(i * 4, v, le) : dv.setFloat32(i * 4, v, le)));
  return out;
}

/** What every parsed mesh must hold, whatever the file was. */
function checkMesh(m: OffMesh): void {
  const nv = m.vertexCount;
  expect(m.positions.length).toBe(nv * 3);
  for (let i = 0; i < m.positions.length; i++) if (!Number.isFinite(m.positions[i])) throw new Error(`position ${i} is ${m.positions[i]}`);
  expect(m.origin.every(Number.isFinite)).toBe(true);
  expect(m.faceStarts.length).toBe(m.faceCount + 1);
  expect(m.faceStarts[0]).toBe(0);
  expect(m.faceStarts[m.faceCount]).toBe(m.faceIndices.length);
  for (let f = 0; f < m.faceCount; f++) if (m.faceStarts[f + 1] - m.faceStarts[f] < 3) throw new Error(`face ${f} has ${m.faceStarts[f + 1] - m.faceStarts[f]} corners`);
  for (let i = 0; i < m.faceIndices.length; i++) if (m.faceIndices[i] >= nv) throw new Error(`corner ${i} is vertex ${m.faceIndices[i]} of ${nv}`);
  if (m.vertexColors) expect(m.vertexColors.length).toBe(nv * 4);
  if (m.faceColors) expect(m.faceColors.length).toBe(m.faceCount * 4);
  for (const c of [m.vertexColors, m.faceColors]) if (c) for (let i = 0; i < c.length; i++) if (!(c[i] >= 0 && c[i] <= 1)) throw new Error(`colour ${i} is ${c[i]}`);
  if (m.vertexNormals) expect(m.vertexNormals.length).toBe(nv * 3);

  const d = prepareMesh(m);
  const n = d.positions.length / 3;
  expect(d.normals.length).toBe(d.positions.length);
  for (let i = 0; i < d.normals.length; i++) if (!Number.isFinite(d.normals[i])) throw new Error(`normal ${i} is ${d.normals[i]}`);
  expect(d.indices.length % 3).toBe(0);
  for (let i = 0; i < d.indices.length; i++) if (d.indices[i] >= n) throw new Error(`index ${i} is ${d.indices[i]} of ${n}`);
  for (let i = 0; i < d.edges.length; i++) if (d.edges[i] >= n) throw new Error(`edge end ${i} is ${d.edges[i]} of ${n}`);
  expect(d.sideFlags.length).toBe(d.indices.length / 3);
  if (d.fileColors) expect(d.fileColors.length).toBe(n * 4);
  // the worker's way to the same edges: a copy of the face lists written over a spent buffer
  const w = findEdges(copyFaces(facesOf(m), new ArrayBuffer(m.faceIndices.length * 8 + 64)));
  expect([Array.from(w.edges), Array.from(w.boundaryEdges), w.sealed]).toEqual([Array.from(d.edges), Array.from(d.boundaryEdges), d.sealed]);
  expect(Number.isFinite(d.radius) && d.radius >= 0).toBe(true);
  expect(d.center.every(Number.isFinite)).toBe(true);
}

const files: [string, Uint8Array][] = readdirSync(CORPUS)
  .filter((f) => f.endsWith('.off') && statSync(join(CORPUS, f)).size < Number(process.env.FUZZ_MAX_BYTES ?? 60_000))
  .sort()
  .map((f) => [f, new Uint8Array(readFileSync(join(CORPUS, f)))]);
files.push(['binary big-endian', binaryFile(false, true)], ['binary little-endian', binaryFile(true, false)]);

describe('broken files: a mesh that holds together, or an error with its line', () => {
  it('takes the corpus files it mutates (small ones) and two binary files', () => expect(files.length).toBeGreaterThan(20));
  files.forEach(([name, bytes], fi) => {
    it(name, () => {
      const r = rng(SEED ^ (fi * 7919 + 1));
      let parsed = 0;
      let errors = 0;
      for (let k = 0; k < MUTANTS_PER_FILE; k++) {
        const b = mutate(bytes, r, name.startsWith('binary') ? BINARY_HEAD.length : -1);
        let m: OffMesh;
        try {
          m = parseOff(b);
        } catch (e) {
          if (!(e instanceof OffParseError)) throw new Error(`mutant ${k}: ${String(e)}\n${new TextDecoder('latin1').decode(b).slice(0, 400)}`);
          expect(e.line).toBeGreaterThanOrEqual(1);
          expect(e.line).toBeLessThanOrEqual(lineCount(b) + 1);
          expect(e.detail.length).toBeGreaterThan(5);
          errors++;
          continue;
        }
        try {
          checkMesh(m);
        } catch (e) {
          throw new Error(`mutant ${k}: ${String(e)}\n${new TextDecoder('latin1').decode(b).slice(0, 400)}`);
        }
        parsed++;
      }
      // both outcomes happen: the mutations neither break every file nor leave every file whole
      expect(parsed + errors).toBe(MUTANTS_PER_FILE);
      if (name !== 'assimp_empty.off') expect(errors).toBeGreaterThan(0);
    });
  });
});
