/**
 * A kernel's WebAssembly module from its base64 bytes (see scripts/build-kernels.mjs), compiled
 * once; null where WebAssembly cannot run: an engine without it, or a Content-Security-Policy
 * that forbids compiling it (one without 'wasm-unsafe-eval'). The kernels' callers then take their
 * TypeScript paths.
 */
const modules = new Map<string, WebAssembly.Module | null>();

export function kernelModule(base64: string): WebAssembly.Module | null {
  let m = modules.get(base64);
  if (m === undefined) {
    try {
      const bin = atob(base64);
      const bytes = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
      m = new WebAssembly.Module(bytes);
    } catch {
      m = null;
    }
    modules.set(base64, m);
  }
  return m;
}

/** An instance of `m` over `memory` (the kernels import no more than it). */
export function kernelInstance<T>(m: WebAssembly.Module, memory: WebAssembly.Memory): T {
  return new WebAssembly.Instance(m, { env: { memory, abort() {} } }).exports as unknown as T;
}

/** Items (triangles, vertices) a kernel call takes at most: short calls, so that V8's optimised code takes over early (it replaces a WebAssembly function's first code only between calls; see off/plain-kernel.ts). */
export const KERNEL_CALL_ITEMS = 1 << 15;

/** Calls `f(from, to)` over [0, n) in pieces of KERNEL_CALL_ITEMS. */
export function inCalls(n: number, f: (from: number, to: number) => void): void {
  for (let i = 0; i < n; i += KERNEL_CALL_ITEMS) f(i, Math.min(n, i + KERNEL_CALL_ITEMS));
}
