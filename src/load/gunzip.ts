/**
 * Gzip-compressed files (`bunny.off.gz`, as some datasets ship them, or a server that stores them
 * so): the load decompresses them before the parse, with the platform's DecompressionStream
 * (browsers, workers and Node 18+). parseOff itself stays synchronous, and tells a caller that
 * hands it such bytes to decompress them first.
 */
/** The decompressed bytes of a gzip file; an Error with a plain message when they are broken. */
export async function gunzip(bytes: Uint8Array): Promise<ArrayBuffer> {
  if (typeof DecompressionStream === 'undefined') throw new Error('the file is gzip-compressed, and this browser cannot decompress it: decompress it first');
  try {
    const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('gzip'));
    return await new Response(stream).arrayBuffer();
  } catch (e) {
    throw new Error(`the file is gzip-compressed but could not be decompressed (${(e as Error).message || e}): it may be cut short`);
  }
}
