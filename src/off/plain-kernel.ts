import { kernelInstance, kernelModule } from '../mem/kernel-module';
import kernelBase64 from './wasm/plain-records.wasm';
import type { Scanner } from './scanner';
import type { Box } from './parse-ascii';
import { kernelMemory, leaveKernelMemory } from '../mem/kernel-memory';

/**
 * The fast paths of plain-records.ts compiled to WebAssembly (wasm/plain-records.as.ts), over
 * thousands of records a call: a large plain file (a million triangles: 36.7 MB) is parsed in
 * 0.52–0.61x the minimal byte scanner's time in a worker of Chromium, where plainNumberLine and
 * plainFaceLine under V8's JIT took 0.94x (bench/RESULTS.md, the twenty-ninth session). The
 * kernel reads what those read, the same way (the same values, the same lines), and stops at the
 * first record that is not plain; parseAsciiBody then reads that one as it reads any, and goes on.
 *
 * Where WebAssembly cannot run (a Content-Security-Policy without 'wasm-unsafe-eval', an old
 * engine), or for a small file, there is no kernel and the parse takes the TypeScript paths alone.
 */

/**
 * Whether parses use the kernel (tests turn it off to read the same bytes without it), from how
 * many bytes after the counts (below, it is not worth its set-up: a copy of the bytes, an
 * instance), and how many records it has read and whole files it has copied (for tests).
 */
export const plainKernelUse = { enabled: true, minBytes: 1 << 18, records: 0, copies: 0 };

/** Records a call reads at most: V8 runs a WebAssembly function as first compiled until it is called again, so calls are kept short enough for the optimised code to take over early in a large file. */
export const KERNEL_CHUNK = 16384;

/** The kernel's own data (its constants and globals) lies below this address; the file's bytes start here. */
const BYTES_AT = 1 << 16;

/** Room for one call's indices: KERNEL_CHUNK triangles or quads (a call of larger faces stops where it ends). */
const INDEX_ROOM = KERNEL_CHUNK * 4;

interface Exports {
  vertices(p: number, n: number, line: number, lineStart: number, count: number, out: number, bx: number, by: number, bz: number): number;
  faces(p: number, n: number, line: number, lineStart: number, count: number, nv: number, indices: number, room: number, starts: number, len: number): number;
  setBox(lx: number, ly: number, lz: number, hx: number, hy: number, hz: number): void;
  box(i: number): number;
  stopPos(): number;
  stopLine(): number;
  stopLineStart(): number;
  lastLine(): number;
}

const compiled = () => kernelModule(kernelBase64);

/** The memory the kernel needs over a file of `n` bytes: its data, the bytes, room for one call's records (see PlainKernel's constructor). */
function memoryFor(n: number): number {
  return ((BYTES_AT + n + 7) & ~7) + INDEX_ROOM * 4 + KERNEL_CHUNK * 4;
}

/** A download's bytes, copied into a kernel's memory as they came (see copyWhileDownloading). */
interface FileCopy {
  mem: WebAssembly.Memory;
  copied: number;
  of?: ArrayBuffer;
}
let copy: FileCopy | undefined;

/**
 * Copies a download of `total` bytes into a memory for the kernel as its pieces come (`received`:
 * all the bytes so far), so that the parse need not copy the whole file when it starts: the
 * worker's thread mostly waits for the pieces meanwhile. `downloaded` then says which buffer the
 * bytes ended in; the parse of that buffer takes the memory over. Undefined where the kernel
 * would not read the file (too small, or no WebAssembly).
 */
export function copyWhileDownloading(total: number): { piece(received: Uint8Array): void; downloaded(bytes: ArrayBuffer | undefined): void } | undefined {
  copy = undefined;
  if (!plainKernelUse.enabled || total < plainKernelUse.minBytes || !compiled()) return undefined;
  let mem: WebAssembly.Memory;
  try {
    mem = new WebAssembly.Memory({ initial: Math.ceil(memoryFor(total) / 65536) });
  } catch {
    return undefined;
  }
  const c: FileCopy = { mem, copied: 0 };
  copy = c;
  return {
    piece(received) {
      if (copy !== c || received.length > total) return;
      new Uint8Array(mem.buffer, BYTES_AT + c.copied, received.length - c.copied).set(received.subarray(c.copied));
      c.copied = received.length;
    },
    downloaded(bytes) {
      if (copy !== c) return;
      if (bytes && bytes.byteLength === c.copied) c.of = bytes;
      else copy = undefined;
    },
  };
}

