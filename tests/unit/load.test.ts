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
