import { describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import { Scanner } from '../../src/off/scanner';
import { plainFace, plainFaceLine, plainNumberLine, plainRecords } from '../../src/off/plain-records';
import { randomFile } from './random-off';

// The fast paths of plain-records.ts must read what the general path reads: each file is parsed
// twice, with them and without them (the general path alone), and the two must agree in every
// array, bit for bit, and in every warning, or give the same error.

const enc = new TextEncoder();

type Outcome = { mesh?: ReturnType<typeof parseOff>; error?: string };
function outcome(text: string): Outcome {
  try {
    return { mesh: parseOff(text) };
  } catch (e) {
    return { error: (e as Error).message };
  }
}

function expectSameAsGeneral(text: string): void {
  const fast = outcome(text);
  plainRecords.enabled = false;
  let general: Outcome;
  try {
    general = outcome(text);
  } finally {
    plainRecords.enabled = true;
  }
  if (general.error !== undefined) {
    expect(fast.error).toBe(general.error);
    return;
  }
  expect(fast.error).toBeUndefined();
  const [a, b] = [fast.mesh!, general.mesh!];
  // bit for bit: the same doubles, rounded to the same floats
  expect(Array.from(a.positions)).toEqual(Array.from(b.positions));
  expect(a.origin).toEqual(b.origin);
  expect(Array.from(a.faceStarts)).toEqual(Array.from(b.faceStarts));
  expect(Array.from(a.faceIndices)).toEqual(Array.from(b.faceIndices));
  expect(a.vertexColors && Array.from(a.vertexColors)).toEqual(b.vertexColors && Array.from(b.vertexColors));
  expect(a.faceColors && Array.from(a.faceColors)).toEqual(b.faceColors && Array.from(b.faceColors));
  expect(a.warnings).toEqual(b.warnings);
}

describe('the fast paths for plain records read what the general path reads', () => {
  it('plain vertex and face lines, and each of the other forms of a number', () => {
    expectSameAsGeneral('OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n');
    expectSameAsGeneral('OFF\r\n4 1 0\r\n-0.5 +1.25 3.\r\n.5 -.5 007\r\n-0 0.000000000000000000001 123456789012345\r\n1 2 3\r\n4 0 1 2 3\r\n');
    expectSameAsGeneral('OFF\r4 1 0\r\t1\v2\f3  \r1 2 3\r1 2 3\r1 2 3\r3\t0  1 2 \r');
    // beyond the fast path: 16 and 17 digits, scales past 1e-22, an exponent, nan, a number ended by a letter
    expectSameAsGeneral('OFF\n4 1 0\n1234567890123456 12345678901234567 0.00000000000000000000000001\n1e3 2.5E-2 nan\n1 2 3x\n0 0 0\n3 0 1 2\n');
    // faces: a colour, a split face, a short one, leading zeros, an index out of range
    expectSameAsGeneral('OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n3 0\n1 2\n2 0 1\n03 00 01 02\n');
    expectSameAsGeneral('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n');
    // tokens that run two numbers together
    expectSameAsGeneral('OFF\n3 1 0\n0 0 0\n1-2 3\n0 1 0\n3 0 1 2\n');
    expectSameAsGeneral('OFF\n3 1 0\n0 0 0\n0.5.5 2\n0 1 0\n3 0 1 2\n');
    // no break after the last face
    expectSameAsGeneral('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2');
  });

  it('3000 random files of mostly plain records (OFF, COFF, NOFF, CNOFF, 4OFF, STOFF), with every other kind among them', () => {
    for (let seed = 1; seed <= 3000; seed++) expectSameAsGeneral(randomFile(seed));
  });

  it('take a line only when it is exactly what they read, and leave the scanner untouched otherwise', () => {
    const out = new Float64Array(3);
    const take = (line: string) => {
      const s = new Scanner(enc.encode(line));
      const ok = plainNumberLine(s, out, 3);
      return { ok, pos: s.pos };
    };
    expect(take('1 2 3\n')).toEqual({ ok: true, pos: 5 });
    expect(Array.from(out)).toEqual([1, 2, 3]);
    expect(take('1 2 3   ')).toEqual({ ok: true, pos: 8 });
    for (const refused of ['1 2\n', '1 2 3 4\n', '1 2 3 # c\n', '1 2 3#\n', '1e2 2 3\n', '1 2 x\n', '1,5 2 3\n', '- 2 3\n', '. 2 3\n', '1 2\n3\n', '1234567890123456 2 3\n', '1-2 3\n', '1+2 3\n', '0.5.5 2\n']) {
      expect(take(refused), refused).toEqual({ ok: false, pos: 0 });
    }
    const idx = new Uint32Array(32);
    const colour = new Float64Array(4);
    // [corners, colour numbers, where the scanner stands], or [-1, -1, 0]: refused, untouched
    const face = (line: string, nv = 10) => {
      const s = new Scanner(enc.encode(line));
      return plainFaceLine(s, idx, nv, colour) ? [plainFace.corners, plainFace.colours, s.pos] : [-1, -1, s.pos];
    };
    expect(face('3 0 1 2\n')).toEqual([3, 0, 7]);
    expect(Array.from(idx.subarray(0, 3))).toEqual([0, 1, 2]);
    expect(face('4 9 8 7 6')).toEqual([4, 0, 9]);
    expect(face('3 0 1 2 255 0 0.5 \n')).toEqual([3, 3, 18]);
    expect(Array.from(colour.subarray(0, 3))).toEqual([255, 0, 0.5]);
    expect(face('3 0 1 2\t7\r\n')).toEqual([3, 1, 9]);
    for (const refused of ['2 0 1\n', '3 0 1\n2\n', '3 0 1 2 1 2 3 4 5\n', '3 0 1 2 1e3\n', '3 0 1 2 0.5 # c\n', '3 0 1 2 # c\n', '3 0 1 10\n', '3 0 -1 2\n', '3 0 1.0 2\n', '3 +0 1 2\n', '33 0 1 2\n', '3 0 1 99999999999\n', '3 0 1+2\n', '3 0 1-2 3\n']) {
      expect(face(refused), refused).toEqual([-1, -1, 0]);
    }
  });
});
