// A Vite plugin: `import wasm from './x.as.ts?wasm'` compiles the AssemblyScript file x.as.ts to
// WebAssembly when the app, the library or the unit tests are built, and gives its bytes as a
// base64 string (a few kB, inside the module that imports it: no file to fetch, and the one-file
// library stays one file). The WebAssembly is never committed, so it cannot drift from its source.
import { readFile } from 'node:fs/promises';
import asc from 'assemblyscript/asc';
import type { Plugin } from 'vite';

const SUFFIX = '.as.ts?wasm';

export function assemblyScript(): Plugin {
  return {
    name: 'assemblyscript',
    enforce: 'pre',
    async load(id) {
      if (!id.endsWith(SUFFIX)) return null;
      const file = id.slice(0, -'?wasm'.length);
      this.addWatchFile(file);
      const source = await readFile(file, 'utf8');
      // the stub runtime (no garbage collector: the code allocates nothing), no assertions, the
      // memory given by the page (it holds the file's bytes)
      const { error, binary, stderr } = await asc.compileString({ 'kernel.ts': source }, { optimizeLevel: 3, shrinkLevel: 0, runtime: 'stub', noAssert: true, importMemory: true });
      if (error || !binary) throw new Error(`${file}: ${error?.message ?? 'no output'}\n${stderr.toString()}`);
      return `export default ${JSON.stringify(Buffer.from(binary).toString('base64'))};`;
    },
  };
}
