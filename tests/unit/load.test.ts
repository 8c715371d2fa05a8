import { describe, expect, it } from 'vitest';
import { ChunkAssembler } from '../../src/load/worker-protocol';

describe('ChunkAssembler (a download into one buffer)', () => {
  const chunks = [Uint8Array.of(1, 2, 3), Uint8Array.of(4), new Uint8Array(0), Uint8Array.of(5, 6)];
  it('fills a buffer of the announced size and returns it without a copy', () => {
    const a = new ChunkAssembler(6);
    const loaded = chunks.map((c) => a.add(c));
    expect(loaded).toEqual([3, 4, 4, 6]);
    const out = a.done();
    expect(Array.from(new Uint8Array(out))).toEqual([1, 2, 3, 4, 5, 6]);
    expect(out.byteLength).toBe(6);
  });
  it('grows when the size is unknown (0) or announced too small, and trims when too large', () => {
    for (const total of [0, 2, 100]) {
      const a = new ChunkAssembler(total);
      for (const c of chunks) a.add(c);
      expect(Array.from(new Uint8Array(a.done())), `total ${total}`).toEqual([1, 2, 3, 4, 5, 6]);
    }
    const big = new ChunkAssembler(0);
    const block = new Uint8Array(700_000).fill(7);
    for (let i = 0; i < 5; i++) big.add(block);
    const out = new Uint8Array(big.done());
    expect(out.length).toBe(3_500_000);
    expect(out.every((b) => b === 7)).toBe(true);
  });
});

describe('readBody (a download or a dropped file, read into one buffer with progress)', async () => {
  const { readBody } = await import('../../src/load/fetch-bytes');
  const data = new Uint8Array(300_000);
  for (let i = 0; i < data.length; i++) data[i] = (i * 7 + (i >> 8)) & 255;
  /** A byte stream (BYOB readers allowed) that hands out at most `piece` bytes a pull. */
  const byteStream = (bytes: Uint8Array, piece: number) => {
    let at = 0;
    return new ReadableStream({
      type: 'bytes',
      pull(c) {
        if (at >= bytes.length) {
          c.close();
          return c.byobRequest?.respond(0); // (a pending BYOB read is answered: done)
        }
        const n = Math.min(piece, bytes.length - at);
        const req = c.byobRequest;
        if (req?.view) {
          const k = Math.min(n, req.view.byteLength);
          new Uint8Array(req.view.buffer, req.view.byteOffset, k).set(bytes.subarray(at, at + k));
          at += k;
          req.respond(k);
        } else {
          c.enqueue(bytes.slice(at, at + n));
          at += n;
        }
      },
    }) as ReadableStream<Uint8Array>;
  };
  const read = async (stream: ReadableStream<Uint8Array>, total: number) => {
    const seen: number[] = [];
    const out = await readBody(stream, total, (loaded, t, received) => {
      expect(t).toBe(total);
      expect(received.length).toBe(loaded);
      // what a callback is shown is what came so far
      expect(received[loaded - 1]).toBe(data[loaded - 1]);
      seen.push(loaded);
    });
    return { out: new Uint8Array(out), seen };
  };
  it('every byte, in order, with progress rising to the end, whatever the announced size and the stream kind', async () => {
    const cases: [string, () => ReadableStream<Uint8Array>, number][] = [
      ['byte stream, size known', () => byteStream(data, 40_000), data.length],
      ['byte stream, size unknown', () => byteStream(data, 40_000), 0],
      ['byte stream, announced too small', () => byteStream(data, 40_000), 100_000],
      ['byte stream, announced too large', () => byteStream(data, 40_000), 400_000],
      ['a Blob\'s stream', () => new Blob([data]).stream() as ReadableStream<Uint8Array>, data.length],
    ];
    for (const [name, stream, total] of cases) {
      const { out, seen } = await read(stream(), total);
      expect(out.length, name).toBe(data.length);
      expect(out.every((b, i) => b === data[i]), name).toBe(true);
      // (the byte streams come in 40 kB pieces; Node's Blob stream gives what it has at once)
      if (name.startsWith('byte')) expect(seen.length, name).toBeGreaterThan(1);
      expect(seen.every((n, i) => i === 0 || n > seen[i - 1]), name).toBe(true);
      expect(seen.at(-1), name).toBe(data.length);
    }
  });
});

