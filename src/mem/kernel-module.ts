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
