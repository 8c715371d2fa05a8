import { afterEach, describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import { KERNEL_CHUNK, copyWhileDownloading, plainKernelUse } from '../../src/off/plain-kernel';
import { BREAKS, SPACES, coordinate, lcg, randomFile } from './random-off';

// The WebAssembly kernel (src/off/wasm/plain-records.as.ts) must read what the TypeScript paths
// read: each file is parsed with it and without it, and the two must agree in every array, bit
// for bit, in every warning, or give the same error (with its line and column).

type Outcome = { mesh?: ReturnType<typeof parseOff>; error?: string; line?: number; column?: number };
function outcome(text: string): Outcome {
  try {
    return { mesh: parseOff(text) };
  } catch (e) {
    const err = e as Error & { line?: number; column?: number };
    return { error: err.message, line: err.line, column: err.column };
  }
}

/** Parses `text` with the kernel (from any size) and without it; returns how many records the kernel read. */
function expectSameWithoutKernel(text: string): number {
  plainKernelUse.minBytes = 0;
  plainKernelUse.records = 0;
  const withKernel = outcome(text);
  const read = plainKernelUse.records;
  plainKernelUse.enabled = false;
  let without: Outcome;
  try {
    without = outcome(text);
  } finally {
    plainKernelUse.enabled = true;
  }
  expect(plainKernelUse.records).toBe(read);
  if (without.error !== undefined) {
    expect(withKernel.error).toBe(without.error);
    expect([withKernel.line, withKernel.column]).toEqual([without.line, without.column]);
    return read;
  }
  expect(withKernel.error).toBeUndefined();
  const [a, b] = [withKernel.mesh!, without.mesh!];
  // whole arrays compared as bytes: bit for bit, and fast at a hundred thousand records
  const bytes = (x?: ArrayBufferView) => x && Buffer.from(x.buffer, x.byteOffset, x.byteLength);
  expect(bytes(a.positions)!.equals(bytes(b.positions)!)).toBe(true);
  expect(a.origin).toEqual(b.origin);
  expect(bytes(a.faceStarts)!.equals(bytes(b.faceStarts)!)).toBe(true);
  expect(bytes(a.faceIndices)!.equals(bytes(b.faceIndices)!)).toBe(true);
  expect(a.faceIndices.length).toBe(b.faceIndices.length);
  expect(bytes(a.vertexColors)?.equals(bytes(b.vertexColors)!)).toBe(b.vertexColors && true);
  expect(bytes(a.faceColors)?.equals(bytes(b.faceColors)!)).toBe(b.faceColors && true);
  expect(a.warnings).toEqual(b.warnings);
  return read;
}

/**
 * A large OFF file of plain records, with now and then each thing the kernel does not read: a
 * comment, blank lines, a number with an exponent or too many digits, a vertex line with a colour,
 * a face with a colour, a polygon of more than 32 corners, a face split over two lines; and, in
 * `broken` files, one error somewhere (a bad token, an index out of range, a missing face).
 */
function largeFile(seed: number, nv: number, nf: number, odd: number, broken: boolean): string {
  const r = lcg(seed);
  const pick = <T,>(a: T[]): T => a[Math.floor(r() * a.length)];
  const br = pick(BREAKS);
  const parts: string[] = [`OFF${br}${nv} ${nf} 0${br}`];
  const errorAt = broken ? Math.floor(r() * (nv + nf)) : -1;
  for (let i = 0; i < nv; i++) {
    let line = [0, 1, 2].map(() => (r() < odd ? coordinate(r, true) : (r() * 20 - 10).toFixed(6))).join(r() < odd ? pick(SPACES) : ' ');
    if (r() < odd) line += pick(['', ` 255 0 0`, ' # a comment', `${br}${br}`, `${br}# a comment line`, '   ']);
    if (i === errorAt) line = pick(['1 2 x', '1,5 2 3', '1 2']);
    parts.push(line + (r() < odd ? pick(BREAKS) : br));
  }
  for (let f = 0; f < nf; f++) {
    const k = r() < odd ? pick([4, 5, 32, 33, 40]) : r() < 0.2 ? 4 : 3;
    const idx = Array.from({ length: k }, () => Math.floor(r() * nv));
    let line = `${k} ${idx.join(' ')}`;
    if (r() < odd) line = pick([line + ' 0.5 0.5 0.5', line + ' 12', line.replace(' ', br), line + ' # c', '0' + line, line + '\t']);
    if (nv + f === errorAt) line = pick([`3 0 1 ${nv}`, '3 0 1 -2', '3 0 1.0 2', 'x']);
    parts.push(line + (r() < odd ? pick(BREAKS) : br));
  }
  let text = parts.join('');
  if (r() < 0.3) text = text.replace(/\s+$/, ''); // no break after the last face
  if (broken && r() < 0.2) text = text.slice(0, Math.floor(text.length * (0.5 + r() / 2))); // cut short
  return text;
}

afterEach(() => {
  plainKernelUse.enabled = true;
  plainKernelUse.minBytes = 1 << 18;
});

describe('the WebAssembly kernel reads what the TypeScript paths read', () => {
  it('3000 random small files of every header and every kind of record', () => {
    let read = 0;
    for (let seed = 1; seed <= 3000; seed++) read += expectSameWithoutKernel(randomFile(seed));
    // (it reads some records of most of them: a test of the kernel, not only of the fallback)
    expect(read).toBeGreaterThan(3000);
  });

  it('large plain files, read almost whole by the kernel, across its calls of KERNEL_CHUNK records', () => {
    for (let seed = 1; seed <= 4; seed++) {
      const nv = KERNEL_CHUNK * 2 + 77 * seed;
      const nf = nv * 2 - 4;
      const read = expectSameWithoutKernel(largeFile(seed, nv, nf, 0, false));
      // every record but vertex 0 (which sets the base) and maybe the last face (without a break)
      expect(read).toBeGreaterThanOrEqual(nv + nf - 2);
    }
  });

  it('large files with records of every other kind among the plain ones, and with an error somewhere', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const nv = 2000 + Math.floor(lcg(seed)() * 20000);
      const read = expectSameWithoutKernel(largeFile(seed, nv, nv * 2, seed % 3 === 0 ? 0.01 : 0.001, seed % 2 === 0));
      expect(read).toBeGreaterThan(0);
    }
  });

  it('quads, whose room the parse projects from its first 1024 faces (inside one of the kernel’s calls)', () => {
    const nv = 5000;
    let text = `OFF\n${nv} ${KERNEL_CHUNK + 10} 0\n`;
    const r = lcg(7);
    for (let i = 0; i < nv; i++) text += `${r().toFixed(4)} ${r().toFixed(4)} ${r().toFixed(4)}\n`;
    for (let f = 0; f < KERNEL_CHUNK + 10; f++) text += f < 100 ? `3 0 1 2\n` : `4 ${f % nv} ${(f + 1) % nv} ${(f + 2) % nv} ${(f + 3) % nv}\n`;
    expect(expectSameWithoutKernel(text)).toBe(nv - 1 + KERNEL_CHUNK + 10);
  });

  it('files it leaves to the TypeScript paths: 4OFF, COFF, exponents throughout', () => {
    const r = lcg(3);
    const verts = Array.from({ length: 3000 }, () => [r(), r(), r()]);
    const faces = Array.from({ length: 3000 }, (_, f) => `3 ${f % 3000} ${(f + 1) % 3000} ${(f + 2) % 3000}`).join('\n');
    expectSameWithoutKernel(`4OFF\n3000 3000 0\n${verts.map((v) => v.join(' ') + ' 1').join('\n')}\n${faces}\n`);
    expectSameWithoutKernel(`COFF\n3000 3000 0\n${verts.map((v) => v.join(' ') + ' 1 0 0 1').join('\n')}\n${faces}\n`);
    const read = expectSameWithoutKernel(`OFF\n3000 3000 0\n${verts.map((v) => v.map((x) => x.toExponential(5)).join(' ')).join('\n')}\n${faces}\n`);
    expect(read).toBe(3000); // the faces
  });

  it('takes over the bytes a download copied as they came, and copies them itself for any other buffer', () => {
    const text = largeFile(9, 30000, 60000, 0.001, false);
    const file = new TextEncoder().encode(text);
    const expected = parseOff(file.slice());
    const download = (cut: number[]) => {
      const buffer = file.slice().buffer;
      const copy = copyWhileDownloading(buffer.byteLength)!;
      for (const at of [...cut, buffer.byteLength]) copy.piece(new Uint8Array(buffer, 0, at));
      copy.downloaded(buffer);
      return buffer;
    };
    const copies = plainKernelUse.copies;
    const mesh = parseOff(new Uint8Array(download([70000, 70001, 900000])));
    expect(plainKernelUse.copies).toBe(copies);
    expect(Buffer.from(mesh.positions.buffer).equals(Buffer.from(expected.positions.buffer))).toBe(true);
    expect(Buffer.from(mesh.faceIndices.buffer).equals(Buffer.from(expected.faceIndices.buffer))).toBe(true);
    // a buffer other than the one downloaded (unpacked, say): copied
    download([70000]);
    parseOff(file.slice());
    expect(plainKernelUse.copies).toBe(copies + 1);
    // a body longer than its announced size (the pieces past it are not copied): copied at the parse
    const buffer = file.slice().buffer;
    const copy = copyWhileDownloading(buffer.byteLength - 10)!;
    copy.piece(new Uint8Array(buffer, 0, buffer.byteLength - 10));
    copy.piece(new Uint8Array(buffer));
    copy.downloaded(buffer);
    parseOff(new Uint8Array(buffer));
    expect(plainKernelUse.copies).toBe(copies + 2);
  });
});