describe('memory reserved from a file\'s counts while it downloads', async () => {
  const { reserveForFile } = await import('../../src/load/reserve-mesh');
  const { releaseReserved, reservedCount, zeroed, reserve, Prefault } = await import('../../src/mem/zeroed');
  const { parseOff, peekCounts } = await import('../../src/off/parse-off');
  const { prepareMeshInStages } = await import('../../src/mesh/mesh-data');
  /** An n×n grid of vertices (triangles, or quads), with a header comment: over 1 MB at n = 200. */
  const grid = (n: number, header: string, quads = false, extra = '') => {
    const v: string[] = [];
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) v.push(`${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(Math.sin(i + j) / 9).toFixed(6)}${extra}`);
    const f: string[] = [];
    for (let i = 0; i + 1 < n; i++) for (let j = 0; j + 1 < n; j++) {
      const a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      if (quads) f.push(`4 ${a} ${b} ${d} ${c}`);
      else f.push(`3 ${a} ${b} ${d}`, `3 ${a} ${d} ${c}`);
    }
    return new TextEncoder().encode(`${header}\n# made by the test\n${n * n} ${f.length} 0\n${v.join('\n')}\n${f.join('\n')}\n`);
  };

  it('peekCounts: the layout and counts of a head; nothing where they are cut off, binary or broken', () => {
    const file = grid(20, 'NOFF', false, ' 0 0 1');
    const c = peekCounts(file.subarray(0, 40))!;
    expect([c.nv, c.nf, c.layout.normal]).toEqual([400, 722, true]);
    expect(peekCounts(file.subarray(0, 28))).toBeUndefined(); // "400 72": the face count cut off
    expect(peekCounts(new TextEncoder().encode('OFF BINARY\n'))).toBeUndefined();
    expect(peekCounts(new TextEncoder().encode('OFF\n-3 2 0\n'))).toBeUndefined();
    expect(peekCounts(new TextEncoder().encode('4 2 0\n0 0 0\n'))).toMatchObject({ nv: 4, nf: 2 }); // headerless
  });

  it('the parse and the preparation take every array reserved for a triangle mesh, and compute the same', () => {
    for (const [header, extra] of [['OFF', ''], ['NOFF', ' 0 0 1'], ['COFF', ' 1 0 0 1']]) {
      const file = grid(200, header, false, extra);
      expect(file.length).toBeGreaterThan(1 << 20);
      const plain = prepareMeshInStages(parseOff(file)).mesh;
      const r = reserveForFile(file.subarray(0, 100), file.length)!;
      expect(r, header).not.toBeNull();
      expect(r.sizes).toEqual({ vertices: 40000, triangles: 2 * 199 * 199, vertexColors: header === 'COFF' });
      const p = r.prefault;
      const n = reservedCount();
      expect(n).toBe(header === 'COFF' ? 7 : 6);
      while (p.step(1 << 16));
      const off = parseOff(file);
      const { mesh } = prepareMeshInStages(off);
      expect(reservedCount(), header).toBe(0);
      for (const k of ['positions', 'normals', 'packedNormals', 'indices', 'sideFlags'] as const) {
        expect(Array.from(mesh[k]), `${header} ${k}`).toEqual(Array.from(plain[k]));
      }
      releaseReserved();
    }
  });

  it('quads: what does not match is left over and released; small, binary or impossible files: no reservation', () => {
    const file = grid(200, 'OFF', true);
    reserveForFile(file.subarray(0, 100), file.length);
    prepareMeshInStages(parseOff(file));
    expect(reservedCount()).toBe(1); // the triangle bytes (2 a face, not 1); the corner list, 3 a face, is taken and grown
    releaseReserved();
    expect(reservedCount()).toBe(0);
    expect(reserveForFile(grid(20, 'OFF').subarray(0, 100), 20_000)).toBeNull();
    expect(reserveForFile(new TextEncoder().encode('OFF\n1000000 2000000 0\n'), 2 << 20)).toBeNull(); // cannot fit
    expect(reserveForFile(new TextEncoder().encode('OFF BINARY\n'), 2 << 20)).toBeNull();
  });

  it('zeroed: a reserved array of that type and length if there is one, else fresh; Prefault writes zeros in steps', () => {
    const r = reserve(Float32Array, 5);
    expect(zeroed(Uint32Array, 5)).not.toBe(r);
    expect(zeroed(Float32Array, 4)).not.toBe(r);
    expect(zeroed(Float32Array, 5)).toBe(r);
    expect(zeroed(Float32Array, 5)).not.toBe(r); // taken once
    const p = new Prefault();
    const a = reserve(Uint32Array, 3), b = reserve(Uint8Array, 6);
    p.add(a);
    p.add(b);
    expect(p.step(8)).toBe(true); // 2 words of a
    expect(p.step(8)).toBe(true); // the last word of a, 4 bytes of b
    expect(p.step(8)).toBe(false);
    expect([...a, ...b].every((x) => x === 0)).toBe(true);
    releaseReserved();
  });
});

describe('gzip files (bunny.off.gz): decompressed before the parse', async () => {
  const { gzipSync } = await import('node:zlib');
  const { readFileSync } = await import('node:fs');
  const { loadMesh, LoadError } = await import('../../src/load/load-mesh');
  const { parseOff } = await import('../../src/off/parse-off');
  const plain = readFileSync(new URL('../../public/models/cube-face-colors.off', import.meta.url));
  it('a gzip file loads as the file inside it does (here, without workers: on this thread)', async () => {
    const gz = gzipSync(plain);
    expect([gz[0], gz[1]]).toEqual([0x1f, 0x8b]);
    const a = await loadMesh(new Uint8Array(gz), 'cube.off.gz');
    const b = await loadMesh(new Uint8Array(plain), 'cube.off');
    expect(a.mesh.stats).toEqual(b.mesh.stats);
    expect(Array.from(a.mesh.positions)).toEqual(Array.from(b.mesh.positions));
    expect(Array.from(a.mesh.fileColors!)).toEqual(Array.from(b.mesh.fileColors!));
    expect(a.bytes).toBe(plain.length); // the size of what was parsed
  });
  it('a broken one is a LoadError that says so; parseOff, handed one, says to decompress it', async () => {
    const gz = gzipSync(plain).subarray(0, 40);
    const err = await loadMesh(new Uint8Array(gz), 'cut.off.gz').then(() => null, (e) => e);
    expect(err).toBeInstanceOf(LoadError);
    expect(err.message).toMatch(/^cut\.off\.gz: the file is gzip-compressed but could not be decompressed \(.*\): it may be cut short$/);
    expect(() => parseOff(gzipSync(plain))).toThrow(/gzip-compressed \(\.gz\): decompress it first/);
  });
});
