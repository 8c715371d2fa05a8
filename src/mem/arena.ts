/**
 * Scratch typed arrays carved one after another out of a buffer whose bytes are spent (in the edge
 * worker: the rest of the file's bytes after the face lists copied over them, see copyFaces), and
 * fresh ones once it is full, or without a buffer.
 *
 * Why: fresh memory costs 0.4–4.5 ms a megabyte the first time it is touched, on the machines
 * measured (the system maps and clears every page; bench/RESULTS.md), and finding a million
 * triangles' edges needs 24 MB of scratch: in memory already touched it takes about two thirds of
 * the time. Only for arrays that do not outlive the job: each is a view of the spent buffer, so
 * keeping one keeps all of it.
 */
export class Arena {
  private at: number;

  /** `buffer` from byte `from` on is free to write over. */
  constructor(private readonly buffer?: ArrayBuffer, from = 0) {
    this.at = from;
  }

  /** `n` 32-bit words; left-over contents unless `zero` (a fresh array is zero anyway). */
  u32(n: number, zero = false): Uint32Array {
    const v = this.take(4, n);
    return v ? (zero ? new Uint32Array(v.buffer, v.byteOffset, n).fill(0) : new Uint32Array(v.buffer, v.byteOffset, n)) : new Uint32Array(n);
  }

  i32(n: number): Int32Array {
    const v = this.take(4, n);
    return v ? new Int32Array(v.buffer, v.byteOffset, n) : new Int32Array(n);
  }

  u8(n: number): Uint8Array {
    return this.take(1, n) ?? new Uint8Array(n);
  }

  /** The next `n` elements of `size` bytes of the spent buffer, 4-byte aligned, if they fit. */
  private take(size: number, n: number): Uint8Array | undefined {
    if (!this.buffer) return undefined;
    const at = (this.at + 3) & ~3;
    if (at + n * size > this.buffer.byteLength) return undefined;
    this.at = at + n * size;
    return new Uint8Array(this.buffer, at, n * size);
  }
}
