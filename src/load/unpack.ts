import { gunzip, isGzip } from './gunzip';
import { isZip, unzipOff } from './unzip';

/**
 * The bytes the parse reads: a gzip file decompressed, the first `.off` file of a ZIP archive
 * unpacked (and decompressed too when it is an `.off.gz`), any other bytes as they are. `notes`
 * says which file of an archive holding several was taken (a parse warning). Both load sites, the
 * page's and the worker's, call it before the parse; errors are Errors with plain messages.
 */
export async function unpack(bytes: ArrayBuffer): Promise<{ bytes: ArrayBuffer; notes: string[] }> {
  const notes: string[] = [];
  if (isZip(new Uint8Array(bytes))) {
    const z = await unzipOff(new Uint8Array(bytes));
    bytes = z.bytes;
    if (z.offFiles > 1) notes.push(`the ZIP archive holds ${z.offFiles} .off files: showing the first, ${z.name}`);
  }
  if (isGzip(new Uint8Array(bytes))) bytes = await gunzip(new Uint8Array(bytes));
  return { bytes, notes };
}