/** Where a kernel call left off, for the scanner. */
function resume(s: Scanner, x: Exports): void {
  s.pos = x.stopPos() - BYTES_AT;
  s.line = x.stopLine();
  s.lineStart = x.stopLineStart() - BYTES_AT;
  s.tokLine = x.lastLine();
}

/**
 * The kernel over the scanner's bytes, or undefined (see above). Its memory holds a copy of the
 * bytes and room for one call's records; when the parse is done (done()), the preparation's kernel
 * takes it over.
 */
export class PlainKernel {
  private readonly x: Exports;
  private readonly mem: WebAssembly.Memory;
  private readonly n: number;
  private readonly out: number;
  private readonly starts: number;

  static over(s: Scanner): PlainKernel | undefined {
    if (!plainKernelUse.enabled || s.bytes.length - s.pos < plainKernelUse.minBytes) return undefined;
    const m = compiled();
    if (!m) return undefined;
    try {
      return new PlainKernel(m, s.bytes);
    } catch {
      // out of memory for the copy, or an instance refused
      return undefined;
    }
  }

  private constructor(m: WebAssembly.Module, bytes: Uint8Array) {
    this.n = BYTES_AT + bytes.length;
    this.out = (this.n + 7) & ~7;
    this.starts = this.out + INDEX_ROOM * 4;
    const copied = copy?.of === bytes.buffer && bytes.byteOffset === 0 && copy.copied === bytes.length ? copy.mem : undefined;
    copy = undefined;
    this.mem = copied ?? kernelMemory(memoryFor(bytes.length));
    this.x = kernelInstance<Exports>(m, this.mem);
    if (!copied) {
      new Uint8Array(this.mem.buffer, BYTES_AT, bytes.length).set(bytes);
      plainKernelUse.copies++;
    }
  }

  /**
   * Reads up to `count` plain vertex lines of three numbers from the scanner's place (a record's
   * start, after skip) into `positions` from vertex `i`, less `base`, as parseAsciiBody stores
   * them, and adds them to `box`; the scanner then stands where the first record not read
   * starts. Returns how many.
   */
  vertices(s: Scanner, positions: Float32Array, i: number, count: number, base: readonly number[], box: Box): number {
    this.x.setBox(box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]);
    const r = this.x.vertices(BYTES_AT + s.pos, this.n, s.line, BYTES_AT + s.lineStart, Math.min(count, KERNEL_CHUNK), this.out, base[0], base[1], base[2]);
    if (r > 0) {
      plainKernelUse.records += r;
      for (let c = 0; c < 3; c++) {
        box.lo[c] = this.x.box(c);
        box.hi[c] = this.x.box(c + 3);
      }
      positions.set(new Float32Array(this.mem.buffer, this.out, r * 3), i * 3);
      resume(s, this.x);
    }
    return r;
  }

  /**
   * Reads up to `count` plain face lines without a colour (corner counts of 3 to 32, indices
   * below `nv`) from the scanner's place. Their indices are then at the start of `indices()`,
   * the running corner totals from `len` (the end of each face, as parseAsciiBody's `starts`
   * holds them) in `ends()`; the scanner stands where the first record not read starts. Returns
   * how many.
   */
  faces(s: Scanner, count: number, nv: number, len: number): number {
    const r = this.x.faces(BYTES_AT + s.pos, this.n, s.line, BYTES_AT + s.lineStart, Math.min(count, KERNEL_CHUNK), nv, this.out, INDEX_ROOM, this.starts, len);
    if (r > 0) {
      plainKernelUse.records += r;
      resume(s, this.x);
    }
    return r;
  }

  /** The parse is done: its memory is left for the preparation's kernel (see kernel-memory.ts). */
  done(): void {
    leaveKernelMemory(this.mem);
  }

  /** The indices of the last faces() call, `count` of them. */
  indices(count: number): Uint32Array {
    return new Uint32Array(this.mem.buffer, this.out, count);
  }

  /** The face ends of the last faces() call, `count` of them. */
  ends(count: number): Uint32Array {
    return new Uint32Array(this.mem.buffer, this.starts, count);
  }
}
