/**
 * Broken OFF files made from good ones, as a student's editor, a truncated download or a bad
 * exporter makes them: bytes changed, spans cut or doubled, tokens put in, the end cut off, and for
 * a binary file its 4-byte words changed. Seeded: the same mutants on every run. Used by the unit
 * fuzz test (tests/unit/fuzz.test.ts) and the browser one (tests/e2e/robustness.spec.ts).
 */

/** xorshift32: the same mutants on every run. */
export function rng(seed: number): () => number {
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

export function mutate(src: Uint8Array, r: () => number, binaryFrom = -1): Uint8Array {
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
export function lineCount(b: Uint8Array): number {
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

export const BINARY_HEAD = 'OFF BINARY\n';

/** A binary OFF: a square of two triangles and a quad face, with or without face colours, either byte order. */
export function binaryFile(le: boolean, colour: boolean): Uint8Array {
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

