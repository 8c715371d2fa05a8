/** False in the library build (vite.lib.config.ts): parse on the main thread, no second file. */
declare const __SL_WORKERS__: boolean | undefined;
