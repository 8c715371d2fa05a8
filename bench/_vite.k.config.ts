import { defineConfig } from 'vite';
import { assemblyScript } from '../scripts/assemblyscript.ts';
export default defineConfig({ plugins: [assemblyScript()], build: { outDir: 'bench/generated/lib-k', emptyOutDir: true, copyPublicDir: false, minify: false, lib: { entry: '/tmp/libentry.ts', formats: ['es'], fileName: () => 'lib.mjs' } } });
