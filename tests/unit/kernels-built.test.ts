import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { builtPath, kernelModuleText, kernelSources } from '../../scripts/build-kernels.mjs';

// The committed WebAssembly (src/**/wasm/NAME.wasm.ts) must be what its AssemblyScript source
// compiles to: a kernel changed without `npm run kernels` fails here.

describe('the WebAssembly kernels', () => {
  it('are built from their sources as committed', async () => {
    const sources = kernelSources();
    expect(sources).toEqual(['src/mesh/wasm/edges.as.ts', 'src/mesh/wasm/prepare.as.ts', 'src/off/wasm/plain-records.as.ts']);
    for (const source of sources) {
      const committed = readFileSync(new URL(`../../${builtPath(source)}`, import.meta.url), 'utf8');
      expect(committed, `${builtPath(source)} is not what ${source} compiles to: run npm run kernels`).toBe(await kernelModuleText(source));
    }
  }, 60000);
});
