/** Resolves a bundled model name (`bunny`) or a URL relative to the page. */
export function modelUrl(model: string, base: string): string {
  return /^[\w-]+$/.test(model) ? new URL(`models/${model}.off`, base).href : new URL(model, base).href;
}
