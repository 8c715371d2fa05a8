/**
 * Zero-filled typed arrays, taken from ones reserved (and touched) ahead of time where there are
 * some of that type and length, else fresh.
 *
 * Why: fresh memory costs 0.4–4.5 ms a megabyte the first time it is written, on the machines
 * measured (the system maps and clears every page; bench/RESULTS.md), and a million-triangle
 * file's parse and preparation ask for about 30 MB: 12–135 ms. The worker knows those sizes from
 * the file's counts, which come with its first bytes, and reserves the arrays while the rest
 * downloads (its thread is idle meanwhile); the parse and the preparation then write into memory
 * already mapped. A reserved array is zeros, as a fresh one is, so what they compute does not
 * depend on whether there was a reservation.
 */
type Zeroable = Float32Array | Uint32Array | Int32Array | Uint8Array;
type Kind<T extends Zeroable> = { new (n: number): T };

const reserved = new Map<Kind<Zeroable>, Map<number, Zeroable[]>>();

/** A zeroed array of `n` elements: a reserved one if there is one, else a fresh one. */
export function zeroed<T extends Zeroable>(C: Kind<T>, n: number): T {
  const list = reserved.get(C)?.get(n);
  const a = list?.pop();
  return a ? (a as T) : new C(n);
}

/**
 * Reserves a zeroed array for a later `zeroed(C, n)` and returns it, not yet touched: the caller may
 * write zeros over it, in steps, to bring its pages in before it is taken (see Prefault).
 */
export function reserve<T extends Zeroable>(C: Kind<T>, n: number): T {
  const a = new C(n);
  let bySize = reserved.get(C);
  if (!bySize) reserved.set(C, (bySize = new Map()));
  let list = bySize.get(n);
  if (!list) bySize.set(n, (list = []));
  list.push(a);
  return a;
}

/** How many reserved arrays no one has taken yet. */
export function reservedCount(): number {
  let n = 0;
  for (const bySize of reserved.values()) for (const list of bySize.values()) n += list.length;
  return n;
}

/** Drops the reserved arrays no one took (a file whose counts were wrong, or a failed parse). */
export function releaseReserved(): void {
  reserved.clear();
}

/**
 * Brings reserved arrays' pages in a few at a time (writing zeros over zeros), so the work can be
 * spread over the idle moments of a download instead of holding it up.
 */
export class Prefault {
  private queue: Zeroable[] = [];
  private done = 0;

  add(a: Zeroable): void {
    this.queue.push(a);
  }

  /** Touches about `bytes` more bytes; false once everything is touched. */
  step(bytes: number): boolean {
    while (bytes > 0 && this.queue.length) {
      const a = this.queue[0];
      const n = Math.min(a.length - this.done, Math.ceil(bytes / a.BYTES_PER_ELEMENT));
      a.fill(0, this.done, this.done + n);
      this.done += n;
      bytes -= n * a.BYTES_PER_ELEMENT;
      if (this.done === a.length) {
        this.queue.shift();
        this.done = 0;
      }
    }
    return this.queue.length > 0;
  }
}
